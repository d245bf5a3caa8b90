// Scene files: the shipped scenes parse, and a wrong key or value fails with the key named.
#include "fe_demo/solver/scene.hpp"
#include "scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

namespace {

using fe_demo::solver::read_scene;
using fe_demo::solver::SceneError;

const std::string scenes = std::string(SOURCE_DIR) + "/fe_demo/scenes/";

std::string message_of(const std::string& file, const std::vector<std::string>& overrides = {}) {
  try {
    read_scene(file, overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(FeScene, DefaultSceneHasTheIssueGeometry) {
  const auto s = read_scene(scenes + "strip_bending.prm");
  EXPECT_EQ(s.name, "strip_bending");
  EXPECT_EQ(s.tool.shape, fe_demo::solver::ToolShape::punch);
  EXPECT_DOUBLE_EQ(s.tool.radius, 19e-3);
  EXPECT_DOUBLE_EQ(s.strip_youngs_modulus, 72e9);
  EXPECT_DOUBLE_EQ(s.pad_shear_modulus, 4.52e6);
  EXPECT_EQ(s.degree, 2u);
  EXPECT_TRUE(s.release);
  ASSERT_EQ(s.stages.size(), 1u);
  EXPECT_LT(s.stages[0].tool_displacement[1], 0.0);  // the punch moves down into the pad
  EXPECT_FALSE(s.deformable_contact.friction.law_file.empty());
}

class FeSceneFile : public ScratchDirectoryTest {};

TEST_F(FeSceneFile, UndeclaredKeyIsNamed) {
  const std::string file = this->file("bad.prm");
  std::ofstream(file) << "set mesh = " << SOURCE_DIR << "/meshes/strip_bending.msh\n"
                      << "subsection Pad\n  set shear modulsu = 4e6\nend\n";
  const std::string msg = message_of(file);
  EXPECT_NE(msg.find("shear modulsu"), std::string::npos) << msg;
  EXPECT_NE(msg.find("bad.prm"), std::string::npos) << msg;
}

TEST_F(FeSceneFile, ValueOutsideItsPatternIsNamed) {
  const std::string file = this->file("bad.prm");
  std::ofstream(file) << "set mesh = " << SOURCE_DIR << "/meshes/strip_bending.msh\n"
                      << "subsection Pad\n  set Poisson's ratio = 0.7\nend\n";
  const std::string msg = message_of(file);
  EXPECT_NE(msg.find("Poisson's ratio"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.7"), std::string::npos) << msg;
}

TEST(FeScene, OverrideOfUnknownKeyIsNamed) {
  const std::string msg = message_of(scenes + "strip_bending.prm", {"Tool/radiuss=0.02"});
  EXPECT_NE(msg.find("Tool/radiuss"), std::string::npos) << msg;
}

TEST(FeScene, OverrideChangesTheValue) {
  const auto s = read_scene(scenes + "strip_bending.prm", {"Tool/radius=0.02", "Loading/Stage 1/steps=7"});
  EXPECT_DOUBLE_EQ(s.tool.radius, 0.02);
  EXPECT_EQ(s.stages.at(0).steps, 7u);
}

TEST(FeScene, MissingLawFileIsNamed) {
  const std::string msg = message_of(scenes + "strip_bending.prm", {"Deformable contact/Friction/law=/nonexistent/law.json"});
  EXPECT_NE(msg.find("/nonexistent/law.json"), std::string::npos) << msg;
}

TEST(FeScene, NoneLawMeansFrictionless) {
  const auto s = read_scene(scenes + "strip_bending.prm", {"Deformable contact/Friction/law=none"});
  EXPECT_TRUE(s.deformable_contact.friction.law_file.empty());
}

// run.json repeats these values for the verification post-processors, which take G, nu, R and
// the law from them: they must be the values after the overrides, not the file's.
TEST(FeScene, ResolvedParametersCarryTheOverrides) {
  const auto s = read_scene(scenes + "hertz.prm", {"Pad/shear modulus=5e6", "Tool/radius=0.03"});
  const auto j = nlohmann::json::parse(s.parameters_json);
  EXPECT_EQ(j.at("Pad").at("shear modulus"), "5e6");
  EXPECT_EQ(j.at("Tool").at("radius"), "0.03");
  EXPECT_EQ(j.at("Pad").at("Poisson's ratio"), "0.49");  // from the file
  EXPECT_EQ(j.at("Rigid contact").at("Friction").at("law"), "none");  // a default
}

// The verification scenes (docs/fe-demo-verification.md) parse and set up what their
// post-processors rely on.
TEST(FeScene, VerificationScenesHaveTheirLoadProgrammes) {
  const auto hertz = read_scene(scenes + "hertz.prm");
  EXPECT_EQ(hertz.tool.shape, fe_demo::solver::ToolShape::cylinder);
  EXPECT_TRUE(hertz.rigid_contact.friction.law_file.empty());  // frictionless
  EXPECT_EQ(hertz.output_every, 1u);                            // contact tables of every step
  const auto mindlin = read_scene(scenes + "mindlin.prm");
  ASSERT_EQ(mindlin.stages.size(), 2u);  // normal, then tangential at the same depth
  EXPECT_EQ(mindlin.stages[1].tool_displacement[1], mindlin.stages[0].tool_displacement[1]);
  EXPECT_GT(mindlin.stages[1].tool_displacement[0], 0.0);
  EXPECT_FALSE(mindlin.rigid_contact.friction.law_file.empty());
  EXPECT_EQ(mindlin.output_every, 1u);
  const auto block = read_scene(scenes + "sliding_block.prm");
  EXPECT_EQ(block.tool.shape, fe_demo::solver::ToolShape::plane);
  EXPECT_GE(block.stages.size(), 2u);
  const auto stick = read_scene(scenes + "stick.prm");
  EXPECT_TRUE(stick.rigid_contact.friction.limiting_displacement);
  EXPECT_EQ(stick.pad_poisson_ratio, 0.0);  // no spreading in the press (docs/fe-demo-verification.md §4)
  EXPECT_EQ(stick.output_every, 1u);
}

TEST(FeScene, PunchNeedsAPositiveRadius) {
  const std::string msg = message_of(scenes + "strip_bending.prm", {"Tool/radius=0"});
  EXPECT_NE(msg.find("Tool/radius"), std::string::npos) << msg;
}

}  // namespace
