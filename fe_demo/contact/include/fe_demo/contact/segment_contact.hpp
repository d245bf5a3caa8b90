#pragma once
// Penalty contact with friction of one slave quadrature point against a deformable quadratic
// master segment.
//
// Segments are faces of Q2 elements: quadratic curves through 3 nodes ordered (start, end,
// mid), as deal.II orders a face's support points (two vertices, then the line's midpoint),
// with xi in [0, 1] and N0 = (1 - xi)(1 - 2 xi), N1 = xi (2 xi - 1), N2 = 4 xi (1 - xi).
// Master normal n = (-t_y, t_x)/|t| with t = dx_m/dxi (t turned counter-clockwise); unit
// tangent t/|t| = (n_y, -n_x), the convention of the rigid surfaces. The caller orders start and
// end so that n points out of the master body: deal.II's face vertex order is not oriented, so
// compare with FEFaceValues::normal_vector (or walk the boundary clockwise) and swap if needed.
//
//   slave point  x_s = sum_a N_a(xi_s) y_a (slave face nodes, xi_s fixed: a quadrature point);
//   projection   xi_m: (x_s - x_m(xi_m)) . x_m'(xi_m) = 0, Newton in doubles, then two Newton
//                steps in Dual<12> so that xi_m carries its exact derivatives;
//   gap          g = n . (x_s - x_m(xi_m)), active when g <= 0, pressure p = -penalty g, or their smoothed
//                forms (normal_penalty.hpp); or as held by the solver (contact_activity.hpp: then
//                p < 0 is possible, friction open);
//   slip         Delta gamma = lambda (S(xi_m) - S_committed), S the reference coordinate of
//                the master material point (below), lambda = |x_m'|/|X_m'| the current stretch
//                of the master at xi_m: the slip of the slave over the master material,
//                measured in current length along the unit tangent t = x_m'/|x_m'|.
//                On first contact (committed.active false) Delta gamma = 0: the trial state
//                stores S(xi_m) as the point where the slave first touched.
//   forces       F = w lambda_s (p n - tau t), lambda_s = |x_s'|/|X_s'| the current stretch of the
//                slave face at xi_s: p and tau act per current length, so the friction law sees
//                the true contact pressure also where the slave surface stretches (a rubber
//                pad); slave node a gets N_a(xi_s) F, master node b gets -N_b(xi_m) F
//                (action-reaction: the forces sum to zero).
// The integral is taken on the slave side only (one pass): integrate over the slave faces, not
// over both sides, or the contact force is counted twice.
// Degrees of freedom, in the order of `force` and `dforce_du`: slave nodes start, end, mid,
// each (x, y), then the master nodes start, end, mid, each (x, y); they are the current node
// coordinates, so d/du = d/dy (current = reference + displacement).
#include "fe_demo/contact/contact_activity.hpp"
#include "fe_demo/contact/contact_point_state.hpp"
#include "fe_demo/contact/friction.hpp"
#include "fe_demo/contact/normal_penalty.hpp"

#include <Eigen/Core>

#include <array>

namespace fe_demo::contact {

constexpr int segment_dofs = 12;
using NodeTriple = std::array<Eigen::Vector2d, 3>; // start, end, mid

// The reference coordinate of a master material point:
//   S(xi) = offset + (X_m(xi) - X_0) . e,  e = (X_1 - X_0)/|X_1 - X_0|,
// X the reference nodes and offset the value at the segment's start. Exactly the arc length
// on a straight reference segment (a straight tool or pad surface); on a curved one it is the
// projection onto the chord. With offset = the sum of the chord lengths (reference_chord_length)
// of the preceding segments, S is continuous across segments, so a slave point may slide from
// one segment onto the next.
double reference_chord_length(const NodeTriple& reference_nodes);

struct SegmentContactInput {
  NodeTriple slave_nodes;               // current [m]
  NodeTriple slave_reference_nodes;     // reference [m] (for the slave face's stretch lambda_s)
  double slave_xi;                      // xi_s of the quadrature point, in [0, 1]
  NodeTriple master_nodes;              // current [m]; start and end ordered so that n = (-t_y, t_x)/|t|,
                                        // t = dx_m/dxi, points out of the master body
  NodeTriple master_reference_nodes;    // reference [m]
  double master_reference_offset;       // S at xi = 0 [m]
  int master_segment;                   // the caller's index of the master segment (stored in trial)
  double master_xi_guess;               // start of the projection (find_master_segment's xi)
  double weight;                        // reference length * quadrature weight [m] (slave side), > 0;
                                        // the force uses w lambda_s, its current length
  NormalPenalty normal;                 // epsilon_N [Pa/m] > 0 and the smoothing s [m] >= 0 (normal_penalty.hpp)
  Activity activity = Activity::by_gap; // whether the gap or the solver decides (contact_activity.hpp)
};

struct SegmentContactResult {
  std::array<double, segment_dofs> force;                      // [N/m], ordering above
  Eigen::Matrix<double, segment_dofs, segment_dofs> dforce_du; // d force_i / d u_j [N/m^2]
  double gap;                                                  // g [m] (also when inactive)
  double pressure;                                             // p [Pa]
  double traction;                                             // tau [Pa], C API sign (friction.hpp)
  double slip_increment;                                       // Delta gamma [m]
  double master_xi;        // xi_m (may lie slightly outside [0, 1]: then search again)
  Eigen::Vector2d normal;  // n of the master at xi_m
  Eigen::Vector2d tangent; // t = (n_y, -n_x)
  bool active;
  ContactPointState trial; // master_segment = input's, master_coordinate = S(xi_m)
  int law_status;
  double mu;                    // mu_s(p), 0 when inactive or frictionless
  double dissipation_increment; // [J/m^2]
  double current_weight;        // w lambda_s [m]: the length the point's p and tau act on
};

// Inactive (g > 0): zero forces and tangent, trial = committed with the spring released and
// active = false (still recording where the point projects).
// Throws friction_law::InputError for non-finite input, xi_s outside [0, 1], weight or penalty
// <= 0, smoothing < 0, a degenerate master or slave reference chord, or a friction update refused by the C API;
// friction_law::NumericalError when the projection fails (no closest point near the guess, a
// degenerate master) or a result is not finite.
SegmentContactResult segment_contact_point(const SegmentContactInput& in, const FrictionSettings& friction,
                                           const ContactPointState& committed);

} // namespace fe_demo::contact
