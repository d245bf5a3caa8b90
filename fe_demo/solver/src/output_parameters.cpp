#include "fe_demo/solver/output_parameters.hpp"

#include <deal.II/base/parameter_handler.h>

namespace fe_demo::solver {

void OutputParameters::declare_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Output");
  prm.declare_entry("every", "0", dealii::Patterns::Integer(0, 100000),
                    "VTU and contact_step_N.csv every n converged steps (0: stage ends only)");
  prm.leave_subsection();
}

void OutputParameters::parse_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Output");
  every = static_cast<unsigned>(prm.get_integer("every"));
  prm.leave_subsection();
}

} // namespace fe_demo::solver
