#include "fe_demo/materials/voce_hardening.hpp"

#include "friction_law/errors/input_error.hpp"

#include <algorithm>
#include <cmath>

namespace fe_demo::materials {

double VoceHardening::flow_stress(double eps_p) const { return sigma_0 + Q * (-std::expm1(-b * eps_p)); }

double VoceHardening::slope(double eps_p) const { return Q * b * std::exp(-b * eps_p); }

void validate(const VoceHardening& h) {
  friction_law::require_positive("sigma_0 (initial yield stress, Pa)", h.sigma_0);
  friction_law::require_non_negative("Q (Voce saturation stress, Pa)", h.Q);
  friction_law::require_non_negative("b (Voce saturation rate)", h.b);
}

namespace {

// (e^y - 1)/y, increasing from 1 at y = 0; the fit solves g(y) = target for y = b eps_pu.
double growth(double y) { return y < 1e-8 ? 1.0 + 0.5 * y : std::expm1(y) / y; }

double solve_growth(double target) {
  double lo = 0.0, hi = 1.0;
  while (growth(hi) < target) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (growth(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

} // namespace

VoceHardening fit_voce_to_tensile_test(const TensileData& d) {
  friction_law::require_positive("E (Young's modulus, Pa)", d.youngs_modulus);
  friction_law::require_positive("yield stress (Pa)", d.yield_stress);
  friction_law::require_open_range("uniform elongation (engineering)", d.uniform_elongation, 0.0, 1.0);
  const double eps_u = std::log1p(d.uniform_elongation);
  const double sigma_u = d.ultimate_strength * (1.0 + d.uniform_elongation);
  // The UTS must lie above the yield stress in engineering terms too, else no Voce curve
  // starting at sigma_0 reaches it.
  friction_law::require_in_range("ultimate strength (engineering, Pa)", d.ultimate_strength,
                                 d.yield_stress * std::exp(-eps_u) * (1.0 + 1e-12), d.youngs_modulus);
  const double eps_pu = eps_u - sigma_u / d.youngs_modulus;
  friction_law::require_positive("plastic strain at the UTS (eps_u - sigma_u/E)", eps_pu);
  const double H = sigma_u / (1.0 - sigma_u / d.youngs_modulus);
  // Q (1 - x) = sigma_u - sigma_0 and Q b x = H with x = exp(-b eps_pu) give
  // (e^y - 1)/y = (sigma_u - sigma_0)/(H eps_pu), y = b eps_pu.
  const double target = (sigma_u - d.yield_stress) / (H * eps_pu);
  if (!(target > 1.0))
    throw friction_law::InputError("uniform elongation (engineering)", d.uniform_elongation,
                                   "small enough that the Considere slope is reachable by a saturating law: "
                                   "(sigma_u - sigma_0) > H eps_pu");
  const double y = solve_growth(target);
  const double b = y / eps_pu;
  return {d.yield_stress, H * std::exp(y) / b, b};
}

double engineering_stress(const VoceHardening& h, double youngs_modulus, double eps) {
  // Solve r(sigma) = eps - sigma/E - eps_p(sigma) = 0 along the curve by Newton on eps_p.
  if (eps <= h.sigma_0 / youngs_modulus) return youngs_modulus * eps * std::exp(-eps);
  double eps_p = std::max(0.0, eps - h.flow_stress(0.0) / youngs_modulus);
  for (int i = 0; i < 100; ++i) {
    const double r = eps - eps_p - h.flow_stress(eps_p) / youngs_modulus;
    const double dr = -1.0 - h.slope(eps_p) / youngs_modulus;
    const double step = -r / dr;
    eps_p = std::max(0.0, eps_p + step);
    if (std::abs(step) < 1e-15) break;
  }
  return h.flow_stress(eps_p) * std::exp(-eps);
}

} // namespace fe_demo::materials
