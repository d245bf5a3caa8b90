#pragma once
// Subsection "Tool" of a scene: the rigid analytic tool (fe_demo/contact/rigid_surface.hpp).
#include <array>

namespace dealii {
class ParameterHandler;
}

namespace fe_demo::solver {

enum class ToolShape { none, punch, cylinder, plane };

struct ToolParameters {
  ToolShape shape = ToolShape::none;
  double radius = 0.0;                  // punch nose or cylinder radius [m]
  std::array<double, 2> position{0, 0}; // punch tip, cylinder centre, or (0, y) of the plane [m]

  static void declare_parameters(dealii::ParameterHandler& prm);
  // Throws SceneError for a punch or cylinder without a positive radius.
  void parse_parameters(dealii::ParameterHandler& prm);
};

} // namespace fe_demo::solver
