#include "fe_demo/solver/tool_parameters.hpp"
#include "fe_demo/solver/parameter_bounds.hpp"

#include "fe_demo/solver/scene_error.hpp"
#include "parameter_values.hpp"

#include <deal.II/base/parameter_handler.h>

namespace fe_demo::solver {

using namespace bounds;
namespace {

ToolShape tool_shape(const std::string& name) {
  if (name == "punch") return ToolShape::punch;
  if (name == "cylinder") return ToolShape::cylinder;
  if (name == "plane") return ToolShape::plane;
  return ToolShape::none;
}

} // namespace

void ToolParameters::declare_parameters(dealii::ParameterHandler& prm) {
  using namespace dealii::Patterns;
  prm.enter_subsection("Tool");
  prm.declare_entry("shape", "none", Selection("none|punch|cylinder|plane"), "rigid analytic tool");
  prm.declare_entry("radius", "0", Double(0.0, max_length), "punch nose or cylinder radius [m]");
  prm.declare_entry("position", "0, 0", List(Double(-max_length, max_length), 2, 2),
                    "punch tip, cylinder centre or (0, y) of the plane [m]");
  prm.leave_subsection();
}

void ToolParameters::parse_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Tool");
  shape = tool_shape(prm.get("shape"));
  radius = prm.get_double("radius");
  position = pair_of(prm.get("position"));
  prm.leave_subsection();
  if ((shape == ToolShape::punch || shape == ToolShape::cylinder) && !(radius > 0))
    throw SceneError("Tool/radius: " + std::to_string(radius) + " must be > 0 for a punch or cylinder");
}

} // namespace fe_demo::solver
