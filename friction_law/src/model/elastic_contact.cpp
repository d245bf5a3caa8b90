#include "friction_law/model/elastic_contact.hpp"

#include "friction_law/model/input_error.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace friction_law::model {

using std::numbers::pi;

HertzContact hertz_contact(double radius, double normal_load, double reduced_modulus) {
  require_positive("R", radius);
  require_non_negative("F_n", normal_load);
  require_positive("E*", reduced_modulus);
  const double a = std::cbrt(3.0 * normal_load * radius / (4.0 * reduced_modulus)); // eq. 4.1
  const double p0 = a > 0.0 ? 3.0 * normal_load / (2.0 * pi * a * a) : 0.0;         // eq. 4.3 at r = 0
  return {a, a * a / radius, p0};                                                   // eq. 4.2
}

double hertz_pressure(const HertzContact& contact, double normal_load, double r) {
  const double a = contact.contact_radius;
  if (std::abs(r) >= a) return 0.0;
  return 3.0 * normal_load / (2.0 * pi * a * a * a) * std::sqrt(a * a - r * r); // eq. 4.3
}

JkrContact jkr_contact(double radius, double normal_load, double reduced_modulus, double work_of_adhesion) {
  require_positive("R", radius);
  require_positive("E*", reduced_modulus);
  require_non_negative("W12", work_of_adhesion);
  const double adhesion = 3.0 * work_of_adhesion * pi * radius; // 3 W12 π R = 2 × pull-off
  if (!(std::isfinite(normal_load) && normal_load >= -0.5 * adhesion))
    throw InputError("F_n", normal_load, ">= -1.5 pi W12 R = " + std::to_string(-0.5 * adhesion) + " N (JKR pull-off)");
  const double root = std::sqrt(std::max(0.0, 2.0 * adhesion * normal_load + adhesion * adhesion));
  const double f1 = normal_load + adhesion + root;                          // eq. 4.6
  const double a1 = std::cbrt(3.0 * f1 * radius / (4.0 * reduced_modulus)); // eq. 4.5
  const double delta =
      a1 > 0.0 ? a1 * a1 / (3.0 * radius) + normal_load / (2.0 * a1 * reduced_modulus) : 0.0;              // eq. 4.7
  const double ac = f1 > 0.0 ? a1 * std::sqrt(std::max(0.0, 1.0 + (normal_load - f1) / (3.0 * f1))) : 0.0; // eq. 4.9
  return {a1, f1, delta, ac};
}

double jkr_pressure(const JkrContact& contact, double normal_load, double r) {
  const double a = contact.contact_radius, f1 = contact.apparent_load;
  if (std::abs(r) >= a) return 0.0;
  const double s = std::sqrt(a * a - r * r);
  return 3.0 * f1 / (2.0 * pi * a * a * a) * s - (f1 - normal_load) / (2.0 * pi * a) / s; // eq. 4.8
}

double jkr_pull_off_force(double radius, double work_of_adhesion) {
  require_positive("R", radius);
  require_non_negative("W12", work_of_adhesion);
  return 1.5 * pi * work_of_adhesion * radius;
}

double dmt_pull_off_force(double radius, double work_of_adhesion) {
  require_positive("R", radius);
  require_non_negative("W12", work_of_adhesion);
  return 2.0 * pi * work_of_adhesion * radius;
}

} // namespace friction_law::model
