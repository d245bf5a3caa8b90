#pragma once
// Shared pieces of the fe_demo/contact tests: the shipped law files, the contact pair of §7.2
// (R_a and E inside the boxes of the deladi2006 laws) and central-difference Jacobians.
#include "fe_demo/contact/friction.hpp"
#include "fe_demo/contact/law_loader.hpp"

#include <Eigen/Core>

#include <string>

namespace contact_test {

inline std::string law_path(const std::string& file) { return std::string(LAWS_DIR) + "/" + file; }
inline const std::string coulomb_file = law_path("coulomb_0.3.json");
inline const std::string power_law_file = law_path("deladi2006_Fs_pn_Ra.json");

constexpr double roughness = 3e-7;   // R_a [m]
constexpr double rubber_E = 13.56e6; // E [Pa]

inline fe_demo::contact::FrictionSettings settings_for(const friction_law_law* law, double delta_min = 1e-9) {
  fe_demo::contact::FrictionSettings s = fe_demo::contact::make_friction_settings(law, roughness, rubber_E);
  s.contact.delta_min = delta_min;
  return s;
}

// tau_s and delta_l of the law at p, through the C API.
inline friction_law_evaluation evaluate(const friction_law_law* law, double p) {
  friction_law_evaluation e{};
  friction_law_evaluate(law, p, roughness, rubber_E, FRICTION_LAW_POLICY_DEFAULT, &e, nullptr);
  return e;
}

// Central differences of f: R^n -> R^m at x, step h in every coordinate.
template <class F> Eigen::MatrixXd central_jacobian(const F& f, const Eigen::VectorXd& x, double h) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  for (int j = 0; j < x.size(); ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    J.col(j) = (f(xp) - f(xm)) / (2.0 * h);
  }
  return J;
}

inline double relative_error(const Eigen::MatrixXd& approx, const Eigen::MatrixXd& exact) {
  return (approx - exact).norm() / exact.norm();
}

} // namespace contact_test
