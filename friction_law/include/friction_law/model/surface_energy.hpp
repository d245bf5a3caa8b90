#pragma once
// Surface free energy of a solid from contact angles, and the work of adhesion (thesis §3.3).
//
// Units: every energy is in J/m² and every angle in radians. The Li–Neumann constant of
// eq. 3.13 is defined for mJ/m²; equation_of_state_* convert at that one place.
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace friction_law::model {

// ---- Work of adhesion -----------------------------------------------------------------------

// Dupré, eq. 3.8: W12 = γ1 + γ2 − γ12. γ12 must lie in [0, γ1 + γ2] so that W12 >= 0.
double work_of_adhesion_dupre(double gamma1, double gamma2, double gamma12);
// Geometric mean (Girifalco–Good–Fowkes), eq. 3.9: W12 = 2 √(γ1 γ2).
double work_of_adhesion_geometric_mean(double gamma1, double gamma2);
// Young–Dupré, eq. 3.12: W_SL = γ_L (1 + cos θ), θ in [0, π].
double work_of_adhesion_young_dupre(double gamma_liquid, double theta);

// ---- Probe liquids (van Oss–Chaudhury–Good parameters) ------------------------------------

// γ = γ^LW + 2 √(γ+ γ−) (eq. 3.14 with γ^AB = 2 √(γ+ γ−)), all in J/m².
struct Liquid {
  std::string_view name; // identifier, e.g. "water"; must outlive the Liquid
  double gamma;          // total surface tension γ_L
  double gamma_lw;       // Lifshitz–van der Waals component γ_L^LW
  double gamma_plus;     // electron-acceptor (Lewis acid) parameter γ_L^+
  double gamma_minus;    // electron-donor (Lewis base) parameter γ_L^−
};

// The six liquids of Table 3.2: water, glycerol, formamide, ethylene-glycol, diiodomethane,
// 1-bromonaphthalene (van Oss–Chaudhury–Good values, converted from mJ/m²).
std::span<const Liquid> reference_liquids();
// The reference liquid with this identifier, or nullptr.
const Liquid* find_liquid(std::string_view name);
// Throws InputError unless the parameters are finite, γ > 0, γ^LW > 0, γ± >= 0 and
// γ^LW + 2√(γ+γ−) equals γ within 1 %.
void validate_liquid(const Liquid& liquid);

// ---- Equation of state (Li–Neumann), §3.3.1 --------------------------------------------------

// Eq. 3.13 with Young's equation 3.10: cos θ = −1 + 2 √(γ_S/γ_L) exp(c (γ_L − γ_S)²).
// γ_S from θ in (0, π) by a bracketed root search on (0, γ_L] where the relation is monotonic.
double equation_of_state_solid_energy(double theta, double gamma_liquid);
// The inverse: θ for a solid of energy γ_S in (0, γ_L] (γ_S > γ_L would mean complete wetting).
double equation_of_state_contact_angle(double gamma_solid, double gamma_liquid);
// Interfacial energy γ_SL of eq. 3.13 itself.
double equation_of_state_interfacial_energy(double gamma_solid, double gamma_liquid);

// ---- Surface tension components (van Oss–Chaudhury–Good), §3.3.2 -------------------------

struct SurfaceEnergyComponents {
  double gamma_lw = 0.0;    // γ_S^LW
  double gamma_plus = 0.0;  // γ_S^+
  double gamma_minus = 0.0; // γ_S^−
  double acid_base() const; // γ_S^AB = 2 √(γ+ γ−)
  double total() const;     // γ_S = γ^LW + γ^AB, eq. 3.14
};

struct ContactAngleMeasurement {
  Liquid liquid;
  double theta; // contact angle [rad], in [0, π]
};

struct ComponentSolution {
  SurfaceEnergyComponents components;
  double gamma_ab = 0.0;             // γ_S^AB
  double gamma_s = 0.0;              // γ_S
  double condition_number = 0.0;     // 2-norm condition number of the 3×3 system
  std::vector<std::string> warnings; // bad triad, ill conditioning, negative square roots
};

// Condition numbers above this are reported as ill-conditioned. With the reference liquids the
// good triads of Table 3.2 give 4.4–5.2 and every other solvable triad 18.7–143 (see the doc).
inline constexpr double ill_conditioned_threshold = 10.0;

// Solves eq. 3.17 written for three liquids for (√γ^LW, √γ^+, √γ^−). Throws InputError when the
// system is singular (two apolar liquids, or one liquid twice).
ComponentSolution solve_surface_energy_components(const std::array<ContactAngleMeasurement, 3>& measurements);
// True when the three liquids form one of Table 3.2's good triads (D-W-F, D-W-G, D-W-EG,
// B-W-F, B-W-G, B-W-EG), in any order.
bool is_recommended_triad(std::string_view a, std::string_view b, std::string_view c);
// The inverse, eq. 3.17: θ of a liquid on a solid with these components. Throws InputError
// when the solid would be wetted completely (cos θ > 1) or not at all (cos θ < −1).
double components_contact_angle(const SurfaceEnergyComponents& solid, const Liquid& liquid);

// ---- Contact angle hysteresis (Chibowski), §3.3.3 ----------------------------------------------

// Eq. 3.18, θ_r <= θ_a. It reduces to γ_S = γ_L (1 + cos θ_a)² / (2 + cos θ_a + cos θ_r), which
// is what is evaluated (no 0/0 when θ_r = θ_a).
double chibowski_solid_energy(double theta_advancing, double theta_receding, double gamma_liquid);
// The inverse: θ_r from γ_S, γ_L and θ_a. γ_S must lie in
// [γ_L (1+cos θ_a)² / (3 + cos θ_a), γ_L (1 + cos θ_a)/2] (θ_r between 0 and θ_a).
double chibowski_receding_angle(double gamma_solid, double gamma_liquid, double theta_advancing);

} // namespace friction_law::model
