// Van Oss–Chaudhury–Good surface tension components (thesis §3.3.2, eq. 3.14–3.17).
#include "friction_law/model/input_error.hpp"
#include "friction_law/model/surface_energy.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace friction_law::model {
namespace {

bool is_one_of(std::string_view name, std::initializer_list<std::string_view> set) {
  return std::find(set.begin(), set.end(), name) != set.end();
}

// One row of eq. 3.17 for the unknowns x = (√γ_S^LW, √γ_S^+, √γ_S^−):
// √γ_L^LW x0 + √γ_L^− x1 + √γ_L^+ x2 = γ_L (1 + cos θ)/2.
Eigen::RowVector3d coefficients(const Liquid& l) {
  return {std::sqrt(l.gamma_lw), std::sqrt(l.gamma_minus), std::sqrt(l.gamma_plus)};
}

void validate(const ContactAngleMeasurement& m) {
  validate_liquid(m.liquid);
  require_in_range("theta on " + std::string(m.liquid.name) + " [rad]", m.theta, 0.0, std::numbers::pi);
}

// Warnings for components whose square root came out negative: the squares are then not the
// solid's parameters (the triad or the angles are inconsistent).
void warn_negative_roots(const Eigen::Vector3d& x, std::vector<std::string>& warnings) {
  const std::array<const char*, 3> names{"gamma_lw", "gamma_plus", "gamma_minus"};
  for (int i = 0; i < 3; ++i)
    if (x[i] < 0.0) {
      std::ostringstream out;
      out << "sqrt(" << names[static_cast<std::size_t>(i)] << ") of the solid came out negative (" << x[i]
          << " sqrt(J/m^2)): the components are not physically consistent";
      warnings.push_back(out.str());
    }
}

} // namespace

double SurfaceEnergyComponents::acid_base() const { return 2.0 * std::sqrt(gamma_plus * gamma_minus); }

double SurfaceEnergyComponents::total() const { return gamma_lw + acid_base(); }

bool is_recommended_triad(std::string_view a, std::string_view b, std::string_view c) {
  const std::array<std::string_view, 3> names{a, b, c};
  int apolar = 0, water = 0, bipolar = 0;
  for (const auto n : names) {
    apolar += is_one_of(n, {"diiodomethane", "1-bromonaphthalene"});
    water += n == "water";
    bipolar += is_one_of(n, {"formamide", "glycerol", "ethylene-glycol"});
  }
  return apolar == 1 && water == 1 && bipolar == 1;
}

ComponentSolution solve_surface_energy_components(const std::array<ContactAngleMeasurement, 3>& measurements) {
  Eigen::Matrix3d a;
  Eigen::Vector3d b;
  for (int i = 0; i < 3; ++i) {
    const auto& m = measurements[static_cast<std::size_t>(i)];
    validate(m);
    a.row(i) = coefficients(m.liquid);
    b[i] = 0.5 * work_of_adhesion_young_dupre(m.liquid.gamma, m.theta); // left side of eq. 3.17 / 2
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d s = svd.singularValues();
  // A singular matrix comes from the choice of liquids (two apolar ones, or one liquid twice),
  // so it is reported as bad input rather than as a numerical failure.
  if (!(s[2] > 1e-12 * s[0]))
    throw InputError("liquid triad (smallest/largest singular value)", s[2] / s[0],
                     "> 1e-12: three independent liquids, at most one of them apolar");
  const Eigen::Vector3d x = svd.solve(b);

  ComponentSolution out;
  out.condition_number = s[0] / s[2];
  out.components = {x[0] * x[0], x[1] * x[1], x[2] * x[2]};
  out.gamma_ab = out.components.acid_base();
  out.gamma_s = require_finite_result("gamma_S (components)", out.components.total());
  const auto& ms = measurements;
  if (!is_recommended_triad(ms[0].liquid.name, ms[1].liquid.name, ms[2].liquid.name))
    out.warnings.push_back("liquids " + std::string(ms[0].liquid.name) + ", " + std::string(ms[1].liquid.name) + ", " +
                           std::string(ms[2].liquid.name) +
                           " are not one of Table 3.2's good triads (D-W-F, D-W-G, D-W-EG, B-W-F, B-W-G, B-W-EG)");
  if (out.condition_number > ill_conditioned_threshold) {
    std::ostringstream msg;
    msg << "the system is ill-conditioned (condition number " << out.condition_number << " > "
        << ill_conditioned_threshold << "): small angle errors change the components a lot";
    out.warnings.push_back(msg.str());
  }
  warn_negative_roots(x, out.warnings);
  return out;
}

double components_contact_angle(const SurfaceEnergyComponents& solid, const Liquid& liquid) {
  validate_liquid(liquid);
  require_non_negative("solid gamma_lw [J/m^2]", solid.gamma_lw);
  require_non_negative("solid gamma_plus [J/m^2]", solid.gamma_plus);
  require_non_negative("solid gamma_minus [J/m^2]", solid.gamma_minus);
  // Eq. 3.17 read forwards: W = 2[√(γS^LW γL^LW) + √(γS^− γL^+) + √(γS^+ γL^−)] = γL (1 + cos θ).
  const double w =
      2.0 * (std::sqrt(solid.gamma_lw * liquid.gamma_lw) + std::sqrt(solid.gamma_minus * liquid.gamma_plus) +
             std::sqrt(solid.gamma_plus * liquid.gamma_minus));
  const double cosine = w / liquid.gamma - 1.0;
  constexpr double slack = 1e-12; // rounding at θ = 0 or π
  if (!(cosine >= -1.0 - slack && cosine <= 1.0 + slack))
    throw InputError("cos(theta) of " + std::string(liquid.name) + " on the solid", cosine,
                     "[-1, 1] (above 1 the liquid spreads completely)");
  return std::acos(std::clamp(cosine, -1.0, 1.0));
}

} // namespace friction_law::model
