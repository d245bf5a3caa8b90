#include "friction_law/model/viscoelastic_adhesion.hpp"

#include "friction_law/model/input_error.hpp"

#include <cmath>
#include <numbers>

namespace friction_law::model {

using std::numbers::pi;

double viscoelastic_adhesion_factor(const ViscoelasticMaterial& material) {
  return material.relaxed_compliance() / material.instantaneous_compliance();
}

double loading_work_of_adhesion(const Adhesion& adhesion, const ViscoelasticMaterial& material) {
  require_non_negative("W12", adhesion.work_of_adhesion);
  if (adhesion.viscoelastic_work_of_adhesion < 0.0)
    return adhesion.work_of_adhesion / viscoelastic_adhesion_factor(material); // eq. 4.25
  require_non_negative("W_v", adhesion.viscoelastic_work_of_adhesion);
  return adhesion.viscoelastic_work_of_adhesion;
}

AdhesiveContact viscoelastic_jkr_contact(double radius, double normal_load, double compliance, double work_of_adhesion,
                                         double loading_work_of_adhesion) {
  require_positive("R", radius);
  require_non_negative("F_n", normal_load);
  require_positive("phi(t)", compliance);
  require_non_negative("W12", work_of_adhesion);
  require_non_negative("W_v", loading_work_of_adhesion);
  // Eq. B.10 as printed: W_v in the linear and squared terms, W12 in the cross term. With W_v = W12
  // it is the elastic JKR eq. 4.6.
  const double adhesion_v = 3.0 * loading_work_of_adhesion * pi * radius;
  const double f1 = normal_load + adhesion_v +
                    std::sqrt(6.0 * work_of_adhesion * pi * radius * normal_load + adhesion_v * adhesion_v);
  const double a1 = std::cbrt(3.0 * radius * compliance * f1 / 8.0);                        // eq. B.9
  const double ac = f1 > 0.0 ? a1 * std::sqrt(1.0 + (normal_load - f1) / (3.0 * f1)) : 0.0; // eq. B.12
  // Load carried by the compressive zone of p_1v (B.11) over r < a_cv; with s = √(a1² − ac²) it is
  // [s (ac² F_n1 − a1² F_n) + a1³ F_n] / a1³, the bracket of eq. 4.28.
  const double s = std::sqrt(std::max(0.0, a1 * a1 - ac * ac));
  const double a1_cubed = a1 * a1 * a1;
  const double compressive_load =
      a1_cubed > 0.0 ? (s * (ac * ac * f1 - a1 * a1 * normal_load) + a1_cubed * normal_load) / a1_cubed : 0.0;
  // Eq. 4.28: R_e such that the Hertzian p_e over a_cv carries the same load.
  const double re = compressive_load > 0.0 ? 8.0 * ac * ac * ac / (3.0 * compliance * compressive_load) : radius;
  const double p0 = 4.0 * ac / (pi * re * compliance); // eq. 4.27 at r = 0
  return {a1, f1, ac, re, p0, compressive_load};
}

} // namespace friction_law::model
