#pragma once
// The plane-strain, finite-deformation contact problem of a scene: a J2-plastic strip and a
// neo-Hookean pad (total Lagrangian, FE_Q(degree)^2), a rigid analytic tool, penalty contact with
// friction through the plugin's C API, Newton-Raphson with line search and step cut-back,
// UMFPACK for the unsymmetric tangent. docs/fe-demo.md describes the formulation.
//
// The implementation is split by concept: problem_setup.cpp (dofs, constraints, sparsity, contact
// points), bulk_assembly.cpp, contact_assembly.cpp, newton.cpp, load_programme.cpp, results.cpp.
// The parameters of each concept are the Scene's per-subsection structs (scene.hpp).
#include "fe_demo/contact/friction.hpp"
#include "fe_demo/contact/law_loader.hpp"
#include "fe_demo/contact/rigid_contact.hpp"
#include "fe_demo/materials/j2_plasticity.hpp"
#include "fe_demo/materials/neo_hookean.hpp"
#include "fe_demo/measure/springback.hpp"
#include "fe_demo/solver/direct_solver.hpp"
#include "fe_demo/solver/newton_criteria.hpp"
#include "fe_demo/solver/scene.hpp"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <Eigen/Core>

#include <array>
#include <cstdlib>
#include <map>
#include <memory>
#include <vector>

namespace fe_demo::solver {

// A frictional contact pair's law, loaded once through the C API.
struct PairFriction {
  contact::LawHandle law; // null: frictionless
  contact::FrictionSettings settings;
};

// One Gauss point on a contact face: where it is and what it remembers between steps.
struct ContactPoint {
  unsigned face = 0;           // index into the pair's face list
  unsigned q = 0;              // Gauss point on that face
  double weight = 0.0;         // reference length * Gauss weight [m]
  double current_weight = 0.0; // the current length it stands for [m] (strip-pad pair; the rigid pair: weight)
  double element_size = 0.0;   // reference length of the face [m]
  bool frictional = true;
  contact::ContactPointState committed, trial;
  // Last evaluation, for reporting.
  Eigen::Vector2d position = Eigen::Vector2d::Zero(), reference_position = Eigen::Vector2d::Zero();
  double gap = 0.0, pressure = 0.0, traction = 0.0, mu = 0.0;
  int law_status = 0;
  bool active = false;
  bool held_closed = false; // its activity while the solver holds the contact set
  bool has_partner = false; // the last evaluation found a surface to measure the gap to
};

// A boundary face with its 3 (degree 2) nodes ordered start, end, mid so that the outward normal
// is the left normal of start -> end; dofs[2*node + component].
struct ContactFace {
  dealii::TriaActiveIterator<dealii::DoFCellAccessor<2, 2, false>> cell;
  unsigned face_no = 0;
  std::vector<dealii::types::global_dof_index> dofs; // 2 per node
  std::vector<Eigen::Vector2d> reference_nodes;
  double arc_offset = 0.0; // reference arc length of the master boundary at the face start
};

// The load state of one step: tool position and drive-boundary displacement (absolute, from the
// start of the run) and, while releasing, the release progress that sets the contact penalties.
struct LoadState {
  Eigen::Vector2d tool_displacement = Eigen::Vector2d::Zero();
  Eigen::Vector2d boundary_displacement = Eigen::Vector2d::Zero();
  bool releasing = false;
  double release_fraction = 1.0; // release progress s, 1 -> 0; the penalties follow penalty_scale()
};

// What one converged step reports (a row of history.csv).
struct StepSummary {
  unsigned step = 0;
  unsigned stage = 0;
  double time = 0.0; // stage index + fraction of the stage
  LoadState load;
  Eigen::Vector2d tool_force = Eigen::Vector2d::Zero();  // force of the body on the tool [N/m]
  Eigen::Vector2d drive_force = Eigen::Vector2d::Zero(); // reaction of the drive boundaries [N/m]
  unsigned iterations = 0;
  double max_penetration_ratio = 0.0; // max over points of penetration / element size
  double p_max = 0.0;
  unsigned active_points = 0, sliding_points = 0;
};

class ContactProblem {
public:
  explicit ContactProblem(const Scene& scene);
  ~ContactProblem();

  // Runs the stages, the release when the scene asks for it, writes results to the output
  // directory. Returns 0 on success; on a step that cannot be recovered by cut-backs it writes
  // the last converged state, prints why, and returns 3.
  int run();

  const std::vector<StepSummary>& history() const { return history_; }

private:
  // problem_setup.cpp
  void setup_system();
  void setup_constraints();
  void setup_sparsity();
  void build_sparsity();
  bool is_coupled(unsigned slave_face, unsigned master_face) const;
  bool couple_missing_pairs();
  void setup_contact_faces();
  std::vector<ContactFace> faces_on(const std::vector<unsigned>& ids) const;
  void setup_friction();

  // bulk_assembly.cpp
  void assemble_bulk(const dealii::Vector<double>& u, bool with_matrix);
  void assemble_strip_cell(const dealii::FEValues<2>& fev, unsigned cell_index, const std::vector<double>& u_local,
                           dealii::FullMatrix<double>& k, dealii::Vector<double>& r, bool with_matrix);
  void assemble_pad_cell(const dealii::FEValues<2>& fev, const std::vector<double>& u_local,
                         dealii::FullMatrix<double>& k, dealii::Vector<double>& r, bool with_matrix) const;

  // contact_assembly.cpp
  void assemble_contact(const dealii::Vector<double>& u, const LoadState& load, bool with_matrix);
  void assemble_rigid_contact(const dealii::Vector<double>& u, const LoadState& load,
                              const contact::NormalPenalty& normal, bool with_matrix);
  void assemble_deformable_contact(const dealii::Vector<double>& u, const contact::NormalPenalty& normal,
                                   bool frictional, bool with_matrix);
  std::vector<Eigen::Vector2d> current_nodes(const ContactFace& f, const dealii::Vector<double>& u) const;

  // newton.cpp
  void assemble(const dealii::Vector<double>& u, const LoadState& load, bool with_matrix);
  double residual_norm() const;
  void add_local(const dealii::FullMatrix<double>& k, const dealii::Vector<double>& r,
                 const std::vector<dealii::types::global_dof_index>& dofs, bool with_matrix);
  // hold_after: Newton iterations before the contact set is held (0: never).
  StepReport solve_step(const LoadState& load, unsigned hold_after);
  void apply_prescribed(dealii::Vector<double>& u, const LoadState& load) const;
  void commit_step();
  bool within_tolerance(StepReport& rep) const;
  void hold_contact_set(bool hold);
  unsigned flip_violating_points();
  contact::Activity activity_of(const ContactPoint& p) const;

  // load_programme.cpp
  bool advance(LoadState from, LoadState to, unsigned steps, unsigned stage);
  StepReport solve_step_or_last_resort(const LoadState& target, bool last_cutback);
  void report_progress(unsigned stage, double fraction, unsigned iterations) const;
  bool release_strip();
  void summarise_step(unsigned stage, double time, const LoadState& load, unsigned iterations);
  void measure_loaded_state();
  void freeze_for_release();
  double penalty_scale(const LoadState& load) const;
  int stop_with_failure(double wall_time);

  // results.cpp
  void write_vtu(const std::string& label);
  void write_history() const;
  void write_contact_points(const std::string& label) const;
  void write_run_summary(bool completed, double wall_time, const std::string& message) const;
  std::vector<Eigen::Vector2d> strip_midline() const;

  Scene scene_;
  dealii::Triangulation<2> tria_;
  dealii::FESystem<2> fe_;
  dealii::DoFHandler<2> dof_handler_;
  dealii::QGauss<2> cell_quadrature_;
  dealii::QGauss<1> face_quadrature_;
  std::vector<dealii::Point<2>> support_points_; // reference position of every dof's node

  materials::J2Parameters strip_;
  materials::NeoHookeanParameters pad_;
  std::vector<std::vector<materials::J2State>> j2_committed_, j2_trial_; // [cell][q]

  std::map<dealii::types::global_dof_index, unsigned> fixed_dofs_; // dof -> 0 fixed, 1 + c driven in component c
  dealii::AffineConstraints<double> constraints_;
  dealii::SparsityPattern sparsity_;
  dealii::SparseMatrix<double> matrix_;
  DirectSolver direct_solver_;
  dealii::Vector<double> solution_, committed_solution_, residual_, internal_force_;
  dealii::Vector<double> last_increment_; // of the last converged step, for the predictor
  double predictor_scale_ = 0.0;          // this step's size over that step's (0: no predictor)
  bool contact_set_held_ = false;         // contact activity held (contact_activity.hpp)
  dealii::Vector<double> contact_force_;  // nodal contact forces of the last assembly

  std::vector<ContactFace> rigid_faces_, slave_faces_, master_faces_;
  std::vector<std::vector<unsigned>> coupled_masters_;           // per slave face: master faces in the pattern
  std::vector<std::pair<unsigned, unsigned>> missing_couplings_; // (slave, master) met outside it
  std::vector<ContactPoint> rigid_points_, slave_points_;
  PairFriction rigid_friction_, deformable_friction_;

  Eigen::Vector2d contact_on_body_ = Eigen::Vector2d::Zero(); // sum of rigid contact forces on the bodies [N/m]
  LoadState committed_load_;
  std::vector<StepSummary> history_;
  unsigned total_iterations_ = 0;
  unsigned stalled_steps_ = 0;         // steps accepted at the stall tolerance
  unsigned last_resort_steps_ = 0;     // steps that converged only in the last-resort attempt
  double worst_accepted_residual_ = 0; // largest |R| / reference of a converged step
  unsigned step_count_ = 0;
  unsigned out_of_range_points_ = 0;
  std::vector<char> point_was_out_of_range_;
  std::vector<std::pair<double, std::string>> vtu_records_; // time, file for the PVD
  measure::Springback springback_;                          // R_f loaded and after springback, with the mid-lines
  StepSummary loaded_summary_;
  double loaded_p_mean_ = 0.0, loaded_mu_mean_ = 0.0;
  std::string last_failure_;
  double strip_bottom_y_ = 0.0, strip_top_y_ = 0.0;          // reference faces of the strip [m]
  double start_time_ = 0.0;                                  // wall clock at the start of run() [s]
  unsigned total_steps_ = 0;                                 // nominal steps of all stages, for the ETA
  bool verbose_ = std::getenv("FE_DEMO_VERBOSE") != nullptr; // Newton residuals on stderr
};

} // namespace fe_demo::solver
