#include "friction_law/runtime/validity_box.hpp"

#include <cmath>

namespace friction_law::runtime {

// The natural centre of a log-spaced range (used as the default R_a and E of `friction-law table`).
double Interval::geometric_centre() const noexcept {
  if (min == max) return min; // exactly the box value, so it stays in range
  return std::sqrt(min) * std::sqrt(max);
}

} // namespace friction_law::runtime
