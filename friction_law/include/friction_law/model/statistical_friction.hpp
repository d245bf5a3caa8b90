#pragma once
// Static friction of a viscoelastic rough surface on a rigid flat by the statistical model
// (thesis §5.1.2–5.1.3, eq. 5.5–5.13, flow chart Fig. 5.2).
//
// A common tangential displacement δ_t is imposed on every summit. A summit indented by d slides
// fully once δ_t reaches its own limiting displacement D = (2 − ν) d μ_l(F_n) (eq. 5.5–5.9);
// before that it carries μ_l F_n [1 − (1 − δ_t/D)^{3/2}] (eq. 5.11). F_t = F_stick + F_slip
// (eq. 5.10–5.12) rises until every summit slides: F_st,max = F_slip when F_stick = 0 (eq. 5.13),
// and the δ_t where that happens is the global limiting displacement δ_lg.
#include "friction_law/model/local_friction.hpp"
#include "friction_law/model/statistical_contact.hpp"

#include <vector>

namespace friction_law::model {

struct StatisticalFrictionInputs {
  StatisticalSurface surface;
  ViscoelasticMaterial material; // bulk, for the summit loads at time t (eq. 5.4)
  double time;                   // t [s] since the normal load was applied
  double total_load;             // F_nt [N]
  double poisson_ratio;          // ν
  LocalFriction local_friction;  // μ_l(F_n)
};

struct TangentialLoadPoint {
  double tangential_displacement; // δ_t [m]
  double stick_force;             // F_stick [N], summits still partially slipping
  double slip_force;              // F_slip [N], summits fully sliding
  double critical_height;         // s_c [m]: lowest summit still partially slipping (above the mean summit height)
};

struct StatisticalFriction {
  StatisticalNormalContact contact;
  double static_friction_force;           // F_st,max [N]
  double static_friction_coefficient;     // μ_s = F_st,max / F_nt
  double limiting_displacement;           // δ_lg [m]
  std::vector<TangentialLoadPoint> curve; // F_t(δ_t), Fig. 5.6
  int summit_nodes;                       // integration nodes (summit classes) used
};

StatisticalFriction solve_statistical_friction(const StatisticalFrictionInputs& inputs, int curve_points = 60);

// The summit loads that carry the friction: from the load below which summits contribute 1 % of
// F_st,max (weighted by count) up to the most loaded summit. Needs a direct local friction law.
struct SummitLoadRange {
  double lowest;  // [N]
  double highest; // [N]
};
SummitLoadRange friction_carrying_summit_loads(const StatisticalFrictionInputs& inputs);

// The Table 5.2 shortcut: a power law μ_l = c F_n^k fitted to the direct model over the summit
// loads that carry the friction in this contact.
PowerLawFit fit_local_power_law(const StatisticalFrictionInputs& inputs, int n = 16);

} // namespace friction_law::model
