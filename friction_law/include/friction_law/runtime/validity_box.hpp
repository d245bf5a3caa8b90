#pragma once
// The box in (p_n, R_a, E) where a law claims to be valid (closed intervals, SI units).
#include <algorithm>

namespace friction_law::runtime {

struct Interval {
  double min = 0.0;
  double max = 0.0;
  bool contains(double x) const noexcept { return x >= min && x <= max; }
  double clamp(double x) const noexcept { return std::clamp(x, min, max); }
  double geometric_centre() const noexcept;
};

struct ValidityBox {
  Interval p_n; // nominal pressure [Pa], min > 0
  Interval R_a; // average roughness [m], min > 0
  Interval E;   // rubber elasticity modulus [Pa], min > 0
  bool contains(double p, double ra, double e) const noexcept {
    return p_n.contains(p) && R_a.contains(ra) && E.contains(e);
  }
};

} // namespace friction_law::runtime
