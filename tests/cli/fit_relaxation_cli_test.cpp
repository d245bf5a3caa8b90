// friction-law fit-relaxation, run as a user would.
#include "cli_helpers.hpp"

namespace {
const std::string synthetic_csv = std::string(TEST_DATA_DIR) + "/relaxation_pu95_synthetic.csv";
} // namespace

using cli_test::expect_bad_input;
using cli_test::run_json;
using cli_test::temp_csv;

TEST(FitRelaxationCli, JsonHasTheSlsParametersAndStatistics) {
  const auto j = run_json("fit-relaxation --csv " + synthetic_csv + " --t-max 30");
  for (const char* key :
       {"g1", "g2", "eta1", "E", "rms_residual", "relative_rms", "r_squared", "iterations", "converged"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["g1"].get<double>(), 6.43e7, 0.003 * 6.43e7);
  EXPECT_NEAR(j["g2"].get<double>(), 2.34e8, 0.01 * 2.34e8);
  EXPECT_NEAR(j["eta1"].get<double>(), 1.49e9, 0.03 * 1.49e9);
  EXPECT_DOUBLE_EQ(j["E"].get<double>(), 1.5 * j["g1"].get<double>());
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_DOUBLE_EQ(j["t_last"].get<double>(), 30.0);
}

TEST(FitRelaxationCli, WindowAndWeightingOptions) {
  const auto all = run_json("fit-relaxation --csv " + synthetic_csv);
  EXPECT_DOUBLE_EQ(all["points_used"].get<double>(), 721.0);
  const auto rel = run_json("fit-relaxation --csv " + synthetic_csv + " --t-max 180 --weighting relative");
  EXPECT_NEAR(rel["g1"].get<double>(), all["g1"].get<double>(), 1e-3 * all["g1"].get<double>());
}

TEST(FitRelaxationCli, OptionalPronySeries) {
  const auto j = run_json("fit-relaxation --csv " + synthetic_csv + " --prony-branches 8");
  ASSERT_TRUE(j.contains("prony_branches"));
  EXPECT_FALSE(j["prony_branches"].empty());
  for (const auto& b : j["prony_branches"]) {
    EXPECT_GT(b["modulus"].get<double>(), 0.0);
    EXPECT_GT(b["relaxation_time"].get<double>(), 0.0);
  }
  EXPECT_LT(j["prony_relative_rms"].get<double>(), 0.003);
  EXPECT_FALSE(run_json("fit-relaxation --csv " + synthetic_csv).contains("prony_branches"));
}

TEST(FitRelaxationCli, TableOutputNamesTheParameters) {
  const ToolResult r = run_tool("fit-relaxation --csv " + synthetic_csv);
  EXPECT_EQ(r.status, 0);
  for (const char* key : {"g1 ", "g2 ", "eta1 ", "rms_residual"}) EXPECT_NE(r.out.find(key), std::string::npos) << key;
}

TEST(FitRelaxationCli, BadInputExitsWithTwo) {
  expect_bad_input("fit-relaxation", "--csv is required");
  expect_bad_input("fit-relaxation --csv /nonexistent/x.csv", "/nonexistent/x.csv: cannot open");
  expect_bad_input("fit-relaxation --csv " + synthetic_csv + " --t-max -1",
                   "--t-max = -1: valid range is finite and > 0");
  expect_bad_input("fit-relaxation --csv " + synthetic_csv + " --t-max 0.5", ">= 4");
  expect_bad_input("fit-relaxation --csv " + synthetic_csv + " --prony-branches 9",
                   "--prony-branches = 9: valid range is [1, 8]");
  expect_bad_input("fit-relaxation --csv " + synthetic_csv + " --prony-branches 2.5", "an integer in [1, 8]");
  const std::string truncated = temp_csv("truncated", "time_s,psi_Pa\n0,6.4e7\n1,6.0e7\n2,\n");
  expect_bad_input("fit-relaxation --csv " + truncated, truncated + ":4: empty modulus field");
  const std::string text = temp_csv("text", "0,6.4e7\n1,six\n");
  expect_bad_input("fit-relaxation --csv " + text, text + ":2: modulus 'six' is not a number");
  const std::string backwards = temp_csv("backwards", "0,6.4e7\n2,6.0e7\n1,5.9e7\n");
  expect_bad_input("fit-relaxation --csv " + backwards, backwards + ":3: time 1 is not greater");
  for (const auto& p : {truncated, text, backwards}) std::remove(p.c_str());
}
