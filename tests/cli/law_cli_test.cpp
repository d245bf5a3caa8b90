// friction-law eval and table over the shipped law files (friction_law/laws/).
#include "run_tool.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace {

const std::string laws = LAWS_DIR;
const std::string mu_law = "--law " + laws + "/deladi2006_mu.json";

nlohmann::json eval_json(const std::string& args) {
  const ToolResult r = run_tool("eval --json " + args);
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

void expect_bad_input(const std::string& args, const std::string& part) {
  const ToolResult r = run_tool(args);
  EXPECT_EQ(r.status, 2) << args;
  EXPECT_TRUE(r.out.empty()) << args;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

std::string temp_path(const std::string& name) {
  return "/tmp/law_cli_test_" + std::to_string(::getpid()) + "_" + name;
}

} // namespace

TEST(EvalCli, JsonHasEveryKeyAndTheThesisValue) {
  const auto j = eval_json(mu_law + " --p 1e5 --Ra 0.3e-6 --E 13.56e6");
  for (const char* key : {"mu_s", "tau_s", "delta_l", "dmu_dp", "dtau_dp", "ddelta_dp", "in_range", "status", "policy"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["mu_s"].get<double>(), 0.0082 * std::pow(1e5, 0.28), 1e-15);
  EXPECT_NEAR(j["tau_s"].get<double>(), 0.0082 * std::pow(1e5, 1.28), 1e-9);
  EXPECT_TRUE(j["in_range"].get<bool>());
  EXPECT_EQ(j["policy"], "clamp");
}

TEST(EvalCli, PolicyFromTheCommandLine) {
  const auto clamped = eval_json(mu_law + " --p 1e7 --Ra 0.3e-6 --E 13.56e6");
  EXPECT_FALSE(clamped["in_range"].get<bool>());
  EXPECT_EQ(clamped["status"], "clamped");
  EXPECT_EQ(clamped["dmu_dp"].get<double>(), 0.0);
  const auto extrapolated = eval_json(mu_law + " --p 1e7 --Ra 0.3e-6 --E 13.56e6 --policy extrapolate");
  EXPECT_EQ(extrapolated["status"], "extrapolated");
  EXPECT_NEAR(extrapolated["mu_s"].get<double>(), 0.0082 * std::pow(1e7, 0.28), 1e-14);
}

TEST(EvalCli, BadInputExitsTwoWithOneLine) {
  expect_bad_input("eval " + mu_law + " --p 1e7 --Ra 0.3e-6 --E 13.56e6 --policy error",
                   "invalid --p = 1e+07: outside the validity box of law 'deladi2006_mu', p_n in [1000, 1e+06] Pa");
  expect_bad_input("eval " + mu_law + " --p 1e5 --Ra 0.3e-6 --E 13.56e6 --policy wrap", "invalid --policy = 'wrap'");
  expect_bad_input("eval " + mu_law + " --p -1 --Ra 0.3e-6 --E 13.56e6", "invalid --p = -1");
  expect_bad_input("eval " + mu_law + " --p 1e5 --Ra 0 --E 13.56e6", "invalid --Ra = 0");
  expect_bad_input("eval " + mu_law + " --p 1e5 --Ra 0.3e-6", "option --E is required");
  expect_bad_input("eval --law /no/such.json --p 1e5 --Ra 0.3e-6 --E 1e7", "law file '/no/such.json': cannot be read");
  const std::string broken = temp_path("broken.json");
  std::ofstream(broken) << R"({"schema": "static-friction-law", "version": 1, "kind": "coulomb", "mu_s": 0.3,
    "out_of_range": "clamp", "box": {"p_n": {"min": 1e3, "max": 10}, "R_a": {"min": 1e-7, "max": 1e-6},
    "E": {"min": 1e6, "max": 1e7}}})";
  expect_bad_input("eval --law " + broken + " --p 1e5 --Ra 0.3e-6 --E 1e7",
                   "law file '" + broken + "': field 'box.p_n.max' must be a number >= box.p_n.min");
  std::remove(broken.c_str());
}

TEST(TableCli, WritesCsvWithUnitsAndTheLawValues) {
  const std::string out = temp_path("mu.csv");
  const ToolResult r = run_tool("table " + mu_law + " --p-min 1e3 --p-max 1e6 --n-p 4 --output " + out + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["rows"].get<double>(), 4.0);
  std::ifstream in(out);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "p_n [Pa],R_a [m],E [Pa],mu_s [-],tau_s [Pa],delta_l [m],in_range");
  int rows = 0;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string cell;
    double v[7];
    for (double& x : v) {
      std::getline(s, cell, ',');
      x = std::stod(cell);
    }
    EXPECT_EQ(v[1], 0.3e-6); // the box's single R_a is the default
    EXPECT_NEAR(v[3], 0.0082 * std::pow(v[0], 0.28), 1e-15);
    EXPECT_NEAR(v[4], v[3] * v[0], 1e-9 * v[4]);
    EXPECT_EQ(v[6], 1.0);
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_FALSE(std::ifstream(out + ".tmp." + std::to_string(::getpid())).good());
  std::remove(out.c_str());
}

TEST(TableCli, BadInputExitsTwo) {
  expect_bad_input("table " + mu_law + " --p-min 1e3 --p-max 1e6 --n-p 4.5 --output /tmp/x.csv", "invalid --n-p = 4.5");
  expect_bad_input("table " + mu_law + " --p-min 1e6 --p-max 1e3 --output /tmp/x.csv", "invalid --p-max");
  expect_bad_input("table " + mu_law + " --p-min 1e3 --p-max 1e7 --policy error --output /tmp/x.csv",
                   "outside the validity box");
  expect_bad_input("table " + mu_law + " --p-min 1e3 --p-max 1e6 --output /no/dir/x.csv", "invalid --output");
  expect_bad_input("table " + mu_law + " --p-min 1e3 --p-max 1e6", "option --output is required");
}
