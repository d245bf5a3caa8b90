#pragma once
// The modified JKR contact of a viscoelastic sphere on a rigid flat under load control
// (thesis §4.2.3.2, app. B.2): JKR with φ(t) and the loading work of adhesion W_v = W12/k_v
// (eq. 4.25), and the compressive part replaced by an equivalent Hertzian pressure (eq. 4.27–4.28).
#include "friction_law/model/viscoelastic.hpp"

namespace friction_law::model {

struct Adhesion {
  double work_of_adhesion = 0.0;               // W12 [J/m²], thermodynamic (eq. 3.8 or 3.9)
  double viscoelastic_work_of_adhesion = -1.0; // W_v [J/m²]; negative = derive W12/k_v by eq. 4.25
};

// k_v = E_0 / E_∞ = φ(∞)/φ(0) of eq. 4.25 for the creep series.
double viscoelastic_adhesion_factor(const ViscoelasticMaterial& material);
// W_v of the given adhesion, derived from W12 and k_v when not given explicitly.
double loading_work_of_adhesion(const Adhesion& adhesion, const ViscoelasticMaterial& material);

struct AdhesiveContact {
  double contact_radius;     // a_1v(t) [m], eq. B.9
  double apparent_load;      // F_n1 [N], eq. B.10 (= F_n + F_a of eq. 4.49)
  double compressive_radius; // a_cv(t) [m], eq. B.12
  double equivalent_radius;  // R_e [m], eq. 4.28
  double peak_pressure;      // p_e(0, t) [Pa], eq. 4.27
  double compressive_load;   // load carried by p_e over a_cv [N]
};

// compliance is φ(t) (or the ramp's effective compliance); F_n >= 0.
AdhesiveContact viscoelastic_jkr_contact(double radius, double normal_load, double compliance, double work_of_adhesion,
                                         double loading_work_of_adhesion);

} // namespace friction_law::model
