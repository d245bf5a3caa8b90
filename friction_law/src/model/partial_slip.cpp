#include "friction_law/model/partial_slip.hpp"

#include "friction_law/model/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace friction_law::model {

using std::numbers::pi;

namespace {
void require_tangential_load(double tangential_load, double limit) {
  require_positive("F_t limit", limit);
  require_in_range("F_t", tangential_load, 0.0, limit);
}
} // namespace

double elastic_shear_compliance(double shear_modulus) {
  require_positive("G", shear_modulus);
  return 1.0 / shear_modulus;
}

double load_controlled_shear_compliance(const ViscoelasticMaterial& material, double t) {
  require_non_negative("t", t);
  return 2.0 * material.creep_compliance(t);
}

double displacement_controlled_shear_compliance(const ViscoelasticMaterial& material, double t) {
  require_non_negative("t", t);
  return 2.0 / material.relaxation_modulus(t);
}

double stick_radius(double contact_radius, double tangential_load, double limit) {
  require_non_negative("a", contact_radius);
  require_tangential_load(tangential_load, limit);
  return contact_radius * std::cbrt(std::max(0.0, 1.0 - tangential_load / limit)); // eq. 4.34
}

double partial_slip_shear_stress(double r, double contact_radius, double stick_radius, double limit) {
  const double a = contact_radius, c = stick_radius;
  r = std::abs(r);
  if (r >= a || a <= 0.0) return 0.0;
  const double scale = 3.0 * limit / (2.0 * pi * a * a * a);
  double tau = scale * std::sqrt(a * a - r * r);      // slip annulus, eq. 4.33
  if (r < c) tau -= scale * std::sqrt(c * c - r * r); // stick zone
  return tau;
}

double no_slip_shear_stress(double r, double contact_radius, double tangential_load) {
  const double a = contact_radius;
  r = std::abs(r);
  if (r >= a) return r == a ? INFINITY : 0.0;
  const double tau0 = tangential_load / (2.0 * pi * a * a); // eq. 4.29
  return tau0 / std::sqrt(1.0 - (r / a) * (r / a));
}

double partial_slip(double r, double contact_radius, double stick_radius, double limit, double shear_compliance,
                    double poisson_ratio) {
  const double a = contact_radius, c = stick_radius;
  r = std::abs(r);
  if (r <= c || r > a || a <= 0.0) return 0.0;
  const double q = c / r;
  const double shape = (1.0 - 2.0 / pi * std::asin(q)) * (1.0 - 2.0 * q * q) + 2.0 / pi * q * std::sqrt(1.0 - q * q);
  return 3.0 * limit * shear_compliance * (2.0 - poisson_ratio) / (32.0 * a) * shape; // eq. 4.35 / 4.43
}

double tangential_displacement(double contact_radius, double tangential_load, double limit, double shear_compliance,
                               double poisson_ratio) {
  require_positive("a", contact_radius);
  require_tangential_load(tangential_load, limit);
  // 1 − (1 − x)^{2/3} through expm1/log1p keeps precision at small x, the linear branch of eq. 4.30.
  const double shape = -std::expm1(2.0 / 3.0 * std::log1p(-tangential_load / limit));
  return 3.0 * limit * shear_compliance * (2.0 - poisson_ratio) / (16.0 * contact_radius) * shape; // eq. 4.36
}

double initial_tangential_compliance(double contact_radius, double shear_compliance, double poisson_ratio) {
  require_positive("a", contact_radius);
  return shear_compliance * (2.0 - poisson_ratio) / (8.0 * contact_radius); // eq. 4.30
}

} // namespace friction_law::model
