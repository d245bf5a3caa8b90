#include "fe_demo/materials/radial_return.hpp"

#include "friction_law/errors/input_error.hpp"

#include <cmath>

namespace fe_demo::materials {

namespace {

Matrix3 deviator(const Matrix3& A) { return A - A.trace() / 3.0 * Matrix3::Identity(); }

// Solves q_tr - 3 G dg - sigma_y(eps_p + dg) = 0 for dg in [0, q_tr / (3G)]. The residual is
// decreasing in dg (hardening slope >= 0), positive at 0 and negative at the upper end, so
// Newton safeguarded by bisection always converges, however large the step.
double solve_multiplier(double G, const VoceHardening& h, double eps_p, double q_tr, int& iterations) {
  double lo = 0.0, hi = q_tr / (3.0 * G), dg = 0.0;
  const double tol = 1e-12 * q_tr;
  for (iterations = 1; iterations <= 100; ++iterations) {
    const double r = q_tr - 3.0 * G * dg - h.flow_stress(eps_p + dg);
    if (std::abs(r) <= tol) return dg;
    (r > 0.0 ? lo : hi) = dg;
    const double newton = dg + r / (3.0 * G + h.slope(eps_p + dg));
    dg = (newton > lo && newton < hi) ? newton : 0.5 * (lo + hi);
  }
  throw friction_law::NumericalError("J2 return mapping: no convergence in 100 iterations");
}

} // namespace

RadialReturn radial_return(double G, double K, const VoceHardening& h, double eps_p_committed,
                           const Matrix3& trial_log_strain) {
  RadialReturn r;
  const double volumetric = trial_log_strain.trace();
  const Matrix3 s_tr = 2.0 * G * deviator(trial_log_strain);
  const double norm_s = s_tr.norm();
  const double q_tr = std::sqrt(1.5) * norm_s; // von Mises equivalent of the trial stress
  r.elastic_strain = trial_log_strain;
  r.kirchhoff = s_tr + K * volumetric * Matrix3::Identity();
  if (q_tr - h.flow_stress(eps_p_committed) <= 1e-12 * h.sigma_0) return r;

  r.plastic = true;
  r.delta_gamma = solve_multiplier(G, h, eps_p_committed, q_tr, r.iterations);
  r.flow_direction = s_tr / norm_s;
  // Radial return: the deviator shrinks by (1 - 3 G dg / q_tr), the pressure is untouched.
  r.a = 1.0 - 3.0 * G * r.delta_gamma / q_tr;
  r.c = r.delta_gamma / q_tr - 1.0 / (3.0 * G + h.slope(eps_p_committed + r.delta_gamma));
  r.kirchhoff = r.a * s_tr + K * volumetric * Matrix3::Identity();
  r.elastic_strain = trial_log_strain - r.delta_gamma * std::sqrt(1.5) * r.flow_direction;
  return r;
}

Matrix3 apply_consistent_tangent(double G, double K, const RadialReturn& r, const Matrix3& de) {
  Matrix3 dtau = 2.0 * G * r.a * deviator(de) + K * de.trace() * Matrix3::Identity();
  if (r.plastic) dtau += 6.0 * G * G * r.c * (r.flow_direction.cwiseProduct(de).sum()) * r.flow_direction;
  return dtau;
}

} // namespace fe_demo::materials
