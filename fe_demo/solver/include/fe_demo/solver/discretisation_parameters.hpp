#pragma once
// Subsection "Discretisation" of a scene: the finite element and the contact quadrature.
namespace dealii {
class ParameterHandler;
}

namespace fe_demo::solver {

struct DiscretisationParameters {
  unsigned degree = 2;                    // FE_Q degree; contact needs 2 (quadratic faces)
  unsigned refinements = 0;               // global refinements of the mesh as read
  unsigned contact_quadrature_points = 4; // Gauss points per contact face

  static void declare_parameters(dealii::ParameterHandler& prm);
  void parse_parameters(dealii::ParameterHandler& prm);
};

} // namespace fe_demo::solver
