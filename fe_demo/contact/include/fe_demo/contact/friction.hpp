#pragma once
// The friction of one contact point: the one-direction (NFDIR = 1) stick/slip update of the
// C API (docs/theory/stick-slip.md), from the committed state of the point. One
// friction_law_stick_slip call per point and Newton iteration gives everything, mu_s included.
//
// Sign convention (the C API's): `traction` is the spring force tau = k_t gamma_e along the
// slip direction t, so tau has the sign of the slip of the slave relative to the master. The
// tangential stress that acts on the slipping (slave) body is -tau t; the master gets +tau t.
#include "fe_demo/contact/dual.hpp"
#include "friction_law/friction_law.h"

namespace fe_demo::contact {

struct FrictionSettings {
  const friction_law_law* law = nullptr; // nullptr: frictionless
  friction_law_contact contact{};        // R_a, E, policy, delta_min (friction_law_contact_init)
};

// A law with the contact pair's roughness R_a [m] and rubber modulus E [Pa], the C API's
// defaults for everything else (policy of the file, no dynamic drop, delta_min = 1 nm).
FrictionSettings make_friction_settings(const friction_law_law* law, double R_a, double E);

struct FrictionResponse {
  double traction;               // tau [Pa], the C API's sign (above)
  double dtraction_dslip;        // d tau / d Delta gamma [Pa/m]
  double dtraction_dpressure;    // d tau / d p [-]
  friction_law_slip_state state; // end-of-increment state: commit it when the step converges
  int branch;                    // FRICTION_LAW_BRANCH_STICK, _SLIP or _OPEN
  int law_status;                // FRICTION_LAW_OK, _CLAMPED or _EXTRAPOLATED
  double mu;                     // the law's static coefficient mu_s(p) [-]; 0 when open or frictionless
  double dissipation_increment;  // frictional work of the increment per unit area [J/m^2], >= 0
};

// One stick/slip update at contact pressure p [Pa] (> 0 closed, <= 0 open) with slip increment
// Delta gamma [m] of the slave relative to the master along t, from the committed state.
// Frictionless (settings.law == nullptr): tau = 0 and all derivatives 0, the elastic slip 0,
// every closed increment counted as free sliding (accumulated slip grows, nothing dissipated).
// Throws friction_law::InputError for a non-finite p or Delta gamma and for a negative status
// of the C API caused by the input (out of range under the error policy, invalid input or
// settings), friction_law::NumericalError for its numerical error; the status name is in the
// message.
FrictionResponse update_friction(const FrictionSettings& settings, double pressure, double slip_increment,
                                 const friction_law_slip_state& committed);

// tau as a dual number: its value from the update, its gradient by the chain rule through the
// dual pressure and slip increment (the committed state is data, not differentiated).
template <int N>
Dual<N> traction_dual(const FrictionResponse& f, const Dual<N>& pressure, const Dual<N>& slip_increment) {
  Dual<N> tau{f.traction, {}};
  for (int i = 0; i < N; ++i)
    tau.grad[i] = f.dtraction_dpressure * pressure.grad[i] + f.dtraction_dslip * slip_increment.grad[i];
  return tau;
}

} // namespace fe_demo::contact
