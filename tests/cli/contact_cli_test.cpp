#include "cli_helpers.hpp"
#include "run_tool.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <unistd.h>

TEST(ContactCli, StatisticalJsonHasTheDocumentedKeys) {
  const ToolResult r = run_tool("contact --model statistical --load 10 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"separation", "n_contacts", "A_r", "area_fraction", "F_s", "mu_s", "delta_l", "curve"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["mu_s"].get<double>(), 1.045, 0.01); // Table 5.1 with the Table 5.2 law, F_nt = 10 N
  EXPECT_EQ(j["curve"]["F_stick"].back().get<double>(), 0.0);
}

TEST(ContactCli, NominalPressureIsLoadOverArea) {
  const auto a = nlohmann::json::parse(run_tool("contact --load 6 --json --curve-points 0").out);
  const auto b = nlohmann::json::parse(run_tool("contact --nominal-pressure 1e4 --json --curve-points 0").out);
  EXPECT_NEAR(a["F_s"].get<double>(), b["F_s"].get<double>(), 1e-9);
}

TEST(ContactCli, CompareReportsBothLocalLawsAndTheirTimes) {
  const ToolResult r = run_tool("contact --load 10 --local-friction direct --compare --json --curve-points 0");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.contains("fitted_mu_s"));
  EXPECT_GT(j["solve_time"].get<double>(), 0.0);
  EXPECT_GT(j["fitted_solve_time"].get<double>(), 0.0);
  EXPECT_LT(std::abs(j["mu_s_relative_difference"].get<double>()), 0.1);
}

TEST(ContactCli, BadInputExitsTwo) {
  for (const char* args : {"contact", "contact --load 1 --nominal-pressure 1", "contact --load -3",
                           "contact --load 1 --sigma-s 0", "contact --load 1 --model nope"}) {
    const ToolResult r = run_tool(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_FALSE(r.err.empty());
  }
}

// ---- contact on a height map: --surface with --model statistical|deterministic|bem ----------

namespace {

// A periodic 128² exponential surface (384 µm square, Rq 16 nm), generated once per test binary.
const std::string& test_surface() {
  static const std::string path = [] {
    const std::string p = "/tmp/friction-law-contact-" + std::to_string(getpid()) + ".gsf";
    const ToolResult r =
        run_tool("surface generate --nx 128 --dx 3e-6 --Rq 1.6e-8 --beta-x 15e-6 --seed 3 --output " + p);
    EXPECT_EQ(r.status, 0) << r.err;
    return p;
  }();
  return path;
}

nlohmann::json contact_json(const std::string& args) {
  const ToolResult r = run_tool("contact --surface " + test_surface() + " --periodic --json " + args);
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

} // namespace

TEST(ContactCli, EveryModelOnASurfaceReportsTheCommonKeys) {
  for (const char* model : {"statistical", "deterministic"}) {
    const auto j = contact_json(std::string("--model ") + model + " --nominal-pressure 1e4");
    for (const char* key : {"n_spots", "A_r", "area_fraction", "mean_pressure", "p_max", "iterations", "F_s", "mu_s",
                            "delta_l", "separation", "F_nt", "A_n", "p_n", "curve"})
      EXPECT_TRUE(j.contains(key)) << model << ": " << key;
    EXPECT_EQ(j["model"], model);
    EXPECT_NEAR(j["A_n"].get<double>(), 384e-6 * 384e-6, 1e-15); // the map area by default
    EXPECT_NEAR(j["F_nt"].get<double>(), 1e4 * 384e-6 * 384e-6, 1e-12);
    EXPECT_GT(j["mu_s"].get<double>(), 0.0);
  }
}

TEST(ContactCli, DeterministicExceedsStatisticalAtLowLoad) {
  const auto s = contact_json("--model statistical --nominal-pressure 3e3 --curve-points 0");
  const auto d = contact_json("--model deterministic --nominal-pressure 3e3 --curve-points 0");
  EXPECT_LT(s["F_s"].get<double>(), d["F_s"].get<double>());
}

TEST(ContactCli, SpotTableAndFieldFiles) {
  const std::string base = "/tmp/friction-law-contact-" + std::to_string(getpid());
  const auto j = contact_json("--model deterministic --load 4e-4 --spots --curve-points 0 --write-pressure " + base +
                              "-p.gsf --write-spots " + base + "-s.gsf");
  ASSERT_TRUE(j.contains("spot_table"));
  const auto& t = j["spot_table"];
  ASSERT_EQ(t["load"].size(), static_cast<std::size_t>(j["n_spots"].get<double>()));
  double load = 0.0;
  for (const auto& f : t["load"]) load += f.get<double>();
  EXPECT_NEAR(load / 4e-4, 1.0, 1e-6);
  for (const char* key : {"area", "radius", "t_max", "F_s", "delta_l", "x", "y"})
    EXPECT_EQ(t[key].size(), t["load"].size());
  for (const std::string& f : {base + "-p.gsf", base + "-s.gsf"}) {
    const ToolResult r = run_tool("surface analyze --form none --json --input " + f);
    EXPECT_EQ(r.status, 0) << f << ": " << r.err;
    std::remove(f.c_str());
  }
}

TEST(ContactCli, BemSolvesWithTheDocumentedKeys) {
  const ToolResult r = run_tool("contact --model bem --surface " + test_surface() + " --periodic --load 4e-4 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"n_spots", "A_r", "area_fraction", "mean_pressure", "p_max", "iterations", "F_s", "mu_s", "delta_l"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["iterations"].get<double>(), 0.0);
  EXPECT_GT(j["n_spots"].get<double>(), 0.0);
  EXPECT_GE(j["p_max"].get<double>(), j["mean_pressure"].get<double>());
}

TEST(ContactCli, SurfaceModelsRejectBadInput) {
  const std::string s = " --surface " + test_surface();
  cli_test::expect_bad_input("contact --model deterministic --load 1e-3", "--surface");
  cli_test::expect_bad_input("contact --model deterministic --load 1e-3 --surface /nonexistent/map.gsf", "map.gsf");
  cli_test::expect_bad_input("contact --model deterministic --load 1e-3 --delta-rate -1" + s, "delta-rate");
  cli_test::expect_bad_input("contact --model deterministic --load 0" + s, "load");
  cli_test::expect_bad_input("contact --model deterministic --load 1e-3 --E-star 0" + s, "E-star");
  cli_test::expect_bad_input("contact --model deterministic --load 1e-3 --connectivity 6" + s, "connectivity");
  cli_test::expect_bad_input("contact --model statistical --load 1e-3 --nu 0.7" + s, "nu");
}

TEST(ContactCli, StatisticalWithoutSurfaceAlsoHasTheSharedKeys) {
  const auto j = nlohmann::json::parse(run_tool("contact --load 10 --json --curve-points 0").out);
  for (const char* key : {"n_spots", "mean_pressure", "p_max"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_DOUBLE_EQ(j["n_spots"].get<double>(), j["n_contacts"].get<double>());
}

TEST(ContactCli, ElasticModulusOrCreepTimeSetTheCompliance) {
  const auto e = contact_json("--model deterministic --load 4e-4 --E-star 1.28e8 --curve-points 0");
  EXPECT_NEAR(e["phi"].get<double>(), 2.0 / 1.28e8, 1e-20); // φ = 2/E*
  // Creep: at a later time the same load covers more area (SLS of Table 5.4).
  const auto early = contact_json("--model deterministic --load 4e-4 --time 0 --curve-points 0");
  const auto late = contact_json("--model deterministic --load 4e-4 --time 20 --curve-points 0");
  EXPECT_GT(late["A_r"].get<double>(), early["A_r"].get<double>());
  EXPECT_NEAR(early["phi"].get<double>(), 1.0 / 6.4e7, 1e-20);
}

TEST(ContactCli, PressureFieldRendersAsPng) {
  const std::string base = std::string(::testing::TempDir()) + "static-friction-png-" + std::to_string(::getpid());
  ASSERT_EQ(run_tool("contact --model bem --surface " + test_surface() + " --periodic --load 4e-4 --write-pressure " +
                     base + ".gsf --curve-points 0")
                .status,
            0);
  const std::string cmd =
      "bash " + std::string(SOURCE_DIR) + "/scripts/gsf_png.sh " + base + ".gsf " + base + ".png test";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream png(base + ".png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  std::remove((base + ".gsf").c_str());
  std::remove((base + ".png").c_str());
}
