#pragma once
// Subsection "Solver" of a scene: Newton's tolerance and the rules that end an attempt early,
// the line search and the damping, the contact-set hold, and the cut-backs of the load
// programme. The defaults are the settings the forming scene needs; newton_criteria.hpp
// implements the rules.
namespace dealii {
class ParameterHandler;
}

namespace fe_demo::solver {

struct NewtonParameters {
  unsigned max_iterations = 30;
  double residual_tolerance = 1e-6; // relative to the larger of the internal and contact force norms
  unsigned max_cutbacks = 6;        // halvings of a step before the run stops
  bool line_search = true;          // backtracking on the residual norm
  bool reversal_damping = true;     // halve a correction that reverses the last one
  double stall_tolerance = 5e-4;    // relative residual accepted after stall_iterations (0: never)
  unsigned stall_iterations = 10;
  unsigned give_up_after = 12;           // cut an attempt still above half the force norm after this (0: never)
  unsigned give_up_without_new_best = 8; // cut an attempt without a new lowest residual for this long (0: never)
  unsigned hold_contact_set_after = 0;   // hold the contact set after this many iterations (0: never)
  unsigned last_resort_hold_after = 5;   // at the last cut-back, try once more, held after this (0: never)
  double contact_set_tolerance = 1e-4;   // gap violation that flips a held point, per element size

  static void declare_parameters(dealii::ParameterHandler& prm);
  void parse_parameters(dealii::ParameterHandler& prm);
};

} // namespace fe_demo::solver
