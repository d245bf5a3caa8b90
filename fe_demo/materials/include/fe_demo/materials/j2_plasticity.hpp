#pragma once
// Finite-strain J2 plasticity with a Hencky (logarithmic) elastic law for the Al 2024 strip.
//
// Formulation (Simo, CMAME 99, 1992; de Souza Neto, Peric & Owen 2008, ch. 14): the
// multiplicative split F = F_e F_p; elastic left Cauchy-Green b_e = F C_p^{-1} F^T; the
// Kirchhoff stress is the small-strain Hencky law in eps_e = 1/2 ln b_e,
//   tau = K tr(eps_e) I + 2 G dev(eps_e);
// the plastic flow is integrated by the exponential map, which for an isotropic law reduces the
// return mapping to the small-strain radial return in the principal logarithmic strains of the
// elastic trial state (de Souza Neto ch. 14). Isotropic Voce hardening in the accumulated
// plastic strain eps_p.
//
// Committed vs trial: update() takes the last converged state by const reference and returns
// the trial state of this step next to the stress; the caller commits it only when the global
// Newton iteration of the step has converged, so a step can be cut and redone.
#include "fe_demo/materials/tensor.hpp"
#include "fe_demo/materials/voce_hardening.hpp"

namespace fe_demo::materials {

struct J2Parameters {
  double youngs_modulus; // E [Pa], > 0
  double poisson_ratio;  // nu, in (-1, 0.5)
  VoceHardening hardening;

  double shear_modulus() const; // G = E / (2 (1 + nu))
  double bulk_modulus() const;  // K = E / (3 (1 - 2 nu))
};

// Throws friction_law::InputError naming the bad parameter.
void validate(const J2Parameters& p);

// The strip of the default scene: Alclad 2024, E = 72 GPa, nu = 0.33, sigma_y = 270 MPa,
// Voce hardening fitted to the engineering UTS of 405 MPa at 16 % uniform elongation.
J2Parameters aluminium_2024();

// Per-quadrature-point history: the inverse plastic right Cauchy-Green tensor
// C_p^{-1} = F_p^{-1} F_p^{-T} (symmetric, det = 1) and the accumulated plastic strain.
struct J2State {
  Matrix3 plastic_metric_inverse = Matrix3::Identity(); // C_p^{-1}
  double accumulated_plastic_strain = 0.0;              // eps_p [-]
};

struct J2Response {
  Matrix3 first_piola;       // P = tau F^{-T} [Pa]
  Matrix3 kirchhoff;         // tau [Pa]
  Tangent tangent;           // consistent dP/dF (tensor.hpp for the index convention)
  J2State trial;             // state after this step; commit it when the step converges
  bool plastic = false;      // the step yielded
  int return_iterations = 0; // Newton iterations of the scalar return equation
};

// Stress, consistent tangent and trial state for the total deformation gradient F of this
// step, starting from the committed state. Throws friction_law::InputError for det F <= 0 or a
// committed state with eps_p < 0 or det C_p^{-1} != 1, and
// friction_law::NumericalError if the return mapping does not converge.
J2Response update(const J2Parameters& p, const J2State& committed, const Matrix3& F);

} // namespace fe_demo::materials
