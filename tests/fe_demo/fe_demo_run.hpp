#pragma once
// Running the fe-demo program as a user does, and reading what it writes: shared by the solver
// tests that need a whole FE run.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fe_demo_run {

inline const std::string source = SOURCE_DIR;

// The exit code of `fe-demo ARGS` (stderr discarded), -1 when it did not exit normally.
inline int run_fe_demo(const std::string& args) {
  const std::string cmd = std::string(FE_DEMO_EXE) + " " + args + " 2>/dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) header.push_back(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::stringstream ss(line);
    for (const auto& h : header) std::getline(ss, row[h], ',');
    rows.push_back(row);
  }
  return rows;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A fresh scratch directory for one test.
inline std::string scratch(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("static-friction-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

} // namespace fe_demo_run
