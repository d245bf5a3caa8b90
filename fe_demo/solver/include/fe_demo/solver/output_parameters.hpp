#pragma once
// Subsection "Output" of a scene: what a run writes besides run.json, history.csv and the stage
// ends (docs/fe-demo.md, "What a run writes").
namespace dealii {
class ParameterHandler;
}

namespace fe_demo::solver {

struct OutputParameters {
  unsigned every = 0; // VTU and contact-point table every n converged steps (0: stage ends only)

  static void declare_parameters(dealii::ParameterHandler& prm);
  void parse_parameters(dealii::ParameterHandler& prm);
};

} // namespace fe_demo::solver
