#include "fe_demo/materials/neo_hookean.hpp"

#include "friction_law/errors/input_error.hpp"

#include <cmath>

namespace fe_demo::materials {

NeoHookeanParameters NeoHookeanParameters::from_poisson(double shear_modulus, double poisson_ratio) {
  friction_law::require_positive("G (shear modulus, Pa)", shear_modulus);
  friction_law::require_open_range("nu (Poisson's ratio)", poisson_ratio, -1.0, 0.5);
  return {shear_modulus, 2.0 * shear_modulus * poisson_ratio / (1.0 - 2.0 * poisson_ratio)};
}

double NeoHookeanParameters::bulk_modulus() const { return lame_lambda + 2.0 * shear_modulus / 3.0; }

void validate(const NeoHookeanParameters& p) {
  friction_law::require_positive("G (shear modulus, Pa)", p.shear_modulus);
  if (!std::isfinite(p.lame_lambda) || !(p.bulk_modulus() > 0.0))
    throw friction_law::InputError("lambda (Lame parameter, Pa)", p.lame_lambda,
                                   "finite and > -2G/3 (positive bulk modulus)");
}

NeoHookeanParameters polyurethane_pad() { return NeoHookeanParameters::from_poisson(4.52e6, 0.49); }

namespace {

template <typename Derived> void require_finite(const Eigen::MatrixBase<Derived>& A, double J) {
  if (!A.allFinite())
    throw friction_law::NumericalError("neo-Hookean pad: stress overflows at J = " + friction_law::format_number(J) +
                                       " (element nearly collapsed)");
}

} // namespace

double strain_energy(const NeoHookeanParameters& p, const Matrix3& F) {
  validate(p);
  const double lnJ = std::log(require_positive_jacobian(F));
  const double G = p.shear_modulus;
  return 0.5 * G * ((F.transpose() * F).trace() - 3.0) - G * lnJ + 0.5 * p.lame_lambda * lnJ * lnJ;
}

NeoHookeanResponse evaluate(const NeoHookeanParameters& p, const Matrix3& F) {
  validate(p);
  const double J = require_positive_jacobian(F);
  const double lnJ = std::log(J);
  const double G = p.shear_modulus, lambda = p.lame_lambda;
  const Matrix3 F_inv_T = F.inverse().transpose();
  NeoHookeanResponse out;
  out.first_piola = G * (F - F_inv_T) + lambda * lnJ * F_inv_T;
  require_finite(out.first_piola, J);
  // dP = G dF + (G - lambda ln J) F^{-T} dF^T F^{-T} + lambda (F^{-T} : dF) F^{-T}.
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) {
      const Matrix3 dF = unit_direction(k, l);
      set_tangent_column(out.tangent, k, l,
                         G * dF + (G - lambda * lnJ) * F_inv_T * dF.transpose() * F_inv_T +
                             lambda * F_inv_T(k, l) * F_inv_T);
    }
  require_finite(out.tangent, J);
  return out;
}

} // namespace fe_demo::materials
