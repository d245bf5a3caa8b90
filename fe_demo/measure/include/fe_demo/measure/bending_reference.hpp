#pragma once
// Plane-strain elastic–perfectly-plastic pure bending of a strip and its springback, the
// reference estimate for the demo's formed radius (REFERENCES §1, thesis §7.2):
//   ρ/ρ_f = 1 − 3x + 4x³,  x = ρ σ' / (E' t),  E' = E/(1 − ν²),  σ' = 2 σ_y/√3,
// ρ the loaded radius of the strip's mid-surface (its neutral surface in pure bending) and ρ_f
// the radius after elastic unloading. x = ρ/ρ_e with ρ_e = E' t/(2σ') the elastic-limit radius.
// Valid for 0 < x < 1/2 (the outer fibres yielded), thin strips (t ≪ ρ), small strains,
// no hardening, no membrane force, no contact pressure through the thickness. At x ≥ 1/2 the
// strip never yields and springs back flat: ρ_f = +∞. SI units throughout.
namespace fe_demo::measure {

struct BendingMaterial {
  double youngs_modulus; // E [Pa]
  double poisson_ratio;  // ν
  double yield_stress;   // σ_y [Pa] (uniaxial, von Mises)
};

// The Alclad 2024 strip (thesis §7.2 / REFERENCES §1).
inline constexpr BendingMaterial alclad_2024{72e9, 0.33, 270e6};
inline constexpr double alclad_2024_thickness = 0.7e-3; // [m]

double plane_strain_modulus(const BendingMaterial& m);                                      // E'
double plane_strain_yield_stress(const BendingMaterial& m);                                 // σ' (von Mises, ε_z = 0)
double elastic_limit_radius(double thickness, const BendingMaterial& m);                    // ρ_e = E' t / (2σ')
double bending_parameter(double loaded_radius, double thickness, const BendingMaterial& m); // x

// ρ/ρ_f as a function of x: 1 − 3x + 4x³ for x < 1/2, 0 (no permanent curvature) beyond.
double springback_ratio(double x);

// ρ_f from the loaded mid-surface radius ρ; +∞ if the strip stays elastic.
double springback_radius(double loaded_radius, double thickness, const BendingMaterial& m);

// The inverse: the loaded mid-surface radius ρ that springs back to ρ_f (any ρ_f > 0; the map
// ρ ↦ ρ_f is increasing on (0, ρ_e), so the root is unique). Throws std::invalid_argument
// for ρ_f ≤ 0 or non-finite input.
double loaded_radius_for_springback(double springback_radius, double thickness, const BendingMaterial& m);

// The same with the strip wrapped round a punch of radius R_p, inner face on the punch:
// ρ = R_p + t/2.
double springback_radius_for_punch(double punch_radius, double thickness, const BendingMaterial& m);
double punch_radius_for_springback(double springback_radius, double thickness, const BendingMaterial& m);

} // namespace fe_demo::measure
