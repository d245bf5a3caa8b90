#pragma once
// The chapter 7 form, per unit nominal area: y = C p_n^a R_a^b E^c for y = tau_s = F_s/A_n [Pa]
// and y = delta_l [m], with p_n [Pa], R_a [m], E [Pa]. Eqs. 7.1-7.4 are special cases with one
// exponent zero; mu = 0.0082 p_n^0.28 (§7.2) is tau_s = 0.0082 p_n^1.28.
#include "friction_law/runtime/point_values.hpp"

#include <cmath>
#include <optional>

namespace friction_law::runtime {

struct PowerLawTerm {
  double coefficient = 1.0; // C, in the SI units that make y come out in Pa (tau_s) or m (delta_l)
  double p_n = 0.0;         // exponent a of p_n
  double R_a = 0.0;         // exponent b of R_a
  double E = 0.0;           // exponent c of E
};

class PowerLaw {
public:
  // coefficient finite > 0, exponents finite. Throws LawError naming "tau_s.*" / "delta_l.*".
  explicit PowerLaw(PowerLawTerm tau_s, std::optional<PowerLawTerm> delta_l = std::nullopt);

  const PowerLawTerm& tau_s() const noexcept { return tau_.term; }
  const std::optional<PowerLawTerm>& delta_l() const noexcept { return delta_term_; }

  // The R_a- and E-part of the exponents, b ln(R/R_ref) + c ln(E/E_ref), for tau_s and delta_l:
  // computed once per call, or once per batch when all points share R_a and E (law.hpp).
  struct Surface {
    double tau, delta;
  };
  Surface surface(double R_a, double E) const noexcept;
  PointValues at_surface(double p_n, const Surface& s) const noexcept;
  PointValues at(double p_n, double R_a, double E) const noexcept { return at_surface(p_n, surface(R_a, E)); }

  // What at_surface computes, as constants for a loop over p_n (law_batch.cpp):
  // y = y_ref exp(a ln(p_n/p_ref) + surface) for tau_s and delta_l (delta_l.y_ref = 0: none).
  struct Exponential {
    double y_ref, a, surface;
  };
  struct PressureForm {
    Exponential tau, delta;
    double inv_p_ref;
  };
  PressureForm pressure_form(const Surface& s) const noexcept {
    return {
        {tau_.y_ref, tau_.term.p_n, s.tau}, {delta_term_ ? delta_.y_ref : 0.0, delta_.term.p_n, s.delta}, inv_p_ref};
  }
  bool uses_R_a() const noexcept { return uses_R_a_; }
  bool uses_E() const noexcept { return uses_E_; }

private:
  // y = y_ref exp(a ln(p/p_ref) + b ln(R/R_ref) + c ln(E/E_ref)): the logarithms stay small, so
  // the result keeps ~1e-15 relative accuracy even for coefficients like 6e12 (eq. 7.3 in SI).
  struct Scaled {
    PowerLawTerm term;
    double y_ref;
  };
  static Scaled scale(const PowerLawTerm& t, const char* field);

  // Reference point of the scaled form: typical magnitudes of rubber-pad contact (Table 7.1).
  static constexpr double p_ref = 1e5, R_ref = 1e-6, E_ref = 1e7; // Pa, m, Pa
  static constexpr double inv_p_ref = 1.0 / p_ref, inv_R_ref = 1.0 / R_ref, inv_E_ref = 1.0 / E_ref;

  Scaled tau_;
  Scaled delta_;
  std::optional<PowerLawTerm> delta_term_;
  bool uses_R_a_ = false;
  bool uses_E_ = false;
};

// Inline: they are the hot path of every FE integration point.
inline PowerLaw::Surface PowerLaw::surface(double R_a, double E) const noexcept {
  // Logarithms only for the variables the law depends on (eqs. 7.1-7.4 use two of three).
  const double lr = uses_R_a_ ? std::log(R_a * inv_R_ref) : 0.0;
  const double le = uses_E_ ? std::log(E * inv_E_ref) : 0.0;
  return {tau_.term.R_a * lr + tau_.term.E * le, delta_.term.R_a * lr + delta_.term.E * le};
}

inline PointValues PowerLaw::at_surface(double p_n, const Surface& s) const noexcept {
  const double lp = std::log(p_n * inv_p_ref);
  // One division, computed while exp runs: chained divisions cost more than the exponentials.
  const double inv_p = 1.0 / p_n;
  const double a = tau_.term.p_n;
  const double tau = tau_.y_ref * std::exp(a * lp + s.tau);
  const double mu = tau * inv_p;
  PointValues v{tau, mu, (a - 1.0) * mu * inv_p, 0.0, 0.0}; // d(k p^(a-1))/dp = (a-1) mu/p
  if (delta_term_) {
    const double ad = delta_.term.p_n;
    v.delta_l = delta_.y_ref * std::exp(ad * lp + s.delta);
    v.ddelta_dp = ad * v.delta_l * inv_p;
  }
  return v;
}

} // namespace friction_law::runtime
