#include "run_tool.hpp"

#include <gtest/gtest.h>

TEST(Cli, UnknownCommandExitsWithTwo) {
  const ToolResult r = run_tool("no-such-command");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown command 'no-such-command'"), std::string::npos);
}

TEST(Cli, HelpListsCommands) {
  const ToolResult r = run_tool("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("commands:"), std::string::npos);
}

// Messages name the program as it was started: static-friction, or the friction-law alias beside it.
TEST(Cli, MessagesNameTheProgramAsStarted) {
  const ToolResult r = run_tool("no-such-command");
  EXPECT_EQ(r.err.rfind("static-friction: unknown command", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("(see static-friction --help)"), std::string::npos) << r.err;
  const std::string exe = FRICTION_LAW_EXE;
  const std::string alias = exe.substr(0, exe.find_last_of('/') + 1) + "friction-law";
  FILE* pipe = popen((alias + " no-such-command 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), pipe)) out += buf.data();
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 2);
  EXPECT_EQ(out.rfind("friction-law: unknown command", 0), 0u) << out;
  const ToolResult usage = run_tool("surface --help");
  EXPECT_EQ(usage.out.rfind("usage: static-friction surface <action>", 0), 0u) << usage.out;
  const ToolResult fit = run_tool("fit --help");
  EXPECT_EQ(fit.out.rfind("usage: static-friction fit", 0), 0u) << fit.out;
}
