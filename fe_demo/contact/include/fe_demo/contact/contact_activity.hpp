#pragma once
// Which contact points carry the penalty force.
//
// By default a point is closed when its gap g <= 0 (g = 0 included: with the plain penalty,
// touching bodies then already have the penalty stiffness in the tangent; normal_penalty.hpp).
// Where a strip lifts off a pad, points near the edge of the contact zone switch between closed
// (stiffness penalty * weight) and open (none) from one Newton iteration to the next, and the
// iteration can cycle without converging. The solver then
// holds the set of closed points fixed: a held-closed point keeps p = -penalty g even at g > 0 (a
// tensile p, friction open), a held-open point carries nothing even at g < 0. Newton converges on
// that smooth problem; the solver then re-evaluates with the gaps deciding and accepts the state
// only if that residual is also within tolerance (NewtonSolver, fe_demo/solver).
namespace fe_demo::contact {

enum class Activity { by_gap, held_closed, held_open };

inline bool is_closed(double gap, Activity activity) {
  switch (activity) {
  case Activity::held_closed: return true;
  case Activity::held_open: return false;
  default: return gap <= 0.0;
  }
}

} // namespace fe_demo::contact
