#pragma once
// Bracketed scalar root finding shared by the models: Illinois-modified regula falsi, which keeps
// the bracket (so it cannot diverge) and converges superlinearly; bisection steps guard it when the
// bracket stops shrinking. The caller supplies a bracket with f(lo) < 0 <= f(hi).
#include <cmath>

namespace friction_law::model {

struct RootResult {
  double x;
  double fx;
  int iterations;
  bool converged;
};

// Stops when hi − lo <= relative_tolerance · |hi| or |f| <= absolute_tolerance.
template <class F>
RootResult find_bracketed_root(F&& f, double lo, double hi, double f_lo, double f_hi, double relative_tolerance,
                               double absolute_tolerance, int max_iterations = 200) {
  int side = 0; // which end was kept last time, for the Illinois halving
  double x = hi, fx = f_hi;
  for (int it = 1; it <= max_iterations; ++it) {
    const double width = hi - lo;
    x = (f_hi - f_lo) != 0.0 ? hi - f_hi * width / (f_hi - f_lo) : 0.5 * (lo + hi);
    // Fall back to bisection when the secant point hugs an end of the bracket.
    if (!(x > lo + 0.01 * width && x < hi - 0.01 * width)) x = 0.5 * (lo + hi);
    fx = f(x);
    if (std::abs(fx) <= absolute_tolerance) return {x, fx, it, true};
    if (fx < 0.0) {
      lo = x, f_lo = fx;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = x, f_hi = fx;
      if (side == +1) f_lo *= 0.5;
      side = +1;
    }
    if (hi - lo <= relative_tolerance * std::abs(hi)) return {hi, f_hi, it, true};
  }
  return {x, fx, max_iterations, false};
}

} // namespace friction_law::model
