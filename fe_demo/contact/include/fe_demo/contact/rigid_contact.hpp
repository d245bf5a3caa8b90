#pragma once
// Penalty contact with friction of one quadrature point of the deformable body against a rigid
// analytic surface (rigid_surface.hpp for the gap, normal and tangent conventions).
//
//   active   g <= 0 (g = 0 included: at the start of the first step the gaps are exactly 0
//            and the penalty stiffness must already be in the tangent); or as held by the
//            solver (contact_activity.hpp);
//   pressure p = -penalty g, or its smoothed form (normal_penalty.hpp); >= 0 unless held closed
//            (then friction is open);
//   slip     Delta gamma = t(x) . ((x - x_start) - rigid_increment): the motion of the body
//            point relative to the tool over the increment, along the tangent at the current x;
//   force    f = weight (p n - tau t) on the deformable body [N/m, per unit thickness], with
//            tau from update_friction (friction.hpp for its sign), so friction opposes the
//            relative slip; the tool gets -f.
// The tangent df/dx is the exact derivative of f (dual numbers through the geometry, the chain
// rule through the friction update), including the turning of n and t with x.
#include "fe_demo/contact/contact_activity.hpp"
#include "fe_demo/contact/contact_point_state.hpp"
#include "fe_demo/contact/friction.hpp"
#include "fe_demo/contact/normal_penalty.hpp"
#include "fe_demo/contact/rigid_surface.hpp"

#include <Eigen/Core>

namespace fe_demo::contact {

struct RigidContactInput {
  Eigen::Vector2d x;                    // current position of the body point [m]
  Eigen::Vector2d x_start;              // its position at the start of the increment [m]
  Eigen::Vector2d rigid_increment;      // displacement of the rigid surface over the increment [m]
  double weight;                        // reference length * quadrature weight [m] (per unit thickness), > 0;
                                        // a constant of the point (not differentiated): p is the force per
                                        // reference length, so pass a reference-configuration weight
  NormalPenalty normal;                 // epsilon_N [Pa/m] > 0 and the smoothing s [m] >= 0 (normal_penalty.hpp)
  Activity activity = Activity::by_gap; // whether the gap or the solver decides (contact_activity.hpp)
};

struct RigidContactResult {
  Eigen::Vector2d force;     // on the deformable body [N/m]
  Eigen::Matrix2d dforce_dx; // d force_i / d x_j [N/m^2]
  double gap;                // g [m] (also when inactive)
  double pressure;           // p [Pa]
  double traction;           // tau [Pa], C API sign
  double slip_increment;     // Delta gamma [m]
  bool active;
  Eigen::Vector2d normal;       // n at x (also when inactive)
  Eigen::Vector2d tangent;      // t at x
  ContactPointState trial;      // commit when the step converges
  int law_status;               // FRICTION_LAW_OK, _CLAMPED, _EXTRAPOLATED
  double mu;                    // mu_s(p) of the law, 0 when inactive or frictionless
  double dissipation_increment; // [J/m^2]
};

// Inactive (g > 0): zero force and tangent, trial = committed with the spring released
// (elastic slip 0, sliding 0) and active = false: a contact that re-closes starts from a
// virgin pre-sliding curve, as an open step of the C API does.
// Throws friction_law::InputError for non-finite input, weight or penalty <= 0, smoothing < 0, bad surface
// parameters, or a friction update refused by the C API; friction_law::NumericalError for a
// non-finite result.
RigidContactResult rigid_contact_point(const PunchSurface& surface, const RigidContactInput& in,
                                       const FrictionSettings& friction, const ContactPointState& committed);
RigidContactResult rigid_contact_point(const CylinderSurface& surface, const RigidContactInput& in,
                                       const FrictionSettings& friction, const ContactPointState& committed);
RigidContactResult rigid_contact_point(const PlaneSurface& surface, const RigidContactInput& in,
                                       const FrictionSettings& friction, const ContactPointState& committed);

} // namespace fe_demo::contact
