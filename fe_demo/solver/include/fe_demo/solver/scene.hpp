#pragma once
// A scene of the forming demo: everything one FE run needs, read from a deal.II ParameterHandler
// `.prm` file (fe_demo/scenes/). Each subsection is one parameter struct that declares and parses
// its own keys (the *_parameters.hpp headers beside this one); `fe-demo --print-parameters` lists
// every key with its default and one line of help. The defaults are the settings the shipped
// scenes need, so a scene file states its geometry, materials, laws and loading. SI units.
#include "fe_demo/solver/body_parameters.hpp"
#include "fe_demo/solver/boundary_parameters.hpp"
#include "fe_demo/solver/contact_parameters.hpp"
#include "fe_demo/solver/discretisation_parameters.hpp"
#include "fe_demo/solver/loading_parameters.hpp"
#include "fe_demo/solver/newton_parameters.hpp"
#include "fe_demo/solver/output_parameters.hpp"
#include "fe_demo/solver/scene_error.hpp"
#include "fe_demo/solver/tool_parameters.hpp"

#include <string>
#include <vector>

namespace fe_demo::solver {

struct Scene {
  std::string name;
  std::string mesh_file;        // absolute path
  std::string output_directory; // where results go
  // Every key's value after the overrides, as deal.II's ShortJSON: run.json repeats it so that
  // a post-processor takes G, nu, R, mu... from the run itself, not from a copy that can drift.
  std::string parameters_json;

  DiscretisationParameters discretisation;
  StripParameters strip; // material id 1
  PadParameters pad;     // material id 2
  BoundaryParameters boundary;
  ToolParameters tool;
  RigidContactParameters rigid_contact;
  DeformableContactParameters deformable_contact;
  LoadingParameters loading;
  NewtonParameters newton; // subsection "Solver"
  OutputParameters output;
};

// Reads `path`, then applies overrides "Section/Sub/key=value" (the command line's --set).
// Paths in the file (mesh, law files) are relative to the scene file's folder. Throws SceneError.
Scene read_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// The whole parameter tree with defaults and documentation, as a .prm text (fe-demo --print-parameters).
std::string default_parameters();

} // namespace fe_demo::solver
