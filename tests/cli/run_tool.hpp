#pragma once
// Runs the static-friction executable as a user would and captures its exit status and output.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

struct ToolResult {
  int status;      // exit status
  std::string out; // stdout
  std::string err; // stderr
};

inline ToolResult run_tool(const std::string& args) {
  char err_template[] = "/tmp/friction-law-stderr-XXXXXX";
  const int fd = mkstemp(err_template);
  if (fd >= 0) close(fd);
  const std::string err_file = err_template;
  const std::string cmd = std::string(FRICTION_LAW_EXE) + " " + args + " 2>" + err_file;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), pipe)) out += buf.data();
  const int raw = pclose(pipe);
  std::string err;
  if (FILE* f = std::fopen(err_file.c_str(), "r")) {
    while (std::fgets(buf.data(), static_cast<int>(buf.size()), f)) err += buf.data();
    std::fclose(f);
  }
  std::remove(err_file.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out, err};
}
