#include "run_tool.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "scratch_directory.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

class SurfaceCli : public ScratchDirectoryTest {};

nlohmann::json parse(const ToolResult& r) {
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

// A bad input: exit status 2 and exactly one line on stderr that contains `needle`.
void expect_bad_input(const std::string& args, const std::string& needle) {
  const ToolResult r = run_tool(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
}

} // namespace

TEST_F(SurfaceCli, GenerateThenAnalyzeReportsEveryKeyInSi) {
  const std::string gsf = file("s.gsf");
  ASSERT_EQ(run_tool("surface generate --nx 256 --dx 1e-6 --Rq 1e-6 --beta-x 8e-6 --seed 4 --output " + gsf).status, 0);
  const auto j = parse(run_tool("surface analyze " + gsf + " --form none --json"));
  for (const char* key : {"Ra", "Rq", "Sk", "Ku", "summit_density", "summit_radius", "sigma_s", "s_a", "n_summits",
                          "m0", "m2", "m4", "alpha", "corr_length_x", "corr_length_y"})
    EXPECT_TRUE(j.contains(key) && j[key].is_number()) << key;
  EXPECT_NEAR(j["Rq"].get<double>(), 1e-6, 1e-7 * 1e-6); // float32 storage only
  EXPECT_NEAR(j["corr_length_x"].get<double>(), 8e-6, 0.2 * 8e-6);
  EXPECT_NEAR(j["Ku"].get<double>(), 3.0, 0.3);
  EXPECT_EQ(j["meta.beta_x_over_dx"], "8");
}

TEST_F(SurfaceCli, PositionalFileAndInputOptionAgree) {
  const std::string txt = file("s.txt");
  ASSERT_EQ(run_tool("surface generate --nx 64 --Ra 0.5e-6 --beta-x 4e-6 --output " + txt).status, 0);
  const auto a = parse(run_tool("surface analyze " + txt + " --json"));
  const auto b = parse(run_tool("surface analyze --input " + txt + " --json"));
  EXPECT_EQ(a["Rq"], b["Rq"]);
  EXPECT_EQ(a["form"], "plane"); // the default
}

TEST_F(SurfaceCli, SelfAffineConvertsBetweenAllFormats) {
  const std::string txt = file("a.txt"), xyz = file("a.xyz"), gsf = file("a.gsf");
  ASSERT_EQ(run_tool("surface generate --kind self-affine --nx 128 --ny 64 --Rq 2e-7 --hurst 0.7 --lambda-short 4e-6 "
                     "--lambda-long 6.4e-5 --output " +
                     txt)
                .status,
            0);
  ASSERT_EQ(run_tool("surface convert --input " + txt + " --output " + xyz).status, 0);
  ASSERT_EQ(run_tool("surface convert --input " + xyz + " --output " + gsf).status, 0);
  const auto t = parse(run_tool("surface analyze " + txt + " --form none --json"));
  const auto x = parse(run_tool("surface analyze " + xyz + " --form none --json"));
  const auto g = parse(run_tool("surface analyze " + gsf + " --form none --json"));
  EXPECT_EQ(t["Rq"], x["Rq"]); // text formats are exact
  EXPECT_NEAR(g["Rq"].get<double>(), t["Rq"].get<double>(), 1e-6 * t["Rq"].get<double>());
  EXPECT_EQ(g["nx"], 128);
  EXPECT_EQ(g["ny"], 64);
  EXPECT_EQ(g["meta.lambda_short_over_dx"], "4");
}

TEST_F(SurfaceCli, HistogramSeriesIsInTheJson) {
  const std::string txt = file("h.txt");
  ASSERT_EQ(run_tool("surface generate --nx 64 --Rq 1e-6 --beta-x 4e-6 --output " + txt).status, 0);
  const auto j = parse(run_tool("surface analyze " + txt + " --histogram-bins 20 --json"));
  ASSERT_EQ(j["histogram"].size(), 20u);
  EXPECT_TRUE(j["histogram"][0].contains("z"));
  EXPECT_TRUE(j["histogram"][0].contains("density"));
}

TEST_F(SurfaceCli, BadInputsExitWithTwoAndOneLine) {
  const std::string out = " --output " + file("x.gsf");
  expect_bad_input("surface generate --Rq -1 --beta-x 1e-5" + out, "invalid --Rq = -1: valid range is finite and > 0");
  expect_bad_input("surface generate --Rq 1e-6 --beta-x 1e-3" + out,
                   "invalid --beta-x = 0.001: valid range is (0, 0.000128)");
  expect_bad_input("surface generate --nx 2.5 --Rq 1e-6 --beta-x 1e-6" + out,
                   "invalid --nx = 2.5: valid range is integers");
  expect_bad_input("surface generate --Rq 1e-6 --Ra 1e-6 --beta-x 1e-6" + out, "either --Rq or --Ra");
  expect_bad_input("surface generate --Rq 1e-6" + out, "--beta-x is required");
  expect_bad_input("surface generate --kind self-affine --Rq 1e-6 --lambda-short 1e-6 --lambda-long 1e-4" + out,
                   "invalid --lambda-short = 1e-06: valid range is [2e-06");
  expect_bad_input("surface generate --Rq 1e-6 --beta-x 1e-6 --output " + file("x.png"),
                   "unknown height-map extension");
  expect_bad_input("surface analyze " + file("absent.gsf"), "cannot open for reading");
  expect_bad_input("surface frobnicate", "unknown surface action 'frobnicate'");
  expect_bad_input("surface analyze " + file("a.txt") + " --form cone", "invalid --form = 'cone'");
}

TEST_F(SurfaceCli, MalformedFileExitsWithTwoNamingFileAndLine) {
  std::ofstream(file("bad.txt")) << "# dx = 1e-6 m\n# dy = 1e-6 m\n1 2 3\n4 five 6\n";
  expect_bad_input("surface analyze " + file("bad.txt"), "bad.txt:4: value 2 'five' is not a finite number");
  std::ofstream(file("bad.gsf"), std::ios::binary) << std::string("Gwyddion Simple Field 1.0\nXRes = 4\nYRes = 4\n"
                                                                  "XReal = 1\nYReal = 1\n\0\0\0\0",
                                                                  68)
                                                   << "abc";
  expect_bad_input("surface analyze " + file("bad.gsf"), "truncated GSF data");
}

TEST_F(SurfaceCli, HelpExitsWithZero) {
  EXPECT_EQ(run_tool("surface --help").status, 0);
  const ToolResult r = run_tool("surface analyze --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("first argument"), std::string::npos);
  EXPECT_EQ(run_tool("surface").status, 2);
}

TEST_F(SurfaceCli, SummitListMatchesTheSummitCount) {
  const std::string gsf = file("s.gsf");
  ASSERT_EQ(run_tool("surface generate --nx 64 --dx 1e-6 --Rq 1e-6 --beta-x 4e-6 --seed 2 --output " + gsf).status, 0);
  const auto j = parse(run_tool("surface analyze " + gsf + " --summits --json"));
  ASSERT_TRUE(j.contains("summit_list"));
  const auto& list = j["summit_list"];
  EXPECT_EQ(list["x"].size(), j["n_summits"].get<std::size_t>());
  EXPECT_EQ(list["z"].size(), list["y"].size());
  for (const auto& x : list["x"]) {
    EXPECT_GE(x.get<double>(), 1e-6); // summits need a neighbour on each side
    EXPECT_LE(x.get<double>(), 62e-6);
  }
}
