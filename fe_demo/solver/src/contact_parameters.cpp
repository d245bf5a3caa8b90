#include "fe_demo/solver/contact_parameters.hpp"
#include "fe_demo/solver/parameter_bounds.hpp"

#include "fe_demo/solver/scene_error.hpp"
#include "friction_law/friction_law.h"
#include "parameter_values.hpp"

#include <deal.II/base/parameter_handler.h>

#include <sstream>

namespace fe_demo::solver {

using namespace bounds;
namespace {

using namespace dealii::Patterns;

// delta_min has one default, the C API's: the demo takes it from friction_law_contact_init.
double c_api_delta_min() {
  friction_law_contact c{};
  friction_law_contact_init(&c, 0.3e-6, 13.56e6);
  return c.delta_min;
}

std::string as_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

} // namespace

FrictionParameters::FrictionParameters() : delta_min(c_api_delta_min()) {}

void FrictionParameters::declare_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Friction");
  prm.declare_entry("law", "none", Anything(),
                    "law file (docs/law-file.md), relative to the scene file; none: frictionless");
  prm.declare_entry("limiting displacement", "true", Bool(),
                    "false: the law's delta_l is dropped and the stick spring is tau_s/delta_min");
  prm.declare_entry("delta_min", as_text(c_api_delta_min()), Double(1e-12, 1e-3),
                    "floor on the law's delta_l [m] (friction_law_contact::delta_min; the C API's default)");
  prm.declare_entry("roughness", "0.3e-6", Double(1e-9, 1e-3), "R_a of the metal surface [m]");
  prm.declare_entry("rubber modulus", "13.56e6", Double(1e3, 1e12), "E of the rubber [Pa]");
  prm.declare_entry("out of range", "default", Selection("default|clamp|extrapolate|error"),
                    "policy outside the law's box; default: the law file's own");
  prm.leave_subsection();
}

void FrictionParameters::parse_parameters(dealii::ParameterHandler& prm, const std::filesystem::path& scene_folder) {
  prm.enter_subsection("Friction");
  law_file = resolve(scene_folder, prm.get("law"));
  limiting_displacement = prm.get_bool("limiting displacement");
  delta_min = prm.get_double("delta_min");
  roughness = prm.get_double("roughness");
  rubber_modulus = prm.get_double("rubber modulus");
  out_of_range = prm.get("out of range");
  prm.leave_subsection();
  if (!law_file.empty() && !std::filesystem::exists(law_file))
    throw SceneError("Friction/law: file '" + law_file + "' does not exist");
}

void PenaltyParameters::declare_parameters(dealii::ParameterHandler& prm) {
  prm.declare_entry("penalty", "1e13", Double(1.0, max_penalty), "epsilon_N [Pa/m]");
  prm.declare_entry(
      "penalty smoothing", "0", Double(0.0, max_length),
      "s [m]: the pressure rises as a C1 quadratic over the first s of penetration (0: the plain penalty)");
}

void PenaltyParameters::parse_parameters(dealii::ParameterHandler& prm) {
  penalty = prm.get_double("penalty");
  smoothing = prm.get_double("penalty smoothing");
}

void RigidContactParameters::declare_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Rigid contact");
  prm.declare_entry("frictional boundaries", "", List(Integer(0, 255)), "boundary ids touching the tool with friction");
  prm.declare_entry("frictionless boundaries", "", List(Integer(0, 255)), "boundary ids touching the tool without");
  PenaltyParameters::declare_parameters(prm);
  FrictionParameters::declare_parameters(prm);
  prm.leave_subsection();
}

void RigidContactParameters::parse_parameters(dealii::ParameterHandler& prm,
                                              const std::filesystem::path& scene_folder) {
  prm.enter_subsection("Rigid contact");
  frictional_boundaries = id_list(prm.get("frictional boundaries"));
  frictionless_boundaries = id_list(prm.get("frictionless boundaries"));
  PenaltyParameters::parse_parameters(prm);
  friction.parse_parameters(prm, scene_folder);
  prm.leave_subsection();
}

void DeformableContactParameters::declare_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Deformable contact");
  prm.declare_entry("slave boundary", "-1", Integer(-1, 255), "strip boundary id; -1: no deformable pair");
  prm.declare_entry("master boundary", "-1", Integer(-1, 255), "pad boundary id, straight along x in the mesh");
  PenaltyParameters::declare_parameters(prm);
  FrictionParameters::declare_parameters(prm);
  prm.leave_subsection();
}

void DeformableContactParameters::parse_parameters(dealii::ParameterHandler& prm,
                                                   const std::filesystem::path& scene_folder) {
  prm.enter_subsection("Deformable contact");
  slave_boundary = prm.get_integer("slave boundary");
  master_boundary = prm.get_integer("master boundary");
  PenaltyParameters::parse_parameters(prm);
  friction.parse_parameters(prm, scene_folder);
  prm.leave_subsection();
  if ((slave_boundary < 0) != (master_boundary < 0))
    throw SceneError("Deformable contact: give both slave boundary and master boundary, or neither");
}

} // namespace fe_demo::solver
