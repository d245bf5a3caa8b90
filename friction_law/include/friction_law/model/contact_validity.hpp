#pragma once
// Where a rough-contact result stops being the thesis's physics (docs/theory/full-contact.md).
// Every spot is a chapter-4 asperity that slides at t_s (eq. 4.61) with the contact radius a(t_s)
// of its creeping Hertz contact; eq. 4.61 with eq. 5.16 gives its static friction force
//   F_s = (c η2 / (2h)) π a(t_s)² (1 − a*/a(t_s)),  a* = 16 h / (3 π φ(t_s) (2 − ν) g3),
// and its limiting displacement δ_l = c t_s grows with a. Two assumptions behind this fail as
// the real area approaches the nominal one:
//  * the spots' areas at sliding, Σ π a(t_s)², must fit in A_n (summits cannot overlap): otherwise
//    neither F_s nor δ_l is valid. Creep alone does not count: when A_r(t) fits and only the
//    creep to t_s would overfill A_n, the contact model lets the spots share A_n (creep_area_cap);
//  * F_s and δ_l: the deterministic model must not have passed its load maximum (beyond it one
//    percolated spot carries any load, so neither depends on p_n any more);
//  * δ_l: no spot may span a fifth of the map, or δ_l = c t_s measures the map, not the roughness.
#include <string>
#include <vector>

namespace friction_law::model {

struct ContactValidity {
  bool friction_force = true;         // F_s, μ_s, τ_s within the model's assumptions
  bool limiting_displacement = true;  // δ_l within them
  double sliding_area_fraction = 0.0; // Σ multiplicity · π a(t_s)² / A_n
  double largest_spot_fraction = 0.0; // largest spot's area / A_n (deterministic: its overlap area)
  double creep_area_cap = 1.0;        // factor on the spots' F_s that kept their creep within A_n (< 1: full contact)
  std::vector<std::string> limits;    // the assumptions left, in words; empty when valid
  bool valid() const noexcept { return friction_force && limiting_displacement; }
};

// Largest spot fraction above which δ_l is the map's rather than the roughness's.
inline constexpr double spanning_spot_fraction = 0.2;

struct ValidityInputs {
  double nominal_area;      // A_n [m²]
  double sliding_area;      // Σ multiplicity · π a(t_s)² [m²]
  double largest_spot_area; // [m²]
  bool past_load_maximum;   // deterministic: one percolated spot carries the load
};

ContactValidity assess_validity(const ValidityInputs& inputs);

} // namespace friction_law::model
