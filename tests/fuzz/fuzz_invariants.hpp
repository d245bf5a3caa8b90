#pragma once
// What every fuzz target checks beyond the sanitizers: an invariant of the documented contract
// that fails aborts the run, so libFuzzer keeps the input as a crash (docs/reliability.md).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <limits>

namespace fuzz {

inline void require(bool holds, const char* invariant) {
  if (holds) return;
  std::fprintf(stderr, "fuzz invariant violated: %s\n", invariant);
  std::abort();
}

inline bool all_finite(std::initializer_list<double> values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

// |tau| <= limit to within the rounding of a 2-vector's length (the slip branch is tau_lim * u/|u|):
// 4 ulp relative, and 4 times the smallest subnormal where the tractions themselves are subnormal.
inline bool within_limit(double t0, double t1, double limit) {
  return std::hypot(t0, t1) <=
         limit * (1.0 + 4 * std::numeric_limits<double>::epsilon()) + 4 * std::numeric_limits<double>::denorm_min();
}

} // namespace fuzz
