// The default scene at a 4 mm stroke, a CI-sized run of the strip-pad pair (deformable contact
// with friction through the C API, the growing sparsity pattern, the release). It must complete,
// keep the penetration under 1 % of the element size, bend the strip to the punch nose under load
// (mid-line radius = nose radius + half the thickness, 19.35 mm) and spring back towards the
// plane-strain pure-bending reference of docs/fe-demo-measure.md (28.25 mm for that radius). At
// 4 mm the bent arc is short and pressed by the pad, so it is not pure bending: the default mesh
// gives 27.23 mm, the 4 x 100 mesh 27.38 mm (docs/fe-demo.md); 5 % is allowed.
#include "fe_demo_run.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace {

using namespace fe_demo_run;

TEST(FeSolver, StripBendingShortStrokeTakesTheNoseAndSpringsBack) {
  const std::string out = scratch("strip_short");
  const std::string settings = " --set 'Loading/Stage 1/tool displacement=0, -4e-3' --set 'Loading/Stage 1/steps=16'";
  ASSERT_EQ(run_fe_demo(source + "/fe_demo/scenes/strip_bending.prm --output " + out + settings), 0);
  const auto run = nlohmann::json::parse(read_text(out + "/run.json"));
  EXPECT_TRUE(run.at("completed").get<bool>());
  EXPECT_LT(run.at("max_penetration_ratio").get<double>(), 0.01);
  const double p_max = run.at("p_max").get<double>(), p_mean = run.at("p_mean").get<double>();
  EXPECT_GT(p_mean, 0.0);
  EXPECT_LT(p_mean, p_max);
  const double nose = 19e-3 + 0.35e-3; // punch nose radius + half the strip thickness
  const double loaded = run.at("R_f_loaded").get<double>(), released = run.at("R_f_springback").get<double>();
  EXPECT_NEAR(loaded, nose, 0.01 * nose);
  EXPECT_GT(released, loaded);
  EXPECT_NEAR(released, 28.25e-3, 0.05 * 28.25e-3);
  // Both radii come from the same nodes: the loaded arc, which starts at the symmetry axis and
  // spans the nose contact (4 mm of stroke wrap the strip some 10-30 degrees round it).
  const auto& arc = run.at("R_f_arc");
  EXPECT_EQ(arc.at("first_node").get<int>(), 0);
  EXPECT_GT(arc.at("last_node").get<int>(), 4);
  EXPECT_GT(arc.at("angle").get<double>(), 0.1);
  EXPECT_LT(arc.at("angle").get<double>(), 0.6);
  EXPECT_GT(run.at("R_f_springback_reselected_arc").get<double>(), loaded);
  std::filesystem::remove_all(out);
}

} // namespace
