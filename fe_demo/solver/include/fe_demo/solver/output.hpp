#pragma once
// What a run leaves in its output directory (subsection "Output" and the scene's output
// directory): VTU/PVD fields for ParaView, contact-point tables, history.csv, the strip mid-line
// profiles and run.json. Every file is written to a temporary name and renamed, so an
// interrupted run never leaves a half-written file. docs/fe-demo.md, "What a run writes".
#include "fe_demo/measure/springback.hpp"
#include "fe_demo/solver/bodies.hpp"
#include "fe_demo/solver/contact_pairs.hpp"
#include "fe_demo/solver/discretisation.hpp"
#include "fe_demo/solver/load_state.hpp"
#include "fe_demo/solver/newton_solver.hpp"
#include "fe_demo/solver/scene.hpp"

#include <string>
#include <utility>
#include <vector>

namespace fe_demo::solver {

// The numbers of a run that run.json reports besides the springback and the history.
struct RunRecord {
  bool completed = false;
  std::string message; // why the run stopped, empty when it completed
  double wall_time = 0.0;
  double p_max = 0.0;         // of the loaded state [Pa]
  ContactPressures pressures; // of the loaded state
  unsigned out_of_range = 0;  // ContactPairs::out_of_range_points()
  NewtonStatistics newton;
  unsigned steps = 0;
};

class Output {
public:
  // Creates the output directory. Throws OutputError (via std::filesystem) when it cannot.
  explicit Output(const Scene& scene);

  // Whether converged step number `step` writes fields and contact points (Output/every).
  bool due(unsigned step) const { return parameters_.every > 0 && step % parameters_.every == 0; }
  // vtu/<label>.vtu with the displacement u, material ids and plastic strain, and the PVD index.
  void write_fields(const std::string& label, const Discretisation& discretisation, const Bodies& bodies,
                    const dealii::Vector<double>& u);
  void write_contact_points(const std::string& label, const ContactPairs& contacts) const;
  void write_history(const std::vector<StepSummary>& history) const;
  // run.json and the loaded and sprung-back mid-line profiles.
  void write_run_summary(const RunRecord& record, const measure::Springback& springback,
                         const std::vector<StepSummary>& history, const Discretisation& discretisation) const;
  const std::string& directory() const { return directory_; }
  const std::string& name() const { return name_; }

private:
  OutputParameters parameters_;
  std::string directory_, name_;
  unsigned degree_;
  std::string deformable_law_, rigid_law_, parameters_json_;
  bool limiting_displacement_;
  std::vector<std::pair<double, std::string>> vtu_records_; // time, file for the PVD
};

} // namespace fe_demo::solver
