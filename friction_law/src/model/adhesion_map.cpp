// Adhesion map of Johnson & Greenwood (1997) as used in thesis §4.1.1 (eq. 4.10–4.12).
#include "friction_law/model/adhesion_map.hpp"

#include "friction_law/model/elastic_contact.hpp"

#include "friction_law/model/input_error.hpp"

#include <cmath>
#include <numbers>

namespace friction_law::model {
namespace {

constexpr double pi = std::numbers::pi;

// (1 + 5 %)³ − 1: the relative change of a³ that makes the contact radius 5 % larger.
double radius_cube_excess() { return std::pow(1.0 + map_radius_tolerance, 3) - 1.0; }

// DMT: a³ ∝ F̄ + 2, so (1 + 2/F̄) = 1 + r.
double hertz_boundary_dmt() { return 2.0 / radius_cube_excess(); }

// JKR, eq. 4.6 in units of πW12R: F̄_1 = F̄ + 3 + √(6F̄ + 9). F̄_1/F̄ = 1 + r gives
// (rF̄ − 3)² = 6F̄ + 9, i.e. F̄ = 6(1 + r)/r².
double hertz_boundary_jkr() {
  const double r = radius_cube_excess();
  return 6.0 * (1.0 + r) / (r * r);
}

} // namespace

double effective_modulus_rigid_flat(double youngs_modulus, double poisson_ratio) {
  require_positive("E [Pa]", youngs_modulus);
  require_in_range("nu", poisson_ratio, 0.0, 0.5);
  return youngs_modulus / (1.0 - poisson_ratio * poisson_ratio);
}

double tabor_parameter(double radius, double work_of_adhesion, double effective_modulus, double z0) {
  require_positive("R [m]", radius);
  require_positive("W12 [J/m^2]", work_of_adhesion);
  require_positive("E* [Pa]", effective_modulus);
  require_positive("z0 [m]", z0);
  // Written as a product of cube roots so that no intermediate over- or underflows.
  const double mu = std::cbrt(radius / z0) * std::cbrt(work_of_adhesion / (effective_modulus * z0)) *
                    std::cbrt(work_of_adhesion / (effective_modulus * z0));
  return require_finite_result("mu_T", mu);
}

double maugis_parameter(double radius, double work_of_adhesion, double effective_modulus, double z0) {
  return maugis_tabor_ratio * tabor_parameter(radius, work_of_adhesion, effective_modulus, z0);
}

double dugdale_range(double z0) {
  require_positive("z0 [m]", z0);
  return dugdale_range_factor * z0;
}

double dugdale_stress(double work_of_adhesion, double z0) {
  require_positive("W12 [J/m^2]", work_of_adhesion);
  return work_of_adhesion / dugdale_range(z0);
}

double maugis_parameter_from_dugdale_stress(double dugdale_stress, double radius, double work_of_adhesion,
                                            double effective_modulus) {
  require_positive("sigma0 [Pa]", dugdale_stress);
  require_positive("R [m]", radius);
  require_positive("W12 [J/m^2]", work_of_adhesion);
  require_positive("E* [Pa]", effective_modulus);
  const double lambda =
      dugdale_stress / effective_modulus * std::cbrt(9.0 * radius * effective_modulus / (2.0 * pi * work_of_adhesion));
  return require_finite_result("lambda", lambda);
}

double normalised_load(double normal_force, double work_of_adhesion, double radius) {
  require_non_negative("F_n [N]", normal_force);
  require_positive("W12 [J/m^2]", work_of_adhesion);
  require_positive("R [m]", radius);
  return require_finite_result("F_bar", normal_force / (pi * work_of_adhesion * radius));
}

std::string_view regime_name(AdhesionRegime regime) {
  switch (regime) {
  case AdhesionRegime::rigid_bradley: return "rigid (Bradley)";
  case AdhesionRegime::dmt: return "DMT";
  case AdhesionRegime::maugis_dugdale: return "Maugis-Dugdale";
  case AdhesionRegime::jkr: return "JKR";
  case AdhesionRegime::hertz: return "Hertz";
  }
  return "unknown";
}

double hertz_boundary_load(double lambda) {
  require_positive("lambda", lambda);
  if (lambda <= map_lambda_dmt) return hertz_boundary_dmt();
  if (lambda >= map_lambda_jkr) return hertz_boundary_jkr();
  const double s = std::log(lambda / map_lambda_dmt) / std::log(map_lambda_jkr / map_lambda_dmt);
  return std::exp((1.0 - s) * std::log(hertz_boundary_dmt()) + s * std::log(hertz_boundary_jkr()));
}

double elastic_indentation_ratio(double lambda, double normalised_load) {
  require_positive("lambda", lambda);
  require_non_negative("F_bar", normalised_load);
  // δ = a²/R with a³ = 3R(F_n + 2πW12R)/(4E*) and h0³ = 9RW12²/(2πE*²λ³) from eq. 4.11.
  return 0.5 * pi * lambda * std::pow(normalised_load + 2.0, 2.0 / 3.0);
}

AdhesionRegime classify_adhesion_regime(double lambda, double normalised_load) {
  require_positive("lambda", lambda);
  require_non_negative("F_bar", normalised_load);
  if (normalised_load >= hertz_boundary_load(lambda)) return AdhesionRegime::hertz;
  if (lambda > map_lambda_jkr) return AdhesionRegime::jkr;
  if (lambda >= map_lambda_dmt) return AdhesionRegime::maugis_dugdale;
  if (elastic_indentation_ratio(lambda, normalised_load) < map_radius_tolerance) return AdhesionRegime::rigid_bradley;
  return AdhesionRegime::dmt;
}

AdhesionMapPoint locate_on_adhesion_map(double radius, double normal_force, double youngs_modulus, double poisson_ratio,
                                        double work_of_adhesion, double z0) {
  AdhesionMapPoint p{};
  p.effective_modulus = effective_modulus_rigid_flat(youngs_modulus, poisson_ratio);
  p.mu_T = tabor_parameter(radius, work_of_adhesion, p.effective_modulus, z0);
  p.lambda = maugis_tabor_ratio * p.mu_T;
  p.F_bar = normalised_load(normal_force, work_of_adhesion, radius);
  p.F_pull_off_JKR = jkr_pull_off_force(radius, work_of_adhesion);
  p.F_pull_off_DMT = dmt_pull_off_force(radius, work_of_adhesion);
  p.regime = classify_adhesion_regime(p.lambda, p.F_bar);
  return p;
}

} // namespace friction_law::model
