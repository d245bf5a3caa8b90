#pragma once
// What one Newton solve of a load step reports, and the two rules besides the residual tolerance
// that end it early: accepting a step that has stalled just above the tolerance, and giving up on
// a step that makes no progress (so the cut-back comes after a few iterations instead of all).
#include "fe_demo/solver/scene.hpp"

#include <string>

namespace fe_demo::solver {

struct StepReport {
  bool converged = false;
  bool stalled = false;     // accepted at the stall tolerance, not the residual tolerance
  unsigned iterations = 0;
  double residual = 0.0;
  double reference = 0.0;   // the force norm the residual is compared with
  std::string failure;  // why Newton gave up
};

// A point at the edge of the contact zone switching with a tiny force can keep Newton a little
// above the residual tolerance; after `stall iterations` the looser stall tolerance accepts it.
inline bool stalled_within_tolerance(const StepReport& rep, const Scene& scene) {
  return scene.stall_tolerance > 0.0 && rep.iterations >= scene.stall_iterations &&
         rep.residual <= scene.stall_tolerance * rep.reference;
}

// A residual still above half the force norm after `give up after` iterations means Newton is
// wandering (in the strip-bending runs such attempts never recovered, while every accepted step
// was below 0.3 of the norm by its eighth iteration): cut the step now.
inline bool without_progress(const StepReport& rep, const Scene& scene) {
  return scene.give_up_after > 0 && rep.iterations >= scene.give_up_after && rep.residual > 0.5 * rep.reference;
}

}  // namespace fe_demo::solver
