#pragma once
// Subsection "Loading" of a scene: the load programme (stages of equal steps, then optionally
// the release of the strip for springback).
#include <array>
#include <vector>

namespace dealii {
class ParameterHandler;
}

namespace fe_demo::solver {

// One stage: the tool and the drive boundaries move linearly to the given displacements
// (relative to the start of the run) over `steps` equal steps.
struct StageParameters {
  unsigned steps = 0;
  std::array<double, 2> tool_displacement{0, 0};     // [m]
  std::array<double, 2> boundary_displacement{0, 0}; // of the drive boundaries [m]
};

struct LoadingParameters {
  static constexpr unsigned max_stages = 4;
  std::vector<StageParameters> stages; // the stages with steps > 0, in order
  bool release = false;                // springback of the strip after the last stage
  unsigned release_steps = 16;
  double release_decades = 8.0; // the contact penalties fall geometrically over these, then to zero

  static void declare_parameters(dealii::ParameterHandler& prm);
  // Throws SceneError when no stage has steps.
  void parse_parameters(dealii::ParameterHandler& prm);
};

} // namespace fe_demo::solver
