#include "friction_law/runtime/table_law.hpp"

#include "friction_law/runtime/law_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace friction_law::runtime {
namespace {

std::string indexed(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

void check_axis(const std::vector<double>& nodes, const std::string& field) {
  if (nodes.empty()) throw LawError(field, "field '" + field + "' must hold at least one node");
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (!(std::isfinite(nodes[i]) && nodes[i] > 0.0))
      throw LawError(indexed(field, i),
                     "field '" + indexed(field, i) + "' must be a finite number > 0" + got(nodes[i]));
    if (i > 0 && !(nodes[i] > nodes[i - 1]))
      throw LawError(indexed(field, i), "field '" + indexed(field, i) + "' must be > " + indexed(field, i - 1) +
                                            " (grid nodes strictly increasing)" + got(nodes[i]));
    // Interpolation divides by the spacing of the logarithms: nodes that differ in the last digits
    // have (nearly) equal logarithms and would make the cell search divide by zero.
    if (i > 0 && !(std::log(nodes[i]) - std::log(nodes[i - 1]) >= table_min_log_spacing))
      throw LawError(indexed(field, i), "field '" + indexed(field, i) + "' must be >= " + indexed(field, i - 1) +
                                            " * exp(" + number_text(table_min_log_spacing) +
                                            ") (minimum node spacing in log space)" + got(nodes[i]));
  }
}

// Values are interpolated as logarithms: zero or negative values have none, so they are refused
// here rather than replaced by an invented floor (docs/law-file.md, "zero values").
void check_values(const std::vector<double>& v, std::size_t expected, const std::string& field, const char* unit) {
  if (v.size() != expected)
    throw LawError(field, "field '" + field + "' has " + std::to_string(v.size()) + " values; the grid needs " +
                              std::to_string(expected) + " (n_p_n * n_R_a * n_E)");
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(std::isfinite(v[i]) && v[i] > 0.0))
      throw LawError(indexed(field, i), "field '" + indexed(field, i) + "' must be a finite number > 0 (" + unit +
                                            "; log-space interpolation admits no zeros)" + got(v[i]));
}

} // namespace

std::vector<double> log_spaced(double lo, double hi, std::size_t n) {
  // Through log10, so that decade grids (1e3 ... 1e6 with 3k + 1 nodes) hit the decades exactly.
  std::vector<double> v(n, lo);
  const double l0 = std::log10(lo), l1 = std::log10(hi);
  for (std::size_t i = 1; i < n; ++i)
    v[i] = std::pow(10.0, l0 + (l1 - l0) * static_cast<double>(i) / static_cast<double>(n - 1));
  if (n > 1) v.back() = hi;
  return v;
}

TableLaw::LogAxis::LogAxis(const std::vector<double>& nodes) {
  for (double x : nodes) ln_.push_back(std::log(x));
  for (std::size_t i = 0; i + 1 < ln_.size(); ++i) inv_h_.push_back(1.0 / (ln_[i + 1] - ln_[i]));
  degenerate_ = ln_.size() < 2;
  if (degenerate_) return;
  ln_first_ = ln_.front();
  last_cell_ = static_cast<double>(ln_.size() - 2);
  // Log-spaced nodes (the usual case) are found by arithmetic instead of a search.
  const double step = (ln_.back() - ln_.front()) / static_cast<double>(ln_.size() - 1);
  uniform_ = true;
  for (std::size_t i = 0; i + 1 < ln_.size(); ++i)
    uniform_ = uniform_ && std::abs((ln_[i + 1] - ln_[i]) - step) <= 1e-9 * step;
  inv_step_ = 1.0 / step;
}

inline TableLaw::Cell TableLaw::LogAxis::locate(double ln_x) const noexcept {
  if (degenerate_) return {0, 0.0, 0.0};
  if (uniform_) {
    // Log-spaced nodes: the cell follows from arithmetic, clamped in floating point (branch-free,
    // and the integer conversion never sees an out-of-range value). Next to a node, rounding may
    // pick the neighbouring cell with t = 1 - 1e-16 instead of t = 0: the value differs by rounding.
    const double s = (ln_x - ln_first_) * inv_step_;
    // max(0, s) before min: a NaN s becomes cell 0 (then a NaN result, reported by the caller)
    // instead of an undefined conversion.
    const auto i = static_cast<std::int64_t>(std::min(std::max(0.0, s), last_cell_));
    return {static_cast<std::size_t>(i), s - static_cast<double>(i), inv_step_};
  }
  const auto it = std::upper_bound(ln_.begin() + 1, ln_.end() - 1, ln_x);
  const auto i = static_cast<std::size_t>(it - ln_.begin()) - 1;
  return {i, (ln_x - ln_[i]) * inv_h_[i], inv_h_[i]};
}

TableLaw::TableLaw(TableGrid grid, std::vector<double> tau_s, std::vector<double> delta_l)
    : grid_(std::move(grid)), tau_(std::move(tau_s)), delta_(std::move(delta_l)) {
  check_axis(grid_.p_n, "grid.p_n");
  check_axis(grid_.R_a, "grid.R_a");
  check_axis(grid_.E, "grid.E");
  check_values(tau_, grid_.size(), "tau_s", "Pa");
  if (!delta_.empty()) check_values(delta_, grid_.size(), "delta_l", "m");
  axes_ = {LogAxis(grid_.p_n), LogAxis(grid_.R_a), LogAxis(grid_.E)};
  const std::size_t np = grid_.p_n.size(), nr = grid_.R_a.size();
  strides_ = {axes_[0].degenerate() ? std::size_t{0} : std::size_t{1}, axes_[1].degenerate() ? std::size_t{0} : np,
              axes_[2].degenerate() ? std::size_t{0} : np * nr};
  row_ = np;
  plane_ = np * nr;
  has_delta_ = !delta_.empty();
  ln_values_.resize(tau_.size());
  for (std::size_t i = 0; i < tau_.size(); ++i)
    ln_values_[i] = {std::log(tau_[i]), delta_.empty() ? 0.0 : std::log(delta_[i])};
}

namespace {

// (ln tau_s, ln delta_l) interpolated together, as one two-lane SSE2 vector (GCC vector extension):
// both quantities cost the arithmetic of one.
using Pair = double __attribute__((vector_size(16)));
inline Pair load(const std::array<double, 2>& a) noexcept {
  Pair p;
  std::memcpy(&p, a.data(), sizeof p);
  return p;
}
inline Pair lerp(Pair a, Pair b, double t) noexcept { return a + t * (b - a); }
inline Pair lerp(const std::array<double, 2>& a, const std::array<double, 2>& b, double t) noexcept {
  return lerp(load(a), load(b), t);
}

} // namespace

inline TableLaw::Surface TableLaw::locate_surface(double R_a, double E) const noexcept {
  return {axes_[1].locate(axes_[1].degenerate() ? 0.0 : std::log(R_a)),
          axes_[2].locate(axes_[2].degenerate() ? 0.0 : std::log(E))};
}

inline PointValues TableLaw::interpolate(double p_n, const Surface& s) const noexcept {
  const Cell cp = axes_[0].locate(axes_[0].degenerate() ? 0.0 : std::log(p_n));
  const Cell& cr = s.r;
  const Cell& ce = s.e;
  // Trilinear in the log coordinates, E first, then R_a, then p_n (whose difference gives the
  // p_n-slope). On a degenerate axis the stride is 0 and t = 0, so one code path serves all shapes.
  const std::array<double, 2>* v = &ln_values_[cp.i + row_ * cr.i + plane_ * ce.i];
  const std::size_t sp = strides_[0], sr = strides_[1], se = strides_[2];
  const Pair p0r0 = lerp(v[0], v[se], ce.t), p0r1 = lerp(v[sr], v[sr + se], ce.t);
  const Pair p1r0 = lerp(v[sp], v[sp + se], ce.t), p1r1 = lerp(v[sp + sr], v[sp + sr + se], ce.t);
  const Pair p0 = lerp(p0r0, p0r1, cr.t), p1 = lerp(p1r0, p1r1, cr.t);
  const Pair f = lerp(p0, p1, cp.t);
  const Pair g = (p1 - p0) * cp.inv_h; // d ln y/d ln p
  const double g_tau = g[0], g_delta = g[1];
  const double inv_p = 1.0 / p_n; // one division (see PowerLaw::at)
  const double tau = std::exp(f[0]), mu = tau * inv_p;
  PointValues out{tau, mu, (g_tau - 1.0) * mu * inv_p, 0.0, 0.0}; // mu = tau/p: d ln mu/d ln p = g - 1
  if (has_delta_) {
    out.delta_l = std::exp(f[1]);
    out.ddelta_dp = g_delta * out.delta_l * inv_p;
  }
  return out;
}

bool TableLaw::pressure_slice(const Surface& s, PressureSlice& out) const noexcept {
  const LogAxis& axis = axes_[0];
  const std::size_t n = axis.size();
  if (n > max_slice_nodes || !(axis.degenerate() || axis.uniform())) return false;
  // Node i of the slice is what interpolate calls p0 for a point in cell i (and p1 for cell i - 1).
  const std::array<double, 2>* v = &ln_values_[row_ * s.r.i + plane_ * s.e.i];
  const std::size_t sp = strides_[0], sr = strides_[1], se = strides_[2];
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<double, 2>* w = v + i * sp;
    const Pair node = lerp(lerp(w[0], w[se], s.e.t), lerp(w[sr], w[sr + se], s.e.t), s.r.t);
    out.ln_tau[i] = node[0];
    out.ln_delta[i] = node[1];
  }
  out.ln_tau[n] = out.ln_tau[n - 1];
  out.ln_delta[n] = out.ln_delta[n - 1];
  out.degenerate = axis.degenerate();
  out.ln_first = axis.ln_first();
  out.inv_step = axis.degenerate() ? 0.0 : axis.inv_step();
  out.last_cell = axis.last_cell();
  out.has_delta = has_delta_;
  return true;
}

TableLaw::Surface TableLaw::surface(double R_a, double E) const noexcept { return locate_surface(R_a, E); }

PointValues TableLaw::at_surface(double p_n, const Surface& s) const noexcept { return interpolate(p_n, s); }

PointValues TableLaw::at(double p_n, double R_a, double E) const noexcept {
  return interpolate(p_n, locate_surface(R_a, E));
}

} // namespace friction_law::runtime
