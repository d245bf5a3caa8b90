#pragma once
// Static friction of one viscoelastic asperity on a rigid flat (thesis §4.6, flow chart Fig. 4.30).
//
// The rubber bulk is a creep series (SLS by default), the interfacial layer a Maxwell element.
// At gross sliding the slip at the contact edge, δ_l/2 (eq. 4.60), sheared through the layer
// (eq. 4.56) must carry the mean shear stress F_s/(π a²); F_s cancels and eq. 4.61,
//   h (1/g3 + t/η2) = 3 π a(t) φ(t) (2 − ν) / 16,
// fixes the time t_max of gross sliding. Then F_s = F_t(t_max) (eq. 4.58) and
// δ_l = 3 F_s φ(t_max) (2 − ν) / (8 a(t_max)) (eq. 4.59).
#include "friction_law/model/interfacial_layer.hpp"
#include "friction_law/model/viscoelastic.hpp"
#include "friction_law/model/viscoelastic_adhesion.hpp"
#include "friction_law/model/viscoelastic_contact.hpp"

#include <optional>
#include <vector>

namespace friction_law::model {

// F_t(t) = c1 t^c2, t from the moment the normal load is fully applied (eq. 4.57; Table 4.6 uses c2 = 1.5).
struct TangentialLoading {
  double c1; // [N/s^c2]
  double c2; // [-], > 0
  double force(double t) const;
};

struct AsperityInputs {
  double radius;                    // R [m]
  NormalLoadHistory normal;         // F_n [N] and optional ramp time [s]
  double poisson_ratio;             // ν [-], 0.5 for rubber
  ViscoelasticMaterial material;    // bulk creep series
  InterfacialLayer layer;           // h, g3, η2
  TangentialLoading loading;        // c1, c2
  std::optional<Adhesion> adhesion; // modified JKR (§4.6.4) when set
};

// Table 4.6 of the thesis (R = 2 mm, h = 0.2 µm, SLS 6.4e7/2.3e8/1.5e9, layer 1e7/1e6,
// F_t = 10^-3.5 t^1.5) at the given normal load.
AsperityInputs table_4_6_inputs(double normal_load);

struct SolverOptions {
  double relative_tolerance = 1e-12; // on t_max and on the residual of eq. 4.61
  int max_iterations = 200;
};

struct StaticFriction {
  bool sliding_at_start;              // eq. 4.61 has no positive root: the layer yields at once (F_s = 0)
  double t_max;                       // [s]
  double static_friction_force;       // F_s [N]
  double static_friction_coefficient; // μ_s = F_s / (F_n + F_a) (eq. 4.58, 4.49)
  double limiting_displacement;       // δ_l [m], eq. 4.59
  double contact_radius;              // a_v or, with adhesion, a_cv at t_max [m]
  double peak_pressure;               // p_v(0) or p_e(0) at t_max [Pa]
  double mean_shear_strength;         // τ_mean = F_s / (π a²) [Pa], eq. 4.58
  double total_normal_load;           // F_n + F_a [N]
  double adhesion_force;              // F_a = F_n1 − F_n [N]
  double relative_residual;           // |lhs − rhs| / lhs of eq. 4.61 at t_max
  int iterations;                     // root-finder function evaluations after bracketing
};

void validate(const AsperityInputs& inputs);

// Solves eq. 4.61 for the first time the layer can no longer hold, with a bracketed root finder.
// Never throws for valid inputs; InputError for invalid ones.
StaticFriction solve_static_friction(const AsperityInputs& inputs, const SolverOptions& options = {});

// Contact radius, peak pressure and total normal load at time t (the normal-contact step of Fig. 4.30).
struct AsperityContactState {
  double contact_radius;
  double peak_pressure;
  double total_normal_load;
  double tangential_compliance; // φ(t) that enters Mindlin's relations
};
AsperityContactState asperity_contact_state(const AsperityInputs& inputs, double t);

// The pre-sliding curve F_t(δ_t) up to gross sliding (Fig. 4.22): eq. 4.44 with the sliding force
// F_s as Mindlin's limit, contact radius and compliance at each time.
struct PreSlidingPoint {
  double t;                       // [s]
  double tangential_load;         // F_t [N]
  double tangential_displacement; // δ_t [m]
  double stick_radius;            // c [m]
};
std::vector<PreSlidingPoint> pre_sliding_curve(const AsperityInputs& inputs, const StaticFriction& result,
                                               int n_points);

} // namespace friction_law::model
