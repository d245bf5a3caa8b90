// fe-demo: runs one scene of the rubber-pad forming demo (fe_demo/scenes/*.prm).
//   fe-demo SCENE.prm [--set Section/key=value]... [--output DIR]
//   fe-demo --print-parameters      every key with its default and meaning
// Exit codes: 0 done, 2 bad input (scene, mesh or law file), 3 the run stopped because a step
// could not converge (the last converged state is written), 4 an output file could not be written
// (disk full; no half-written file is left), 1 any other failure.
#include "fe_demo/contact/law_loader.hpp"
#include "fe_demo/solver/problem.hpp"
#include "fe_demo/solver/scene.hpp"
#include "friction_law/errors/input_error.hpp"

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

int usage(const char* message) {
  std::fprintf(stderr,
               "fe-demo: %s\nusage: fe-demo SCENE.prm [--set Section/key=value]... [--output DIR]\n"
               "       fe-demo --print-parameters\n",
               message);
  return 2;
}

} // namespace

int main(int argc, char** argv) {
  std::string scene_file, output;
  std::vector<std::string> overrides;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--print-parameters") {
      std::cout << fe_demo::solver::default_parameters();
      return 0;
    }
    if ((a == "--set" || a == "--output") && i + 1 < argc) {
      (a == "--set" ? overrides.emplace_back(argv[++i]) : output = argv[++i]);
    } else if (!a.empty() && a[0] != '-' && scene_file.empty()) {
      scene_file = a;
    } else {
      return usage(("unexpected argument '" + a + "'").c_str());
    }
  }
  if (scene_file.empty()) return usage("no scene file given");
  try {
    if (!output.empty()) overrides.push_back("output directory=" + output);
    const auto scene = fe_demo::solver::read_scene(scene_file, overrides);
    fe_demo::solver::ContactProblem problem(scene);
    return problem.run();
  } catch (const fe_demo::solver::SceneError& e) {
    std::fprintf(stderr, "fe-demo: %s\n", e.what());
  } catch (const fe_demo::contact::LawLoadError& e) {
    std::fprintf(stderr, "fe-demo: %s\n", e.what());
  } catch (const friction_law::InputError& e) {
    std::fprintf(stderr, "fe-demo: %s\n", e.what());
  } catch (const fe_demo::solver::OutputError& e) {
    std::fprintf(stderr, "fe-demo: %s\n", e.what());
    return 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fe-demo: error: %s\n", e.what());
    return 1;
  }
  return 2;
}
