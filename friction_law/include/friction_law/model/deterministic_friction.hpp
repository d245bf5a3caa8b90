#pragma once
// Multi-asperity static friction under an imposed tangential displacement (thesis §5.2.2,
// eq. 5.16–5.17, flow chart Fig. 5.15). Every contact spot is one single asperity of chapter 4
// (its radius and normal load; equivalent asperities, BEM spots or summits alike).
//
// The rubber is displaced tangentially by δ_t(t) = c t, t counted from the application of the
// normal load (the clock of eq. 4.61). A spot i slides fully at t_s,i, the root of eq. 4.61
// (solve_static_friction; it does not depend on the tangential loading). Its limiting
// displacement is the imposed displacement at that moment, δ_l,i = c t_s,i, and Mindlin's
// relation δ_l = μ (2 − ν) δ_n (eq. 4.59 with eq. B.3, as in eq. 5.7) gives its static friction
// force F_s,i = μ_i F_n,i = c t_s,i F_n,i / ((2 − ν) δ_n,i(t_s,i)), δ_n = a²/R — eq. 5.16 at t = t_s.
// Before t_s,i the spot is partially slipping and carries eq. 5.17,
//   F_t,i = δ_t F_n t / ((2 − ν) δ_n(t) t_s [1 − (1 − t/t_s)^{2/3}]),
// which equals F_s,i at t = t_s,i.
//
// After t_s,i the thesis writes eq. 5.16 with the current δ_t, which keeps growing with t; that
// would let a sliding spot carry more and more force. By default a sliding spot keeps its force
// at the moment it slid (F_s,i: kinetic = static, as the sliding summits of eq. 5.12 do);
// SlidingSpotLoad::current_displacement evaluates eq. 5.16 literally.
//
// Macro-sliding: all spots slide at t_lg = max t_s,i; δ_lg = c t_lg and F_st,max = F_t(t_lg)
// (eq. 5.13's condition F_stick = 0). μ_s = F_st,max / Σ F_n,i. Spots whose layer yields at once
// (eq. 4.61 without a positive root) carry no static friction.
#include "friction_law/model/asperity.hpp"

#include <span>
#include <vector>

namespace friction_law::model {

struct FrictionSpot {
  double radius;             // R [m]
  double normal_load;        // F_n [N]
  double multiplicity = 1.0; // number of identical spots (summit classes of the statistical model)
};

enum class SlidingSpotLoad { held_at_sliding, current_displacement };

struct MultiAsperityFrictionInputs {
  ViscoelasticMaterial material = ViscoelasticMaterial::standard_linear_solid(6.4e7, 2.3e8, 1.5e9);
  double poisson_ratio = 0.5;
  InterfacialLayer layer{5e-8, 1e7, 1e6}; // Table 5.5
  double displacement_rate = 5e-8;        // c [m/s], δ_t = c t (Table 5.5)
  SlidingSpotLoad sliding = SlidingSpotLoad::held_at_sliding;
  int curve_points = 60; // points of F_t(t) from 0 to t_lg (0 = none)
};

struct SpotFriction {
  double radius, normal_load, multiplicity;
  bool sliding_at_start;        // eq. 4.61 has no positive root: F_s = 0
  double t_max;                 // t_s [s], eq. 4.61
  double contact_radius;        // a(t_s) [m]
  double indentation;           // δ_n(t_s) = a²/R [m]
  double static_friction_force; // F_s [N] of one spot
  double friction_coefficient;  // μ = F_s / F_n
  double limiting_displacement; // δ_l = c t_s [m]
};

struct MultiAsperityCurvePoint {
  double t;                       // [s]
  double tangential_displacement; // δ_t = c t [m]
  double stick_force;             // Σ over spots with t < t_s (eq. 5.17) [N]
  double slip_force;              // Σ over spots with t >= t_s (eq. 5.16) [N]
  double sliding_spots;           // number of spots fully sliding
};

struct MultiAsperityFriction {
  std::vector<SpotFriction> spots;
  double total_normal_load;           // Σ multiplicity · F_n [N]
  double static_friction_force;       // F_st,max [N]
  double static_friction_coefficient; // μ_s [-]
  double limiting_displacement;       // δ_lg [m]
  double sliding_time;                // t_lg [s]
  double peak_tangential_load;        // max of the curve and F_st,max (eq. 5.17 overshoots F_s by up to ~4 %) [N]
  std::vector<MultiAsperityCurvePoint> curve;
};

void validate(const MultiAsperityFrictionInputs& inputs);

// One spot: eq. 4.61, then F_s, μ, δ_l as above.
SpotFriction spot_friction(const FrictionSpot& spot, const MultiAsperityFrictionInputs& inputs);

// F_t,i(t) of one spot (eq. 5.16–5.17).
double spot_tangential_load(const SpotFriction& spot, const MultiAsperityFrictionInputs& inputs, double t);

// The whole interface. Throws InputError for bad inputs or an empty spot list.
MultiAsperityFriction solve_multi_asperity_friction(std::span<const FrictionSpot> spots,
                                                    const MultiAsperityFrictionInputs& inputs);

} // namespace friction_law::model
