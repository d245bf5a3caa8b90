#pragma once
// A scene of the forming demo: everything one FE run needs, read from a deal.II ParameterHandler
// `.prm` file (fe_demo/scenes/, docs/fe-demo.md lists every key). A scene switches on only what it
// needs: the bodies come from the mesh's material ids, each contact pair is on only when it names
// boundary ids, and friction is off when a pair names no law. SI units throughout.
#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fe_demo::solver {

// Thrown for a scene file that cannot be used; the message names the key (or line) and the value.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown when a result file cannot be written (a full disk, no permission); nothing half-written
// is left under the file's name.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ToolShape { none, punch, cylinder, plane };

struct FrictionScene {
  std::string law_file;                  // absolute path, empty: frictionless
  bool limiting_displacement = true;     // false: delta_l dropped, delta_min regularises stick
  double regularisation_slip = 1e-7;     // delta_min [m]
  double roughness = 0.3e-6;             // R_a of the metal surface [m]
  double rubber_modulus = 13.56e6;       // E of the rubber [Pa]
  std::string out_of_range = "default";  // default | clamp | extrapolate | error
};

struct RigidContactScene {
  std::vector<unsigned> frictional_boundaries;    // boundary ids that touch the tool with friction
  std::vector<unsigned> frictionless_boundaries;  // ... and without
  double penalty = 0.0;                           // epsilon_N [Pa/m]
  double smoothing = 0.0;                         // s [m] (contact/normal_penalty.hpp)
  FrictionScene friction;
};

struct DeformableContactScene {
  int slave_boundary = -1;   // -1: no deformable pair
  int master_boundary = -1;
  double penalty = 0.0;      // [Pa/m]
  double smoothing = 0.0;    // s [m] (contact/normal_penalty.hpp)
  FrictionScene friction;
};

struct ToolScene {
  ToolShape shape = ToolShape::none;
  double radius = 0.0;                    // punch nose or cylinder radius [m]
  std::array<double, 2> position{0, 0};   // punch tip, cylinder centre, or (0, y) of the plane [m]
};

// One stage of the load programme: the tool and the driven boundaries move linearly to the
// given displacements (relative to the start of the run) over `steps` equal steps.
struct StageScene {
  unsigned steps = 0;
  std::array<double, 2> tool_displacement{0, 0};      // [m]
  std::array<double, 2> boundary_displacement{0, 0};  // of the "drive" boundaries [m]
};

struct Scene {
  std::string name;
  std::string mesh_file;         // absolute path
  std::string output_directory;  // where results go
  // Every key's value after the overrides, as deal.II's ShortJSON: run.json repeats it so that
  // a post-processor takes G, nu, R, mu... from the run itself, not from a copy that can drift.
  std::string parameters_json;
  unsigned degree = 2;
  unsigned refinements = 0;
  unsigned contact_quadrature_points = 4;

  // Strip (material id 1): J2 plasticity; pad (material id 2): neo-Hookean.
  double strip_youngs_modulus = 72e9, strip_poisson_ratio = 0.33;
  double strip_yield_stress = 270e6, strip_hardening_saturation = 235.3e6, strip_hardening_rate = 13.34;
  bool strip_plasticity = true;
  double pad_shear_modulus = 4.52e6, pad_poisson_ratio = 0.49;
  bool pad_mean_dilatation = true;

  std::vector<unsigned> fix_x, fix_y;         // boundary ids with u_x = 0, u_y = 0
  std::vector<unsigned> drive_x, drive_y;     // boundary ids following the stage programme

  ToolScene tool;
  RigidContactScene rigid_contact;
  DeformableContactScene deformable_contact;

  std::vector<StageScene> stages;
  bool release = false;             // springback of the strip after the last stage
  unsigned release_steps = 16;
  double release_decades = 8.0;      // the penalties fall geometrically over these, then to zero

  unsigned max_newton_iterations = 30;
  double residual_tolerance = 1e-6;  // relative to the internal force norm
  unsigned max_cutbacks = 6;
  bool line_search = true;
  double stall_tolerance = 0.0;     // relative residual accepted after stall_iterations (0: never)
  unsigned stall_iterations = 10;
  unsigned give_up_after = 0;       // Newton iterations after which a step without progress is cut (0: never)
  unsigned give_up_without_new_best = 0;  // iterations without a new lowest residual before a step is cut (0: never)
  unsigned hold_contact_set_after = 0;  // Newton iterations before the contact set is held (0: never)
  unsigned last_resort_hold_after = 0;  // a step failed at the last cut-back is tried once more, held after this (0: never)
  bool reversal_damping = false;         // halve a Newton correction that reverses the last one
  double contact_set_tolerance = 1e-4;  // gap violation that flips a held point, per element size
  unsigned output_every = 0;         // VTU every n converged steps (0: stage ends only)
};

// Reads `path`, then applies overrides "Section/Sub/key=value" (the command line's --set).
// Paths in the file (mesh, law files) are relative to the scene file's folder. Throws SceneError.
Scene read_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// The whole parameter tree with defaults and documentation, as a .prm text (fe-demo --print-parameters).
std::string default_parameters();

}  // namespace fe_demo::solver
