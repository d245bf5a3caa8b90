#pragma once
// Cattaneo–Mindlin partial slip of a sphere on a rigid flat (thesis §4.3–4.4, eq. 4.29–4.48).
//
// One shear compliance C covers the elastic and the viscoelastic cases: C = 1/G elastically;
// C = 2 φ(t) under load control (eq. 4.43–4.44, since G = 1/(2φ)); C = 2/ψ(t) under displacement
// control (the thesis says "replace φ by ψ"; dimensionally that is 1/ψ for φ).
// "Limit" is the tangential force of gross sliding, μ F_n in Mindlin's theory.
#include "friction_law/model/viscoelastic.hpp"

namespace friction_law::model {

double elastic_shear_compliance(double shear_modulus);                                           // 1/G
double load_controlled_shear_compliance(const ViscoelasticMaterial& material, double t);         // 2 φ(t)
double displacement_controlled_shear_compliance(const ViscoelasticMaterial& material, double t); // 2/ψ(t)

// Stick radius c = a (1 − F_t/limit)^{1/3} (eq. 4.34, 4.42); requires 0 <= F_t <= limit.
double stick_radius(double contact_radius, double tangential_load, double limit);

// τ(r) with a stick zone of radius c (eq. 4.33, 4.41): limit·3/(2πa³)[√(a²−r²) − √(c²−r²)].
double partial_slip_shear_stress(double r, double contact_radius, double stick_radius, double limit);

// τ(r) without slip (eq. 4.29): τ0 (1 − r²/a²)^{-1/2}, τ0 = F_t/(2πa²); infinite at r = a.
double no_slip_shear_stress(double r, double contact_radius, double tangential_load);

// Slip s(r) in the annulus c <= r <= a (eq. 4.35, 4.43); zero inside the stick zone.
double partial_slip(double r, double contact_radius, double stick_radius, double limit, double shear_compliance,
                    double poisson_ratio);

// Tangential displacement δ_t (eq. 4.36, 4.44): 3 limit C (2−ν)/(16 a) [1 − (1 − F_t/limit)^{2/3}].
double tangential_displacement(double contact_radius, double tangential_load, double limit, double shear_compliance,
                               double poisson_ratio);

// Initial (no-slip) compliance dδ_t/dF_t = C (2−ν)/(8 a) (eq. 4.30).
double initial_tangential_compliance(double contact_radius, double shear_compliance, double poisson_ratio);

} // namespace friction_law::model
