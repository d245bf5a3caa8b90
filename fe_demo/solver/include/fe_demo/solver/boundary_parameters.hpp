#pragma once
// Subsection "Boundary" of a scene: the Dirichlet conditions, by the mesh's boundary ids.
#include <vector>

namespace dealii {
class ParameterHandler;
}

namespace fe_demo::solver {

struct BoundaryParameters {
  std::vector<unsigned> fix_x, fix_y;     // boundary ids held at u_x = 0, u_y = 0
  std::vector<unsigned> drive_x, drive_y; // boundary ids whose u_x, u_y follow the load stages

  static void declare_parameters(dealii::ParameterHandler& prm);
  void parse_parameters(dealii::ParameterHandler& prm);
};

} // namespace fe_demo::solver
