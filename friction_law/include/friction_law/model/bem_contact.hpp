#pragma once
// Bulk deformation by the boundary-element method (thesis §5.2 and recommendation §8.2): a rigid
// flat pressed on a linear elastic half-space whose surface carries the heights of a HeightMap
// (the rough rubber surface). Polonsky & Keer (Wear 231, 1999) constrained conjugate gradients on
// the pressure, with the surface compliance applied by FFT: periodic (spectral kernel 2/(E*|q|))
// or non-periodic (DC-FFT, Liu, Wang & Liu, Wear 243, 2000). Method: docs/theory/bem.md.
//
// Conventions (SI units throughout).
//  * Heights h(x, y) point up, towards the flat: the highest point touches first.
//  * The elastic displacement u ≥ 0 points down, into the half-space; u = K p / E*.
//  * The flat sits at height z_f; gap g = z_f − h + u ≥ 0, pressure p ≥ 0 (compression
//    positive), and p·g = 0 in every cell.
//  * approach δ = max(h) − z_f: how far the flat has moved down from first touch of the undeformed
//    surface. Non-periodic: u is the true half-space displacement (zero far away), so δ is the
//    rigid-body approach (Hertz: δ = a²/R). Periodic: u has zero mean over the period (the q = 0
//    displacement of a periodic half-space is undefined), so δ is measured with the mean plane of
//    the deformed surface at the mean plane of the heights, and mean_gap = z_f − mean(h).
//  * Cells: the pressure is one value per grid point (i, j), acting on the dx × dy cell centred on
//    it; row-major with x fastest, like HeightMap.
#include "friction_law/model/height_map.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace friction_law::model {

struct BemOptions {
  bool periodic = true; // periodic kernel E*|q|/2, or non-periodic DC-FFT with zero padding
  // Convergence: residual <= relative_tolerance, where
  //   residual = max over cells of v_i / (max h − min h),
  //   v_i = |g_i| where p_i > 0 (contact cells must touch the flat),
  //   v_i = max(0, −g_i) where p_i = 0 (free cells must not penetrate it).
  // p ≥ 0 and the load (or flat position) hold exactly at every iteration, so this measures the
  // whole Karush–Kuhn–Tucker violation in units of the surface's height range.
  double relative_tolerance = 1e-8;
  int max_iterations = 10000; // conjugate-gradient iterations per solve, >= 1
};

struct BemSolution {
  std::size_t nx = 0, ny = 0;
  double dx = 0.0, dy = 0.0;
  std::vector<double> pressure; // p ≥ 0 [Pa] per cell, row-major like HeightMap
  // g ≥ 0 [m] per cell: exactly 0 on contact cells (p > 0); elsewhere max(0, z_f − h + u). The
  // values clipped this way are below relative_tolerance·(max h − min h).
  std::vector<double> gap;
  double total_load = 0.0;    // Σ p dx dy [N]
  double approach = 0.0;      // δ = max(h) − z_f [m] (see the conventions above)
  double mean_gap = 0.0;      // mean of gap over all cells [m]
  double contact_area = 0.0;  // (cells with p > 0) × dx dy [m²]
  double area_fraction = 0.0; // contact_area / (nx dx · ny dy)
  double max_pressure = 0.0;  // [Pa]
  int iterations = 0;         // conjugate-gradient iterations (summed over the root search of
                              // a non-periodic mean-gap solve)
  double residual = 0.0;      // final residual as defined in BemOptions
  bool converged = false;     // always true in a returned solution (failures throw)
};

namespace detail {
class BemSolverImpl;
}

// Holds the compliance kernel's transform and the FFT work arrays of one grid (size, spacing,
// periodicity), so a load path of solves pays for them once. The kernel is stored for E* = 1 and
// scaled per solve, so one solver serves every time-dependent modulus E*(t) = 2/φ(t).
// Not safe for concurrent solves on the same object (it owns the work arrays): use one solver
// per thread. Distinct solvers may run concurrently (FFTW planning is mutex-guarded).
class BemSolver {
public:
  // nx, ny >= 2; dx, dy finite and > 0; non-periodic grids need 4·nx·ny <= 2^28. Throws InputError.
  BemSolver(std::size_t nx, std::size_t ny, double dx, double dy, bool periodic);
  ~BemSolver();
  BemSolver(BemSolver&&) noexcept;
  BemSolver& operator=(BemSolver&&) noexcept;

  std::size_t nx() const noexcept;
  std::size_t ny() const noexcept;
  double dx() const noexcept;
  double dy() const noexcept;
  bool periodic() const noexcept;

  // The surface must have the solver's grid; options.periodic is ignored (the solver's own
  // periodicity applies). warm_start: a previous solution on the same grid whose pressure starts
  // the iteration (rescaled to the new load), e.g. the previous point of a load path.
  // Throws InputError for invalid inputs, NumericalError when not converged within max_iterations.
  BemSolution solve_under_load(const HeightMap& surface, double reduced_modulus, double total_load,
                               const BemOptions& options = {}, const BemSolution* warm_start = nullptr);
  // mean_gap > 0. When mean_gap is at least that of the untouched surface, the flat does not touch:
  // the solution has p = 0 everywhere (no error). Periodic: one displacement-controlled solve.
  // Non-periodic: the mean displacement depends on p, so the approach is found by bracketed root
  // finding (the project's Illinois regula falsi, root_finding.hpp), each step warm-started from the last.
  BemSolution solve_at_mean_gap(const HeightMap& surface, double reduced_modulus, double mean_gap,
                                const BemOptions& options = {}, const BemSolution* warm_start = nullptr);
  // Displacement control: the flat at approach δ (finite; δ <= 0 gives no contact).
  BemSolution solve_at_approach(const HeightMap& surface, double reduced_modulus, double approach,
                                const BemOptions& options = {}, const BemSolution* warm_start = nullptr);

private:
  std::unique_ptr<detail::BemSolverImpl> impl_;
};

// Rigid flat pressed on the elastic half-space whose surface has the given heights (the rough rubber
// surface; its highest point touches first). E* = reduced modulus [Pa], total_load > 0 [N].
// Each call builds a BemSolver for the surface's grid; hold a BemSolver for repeated solves.
BemSolution solve_bem_under_load(const HeightMap& surface, double reduced_modulus, double total_load,
                                 const BemOptions& options = {}, const BemSolution* warm_start = nullptr);
BemSolution solve_bem_at_mean_gap(const HeightMap& surface, double reduced_modulus, double mean_gap,
                                  const BemOptions& options = {}, const BemSolution* warm_start = nullptr);

} // namespace friction_law::model
