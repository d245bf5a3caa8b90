#pragma once
// Which adhesion theory applies to a sphere on a flat (thesis §4.1.1): Tabor and Maugis
// parameters, the normalised load and the Johnson–Greenwood (1997) adhesion map.
// SI units throughout: R [m], F_n [N], E, E*, σ0 [Pa], W12 [J/m²], z0, h0 [m].
//
// Map boundaries used here (chosen for this library; see docs/theory/surface-energy-and-adhesion.md):
//  * Hertz            F̄ >= F̄_H(λ): adhesion changes the contact radius by less than 5 %.
//                     DMT side (λ <= 0.1): (1 + 2/F̄)^(1/3) = 1.05  -> F̄_H = 12.69;
//                     JKR side (λ >= 5):   (F̄_1/F̄)^(1/3) = 1.05 with eq. 4.6 -> F̄_H = 279.6;
//                     in between log F̄_H is linear in log λ.
//  * JKR              λ > 5 (Johnson–Greenwood: JKR within 5 % of Maugis–Dugdale).
//  * Maugis–Dugdale   0.1 <= λ <= 5.
//  * DMT              λ < 0.1 and the elastic (Hertz) indentation under F_n + 2πW12R is at least
//                     5 % of the range h0 of the surface forces.
//  * rigid (Bradley)  λ < 0.1 and that indentation is below 0.05 h0: δ/h0 = (π/2) λ (F̄ + 2)^(2/3).
// Only compressive or zero loads (F̄ >= 0) are classified.
#include <string_view>

namespace friction_law::model {

inline constexpr double dugdale_range_factor = 0.97; // h0 = 0.97 z0 (same separation energy as L-J)
inline constexpr double maugis_tabor_ratio = 1.16;   // λ = 1.16 μ_T, eq. 4.11
inline constexpr double map_lambda_dmt = 0.1;        // below: DMT or rigid
inline constexpr double map_lambda_jkr = 5.0;        // above: JKR
inline constexpr double map_radius_tolerance = 0.05; // "negligible" = changes a or δ by < 5 %

// E* of an elastic body (E, ν) pressed on a rigid flat: E/(1 − ν²).
double effective_modulus_rigid_flat(double youngs_modulus, double poisson_ratio);
// Tabor parameter μ_T = (R W12² / (E*² z0³))^(1/3), eq. 4.10.
double tabor_parameter(double radius, double work_of_adhesion, double effective_modulus, double z0);
// Maugis elasticity parameter λ = 1.16 μ_T, eq. 4.11 (right-hand form).
double maugis_parameter(double radius, double work_of_adhesion, double effective_modulus, double z0);
// Dugdale range h0 = 0.97 z0 and stress σ0 = W12/h0 (the Dugdale law carries the same energy).
double dugdale_range(double z0);
double dugdale_stress(double work_of_adhesion, double z0);
// λ = σ0 (9R / (2π W12 E*²))^(1/3), eq. 4.11 left-hand form. The thesis prints E* to the first
// power, which is not dimensionless; E*² is Maugis's form and gives 1.162 μ_T with σ0 above.
double maugis_parameter_from_dugdale_stress(double dugdale_stress, double radius, double work_of_adhesion,
                                            double effective_modulus);
// F̄ = F_n / (π W12 R), eq. 4.12.
double normalised_load(double normal_force, double work_of_adhesion, double radius);

enum class AdhesionRegime { rigid_bradley, dmt, maugis_dugdale, jkr, hertz };
std::string_view regime_name(AdhesionRegime regime); // "rigid (Bradley)", "DMT", ...

// F̄_H(λ), the load above which the contact is Hertzian (see the boundaries above).
double hertz_boundary_load(double lambda);
// δ/h0 = (π/2) λ (F̄ + 2)^(2/3): Hertz indentation under the DMT load over the Dugdale range.
double elastic_indentation_ratio(double lambda, double normalised_load);
AdhesionRegime classify_adhesion_regime(double lambda, double normalised_load);

struct AdhesionMapPoint {
  double effective_modulus; // E* [Pa]
  double mu_T;              // Tabor parameter
  double lambda;            // Maugis parameter
  double F_bar;             // normalised load
  double F_pull_off_JKR;    // [N]
  double F_pull_off_DMT;    // [N]
  AdhesionRegime regime;
};

// A rubber sphere (E, ν) of radius R on a rigid flat under F_n >= 0.
AdhesionMapPoint locate_on_adhesion_map(double radius, double normal_force, double youngs_modulus, double poisson_ratio,
                                        double work_of_adhesion, double z0);

} // namespace friction_law::model
