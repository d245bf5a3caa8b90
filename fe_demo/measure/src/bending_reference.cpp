#include "fe_demo/measure/bending_reference.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace fe_demo::measure {

namespace {
void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("bending reference: ") + what + " must be positive and finite");
  }
}
void require_material(const BendingMaterial& m) {
  require_positive(m.youngs_modulus, "E");
  require_positive(m.yield_stress, "yield stress");
  if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5)) {
    throw std::invalid_argument("bending reference: Poisson's ratio must lie in (-1, 0.5)");
  }
}
} // namespace

double plane_strain_modulus(const BendingMaterial& m) {
  return m.youngs_modulus / (1.0 - m.poisson_ratio * m.poisson_ratio);
}

// Von Mises with σ_z = (σ_x + σ_y)/2 and σ_y = 0 in the strip: yield at σ_x = 2σ_y/√3.
double plane_strain_yield_stress(const BendingMaterial& m) { return 2.0 * m.yield_stress / std::sqrt(3.0); }

double elastic_limit_radius(double thickness, const BendingMaterial& m) {
  require_material(m);
  require_positive(thickness, "thickness");
  return plane_strain_modulus(m) * thickness / (2.0 * plane_strain_yield_stress(m));
}

double bending_parameter(double loaded_radius, double thickness, const BendingMaterial& m) {
  require_positive(loaded_radius, "loaded radius");
  return 0.5 * loaded_radius / elastic_limit_radius(thickness, m);
}

double springback_ratio(double x) {
  if (!(x >= 0.0)) throw std::invalid_argument("bending reference: x must be non-negative");
  return x >= 0.5 ? 0.0 : 1.0 - 3.0 * x + 4.0 * x * x * x;
}

double springback_radius(double loaded_radius, double thickness, const BendingMaterial& m) {
  const double ratio = springback_ratio(bending_parameter(loaded_radius, thickness, m));
  return ratio > 0.0 ? loaded_radius / ratio : std::numeric_limits<double>::infinity();
}

// 1/ρ_f = 1/ρ − 3k + 4k³ρ² with k = σ'/(E't), decreasing in ρ on (0, ρ_e] (its derivative is
// (8x³ − 1)/ρ² < 0): bisection on that bracket, to the last bit.
double loaded_radius_for_springback(double springback_radius_target, double thickness, const BendingMaterial& m) {
  require_positive(springback_radius_target, "springback radius");
  const double rho_e = elastic_limit_radius(thickness, m);
  const double k = 0.5 / rho_e;
  const double target = 1.0 / springback_radius_target;
  auto inverse_rf = [k](double rho) { return 1.0 / rho - 3.0 * k + 4.0 * k * k * k * rho * rho; };
  double lo = 0.0, hi = rho_e;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid > 0.0 && inverse_rf(mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double springback_radius_for_punch(double punch_radius, double thickness, const BendingMaterial& m) {
  require_positive(punch_radius, "punch radius");
  return springback_radius(punch_radius + 0.5 * thickness, thickness, m);
}

double punch_radius_for_springback(double springback_radius_target, double thickness, const BendingMaterial& m) {
  return loaded_radius_for_springback(springback_radius_target, thickness, m) - 0.5 * thickness;
}

} // namespace fe_demo::measure
