#pragma once
// What each kind of law computes at a point strictly inside its domain (p_n > 0, R_a > 0, E > 0):
// the coefficient and the limiting displacement with their p_n-derivatives. The Law applies the
// validity box, the out-of-range policy and the p_n -> 0 regularisation on top (law.hpp).

namespace friction_law::runtime {

struct PointValues {
  double tau_s;     // [Pa]
  double mu_s;      // tau_s/p_n [-]
  double dmu_dp;    // [1/Pa]
  double delta_l;   // [m], 0 when the law defines no limiting displacement
  double ddelta_dp; // [m/Pa]
};

} // namespace friction_law::runtime
