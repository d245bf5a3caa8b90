#include "fe_demo/solver/loading_parameters.hpp"
#include "fe_demo/solver/parameter_bounds.hpp"

#include "fe_demo/solver/scene_error.hpp"
#include "parameter_values.hpp"

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace fe_demo::solver {

using namespace bounds;

using namespace dealii::Patterns;

void LoadingParameters::declare_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Loading");
  for (unsigned s = 1; s <= max_stages; ++s) {
    prm.enter_subsection("Stage " + std::to_string(s));
    prm.declare_entry("steps", "0", Integer(0, 100000), "equal load steps of this stage (0: stage unused)");
    prm.declare_entry("tool displacement", "0, 0", List(Double(-max_length, max_length), 2, 2),
                      "tool displacement at the end of the stage [m]");
    prm.declare_entry("boundary displacement", "0, 0", List(Double(-max_length, max_length), 2, 2),
                      "displacement of the drive boundaries at the end of the stage [m]");
    prm.leave_subsection();
  }
  prm.declare_entry("release", "false", Bool(), "springback of the strip after the last stage");
  prm.declare_entry("release steps", "16", Integer(1, 1000), "steps over which the contact penalties fall to zero");
  prm.declare_entry(
      "release decades", "8", Double(1.0, 16.0),
      "decades over which the penalties fall geometrically before the last release step takes them to zero");
  prm.leave_subsection();
}

void LoadingParameters::parse_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Loading");
  stages.clear();
  for (unsigned i = 1; i <= max_stages; ++i) {
    prm.enter_subsection("Stage " + std::to_string(i));
    StageParameters stage;
    stage.steps = static_cast<unsigned>(prm.get_integer("steps"));
    stage.tool_displacement = pair_of(prm.get("tool displacement"));
    stage.boundary_displacement = pair_of(prm.get("boundary displacement"));
    prm.leave_subsection();
    if (stage.steps > 0) stages.push_back(stage);
  }
  release = prm.get_bool("release");
  release_steps = static_cast<unsigned>(prm.get_integer("release steps"));
  release_decades = prm.get_double("release decades");
  prm.leave_subsection();
  if (stages.empty()) throw SceneError("Loading/Stage 1/steps: 0, at least one stage needs steps > 0");
}

} // namespace fe_demo::solver
