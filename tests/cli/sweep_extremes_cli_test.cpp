// A sweep's results file in the states a user meets: damaged in the middle, made by another
// configuration, cut off by a kill, or on a disk that fills. Each ends with one clear message and
// exit status 2, or resumes; the results file never holds a partial row afterwards.
#include "run_tool.hpp"

#include <gtest/gtest.h>

#include "scratch_directory.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

class SweepExtremes : public ScratchDirectoryTest {
protected:
  void SetUp() override {
    ScratchDirectoryTest::SetUp();
    write("config.json", R"({"pressure": {"min": 1e4, "max": 1e5, "count": 2},
      "roughness": {"min": 0.5e-6, "max": 0.5e-6, "count": 1}, "surfaces_per_point": 2, "surface": {"grid_points": 32}})");
    write("other.json", R"({"pressure": {"min": 2e4, "max": 1e5, "count": 2},
      "roughness": {"min": 0.5e-6, "max": 0.5e-6, "count": 1}, "surfaces_per_point": 2, "surface": {"grid_points": 32}})");
  }
  void write(const std::string& name, const std::string& text) const { std::ofstream(file(name)) << text; }
  std::string read(const std::string& name) const {
    std::ifstream in(file(name));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  ToolResult sweep(const std::string& config, const std::string& results, const std::string& prefix = "") const {
    return run_tool_with_prefix(prefix,
                                "sweep --quiet --threads 1 --config " + file(config) + " --results " + file(results));
  }
  static ToolResult run_tool_with_prefix(const std::string& prefix, const std::string& args) {
    if (prefix.empty()) return run_tool(args);
    // run_tool prepends the executable: wrap it in a shell that sets the limit first.
    char err_template[] = "/tmp/friction-law-stderr-XXXXXX";
    const int fd = mkstemp(err_template);
    if (fd >= 0) close(fd);
    const std::string cmd =
        "bash -c '" + prefix + "; exec " + std::string(FRICTION_LAW_EXE) + " " + args + "' 2>" + err_template;
    const int raw = std::system(cmd.c_str());
    std::ifstream in(err_template);
    std::ostringstream err;
    err << in.rdbuf();
    std::remove(err_template);
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, "", err.str()};
  }
};

bool only_whole_rows(const std::string& text) {
  std::istringstream in(text);
  std::string header;
  std::getline(in, header);
  const auto columns = std::count(header.begin(), header.end(), ','); // a whole row has the header's columns
  for (std::string line; std::getline(in, line);)
    if (std::count(line.begin(), line.end(), ',') != columns) return false;
  return text.empty() || text.back() == '\n';
}

} // namespace

TEST_F(SweepExtremes, DamagedRowInTheMiddleExitsTwoNamingTheLineAndKeepsTheFile) {
  ASSERT_EQ(sweep("config.json", "r.csv").status, 0);
  std::string text = read("r.csv");
  const std::size_t second_row = text.find('\n', text.find('\n') + 1) + 1;
  text.replace(second_row, 5, "x,y,z");
  write("r.csv", text);
  const ToolResult r = sweep("config.json", "r.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("sweep results '" + file("r.csv") + "' line 3"), std::string::npos) << r.err;
  EXPECT_EQ(read("r.csv"), text);
}

TEST_F(SweepExtremes, TornLastRowIsDroppedAndTheSweepResumes) {
  ASSERT_EQ(sweep("config.json", "whole.csv").status, 0);
  const std::string whole = read("whole.csv");
  write("cut.csv", whole.substr(0, whole.size() - 20)); // the last row loses its end and newline
  ASSERT_EQ(sweep("config.json", "cut.csv").status, 0);
  const std::string resumed = read("cut.csv");
  EXPECT_TRUE(only_whole_rows(resumed));
  EXPECT_EQ(std::count(resumed.begin(), resumed.end(), '\n'), std::count(whole.begin(), whole.end(), '\n'));
}

TEST_F(SweepExtremes, ResultsOfAnotherConfigurationExitTwoAndAreKept) {
  ASSERT_EQ(sweep("config.json", "r.csv").status, 0);
  const std::string before = read("r.csv");
  const ToolResult r = sweep("other.json", "r.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("made by another sweep configuration"), std::string::npos) << r.err;
  EXPECT_EQ(read("r.csv"), before);
}

TEST_F(SweepExtremes, DiskThatFillsExitsTwoWithWholeRowsOnly) {
  // A file-size limit of 1 KiB stands in for a full disk: the write fails with EFBIG (SIGXFSZ
  // ignored) after the header and about 4 of the 12 rows (~185 bytes each).
  write("twelve.json", R"({"pressure": {"min": 1e4, "max": 1e5, "count": 6},
      "roughness": {"min": 0.5e-6, "max": 0.5e-6, "count": 1}, "surfaces_per_point": 2, "surface": {"grid_points": 32}})");
  const ToolResult r = sweep("twelve.json", "r.csv", "trap \"\" XFSZ; ulimit -f 1");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("write failed"), std::string::npos) << r.err;
  EXPECT_TRUE(only_whole_rows(read("r.csv"))) << read("r.csv");
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().extension(), entry.path().filename() == "r.csv" ? ".csv" : ".json") << entry.path();
  // Resuming without the limit finishes the sweep from the rows that were kept.
  EXPECT_EQ(sweep("twelve.json", "r.csv").status, 0);
  const std::string finished = read("r.csv");
  EXPECT_EQ(std::count(finished.begin(), finished.end(), '\n'), 13);
}

TEST_F(SweepExtremes, DeeplyNestedConfigurationIsRefusedWithTheLimit) {
  write("deep.json", "{\"pressure\": " + std::string(100000, '[') + std::string(100000, ']') + "}");
  const ToolResult r = sweep("deep.json", "r.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nests deeper than 64 levels"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(file("r.csv")));
}
