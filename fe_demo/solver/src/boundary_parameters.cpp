#include "fe_demo/solver/boundary_parameters.hpp"

#include "parameter_values.hpp"

#include <deal.II/base/parameter_handler.h>

namespace fe_demo::solver {

void BoundaryParameters::declare_parameters(dealii::ParameterHandler& prm) {
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  prm.enter_subsection("Boundary");
  prm.declare_entry("fix x", "", List(Integer(0, 255)), "boundary ids with u_x = 0");
  prm.declare_entry("fix y", "", List(Integer(0, 255)), "boundary ids with u_y = 0");
  prm.declare_entry("drive x", "", List(Integer(0, 255)), "boundary ids whose u_x follows the stages");
  prm.declare_entry("drive y", "", List(Integer(0, 255)), "boundary ids whose u_y follows the stages");
  prm.leave_subsection();
}

void BoundaryParameters::parse_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Boundary");
  fix_x = id_list(prm.get("fix x"));
  fix_y = id_list(prm.get("fix y"));
  drive_x = id_list(prm.get("drive x"));
  drive_y = id_list(prm.get("drive y"));
  prm.leave_subsection();
}

} // namespace fe_demo::solver
