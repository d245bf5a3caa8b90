#include "fe_demo/solver/discretisation_parameters.hpp"

#include <deal.II/base/parameter_handler.h>

namespace fe_demo::solver {

void DiscretisationParameters::declare_parameters(dealii::ParameterHandler& prm) {
  using dealii::Patterns::Integer;
  prm.enter_subsection("Discretisation");
  prm.declare_entry("degree", "2", Integer(1, 4), "polynomial degree of FE_Q (contact needs 2)");
  prm.declare_entry("refinements", "0", Integer(0, 4), "global refinements of the mesh as read");
  prm.declare_entry("contact quadrature points", "4", Integer(1, 10), "Gauss points per contact face");
  prm.leave_subsection();
}

void DiscretisationParameters::parse_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Discretisation");
  degree = static_cast<unsigned>(prm.get_integer("degree"));
  refinements = static_cast<unsigned>(prm.get_integer("refinements"));
  contact_quadrature_points = static_cast<unsigned>(prm.get_integer("contact quadrature points"));
  prm.leave_subsection();
}

} // namespace fe_demo::solver
