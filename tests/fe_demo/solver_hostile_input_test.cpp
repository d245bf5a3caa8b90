// fe-demo as a user runs it, with inputs at the extremes: scene values far outside any forming
// scene, malformed scene files, inverted or collapsed mesh cells, law files that cannot be read,
// and an output disk that fills. Each ends with one message, a non-zero exit and no half-written
// file (docs/reliability.md).
#include "fe_demo_run.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

using namespace fe_demo_run;

struct DemoRun {
  int status;
  std::string output; // stdout and stderr
};

// fe-demo ARGS, optionally after shell commands that set limits (`prefix`).
DemoRun fe_demo(const std::string& args, const std::string& prefix = "") {
  const std::string exe = std::string(FE_DEMO_EXE) + " " + args;
  const std::string cmd = prefix.empty() ? exe + " 2>&1" : "bash -c '" + prefix + "; exec " + exe + "' 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string output;
  char buffer[256];
  while (pipe != nullptr && fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int raw = pipe != nullptr ? pclose(pipe) : -1;
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, output};
}

const std::string patch_scene = source + "/fe_demo/scenes/patch_test.prm";
const std::string sliding_scene = source + "/fe_demo/scenes/sliding_block.prm";

// A mesh of one pad cell (material 2) with the corners in the order given.
std::string one_cell_mesh(const std::string& dir, const std::string& nodes, const std::string& order) {
  const std::string msh = dir + "/cell.msh";
  std::ofstream(msh) << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n"
                     << nodes << "$EndNodes\n$Elements\n1\n1 3 2 2 2 " << order << "\n$EndElements\n";
  return msh;
}

// Serves `text` once through the FIFO `path` and removes the path as soon as the reader has the
// text: the reader has opened the FIFO when the writer's open succeeds. Gives up after 120 s
// without a reader (the demo failed before it read its law), so a failing run cannot hang the test.
void serve_once_then_remove(const std::string& path, const std::string& text) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  int fd = -1;
  while ((fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK)) < 0 && errno == ENXIO &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  if (fd >= 0) {
    ::fcntl(fd, F_SETFL, 0); // blocking writes from here on
    for (std::size_t done = 0; done < text.size();) {
      const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    ::close(fd);
  }
  std::filesystem::remove(path);
}

} // namespace

TEST(FeHostileInput, ExtremeSceneValuesExitTwoNamingTheKey) {
  for (const char* text : {"Strip/Young's modulus=1e308", "Pad/shear modulus=-4e6", "Tool/position=0, 1e300",
                           "Loading/Stage 1/boundary displacement=0, nan", "Rigid contact/penalty=inf",
                           "Loading/Stage 1/steps=99999999999", "refinements=-1"}) {
    const std::string set = text;
    const DemoRun r = fe_demo(sliding_scene + " --set \"" + set + "\""); // one key has an apostrophe
    EXPECT_EQ(r.status, 2) << set << "\n" << r.output;
    const std::string key = set.substr(set.rfind('/') + 1, set.find('=') - set.rfind('/') - 1);
    EXPECT_NE(r.output.find(key), std::string::npos) << set << "\n" << r.output;
  }
}

TEST(FeHostileInput, MalformedSceneFileExitsTwoNamingTheFile) {
  const std::string dir = scratch("malformed-scene");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/bad.prm") << "set mesh = " << source << "/meshes/sliding_block.msh\nsubsection Pad\n"
                                  << "  set shear modulus = \x01\xff garbage\n"; // and no 'end'
  const DemoRun r = fe_demo(dir + "/bad.prm");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("bad.prm"), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

TEST(FeHostileInput, InvertedOrCollapsedCellIsRefusedBeforeTheFirstStep) {
  const std::string dir = scratch("bad-cell");
  std::filesystem::create_directories(dir);
  const std::string square = "1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n";
  // Corners crossed (a bow tie), and three corners on one line (zero area at a corner).
  for (const auto& [nodes, order] :
       {std::pair{square, std::string("1 2 4 3")},
        std::pair{std::string("1 0 0 0\n2 1 0 0\n3 2 0 0\n4 0 1 0\n"), std::string("1 2 3 4")}}) {
    const DemoRun r =
        fe_demo(patch_scene + " --set mesh=" + one_cell_mesh(dir, nodes, order) + " --output " + dir + "/out");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("mesh: file '" + dir + "/cell.msh'"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/run.json"));
  }
  std::filesystem::remove_all(dir);
}

TEST(FeHostileInput, UnreadableLawFileExitsTwoNamingIt) {
  const std::string dir = scratch("bad-law");
  std::filesystem::create_directories(dir + "/law_is_a_directory.json");
  std::ofstream(dir + "/deep.json") << std::string(100000, '[') << std::string(100000, ']');
  for (const std::string& law : {dir + "/law_is_a_directory.json", dir + "/deep.json"}) {
    const DemoRun r =
        fe_demo(sliding_scene + " --set 'Rigid contact/Friction/law=" + law + "' --output " + dir + "/out");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(law), std::string::npos) << r.output;
  }
  std::filesystem::remove_all(dir);
}

// A law file that goes missing while the run goes on: the demo reads its law once, at start-up, so
// the run completes on the law it read, with the history of a run whose law file stayed in place.
TEST(FeHostileInput, LawFileRemovedDuringTheRunLeavesTheRunUnchanged) {
  const std::string dir = scratch("law-vanishes");
  std::filesystem::create_directories(dir);
  const std::string law = source + "/friction_law/laws/coulomb_0.3.json";
  const DemoRun reference =
      fe_demo(sliding_scene + " --set 'Rigid contact/Friction/law=" + law + "' --output " + dir + "/reference");
  ASSERT_EQ(reference.status, 0) << reference.output;

  const std::string fifo = dir + "/law.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread server(serve_once_then_remove, fifo, read_text(law));
  const DemoRun r =
      fe_demo(sliding_scene + " --set 'Rigid contact/Friction/law=" + fifo + "' --output " + dir + "/run");
  server.join();
  EXPECT_FALSE(std::filesystem::exists(fifo));
  EXPECT_EQ(r.status, 0) << r.output;
  const std::string history = read_text(dir + "/run/history.csv");
  EXPECT_FALSE(history.empty());
  EXPECT_EQ(history, read_text(dir + "/reference/history.csv"));
  std::filesystem::remove_all(dir);
}

TEST(FeHostileInput, DiskThatFillsExitsFourWithOnlyWholeFiles) {
  // A 64 KiB file-size limit (SIGXFSZ ignored) stands in for a full disk: the first VTU is larger.
  const std::string dir = scratch("disk-full");
  const DemoRun r = fe_demo(patch_scene + " --output " + dir, "trap \"\" XFSZ; ulimit -f 64");
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_NE(r.output.find("disk full"), std::string::npos) << r.output;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  std::filesystem::remove_all(dir);
}
