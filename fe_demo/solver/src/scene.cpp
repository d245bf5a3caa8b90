// Scene files: the whole key tree (each subsection's struct declares its own keys), parsing,
// the command line's overrides, and the checks across subsections. ParameterHandler rejects
// undeclared keys and values that break a pattern; every message names the key.
#include "fe_demo/solver/scene.hpp"

#include "parameter_values.hpp"

#include <deal.II/base/parameter_handler.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fe_demo::solver {
namespace {

using dealii::ParameterHandler;
namespace fs = std::filesystem;

void declare_all(ParameterHandler& prm) {
  prm.declare_entry("name", "scene", dealii::Patterns::Anything(), "scene name (results/<name>/)");
  prm.declare_entry("mesh", "", dealii::Patterns::Anything(), "gmsh MSH 2.2 file, relative to the scene file");
  prm.declare_entry("output directory", "", dealii::Patterns::Anything(), "default: results/<name>");
  DiscretisationParameters::declare_parameters(prm);
  StripParameters::declare_parameters(prm);
  PadParameters::declare_parameters(prm);
  BoundaryParameters::declare_parameters(prm);
  ToolParameters::declare_parameters(prm);
  RigidContactParameters::declare_parameters(prm);
  DeformableContactParameters::declare_parameters(prm);
  LoadingParameters::declare_parameters(prm);
  NewtonParameters::declare_parameters(prm);
  OutputParameters::declare_parameters(prm);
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

// The checks that involve more than one subsection.
void check_consistency(const Scene& s) {
  if (s.rigid_contact.present() && s.tool.shape == ToolShape::none)
    throw SceneError("Rigid contact: boundaries are given but Tool/shape is none");
}

} // namespace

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
  s.discretisation.parse_parameters(prm);
  s.strip.parse_parameters(prm);
  s.pad.parse_parameters(prm);
  s.boundary.parse_parameters(prm);
  s.tool.parse_parameters(prm);
  s.rigid_contact.parse_parameters(prm, base);
  s.deformable_contact.parse_parameters(prm, base);
  s.loading.parse_parameters(prm);
  s.newton.parse_parameters(prm);
  s.output.parse_parameters(prm);
  check_consistency(s);
  return s;
}

std::string default_parameters() {
  ParameterHandler prm;
  declare_all(prm);
  std::ostringstream out;
  prm.print_parameters(out, ParameterHandler::PRM);
  return out.str();
}

} // namespace fe_demo::solver
