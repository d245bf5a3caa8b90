#include "fe_demo/materials/j2_plasticity.hpp"

#include "fe_demo/materials/radial_return.hpp"
#include "fe_demo/materials/spectral.hpp"
#include "friction_law/errors/input_error.hpp"

#include <cmath>

namespace fe_demo::materials {

double J2Parameters::shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }

double J2Parameters::bulk_modulus() const { return youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio)); }

void validate(const J2Parameters& p) {
  friction_law::require_positive("E (Young's modulus, Pa)", p.youngs_modulus);
  friction_law::require_open_range("nu (Poisson's ratio)", p.poisson_ratio, -1.0, 0.5);
  validate(p.hardening);
}

J2Parameters aluminium_2024() {
  const TensileData test{72e9, 270e6, 405e6, 0.16};
  return {test.youngs_modulus, 0.33, fit_voce_to_tensile_test(test)};
}

namespace {

// Exponential map back to the elastic left Cauchy-Green tensor: eps_e is coaxial with the
// trial log strain, so b_e = sum_a exp(2 eps_e,a) n_a (x) n_a in the trial eigenbasis.
Matrix3 elastic_left_cauchy_green(const SpectralDecomposition& trial, const Matrix3& eps_e) {
  const Matrix3 in_basis = trial.vectors.transpose() * eps_e * trial.vectors;
  const Eigen::Vector3d principal = in_basis.diagonal();
  return compose(trial.vectors, (2.0 * principal).array().exp().matrix());
}

// dP/dF column by column: P = tau F^{-T}, tau = tau(eps_tr), eps_tr = 1/2 ln(F C_p^{-1} F^T).
Tangent consistent_tangent(const J2Parameters& p, const RadialReturn& r, const SpectralDecomposition& trial,
                           const Matrix3& F, const Matrix3& plastic_metric_inverse) {
  const Matrix3 F_inv_T = F.inverse().transpose();
  const Matrix3 FCp = F * plastic_metric_inverse;
  Tangent tangent;
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) {
      const Matrix3 dF = unit_direction(k, l);
      const Matrix3 db = dF * FCp.transpose() + FCp * dF.transpose();
      const Matrix3 de = 0.5 * log_derivative(trial, db);
      const Matrix3 dtau = apply_consistent_tangent(p.shear_modulus(), p.bulk_modulus(), r, de);
      set_tangent_column(tangent, k, l, dtau * F_inv_T - r.kirchhoff * F_inv_T * dF.transpose() * F_inv_T);
    }
  return tangent;
}

// A corrupted history (uninitialised, or written back from a failed step) would otherwise give
// a NaN stress far from its cause.
void validate(const J2State& s) {
  friction_law::require_non_negative("eps_p (accumulated plastic strain of the committed state)",
                                     s.accumulated_plastic_strain);
  const double det = s.plastic_metric_inverse.determinant();
  if (!s.plastic_metric_inverse.allFinite() || !(std::abs(det - 1.0) < 1e-6))
    throw friction_law::InputError("det C_p^-1 (committed plastic metric)", det,
                                   "1 within 1e-6 (plastic flow is isochoric)");
}

} // namespace

J2Response update(const J2Parameters& p, const J2State& committed, const Matrix3& F) {
  validate(p);
  validate(committed);
  require_positive_jacobian(F);
  const Matrix3& Cp_inv = committed.plastic_metric_inverse;
  Matrix3 b_trial = F * Cp_inv * F.transpose();
  b_trial = 0.5 * (b_trial + b_trial.transpose()); // symmetric to round-off for the solver
  const SpectralDecomposition trial = decompose_symmetric(b_trial);
  const Matrix3 trial_log_strain = compose(trial.vectors, 0.5 * trial.values.array().log().matrix());

  const RadialReturn r = radial_return(p.shear_modulus(), p.bulk_modulus(), p.hardening,
                                       committed.accumulated_plastic_strain, trial_log_strain);
  J2Response out;
  out.kirchhoff = r.kirchhoff;
  out.first_piola = r.kirchhoff * F.inverse().transpose();
  out.tangent = consistent_tangent(p, r, trial, F, Cp_inv);
  out.plastic = r.plastic;
  out.return_iterations = r.iterations;
  out.trial.accumulated_plastic_strain = committed.accumulated_plastic_strain + r.delta_gamma;
  if (r.plastic) {
    // C_p^{-1} = F^{-1} b_e F^{-T} (b_e = F C_p^{-1} F^T solved for C_p^{-1}).
    const Matrix3 F_inv = F.inverse();
    const Matrix3 Cp_new = F_inv * elastic_left_cauchy_green(trial, r.elastic_strain) * F_inv.transpose();
    out.trial.plastic_metric_inverse = 0.5 * (Cp_new + Cp_new.transpose());
  } else {
    out.trial.plastic_metric_inverse = Cp_inv;
  }
  return out;
}

} // namespace fe_demo::materials
