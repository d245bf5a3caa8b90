// Scene files: the shipped scenes parse, and a wrong key or value fails with the key named.
#include "fe_demo/solver/scene.hpp"
#include "scratch_directory.hpp"

#include <gtest/gtest.h>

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

TEST(FeScene, PunchNeedsAPositiveRadius) {
  const std::string msg = message_of(scenes + "strip_bending.prm", {"Tool/radius=0"});
  EXPECT_NE(msg.find("Tool/radius"), std::string::npos) << msg;
}

}  // namespace
