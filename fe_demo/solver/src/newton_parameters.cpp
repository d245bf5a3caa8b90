#include "fe_demo/solver/newton_parameters.hpp"

#include <deal.II/base/parameter_handler.h>

namespace fe_demo::solver {

using namespace dealii::Patterns;

void NewtonParameters::declare_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Solver");
  prm.declare_entry("max Newton iterations", "30", Integer(1, 1000), "Newton iterations of one attempt at a step");
  prm.declare_entry("residual tolerance", "1e-6", Double(1e-14, 1e-2), "residual norm relative to the force norm");
  prm.declare_entry("max cutbacks", "6", Integer(0, 30), "halvings of a step before the run stops");
  prm.declare_entry("line search", "true", Bool(), "backtracking on the residual norm");
  prm.declare_entry("damp reversals", "true", Bool(),
                    "start from half the last step when a correction reverses the previous one");
  prm.declare_entry(
      "stall tolerance", "5e-4", Double(0.0, 1e-2),
      "relative residual accepted after 'stall iterations' though above the residual tolerance (0: never)");
  prm.declare_entry("stall iterations", "10", Integer(1, 1000), "Newton iterations before the stall tolerance applies");
  prm.declare_entry(
      "give up after", "12", Integer(0, 1000),
      "cut an attempt whose residual is still above half the force norm after this many iterations (0: never)");
  prm.declare_entry("give up when no new best for", "8", Integer(0, 1000),
                    "cut an attempt whose residual has found no new low in this many iterations (cycling; 0: never)");
  prm.declare_entry("hold contact set after", "0", Integer(0, 1000),
                    "hold the set of closed contact points after this many iterations, then check it (0: never)");
  prm.declare_entry(
      "last resort hold contact set after", "5", Integer(0, 1000),
      "retry a step that fails at the last cut-back with the contact set held after this many iterations (0: never)");
  prm.declare_entry("contact set tolerance", "1e-4", Double(0.0, 1.0),
                    "gap, per element size, by which a held point must contradict its held state to flip");
  prm.leave_subsection();
}

void NewtonParameters::parse_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Solver");
  max_iterations = static_cast<unsigned>(prm.get_integer("max Newton iterations"));
  residual_tolerance = prm.get_double("residual tolerance");
  max_cutbacks = static_cast<unsigned>(prm.get_integer("max cutbacks"));
  line_search = prm.get_bool("line search");
  reversal_damping = prm.get_bool("damp reversals");
  stall_tolerance = prm.get_double("stall tolerance");
  stall_iterations = static_cast<unsigned>(prm.get_integer("stall iterations"));
  give_up_after = static_cast<unsigned>(prm.get_integer("give up after"));
  give_up_without_new_best = static_cast<unsigned>(prm.get_integer("give up when no new best for"));
  hold_contact_set_after = static_cast<unsigned>(prm.get_integer("hold contact set after"));
  last_resort_hold_after = static_cast<unsigned>(prm.get_integer("last resort hold contact set after"));
  contact_set_tolerance = prm.get_double("contact set tolerance");
  prm.leave_subsection();
}

} // namespace fe_demo::solver
