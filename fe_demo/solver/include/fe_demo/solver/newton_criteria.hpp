#pragma once
// What one Newton solve of a load step reports, the rules besides the residual tolerance that end
// it early (accepting a step that has stalled just above the tolerance; giving up on a step that
// makes no progress or cycles, so the cut-back comes after a few iterations instead of all), and
// the damping of a correction that reverses the last one. Each rule reads its keys from
// NewtonParameters (subsection "Solver"); a new rule adds its key there and its test to
// tests/fe_demo/solver_newton_criteria_test.cpp.
#include "fe_demo/solver/newton_parameters.hpp"

#include <limits>
#include <string>

namespace fe_demo::solver {

struct StepReport {
  bool converged = false;
  bool stalled = false; // accepted at the stall tolerance, not the residual tolerance
  unsigned iterations = 0;
  double residual = 0.0;
  double reference = 0.0;                                         // the force norm the residual is compared with
  double best_residual = std::numeric_limits<double>::infinity(); // lowest residual so far
  unsigned best_iteration = 0;                                    // and where
  std::string failure;                                            // why Newton gave up
};

// The residual of this iteration, and the lowest so far (what the cycling rule counts from).
inline void note_residual(StepReport& rep, double residual) {
  rep.residual = residual;
  if (residual < rep.best_residual) {
    rep.best_residual = residual;
    rep.best_iteration = rep.iterations;
  }
}

// A changed problem (the held contact set flipped): its residual starts the count afresh.
inline void restart_residual_history(StepReport& rep, double residual) {
  rep.residual = rep.best_residual = residual;
  rep.best_iteration = rep.iterations;
}

// A point at the edge of the contact zone switching with a tiny force can keep Newton a little
// above the residual tolerance; after `stall iterations` the looser stall tolerance accepts it.
inline bool stalled_within_tolerance(const StepReport& rep, const NewtonParameters& newton) {
  return newton.stall_tolerance > 0.0 && rep.iterations >= newton.stall_iterations &&
         rep.residual <= newton.stall_tolerance * rep.reference;
}

// A residual still above half the force norm after `give up after` iterations means Newton is
// wandering (in the strip-bending runs such attempts never recovered, while every accepted step
// was below 0.3 of the norm by its eighth iteration): cut the step now.
inline bool without_progress(const StepReport& rep, const NewtonParameters& newton) {
  return newton.give_up_after > 0 && rep.iterations >= newton.give_up_after && rep.residual > 0.5 * rep.reference;
}

// Newton cycling between contact states: no residual below the best so far for `give up when no
// new best for` iterations (in the strip-bending runs such attempts cycled to the iteration limit).
// An attempt that has been within the stall tolerance is left to that rule: it may be accepted.
inline bool cycling(const StepReport& rep, const NewtonParameters& newton) {
  return newton.give_up_without_new_best > 0 &&
         rep.iterations >= rep.best_iteration + newton.give_up_without_new_best &&
         rep.best_residual > newton.stall_tolerance * rep.reference;
}

// A Newton correction that nearly reverses the previous one (cosine below -1/2) is Newton
// jumping to and fro across a kink of the contact forces: a point switching between stick and
// slip, each state sending the solution to where the other holds. The step then starts from half
// the previous start, which walks onto the kink; any other correction starts from the full step.
template <class Vector>
double reversal_damping(const Vector& du, const Vector& previous_du, double previous_damping, bool enabled) {
  if (!enabled) return 1.0;
  const double norms = du.l2_norm() * previous_du.l2_norm();
  const bool reversed = norms > 0.0 && (du * previous_du) < -0.5 * norms;
  return reversed ? 0.5 * previous_damping : 1.0;
}

} // namespace fe_demo::solver
