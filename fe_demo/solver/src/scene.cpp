// Scene files: declaration of every key with its pattern and meaning, parsing, and conversion to
// the Scene struct. ParameterHandler rejects undeclared keys and values that break a pattern; the
// checks that patterns cannot express (ranges that depend on each other) are done here, and every
// message names the key.
#include "fe_demo/solver/scene.hpp"

#include <deal.II/base/parameter_handler.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fe_demo::solver {
namespace {

using dealii::ParameterHandler;
using dealii::Patterns::Bool;
using dealii::Patterns::Double;
using dealii::Patterns::Integer;
using dealii::Patterns::List;
using dealii::Patterns::Selection;
namespace fs = std::filesystem;

// Upper bounds of the open-ended keys: far beyond any forming scene, but small enough that
// stiffness times displacement stays finite in the assembly (1e308 passed the patterns before).
constexpr double max_modulus = 1e15;    // [Pa]
constexpr double max_penalty = 1e20;    // [Pa/m]
constexpr double max_length = 1e3;     // positions, displacements, radii, smoothing [m]

// The normal law of a contact pair (fe_demo/contact/normal_penalty.hpp).
void declare_penalty(ParameterHandler& prm) {
  prm.declare_entry("penalty", "1e13", Double(1.0, max_penalty), "epsilon_N [Pa/m]");
  prm.declare_entry("penalty smoothing", "0", Double(0.0, max_length),
                    "s [m]: the pressure rises as a C1 quadratic over the first s of penetration (0: the plain"
                    " penalty)");
}

void declare_friction(ParameterHandler& prm) {
  prm.enter_subsection("Friction");
  prm.declare_entry("law", "none", dealii::Patterns::Anything(),
                    "law file (docs/law-file.md), relative to the scene file; none: frictionless");
  prm.declare_entry("limiting displacement", "true", Bool(),
                    "false: the law's delta_l is dropped and stick is regularised by the regularisation slip");
  prm.declare_entry("regularisation slip", "1e-7", Double(1e-12, 1e-3), "delta_min [m]");
  prm.declare_entry("roughness", "0.3e-6", Double(1e-9, 1e-3), "R_a of the metal surface [m]");
  prm.declare_entry("rubber modulus", "13.56e6", Double(1e3, 1e12), "E of the rubber [Pa]");
  prm.declare_entry("out of range", "default", Selection("default|clamp|extrapolate|error"),
                    "policy outside the law's box; default: the law file's own");
  prm.leave_subsection();
}

void declare_stage(ParameterHandler& prm, unsigned index) {
  prm.enter_subsection("Stage " + std::to_string(index));
  prm.declare_entry("steps", "0", Integer(0, 100000), "equal load steps of this stage (0: stage unused)");
  prm.declare_entry("tool displacement", "0, 0", List(Double(-max_length, max_length), 2, 2), "tool displacement at the end of the stage [m]");
  prm.declare_entry("boundary displacement", "0, 0", List(Double(-max_length, max_length), 2, 2),
                    "displacement of the drive boundaries at the end of the stage [m]");
  prm.leave_subsection();
}

constexpr unsigned max_stages = 4;

void declare_all(ParameterHandler& prm) {
  prm.declare_entry("name", "scene", dealii::Patterns::Anything(), "scene name (results/<name>/)");
  prm.declare_entry("mesh", "", dealii::Patterns::Anything(), "gmsh MSH 2.2 file, relative to the scene file");
  prm.declare_entry("output directory", "", dealii::Patterns::Anything(), "default: results/<name>");
  prm.enter_subsection("Discretisation");
  prm.declare_entry("degree", "2", Integer(1, 4), "polynomial degree of FE_Q");
  prm.declare_entry("refinements", "0", Integer(0, 4), "global refinements of the mesh as read");
  prm.declare_entry("contact quadrature points", "4", Integer(1, 10), "Gauss points per contact face");
  prm.leave_subsection();
  prm.enter_subsection("Strip");
  prm.declare_entry("Young's modulus", "72e9", Double(1e3, max_modulus), "[Pa]");
  prm.declare_entry("Poisson's ratio", "0.33", Double(-0.99, 0.4999), "[-]");
  prm.declare_entry("yield stress", "270e6", Double(1.0, max_modulus), "initial yield stress sigma_0 [Pa]");
  prm.declare_entry("hardening saturation", "235.3e6", Double(0.0, max_modulus), "Voce Q [Pa]");
  prm.declare_entry("hardening rate", "13.34", Double(0.0, 1e6), "Voce b [-]");
  prm.declare_entry("plasticity", "true", Bool(), "false: Hencky elasticity only");
  prm.leave_subsection();
  prm.enter_subsection("Pad");
  prm.declare_entry("shear modulus", "4.52e6", Double(1.0, max_modulus), "G [Pa]");
  prm.declare_entry("Poisson's ratio", "0.49", Double(-0.99, 0.49999), "small-strain nu [-]");
  prm.declare_entry("mean dilatation", "true", Bool(), "volumetric term on the element mean of J (locking-free)");
  prm.leave_subsection();
  prm.enter_subsection("Boundary");
  prm.declare_entry("fix x", "", List(Integer(0, 255)), "boundary ids with u_x = 0");
  prm.declare_entry("fix y", "", List(Integer(0, 255)), "boundary ids with u_y = 0");
  prm.declare_entry("drive x", "", List(Integer(0, 255)), "boundary ids whose u_x follows the stages");
  prm.declare_entry("drive y", "", List(Integer(0, 255)), "boundary ids whose u_y follows the stages");
  prm.leave_subsection();
  prm.enter_subsection("Tool");
  prm.declare_entry("shape", "none", Selection("none|punch|cylinder|plane"), "rigid analytic tool");
  prm.declare_entry("radius", "0", Double(0.0, max_length), "punch nose or cylinder radius [m]");
  prm.declare_entry("position", "0, 0", List(Double(-max_length, max_length), 2, 2), "punch tip, cylinder centre or (0, y) of the plane [m]");
  prm.leave_subsection();
  prm.enter_subsection("Rigid contact");
  prm.declare_entry("frictional boundaries", "", List(Integer(0, 255)), "boundary ids touching the tool with friction");
  prm.declare_entry("frictionless boundaries", "", List(Integer(0, 255)), "boundary ids touching the tool without");
  declare_penalty(prm);
  declare_friction(prm);
  prm.leave_subsection();
  prm.enter_subsection("Deformable contact");
  prm.declare_entry("slave boundary", "-1", Integer(-1, 255), "-1: no deformable pair");
  prm.declare_entry("master boundary", "-1", Integer(-1, 255), "");
  declare_penalty(prm);
  declare_friction(prm);
  prm.leave_subsection();
  prm.enter_subsection("Loading");
  for (unsigned s = 1; s <= max_stages; ++s) declare_stage(prm, s);
  prm.declare_entry("release", "false", Bool(), "springback of the strip after the last stage");
  prm.declare_entry("release steps", "16", Integer(1, 1000), "steps over which the contact penalties fall to zero");
  prm.declare_entry("release decades", "8", Double(1.0, 16.0),
                    "decades over which the contact penalties fall geometrically during the release, before the"
                    " last step takes them to zero");
  prm.leave_subsection();
  prm.enter_subsection("Solver");
  prm.declare_entry("max Newton iterations", "30", Integer(1, 1000), "");
  prm.declare_entry("residual tolerance", "1e-6", Double(1e-14, 1e-2), "residual norm relative to the internal force norm");
  prm.declare_entry("max cutbacks", "6", Integer(0, 30), "halvings of a step before the run stops");
  prm.declare_entry("stall tolerance", "0", Double(0.0, 1e-2),
                    "after 'stall iterations', accept a step whose residual is below this (relative, as the"
                    " residual tolerance) though above the residual tolerance (0: never)");
  prm.declare_entry("stall iterations", "10", Integer(1, 1000), "Newton iterations before the stall tolerance applies");
  prm.declare_entry("give up after", "0", Integer(0, 1000),
                    "cut the step when Newton has iterated this often and the residual is still above half the"
                    " force norm, instead of using up 'max Newton iterations' (0: never)");
  prm.declare_entry("give up when no new best for", "0", Integer(0, 1000),
                    "cut the step when this many Newton iterations in a row have not lowered the residual below"
                    " its lowest so far (Newton cycling between contact states; 0: never)");
  prm.declare_entry("line search", "true", Bool(), "backtracking on the residual norm");
  prm.declare_entry("damp reversals", "false", Bool(),
                    "start from half the last step when a Newton correction reverses the previous one");
  prm.declare_entry("hold contact set after", "0", Integer(0, 1000),
                    "Newton iterations after which the set of closed contact points is held fixed until converged,"
                    " then checked (0: never)");
  prm.declare_entry("last resort hold contact set after", "0", Integer(0, 1000),
                    "a step that still fails at the last cut-back is tried once more with the contact set held after"
                    " this many iterations, before the run stops; run.json counts such steps (0: never)");
  prm.declare_entry("contact set tolerance", "1e-4", Double(0.0, 1.0),
                    "a held contact point is flipped when its gap violates the held state by more than this"
                    " fraction of its element size (tension when closed, penetration when open)");
  prm.declare_entry("output every", "0", Integer(0, 100000), "VTU every n steps (0: stage ends only)");
  prm.leave_subsection();
}

std::vector<unsigned> id_list(const std::string& text) {
  std::vector<unsigned> ids;
  for (const auto& item : dealii::Utilities::split_string_list(text)) ids.push_back(static_cast<unsigned>(std::stoul(item)));
  return ids;
}

std::array<double, 2> pair_of(const std::string& text) {
  const auto v = dealii::Utilities::string_to_double(dealii::Utilities::split_string_list(text));
  return {v.at(0), v.at(1)};
}

std::string resolve(const fs::path& base, const std::string& file) {
  if (file.empty() || file == "none") return "";
  const fs::path p(file);
  return (p.is_absolute() ? p : base / p).lexically_normal().string();
}

FrictionScene read_friction(ParameterHandler& prm, const fs::path& base) {
  prm.enter_subsection("Friction");
  FrictionScene f;
  f.law_file = resolve(base, prm.get("law"));
  f.limiting_displacement = prm.get_bool("limiting displacement");
  f.regularisation_slip = prm.get_double("regularisation slip");
  f.roughness = prm.get_double("roughness");
  f.rubber_modulus = prm.get_double("rubber modulus");
  f.out_of_range = prm.get("out of range");
  prm.leave_subsection();
  if (!f.law_file.empty() && !fs::exists(f.law_file))
    throw SceneError("Friction/law: file '" + f.law_file + "' does not exist");
  return f;
}

ToolShape tool_shape(const std::string& name) {
  if (name == "punch") return ToolShape::punch;
  if (name == "cylinder") return ToolShape::cylinder;
  if (name == "plane") return ToolShape::plane;
  return ToolShape::none;
}

void read_bodies(ParameterHandler& prm, Scene& s) {
  prm.enter_subsection("Strip");
  s.strip_youngs_modulus = prm.get_double("Young's modulus");
  s.strip_poisson_ratio = prm.get_double("Poisson's ratio");
  s.strip_yield_stress = prm.get_double("yield stress");
  s.strip_hardening_saturation = prm.get_double("hardening saturation");
  s.strip_hardening_rate = prm.get_double("hardening rate");
  s.strip_plasticity = prm.get_bool("plasticity");
  prm.leave_subsection();
  prm.enter_subsection("Pad");
  s.pad_shear_modulus = prm.get_double("shear modulus");
  s.pad_poisson_ratio = prm.get_double("Poisson's ratio");
  s.pad_mean_dilatation = prm.get_bool("mean dilatation");
  prm.leave_subsection();
}

void read_boundaries_and_tool(ParameterHandler& prm, Scene& s) {
  prm.enter_subsection("Boundary");
  s.fix_x = id_list(prm.get("fix x"));
  s.fix_y = id_list(prm.get("fix y"));
  s.drive_x = id_list(prm.get("drive x"));
  s.drive_y = id_list(prm.get("drive y"));
  prm.leave_subsection();
  prm.enter_subsection("Tool");
  s.tool.shape = tool_shape(prm.get("shape"));
  s.tool.radius = prm.get_double("radius");
  s.tool.position = pair_of(prm.get("position"));
  prm.leave_subsection();
  if ((s.tool.shape == ToolShape::punch || s.tool.shape == ToolShape::cylinder) && !(s.tool.radius > 0))
    throw SceneError("Tool/radius: " + std::to_string(s.tool.radius) + " must be > 0 for a punch or cylinder");
}

void read_contact(ParameterHandler& prm, Scene& s, const fs::path& base) {
  prm.enter_subsection("Rigid contact");
  s.rigid_contact.frictional_boundaries = id_list(prm.get("frictional boundaries"));
  s.rigid_contact.frictionless_boundaries = id_list(prm.get("frictionless boundaries"));
  s.rigid_contact.penalty = prm.get_double("penalty");
  s.rigid_contact.smoothing = prm.get_double("penalty smoothing");
  s.rigid_contact.friction = read_friction(prm, base);
  prm.leave_subsection();
  prm.enter_subsection("Deformable contact");
  s.deformable_contact.slave_boundary = prm.get_integer("slave boundary");
  s.deformable_contact.master_boundary = prm.get_integer("master boundary");
  s.deformable_contact.penalty = prm.get_double("penalty");
  s.deformable_contact.smoothing = prm.get_double("penalty smoothing");
  s.deformable_contact.friction = read_friction(prm, base);
  prm.leave_subsection();
  const bool has_rigid = !s.rigid_contact.frictional_boundaries.empty() || !s.rigid_contact.frictionless_boundaries.empty();
  if (has_rigid && s.tool.shape == ToolShape::none)
    throw SceneError("Rigid contact: boundaries are given but Tool/shape is none");
  if ((s.deformable_contact.slave_boundary < 0) != (s.deformable_contact.master_boundary < 0))
    throw SceneError("Deformable contact: give both slave boundary and master boundary, or neither");
}

void read_loading_and_solver(ParameterHandler& prm, Scene& s) {
  prm.enter_subsection("Loading");
  for (unsigned i = 1; i <= max_stages; ++i) {
    prm.enter_subsection("Stage " + std::to_string(i));
    StageScene stage;
    stage.steps = static_cast<unsigned>(prm.get_integer("steps"));
    stage.tool_displacement = pair_of(prm.get("tool displacement"));
    stage.boundary_displacement = pair_of(prm.get("boundary displacement"));
    prm.leave_subsection();
    if (stage.steps > 0) s.stages.push_back(stage);
  }
  s.release = prm.get_bool("release");
  s.release_steps = static_cast<unsigned>(prm.get_integer("release steps"));
  s.release_decades = prm.get_double("release decades");
  prm.leave_subsection();
  if (s.stages.empty()) throw SceneError("Loading/Stage 1/steps: 0, at least one stage needs steps > 0");
  prm.enter_subsection("Solver");
  s.max_newton_iterations = static_cast<unsigned>(prm.get_integer("max Newton iterations"));
  s.residual_tolerance = prm.get_double("residual tolerance");
  s.max_cutbacks = static_cast<unsigned>(prm.get_integer("max cutbacks"));
  s.line_search = prm.get_bool("line search");
  s.reversal_damping = prm.get_bool("damp reversals");
  s.stall_tolerance = prm.get_double("stall tolerance");
  s.stall_iterations = static_cast<unsigned>(prm.get_integer("stall iterations"));
  s.give_up_after = static_cast<unsigned>(prm.get_integer("give up after"));
  s.give_up_without_new_best = static_cast<unsigned>(prm.get_integer("give up when no new best for"));
  s.hold_contact_set_after = static_cast<unsigned>(prm.get_integer("hold contact set after"));
  s.last_resort_hold_after = static_cast<unsigned>(prm.get_integer("last resort hold contact set after"));
  s.contact_set_tolerance = prm.get_double("contact set tolerance");
  s.output_every = static_cast<unsigned>(prm.get_integer("output every"));
  prm.leave_subsection();
}

// "A/B/key=value": enter A and B, set key. Relative paths of file keys are taken from the
// current directory, where the user typed them.
void apply_override(ParameterHandler& prm, const std::string& item) {
  const auto eq = item.find('=');
  if (eq == std::string::npos) throw SceneError("--set " + item + ": expected Section/key=value");
  std::string path = item.substr(0, eq);
  std::string value = item.substr(eq + 1);
  std::vector<std::string> sections;
  for (auto slash = path.find('/'); slash != std::string::npos; slash = path.find('/')) {
    sections.push_back(path.substr(0, slash));
    path.erase(0, slash + 1);
  }
  if ((path == "law" || path == "mesh") && value != "none" && !value.empty() && fs::path(value).is_relative())
    value = fs::absolute(value).lexically_normal().string();
  for (const auto& sec : sections) prm.enter_subsection(sec);
  try {
    prm.set(path, value);
  } catch (const std::exception&) {
    for (std::size_t i = 0; i < sections.size(); ++i) prm.leave_subsection();
    throw SceneError("--set " + item + ": no key '" + item.substr(0, eq) + "' takes the value '" + value + "'");
  }
  for (std::size_t i = 0; i < sections.size(); ++i) prm.leave_subsection();
}

// ParameterHandler's own message is several lines with the valid pattern; keep it but lead with
// the file name so the user knows where to look.
void parse_file(ParameterHandler& prm, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError("scene file '" + path + "' cannot be opened");
  try {
    prm.parse_input(in, path, "", false);
  } catch (const dealii::ExceptionBase& e) {
    std::ostringstream msg;
    e.print_info(msg);
    throw SceneError("scene file '" + path + "': " + msg.str());
  }
}

}  // namespace

Scene read_scene(const std::string& path, const std::vector<std::string>& overrides) {
  ParameterHandler prm;
  declare_all(prm);
  parse_file(prm, path);
  for (const auto& o : overrides) apply_override(prm, o);
  const fs::path base = fs::absolute(fs::path(path)).parent_path();
  Scene s;
  std::ostringstream values;
  prm.print_parameters(values, ParameterHandler::ShortJSON);
  s.parameters_json = values.str();
  s.name = prm.get("name");
  s.mesh_file = resolve(base, prm.get("mesh"));
  if (s.mesh_file.empty() || !fs::exists(s.mesh_file))
    throw SceneError("mesh: file '" + s.mesh_file + "' does not exist");
  s.output_directory = prm.get("output directory").empty() ? "results/" + s.name : prm.get("output directory");
  prm.enter_subsection("Discretisation");
  s.degree = static_cast<unsigned>(prm.get_integer("degree"));
  s.refinements = static_cast<unsigned>(prm.get_integer("refinements"));
  s.contact_quadrature_points = static_cast<unsigned>(prm.get_integer("contact quadrature points"));
  prm.leave_subsection();
  read_bodies(prm, s);
  read_boundaries_and_tool(prm, s);
  read_contact(prm, s, base);
  read_loading_and_solver(prm, s);
  return s;
}

std::string default_parameters() {
  ParameterHandler prm;
  declare_all(prm);
  std::ostringstream out;
  prm.print_parameters(out, ParameterHandler::PRM);
  return out.str();
}

}  // namespace fe_demo::solver
