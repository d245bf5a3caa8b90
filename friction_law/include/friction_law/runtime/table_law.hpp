#pragma once
// A law given by values on a grid over (p_n, R_a, E), interpolated multilinearly in log space:
// ln y is multilinear in (ln p_n, ln R_a, ln E) inside each cell, so any power law is reproduced
// exactly and only curvature in log-log space costs accuracy (docs/law-file.md, resolution study).
// Stored quantities: tau_s [Pa] and, optionally, delta_l [m]; values must be > 0.
#include "friction_law/runtime/point_values.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace friction_law::runtime {

// Nodes per non-degenerate axis chosen by the resolution study (docs/law-file.md).
inline constexpr std::size_t default_table_nodes_per_axis = 16;

// Smallest accepted difference of the logarithms of neighbouring nodes (relative spacing 1e-6):
// closer nodes carry no information a law file could use and make the log-space cells singular.
inline constexpr double table_min_log_spacing = 1e-6;

struct TableGrid {
  std::vector<double> p_n; // [Pa], strictly increasing (see table_min_log_spacing), > 0; size 1 = the law ignores p_n
  std::vector<double> R_a; // [m]
  std::vector<double> E;   // [Pa]
  std::size_t size() const noexcept { return p_n.size() * R_a.size() * E.size(); }
  // Flat index of node (i, j, k): p_n runs fastest, E slowest.
  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const noexcept {
    return i + p_n.size() * (j + R_a.size() * k);
  }
};

// n log-spaced nodes from lo to hi (n = 1 gives {lo}); the ends are exactly lo and hi.
std::vector<double> log_spaced(double lo, double hi, std::size_t n);

class TableLaw {
public:
  // Throws LawError naming "grid.p_n[3]", "tau_s", "delta_l[7]", ... . delta_l empty = none.
  TableLaw(TableGrid grid, std::vector<double> tau_s, std::vector<double> delta_l = {});

  const TableGrid& grid() const noexcept { return grid_; }
  const std::vector<double>& tau_s() const noexcept { return tau_; }
  const std::vector<double>& delta_l() const noexcept { return delta_; }
  // Outside the grid the end cells are continued (power-law extrapolation in log space).
  PointValues at(double p_n, double R_a, double E) const noexcept;

private:
  struct Cell {
    std::size_t i; // lower node
    double t;      // position in the cell, 0 at node i, 1 at node i + 1 (may leave [0, 1])
    double inv_h;  // 1/(ln x_{i+1} - ln x_i), 0 on a degenerate axis
  };

public:
  // The R_a and E cells, found once per call, or once per batch when all points share R_a and E.
  struct Surface {
    Cell r, e;
  };
  Surface surface(double R_a, double E) const noexcept;
  PointValues at_surface(double p_n, const Surface& s) const noexcept;

  // The table along p_n at one (R_a, E), already interpolated in E and R_a: for points sharing R_a
  // and E (law_batch.cpp) at_surface reduces to a lerp between two neighbours of this slice, with
  // the same arithmetic. Only for log-spaced (or single) p_n nodes, at most max_slice_nodes.
  static constexpr std::size_t max_slice_nodes = 256;
  struct PressureSlice {
    std::array<double, max_slice_nodes + 1> ln_tau, ln_delta; // per p_n node; a single node is repeated
    double ln_first, inv_step, last_cell; // cell of ln p_n: (ln p_n - ln_first) inv_step in [0, last_cell]
    bool degenerate;                      // one p_n node: the law ignores p_n
    bool has_delta;
  };
  // False (out unwritten) when the p_n nodes are not log-spaced or too many.
  bool pressure_slice(const Surface& s, PressureSlice& out) const noexcept;

private:
  // The bodies of surface and at_surface, inlined into at (defined and used in table_law.cpp only).
  [[gnu::always_inline]] inline Surface locate_surface(double R_a, double E) const noexcept;
  [[gnu::always_inline]] inline PointValues interpolate(double p_n, const Surface& s) const noexcept;

  class LogAxis {
  public:
    LogAxis() = default;
    explicit LogAxis(const std::vector<double>& nodes);
    bool degenerate() const noexcept { return degenerate_; }
    bool uniform() const noexcept { return uniform_; }
    double ln_first() const noexcept { return ln_first_; }
    double inv_step() const noexcept { return inv_step_; }
    double last_cell() const noexcept { return last_cell_; }
    std::size_t size() const noexcept { return ln_.size(); }
    [[gnu::always_inline]] inline TableLaw::Cell locate(double ln_x) const noexcept;

  private:
    std::vector<double> ln_, inv_h_;
    double ln_first_ = 0.0, inv_step_ = 0.0, last_cell_ = 0.0; // last_cell_ = n - 2
    bool uniform_ = false;
    bool degenerate_ = true;
  };

  TableGrid grid_;
  std::vector<double> tau_, delta_;
  std::vector<std::array<double, 2>> ln_values_; // (ln tau_s, ln delta_l) per node, together in memory
  std::array<LogAxis, 3> axes_;
  std::array<std::size_t, 3> strides_{}; // 0 on degenerate axes, so one code path serves all shapes
  std::size_t row_ = 0, plane_ = 0;      // n_p and n_p n_R: grid_.index without reading the vectors
  bool has_delta_ = false;
};

} // namespace friction_law::runtime
