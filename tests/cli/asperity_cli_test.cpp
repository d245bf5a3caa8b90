#include "run_tool.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

namespace {
nlohmann::json asperity_json(const std::string& args) {
  const ToolResult r = run_tool("asperity --json " + args);
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

void expect_bad_input(const std::string& args, const std::string& parameter) {
  const ToolResult r = run_tool("asperity " + args);
  EXPECT_EQ(r.status, 2) << args;
  EXPECT_TRUE(r.out.empty()) << "nothing on stdout for bad input: " << args;
  EXPECT_NE(r.err.find(parameter), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}
} // namespace

TEST(AsperityCli, DefaultsAreTable46AtOneNewton) {
  const auto j = asperity_json("");
  for (const char* key :
       {"t_max", "F_s", "mu_s", "delta_l", "a", "p_max", "sliding_at_start", "tau_mean", "F_a", "curve"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["t_max"].get<double>(), 21.41, 0.01);
  EXPECT_NEAR(j["F_s"].get<double>(), 0.0313, 0.0001);
  EXPECT_NEAR(j["delta_l"].get<double>(), 1.42e-6, 0.01e-6);
  EXPECT_FALSE(j["sliding_at_start"].get<bool>());
  EXPECT_EQ(j["curve"]["delta_t"].size(), 50u);
}

TEST(AsperityCli, ConfigFileIsReadAndCommandLineOverridesIt) {
  const std::string config = std::string("--config ") + TEST_DATA_DIR + "/asperity_table_4_7.json";
  const auto from_file = asperity_json(config);
  const auto overridden = asperity_json(config + " --Fn 1e-4");
  EXPECT_LT(from_file["a"].get<double>(), 1e-5); // a 50 µm asperity at 10 µN
  EXPECT_GT(overridden["F_s"].get<double>(), from_file["F_s"].get<double>());
}

TEST(AsperityCli, AdhesionRaisesTheTotalNormalLoad) {
  const auto j = asperity_json("--adhesion jkr --W12 0.071 --Fn 0.01");
  EXPECT_GT(j["F_a"].get<double>(), 0.0);
  EXPECT_NEAR(j["F_total"].get<double>(), 0.01 + j["F_a"].get<double>(), 1e-12);
}

TEST(AsperityCli, HumanOutputIsATable) {
  const ToolResult r = run_tool("asperity");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("t_max"), std::string::npos);
  EXPECT_NE(r.out.find("delta_l"), std::string::npos);
}

TEST(AsperityCli, HelpExitsZero) {
  const ToolResult r = run_tool("asperity --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--eta2"), std::string::npos);
}

TEST(AsperityCli, InvalidInputsExitTwoNamingTheParameter) {
  expect_bad_input("--Fn -1", "--Fn = -1");
  expect_bad_input("--R 0", "--R = 0");
  expect_bad_input("--h nan", "--h = nan");
  expect_bad_input("--g1 inf", "--g1 = inf");
  expect_bad_input("--nu 0.7", "--nu = 0.7");
  expect_bad_input("--eta2 abc", "--eta2 = 'abc'");
  expect_bad_input("--adhesion maybe", "--adhesion = 'maybe'");
  expect_bad_input("--no-such-flag 3", "--no-such-flag");
  expect_bad_input("--Fn", "--Fn needs a value");
  expect_bad_input(std::string("--config ") + TEST_DATA_DIR + "/malformed_config.json", "malformed --config");
  expect_bad_input("--config /no/such/file.json", "cannot read --config");
}

TEST(AsperityCli, OneBranchPronySeriesEqualsTheSls) {
  // J0 = 1/g1, J1 = 1/g2, λ1 = η1/g2 for Table 4.6.
  const auto sls = asperity_json("--curve-points 0");
  const auto prony = asperity_json("--curve-points 0 --prony 1.5625e-8,4.347826086956522e-9:6.521739130434782");
  EXPECT_NEAR(prony["t_max"].get<double>(), sls["t_max"].get<double>(), 1e-9 * sls["t_max"].get<double>());
  const auto two = asperity_json("--curve-points 0 --prony 1.5625e-8,2e-9:0.5,2.3478e-9:20");
  EXPECT_NE(two["t_max"].get<double>(), sls["t_max"].get<double>());
  expect_bad_input("--prony 1.5e-8,x:1", "--prony");
  expect_bad_input("--prony 1.5e-8,3e-9", "--prony");
}

TEST(AsperityCli, TemperatureShiftsTheBulkByWlf) {
  const auto at_t0 = asperity_json("--curve-points 0 --temperature 293.15");
  const auto base = asperity_json("--curve-points 0");
  EXPECT_NEAR(at_t0["t_max"].get<double>(), base["t_max"].get<double>(), 1e-9);
  EXPECT_DOUBLE_EQ(at_t0["wlf_shift_factor"].get<double>(), 1.0);
  // Colder rubber creeps more slowly (a_T/a_T0 > 1): smaller contact at sliding, less friction.
  const auto cold = asperity_json("--curve-points 0 --temperature 273.15");
  EXPECT_GT(cold["wlf_shift_factor"].get<double>(), 1.0);
  EXPECT_LT(cold["F_s"].get<double>(), base["F_s"].get<double>());
  const auto hot = asperity_json("--curve-points 0 --temperature 353.15");
  EXPECT_TRUE(hot.contains("warnings")); // beyond Tg + 100 K for PU 95
  expect_bad_input("--temperature -5", "--temperature = -5");
}
