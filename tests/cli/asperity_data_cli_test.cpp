// The --contact-history series of `friction-law asperity` (contact radius vs time, Fig. 4.15).
#include "run_tool.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>
#include <string>

namespace {

nlohmann::json run_json(const std::string& args) {
  const ToolResult r = run_tool("asperity --json --curve-points 0 " + args);
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

} // namespace

TEST(AsperityContactHistory, AbsentByDefault) {
  const auto j = run_json("");
  EXPECT_FALSE(j.contains("contact_history"));
}

TEST(AsperityContactHistory, HertzSeriesStartsAtTheInstantaneousRadiusAndCreeps) {
  // R = 2 mm, F_n = 1 N, g1 = 6.4e7: a_v(0) = (3 R F_n / (8 g1))^(1/3).
  const auto j = run_json("--contact-history 40 --history-points 5");
  ASSERT_TRUE(j.contains("contact_history"));
  const auto& h = j["contact_history"];
  EXPECT_FALSE(h.contains("a_1v"));
  ASSERT_EQ(h["t"].size(), 5u);
  ASSERT_EQ(h["a_v"].size(), 5u);
  EXPECT_DOUBLE_EQ(h["t"][0].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(h["t"][4].get<double>(), 40.0);
  EXPECT_NEAR(h["a_v"][0].get<double>(), std::cbrt(3.0 * 2e-3 * 1.0 / (8.0 * 6.4e7)), 1e-15);
  EXPECT_NEAR(h["phi"][0].get<double>(), 1.0 / 6.4e7, 1e-22);
  for (int i = 1; i < 5; ++i) EXPECT_GT(h["a_v"][i].get<double>(), h["a_v"][i - 1].get<double>());
  // Fully crept limit: φ(∞) = 1/g1 + 1/g2; at 40 s (6 retardation times η1/g2) it is nearly reached.
  const double a_inf = std::cbrt(3.0 * 2e-3 * (1.0 / 6.4e7 + 1.0 / 2.3e8) / 8.0);
  EXPECT_NEAR(h["a_v"][4].get<double>(), a_inf, 1e-3 * a_inf);
}

TEST(AsperityContactHistory, AdhesiveSeriesFollowsEquationsB9ToB12) {
  const auto j = run_json("--R 5e-5 --Fn 1e-5 --adhesion jkr --Wv 0.34 --contact-history 50 --history-points 3");
  const auto& h = j["contact_history"];
  ASSERT_EQ(h["a_1v"].size(), 3u);
  const double fn = 1e-5, fn1 = h["F_n1"][0].get<double>();
  EXPECT_NEAR(
      fn1,
      fn + 3.0 * 0.34 * std::numbers::pi * 5e-5 +
          std::sqrt(6.0 * 0.071 * std::numbers::pi * 5e-5 * fn + std::pow(3.0 * 0.34 * std::numbers::pi * 5e-5, 2)),
      1e-15);
  for (int i = 0; i < 3; ++i) {
    const double a1 = h["a_1v"][i].get<double>(), ac = h["a_cv"][i].get<double>();
    EXPECT_GT(a1, h["a_v"][i].get<double>());
    EXPECT_NEAR(ac / a1, std::sqrt(1.0 + (fn - fn1) / (3.0 * fn1)), 1e-12);
    EXPECT_NEAR(a1, std::cbrt(3.0 * 5e-5 * h["phi"][i].get<double>() * fn1 / 8.0), 1e-15);
  }
  // The solver's contact radius at t_max is the compressive radius a_cv of the same model.
  EXPECT_GT(j["a"].get<double>(), h["a_cv"][0].get<double>());
  EXPECT_LT(j["a"].get<double>(), h["a_cv"][2].get<double>());
}

TEST(AsperityContactHistory, RejectsASinglePoint) {
  const ToolResult r = run_tool("asperity --contact-history 10 --history-points 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("history-points"), std::string::npos);
}
