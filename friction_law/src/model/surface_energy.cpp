// Work of adhesion (eq. 3.8, 3.9, 3.12), Li–Neumann equation of state (eq. 3.13) and
// Chibowski's hysteresis approach (eq. 3.18).
#include "friction_law/model/surface_energy.hpp"

#include "friction_law/model/input_error.hpp"
#include "friction_law/model/root_finding.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace friction_law::model {
namespace {

constexpr double pi = std::numbers::pi;

// Li–Neumann constant of eq. 3.13, c = −0.0001247 (m²/mJ)²: it multiplies energies squared in
// mJ/m², so SI energies are scaled by 1e3 before use.
constexpr double li_neumann_c = -0.0001247;
constexpr double mj_per_j = 1e3;

// exp(c (γ_L − γ_S)²) with γ in J/m².
double li_neumann_factor(double gamma_solid, double gamma_liquid) {
  const double difference_mj = (gamma_liquid - gamma_solid) * mj_per_j;
  return std::exp(li_neumann_c * difference_mj * difference_mj);
}

// cos θ predicted by eq. 3.13 combined with Young's eq. 3.10.
double equation_of_state_cosine(double gamma_solid, double gamma_liquid) {
  return -1.0 + 2.0 * std::sqrt(gamma_solid / gamma_liquid) * li_neumann_factor(gamma_solid, gamma_liquid);
}

// acos that tolerates rounding just outside [−1, 1].
double safe_acos(double c) { return std::acos(std::clamp(c, -1.0, 1.0)); }

} // namespace

double work_of_adhesion_dupre(double gamma1, double gamma2, double gamma12) {
  require_positive("gamma1 [J/m^2]", gamma1);
  require_positive("gamma2 [J/m^2]", gamma2);
  require_in_range("gamma12 [J/m^2]", gamma12, 0.0, gamma1 + gamma2);
  return gamma1 + gamma2 - gamma12;
}

double work_of_adhesion_geometric_mean(double gamma1, double gamma2) {
  require_positive("gamma1 [J/m^2]", gamma1);
  require_positive("gamma2 [J/m^2]", gamma2);
  return require_finite_result("W12", 2.0 * std::sqrt(gamma1 * gamma2));
}

double work_of_adhesion_young_dupre(double gamma_liquid, double theta) {
  require_positive("gamma_L [J/m^2]", gamma_liquid);
  require_in_range("theta [rad]", theta, 0.0, pi);
  return gamma_liquid * (1.0 + std::cos(theta));
}

double equation_of_state_solid_energy(double theta, double gamma_liquid) {
  require_open_range("theta [rad]", theta, 0.0, pi);
  require_positive("gamma_L [J/m^2]", gamma_liquid);
  const double target = std::cos(theta);
  // On [0, γ_L] cos θ(γ_S) rises monotonically from −1 to 1 (c < 0), so the bracket holds one root.
  const auto residual = [&](double gs) { return equation_of_state_cosine(gs, gamma_liquid) - target; };
  const RootResult root =
      find_bracketed_root(residual, 0.0, gamma_liquid, residual(0.0), residual(gamma_liquid), 1e-15, 0.0, 400);
  return require_finite_result("gamma_S (equation of state)", root.x);
}

double equation_of_state_contact_angle(double gamma_solid, double gamma_liquid) {
  require_positive("gamma_L [J/m^2]", gamma_liquid);
  if (!(std::isfinite(gamma_solid) && gamma_solid > 0.0 && gamma_solid <= gamma_liquid))
    throw InputError("gamma_S [J/m^2]", gamma_solid, "(0, gamma_L] (larger gamma_S wets completely)");
  return safe_acos(equation_of_state_cosine(gamma_solid, gamma_liquid));
}

double equation_of_state_interfacial_energy(double gamma_solid, double gamma_liquid) {
  require_positive("gamma_S [J/m^2]", gamma_solid);
  require_positive("gamma_L [J/m^2]", gamma_liquid);
  return gamma_liquid + gamma_solid -
         2.0 * std::sqrt(gamma_liquid * gamma_solid) * li_neumann_factor(gamma_solid, gamma_liquid);
}

double chibowski_solid_energy(double theta_advancing, double theta_receding, double gamma_liquid) {
  require_in_range("theta_advancing [rad]", theta_advancing, 0.0, pi);
  require_in_range("theta_receding [rad]", theta_receding, 0.0, theta_advancing);
  require_positive("gamma_L [J/m^2]", gamma_liquid);
  const double a = 1.0 + std::cos(theta_advancing);
  const double r = 1.0 + std::cos(theta_receding);
  // Eq. 3.18: (cos θ_r − cos θ_a)/((1+cos θ_r)² − (1+cos θ_a)²) = 1/(r + a).
  const double denominator = a + r;
  if (!(denominator > 0.0)) throw InputError("theta_receding [rad]", theta_receding, "[0, pi) (both angles pi)");
  return require_finite_result("gamma_S (Chibowski)", gamma_liquid * a * a / denominator);
}

double chibowski_receding_angle(double gamma_solid, double gamma_liquid, double theta_advancing) {
  require_positive("gamma_L [J/m^2]", gamma_liquid);
  require_in_range("theta_advancing [rad]", theta_advancing, 0.0, pi);
  const double a = 1.0 + std::cos(theta_advancing);
  const double lo = gamma_liquid * a * a / (a + 2.0); // θ_r = 0
  const double hi = gamma_liquid * a / 2.0;           // θ_r = θ_a
  // Relative slack for rounding at the two ends of the interval.
  if (!(std::isfinite(gamma_solid) && gamma_solid > 0.0 && gamma_solid >= lo * (1.0 - 1e-12) &&
        gamma_solid <= hi * (1.0 + 1e-12)))
    throw InputError("gamma_S [J/m^2]", gamma_solid,
                     "[" + std::to_string(lo) + ", " + std::to_string(hi) + "] for this theta_advancing and gamma_L");
  const double cos_receding = gamma_liquid * a * a / gamma_solid - 2.0 - std::cos(theta_advancing);
  return safe_acos(std::max(cos_receding, std::cos(theta_advancing)));
}

} // namespace friction_law::model
