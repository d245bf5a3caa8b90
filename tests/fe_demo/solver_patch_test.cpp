// The FE demo run as a user runs it (the fe-demo program): the contact patch test, and a Newton
// failure that cannot be recovered by cut-backs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "fe_demo_run.hpp"

namespace {

using namespace fe_demo_run;

// Uniaxial strain of the compressible neo-Hookean pad with the mean dilatation (homogeneous, so
// Jbar = J = s): P_yy = G (s - 1/s) + lambda ln(s) / s, s the vertical stretch.
double uniaxial_strain_stress(double G, double nu, double s) {
  const double lambda = 2 * G * nu / (1 - 2 * nu);
  return G * (s - 1 / s) + lambda * std::log(s) / s;
}

void expect_uniform_closed_form_pressure(const std::string& name, const std::string& settings) {
  const std::string out = scratch(name);
  ASSERT_EQ(run_fe_demo(source + "/fe_demo/scenes/patch_test.prm --output " + out + settings), 0);
  const auto rows = read_csv(out + "/contact_stage_1.csv");
  ASSERT_GT(rows.size(), 100u);
  const double height = 5e-3, top = -0.25e-3, G = 4.52e6, nu = 0.49;
  for (const auto& r : rows) {
    ASSERT_EQ(r.at("active"), "1");
    const double gap = std::stod(r.at("gap")), p = std::stod(r.at("pressure"));
    // The bottom sinks into the plane by -gap: the block itself is shortened by |top| + gap.
    const double s = 1.0 + (top - gap) / height;
    EXPECT_NEAR(p, -uniaxial_strain_stress(G, nu, s), 1e-6 * p) << "X = " << r.at("X");
    EXPECT_LT(-gap / std::stod(r.at("element_size")), 0.01); // penetration below 1 % of the element
  }
  std::filesystem::remove_all(out);
}

TEST(FeSolver, ContactPatchTestGivesUniformClosedFormPressure) { expect_uniform_closed_form_pressure("patch", ""); }

// Holding the contact set from the first iteration (contact_activity.hpp) must not change the
// converged answer: the held state is accepted only when no point contradicts it.
TEST(FeSolver, ContactPatchTestIsTheSameWithTheContactSetHeld) {
  expect_uniform_closed_form_pressure("patch_held", " --set 'Solver/hold contact set after=1'");
}

TEST(FeSolver, UnrecoverableNewtonFailureStopsWithTheLastConvergedState) {
  const std::string out = scratch("newton_failure");
  // One Newton iteration and one cut-back cannot reach equilibrium after the first step.
  const int code = run_fe_demo(source + "/fe_demo/scenes/patch_test.prm --output " + out +
                               " --set 'Solver/max Newton iterations=1' --set 'Solver/max cutbacks=1'");
  EXPECT_EQ(code, 3);
  const std::string text = read_text(out + "/run.json");
  EXPECT_NE(text.find("\"completed\": false"), std::string::npos) << text;
  EXPECT_NE(text.find("cut-backs"), std::string::npos) << text;
  EXPECT_TRUE(std::filesystem::exists(out + "/vtu/last_converged.vtu"));
  EXPECT_TRUE(std::filesystem::exists(out + "/history.csv"));
  std::filesystem::remove_all(out);
}

// The last-resort attempt (contact set held) cannot save a step that one Newton iteration
// cannot solve either: the run still stops, and run.json says no step was saved that way.
TEST(FeSolver, LastResortAttemptDoesNotHideAnUnrecoverableFailure) {
  const std::string out = scratch("last_resort");
  const int code = run_fe_demo(source + "/fe_demo/scenes/patch_test.prm --output " + out +
                               " --set 'Solver/max Newton iterations=1' --set 'Solver/max cutbacks=1'"
                               " --set 'Solver/last resort hold contact set after=1'");
  EXPECT_EQ(code, 3);
  const std::string text = read_text(out + "/run.json");
  EXPECT_NE(text.find("\"completed\": false"), std::string::npos) << text;
  EXPECT_NE(text.find("\"steps_converged_as_last_resort\": 0"), std::string::npos) << text;
  std::filesystem::remove_all(out);
}

TEST(FeSolver, WrongSceneKeyExitsWithTwoAndNamesIt) {
  const std::string cmd =
      std::string(FE_DEMO_EXE) + " " + source + "/fe_demo/scenes/patch_test.prm --set 'Tool/shapee=plane' 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[256];
  while (fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(output.find("Tool/shapee"), std::string::npos) << output;
}

TEST(FeSolver, SharedVertexBetweenBodiesIsRefused) {
  // A mesh whose two bodies share the node line y = 0 (made with AutoCoherence on).
  const std::string out = scratch("shared");
  std::filesystem::create_directories(out);
  const std::string msh = out + "/glued.msh";
  std::ofstream(msh)
      << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n6\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
         "5 0 -1 0\n6 1 -1 0\n$EndNodes\n$Elements\n2\n1 3 2 1 1 1 2 3 4\n2 3 2 2 2 5 6 2 1\n$EndElements\n";
  const std::string cmd =
      std::string(FE_DEMO_EXE) + " " + source + "/fe_demo/scenes/patch_test.prm --set mesh=" + msh + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string output;
  char buffer[256];
  while (fgets(buffer, sizeof buffer, pipe)) output += buffer;
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 2);
  EXPECT_NE(output.find("shared by material ids"), std::string::npos) << output;
  std::filesystem::remove_all(out);
}

} // namespace
