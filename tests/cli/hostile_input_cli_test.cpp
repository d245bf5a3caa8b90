// The tool on inputs built for the edges: JSON nested deep enough to overflow a parser's stack,
// and height maps with control characters or coordinates near the largest double. Each exits 2
// with one line naming the file (docs/reliability.md).
#include "cli_helpers.hpp"

#include "scratch_directory.hpp"

#include <fstream>
#include <string>

namespace {

class HostileInputCli : public ScratchDirectoryTest {
protected:
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }
};

} // namespace

TEST_F(HostileInputCli, DeeplyNestedConfigAndLawFilesExitTwo) {
  const std::string config = write("deep.json", "{\"Fn\": " + std::string(100000, '{') + "}");
  cli_test::expect_bad_input("asperity --config " + config, "nests deeper than 64 levels");
  const std::string law = write("law.json", std::string(70000, '[') + std::string(70000, ']'));
  cli_test::expect_bad_input("eval --law " + law + " --p 1e5 --Ra 3e-7 --E 1e7", "nests deeper than 64 levels");
}

TEST_F(HostileInputCli, HeightMapsWithControlCharactersOrHugeCoordinatesNameFileAndLine) {
  const std::string cr = write("cr.xyz", "# meta.note = a\rb\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n");
  cli_test::expect_bad_input("surface analyze --input " + cr, cr + ":1: the value of 'meta.note'");
  const std::string wide = write("wide.xyz", "-1e308 0 1\n1e308 0 1\n-1e308 1 1\n1e308 1 1\n");
  cli_test::expect_bad_input("surface analyze --input " + wide, "span more than the largest double");
  const std::string commas = write("commas.txt", "# dx = 1e-6 m\n# dy = 1e-6 m\n,,,\n");
  cli_test::expect_bad_input("surface analyze --input " + commas, commas + ":3: row holds separators but no values");
}
