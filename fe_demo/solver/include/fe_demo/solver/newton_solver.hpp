#pragma once
// Newton-Raphson for one load step (subsection "Solver"): the consistent tangent of bulk and
// contact, UMFPACK for the unsymmetric system, a backtracking line search on the residual norm,
// the rules of newton_criteria.hpp that end an attempt early, the predictor from the last
// converged increment, and, at the last cut-back, one more attempt with the contact set held.
// A step that fails reports why and leaves the committed state untouched, so the load
// programme can cut the step and redo it. A new rule goes into newton_criteria.hpp or this
// class, its key into NewtonParameters, its test into tests/fe_demo/solver_newton_criteria_test.cpp.
#include "fe_demo/solver/direct_solver.hpp"
#include "fe_demo/solver/discretisation.hpp"
#include "fe_demo/solver/equilibrium.hpp"
#include "fe_demo/solver/newton_criteria.hpp"
#include "fe_demo/solver/newton_parameters.hpp"

#include <deal.II/lac/vector.h>

#include <string>

namespace fe_demo::solver {

// What the solver has done over the run (run.json).
struct NewtonStatistics {
  unsigned iterations = 0;              // Newton iterations of the converged steps
  unsigned stalled_steps = 0;           // steps accepted at the stall tolerance
  unsigned last_resort_steps = 0;       // steps that converged only in the last-resort attempt
  double worst_accepted_residual = 0.0; // largest |R| / reference of a converged step
};

class NewtonSolver {
public:
  // `name` prefixes the messages on stderr.
  NewtonSolver(const NewtonParameters& parameters, const Discretisation& discretisation, std::string name);

  // Solves `equilibrium` at `target` from the committed state, starting from the last converged
  // increment times predictor_scale (0: none). `last_cutback`: a failed attempt is tried once
  // more with the contact set held (the last resort).
  StepReport solve(Equilibrium& equilibrium, const LoadState& target, double predictor_scale, bool last_cutback);
  // The converged step: its solution becomes the committed one.
  void commit(const StepReport& report);
  // Back to the committed state after a failed attempt.
  void discard() { solution_ = committed_solution_; }

  const dealii::Vector<double>& solution() const { return solution_; }
  const NewtonStatistics& statistics() const { return statistics_; }
  unsigned max_cutbacks() const { return parameters_.max_cutbacks; }

private:
  // hold_after: Newton iterations before the contact set is held (0: never).
  StepReport solve_step(Equilibrium& equilibrium, const LoadState& load, unsigned hold_after);
  bool within_tolerance(const Equilibrium& equilibrium, StepReport& rep) const;
  void line_search(Equilibrium& equilibrium, const LoadState& load, const dealii::Vector<double>& du, double damping,
                   double r0);

  NewtonParameters parameters_;
  const Discretisation& discretisation_;
  std::string name_;
  DirectSolver direct_solver_;
  dealii::Vector<double> solution_, committed_solution_;
  dealii::Vector<double> last_increment_; // of the last converged step, for the predictor
  double predictor_scale_ = 0.0;          // this step's size over that step's (0: no predictor)
  NewtonStatistics statistics_;
  bool verbose_; // Newton residuals on stderr (FE_DEMO_VERBOSE)
};

} // namespace fe_demo::solver
