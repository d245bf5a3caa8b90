#include "friction_law/model/viscoelastic_contact.hpp"

#include "friction_law/model/input_error.hpp"

#include <cmath>
#include <numbers>

namespace friction_law::model {

using std::numbers::pi;

double effective_compliance(const ViscoelasticMaterial& material, double ramp_time, double t) {
  if (ramp_time <= 0.0) return material.creep_compliance(t);
  // ∫_0^{t_r} [J0 + Σ J_i (1 − e^{−(T−t')/λ_i})] dt' / t_r with T = t + t_r.
  double phi = material.instantaneous_compliance();
  for (const auto& b : material.kelvin_branches()) {
    const double lambda = b.retardation_time;
    // e^{−t/λ} − e^{−(t+t_r)/λ} = e^{−t/λ} (1 − e^{−t_r/λ}), written to keep precision when t_r ≪ λ.
    const double decayed = std::exp(-t / lambda) * -std::expm1(-ramp_time / lambda);
    phi += b.compliance * (1.0 - lambda / ramp_time * decayed);
  }
  return phi;
}

ViscoelasticContact viscoelastic_contact_under_load(double radius, const NormalLoadHistory& load,
                                                    const ViscoelasticMaterial& material, double t) {
  require_positive("R", radius);
  require_non_negative("F_n", load.normal_load);
  require_non_negative("ramp time", load.ramp_time);
  require_non_negative("t", t);
  const double phi = effective_compliance(material, load.ramp_time, t);
  const double a = std::cbrt(3.0 * radius * load.normal_load * phi / 8.0); // eq. B.3 / 4.39
  const double p0 = 4.0 * a / (pi * radius * phi);                         // eq. B.4 at r = 0
  return {a, load.normal_load, p0, a * a / radius};
}

double viscoelastic_pressure(const ViscoelasticContact& contact, double r) {
  const double a = contact.contact_radius;
  if (std::abs(r) >= a) return 0.0;
  return contact.peak_pressure * std::sqrt(1.0 - (r / a) * (r / a)); // eq. B.4
}

ViscoelasticContact viscoelastic_contact_under_displacement(double radius, double approach,
                                                            const ViscoelasticMaterial& material, double t) {
  require_positive("R", radius);
  require_non_negative("delta_n", approach);
  require_non_negative("t", t);
  const double a = std::sqrt(radius * approach); // eq. B.6
  const double psi = material.relaxation_modulus(t);
  const double load = 8.0 / (3.0 * radius) * psi * a * a * a; // eq. B.8
  const double p0 = 4.0 / (pi * radius) * psi * a;            // eq. B.7 at r = 0
  return {a, load, p0, approach};
}

} // namespace friction_law::model
