#pragma once
// Subsections "Rigid contact" and "Deformable contact" of a scene: the two contact pairs, each
// a penalty normal law (fe_demo/contact/normal_penalty.hpp) with friction through the C API.
// A pair is on only when it names boundary ids; friction is off when it names no law.
#include <filesystem>
#include <string>
#include <vector>

namespace dealii {
class ParameterHandler;
}

namespace fe_demo::solver {

// Subsection "Friction" of a pair: the law file and the friction_law_contact settings.
struct FrictionParameters {
  std::string law_file;                 // absolute path; empty: frictionless
  bool limiting_displacement = true;    // false: the law's delta_l is dropped, delta_min sets the stick spring
  double delta_min;                     // floor on delta_l [m]; default the C API's (friction_law_contact_init)
  double roughness = 0.3e-6;            // R_a of the metal surface [m]
  double rubber_modulus = 13.56e6;      // E of the rubber [Pa]
  std::string out_of_range = "default"; // default | clamp | extrapolate | error

  FrictionParameters();
  static void declare_parameters(dealii::ParameterHandler& prm);
  // The law file is taken relative to `scene_folder`. Throws SceneError when it does not exist.
  void parse_parameters(dealii::ParameterHandler& prm, const std::filesystem::path& scene_folder);
};

// The normal law of a pair: p = penalty * penetration, as a C1 quadratic over the first
// `smoothing` of penetration when that is > 0.
struct PenaltyParameters {
  double penalty = 1e13;  // epsilon_N [Pa/m]
  double smoothing = 0.0; // s [m]; 0: the plain penalty

  static void declare_parameters(dealii::ParameterHandler& prm);
  void parse_parameters(dealii::ParameterHandler& prm);
};

// Body faces against the rigid tool.
struct RigidContactParameters : PenaltyParameters {
  std::vector<unsigned> frictional_boundaries;   // boundary ids that touch the tool with friction
  std::vector<unsigned> frictionless_boundaries; // ... and without
  FrictionParameters friction;

  bool present() const { return !frictional_boundaries.empty() || !frictionless_boundaries.empty(); }
  static void declare_parameters(dealii::ParameterHandler& prm);
  void parse_parameters(dealii::ParameterHandler& prm, const std::filesystem::path& scene_folder);
};

// The strip (slave faces) against the pad's quadratic faces (master).
struct DeformableContactParameters : PenaltyParameters {
  int slave_boundary = -1; // -1: no deformable pair
  int master_boundary = -1;
  FrictionParameters friction;

  bool present() const { return slave_boundary >= 0; }
  static void declare_parameters(dealii::ParameterHandler& prm);
  // Throws SceneError when only one of the two boundaries is given.
  void parse_parameters(dealii::ParameterHandler& prm, const std::filesystem::path& scene_folder);
};

} // namespace fe_demo::solver
