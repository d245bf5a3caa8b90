#include "run_tool.hpp"

#include <gtest/gtest.h>

#include "scratch_directory.hpp"
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

class SweepCli : public ScratchDirectoryTest {
protected:
  void SetUp() override {
    ScratchDirectoryTest::SetUp();
    std::ofstream(file("config.json")) << R"({"pressure": {"min": 1e3, "max": 1e6, "count": 10},
      "roughness": {"min": 0.3e-6, "max": 1.2e-6, "count": 3}, "modulus": {"min": 6e6, "max": 24e6, "count": 2},
      "surfaces_per_point": 2, "surface": {"grid_points": 128}})";
  }
};

std::size_t lines_of(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// Rows sorted by task index, without the timing column (the only one that may differ).
std::string physics_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line.substr(0, line.rfind(',')));
  std::sort(rows.begin() + 1, rows.end(), [](const std::string& a, const std::string& b) {
    return std::stoul(a.substr(0, a.find(','))) < std::stoul(b.substr(0, b.find(',')));
  });
  std::ostringstream out;
  for (const auto& r : rows) out << r << "\n";
  return out.str();
}

} // namespace

TEST_F(SweepCli, KilledSweepResumesToIdenticalResults) {
  ASSERT_EQ(run_tool("sweep --config " + file("config.json") + " --results " + file("whole.csv") + " --quiet").status,
            0);
  EXPECT_EQ(lines_of(file("whole.csv")), 121u); // header + 10 × 3 × 2 × 2 tasks
  // Start the same sweep, SIGKILL it once it has written a few rows, then resume.
  const std::string cmd = std::string(FRICTION_LAW_EXE) + " sweep --threads 1 --quiet --config " + file("config.json") +
                          " --results " + file("killed.csv") + " >/dev/null 2>&1 & echo $!";
  FILE* p = popen(cmd.c_str(), "r");
  int pid = 0;
  ASSERT_EQ(std::fscanf(p, "%d", &pid), 1);
  pclose(p);
  for (int i = 0; i < 20000 && lines_of(file("killed.csv")) < 6; ++i)
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  ::kill(pid, SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const std::size_t before = lines_of(file("killed.csv"));
  EXPECT_GE(before, 6u);
  const ToolResult resumed =
      run_tool("sweep --json --quiet --config " + file("config.json") + " --results " + file("killed.csv"));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const auto j = nlohmann::json::parse(resumed.out);
  EXPECT_GE(j["already_done"].get<double>(), 5.0);
  EXPECT_EQ(j["remaining"].get<double>(), 0.0);
  EXPECT_EQ(physics_of(file("killed.csv")), physics_of(file("whole.csv")));
}

TEST_F(SweepCli, FitReportsThePowerLawsAndTheThesisForms) {
  ASSERT_EQ(run_tool("sweep --quiet --config " + file("config.json") + " --results " + file("r.csv")).status, 0);
  const ToolResult r = run_tool("fit --results " + file("r.csv") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"F_s_a_p", "F_s_b_Ra", "F_s_c_E", "delta_l_a_p", "tau_s_C", "F_s_pE_c_E"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["F_s_a_p"].get<double>(), 0.0);  // more pressure, more friction force
  EXPECT_LT(j["F_s_b_Ra"].get<double>(), 0.0); // rougher, less (Fig. 7.1)
  EXPECT_LT(j["F_s_c_E"].get<double>(), 0.0);  // stiffer, less (Fig. 7.3)
  EXPECT_GT(j["F_s_R2"].get<double>(), 0.9);
}

TEST_F(SweepCli, BadConfigExitsTwoNamingTheKey) {
  std::ofstream(file("bad.json")) << R"({"pressure": {"min": 1e3, "max": 1e2, "count": 3}})";
  const ToolResult r = run_tool("sweep --config " + file("bad.json") + " --results " + file("x.csv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("pressure.max"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file("x.csv")));
  EXPECT_EQ(run_tool("sweep --results " + file("x.csv")).status, 2); // no --config
  EXPECT_EQ(run_tool("fit --results " + file("missing.csv")).status, 2);
}

TEST_F(SweepCli, FitWritesALawFileTheEvaluatorReads) {
  ASSERT_EQ(run_tool("sweep --quiet --config " + file("config.json") + " --results " + file("r.csv")).status, 0);
  const ToolResult r =
      run_tool("fit --results " + file("r.csv") + " --json --output " + file("law.json") + " --name mine");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto fit = nlohmann::json::parse(r.out);
  const ToolResult e = run_tool("eval --law " + file("law.json") + " --p 1e5 --Ra 6e-7 --E 1.2e7 --json");
  ASSERT_EQ(e.status, 0) << e.err;
  const auto j = nlohmann::json::parse(e.out);
  // τ_s = C p^a R_a^b E^c of the whole-box fit, evaluated by the runtime.
  const double tau = fit["tau_s_C"].get<double>() * std::pow(1e5, fit["tau_s_a_p"].get<double>()) *
                     std::pow(6e-7, fit["tau_s_b_Ra"].get<double>()) * std::pow(1.2e7, fit["tau_s_c_E"].get<double>());
  EXPECT_NEAR(j["tau_s"].get<double>(), tau, 1e-9 * tau);
  EXPECT_TRUE(j["in_range"].get<bool>());
}

TEST_F(SweepCli, MpirunSplitsTheGridOverRanks) {
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "mpirun not installed (scripts/setup.sh installs openmpi-bin)";
  const std::string cmd = "mpirun --allow-run-as-root --oversubscribe -n 2 " + std::string(FRICTION_LAW_EXE) +
                          " sweep --quiet --threads 1 --config " + file("config.json") + " --results " + file("m.csv") +
                          " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  ASSERT_TRUE(fs::exists(file("m.csv.rank0")));
  ASSERT_TRUE(fs::exists(file("m.csv.rank1")));
  EXPECT_EQ(lines_of(file("m.csv.rank0")) + lines_of(file("m.csv.rank1")), 122u); // two headers + 120 tasks
  ASSERT_EQ(run_tool("sweep --quiet --config " + file("config.json") + " --results " + file("one.csv")).status, 0);
  // fit reads the rank files together: the same laws as the single-process sweep.
  const auto split = nlohmann::json::parse(run_tool("fit --json --results " + file("m.csv")).out);
  const auto single = nlohmann::json::parse(run_tool("fit --json --results " + file("one.csv")).out);
  EXPECT_EQ(split["rows"], single["rows"]);
  EXPECT_DOUBLE_EQ(split["F_s_a_p"].get<double>(), single["F_s_a_p"].get<double>());
}

TEST_F(SweepCli, EvalDirectRunsTheModelAtThePoint) {
  const ToolResult r = run_tool("eval --json --direct " + file("config.json") + " --p 1e5 --Ra 6e-7 --E 1.2e7");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kind"], "direct");
  for (const char* key : {"mu_s", "tau_s", "delta_l", "dmu_dp", "in_range"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["mu_s"].get<double>(), j["tau_s"].get<double>() / 1e5, 1e-15);
  EXPECT_EQ(run_tool("eval --direct " + file("config.json") + " --law x.json --p 1e5 --Ra 6e-7 --E 1.2e7").status, 2);
}
