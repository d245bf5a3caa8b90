#include "friction_law/model/height_map_io.hpp"

#include "friction_law/model/height_map.hpp"
#include "friction_law/model/input_error.hpp"

#include <gtest/gtest.h>

#include "scratch_directory.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

using friction_law::model::HeightMap;
using friction_law::model::HeightMapFileError;
using friction_law::model::read_height_map;
using friction_law::model::write_height_map;
namespace fs = std::filesystem;

namespace {

class HeightMapIo : public ScratchDirectoryTest {
protected:
  void write_text(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
  }
};

// Heights that are exactly representable as float32, so that GSF must reproduce them bit for bit.
HeightMap sample_map(std::size_t nx, std::size_t ny) {
  HeightMap m(nx, ny, 0.25e-6, 0.5e-6);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (double& z : m.heights()) z = static_cast<double>(u(rng) * 1e-6f);
  m.set_metadata("generator", "test");
  m.set_metadata("beta_x_over_dx", 8.0);
  return m;
}

void expect_same_grid(const HeightMap& a, const HeightMap& b, double spacing_tolerance) {
  ASSERT_EQ(a.nx(), b.nx());
  ASSERT_EQ(a.ny(), b.ny());
  EXPECT_NEAR(a.dx(), b.dx(), spacing_tolerance * a.dx());
  EXPECT_NEAR(a.dy(), b.dy(), spacing_tolerance * a.dy());
}

std::string error_of(const fs::path& p) {
  try {
    read_height_map(p);
  } catch (const HeightMapFileError& e) {
    return e.what();
  }
  return "(no error)";
}

// A minimal GSF file: header lines, NUL padding to a multiple of 4, then `values` float32 LE.
std::string gsf_bytes(const std::string& header_lines, const std::vector<float>& values) {
  std::string text = "Gwyddion Simple Field 1.0\n" + header_lines;
  text.append(4 - text.size() % 4, '\0');
  for (float f : values) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    for (int b = 0; b < 4; ++b) text.push_back(static_cast<char>((u >> (8 * b)) & 0xFF));
  }
  return text;
}

} // namespace

TEST_F(HeightMapIo, AsciiRoundTripIsExactIncludingMetadata) {
  HeightMap m = sample_map(7, 5);
  m(3, 2) = 1.234567890123456789e-7; // needs all 17 digits
  write_height_map(m, file("a.txt"));
  const HeightMap r = read_height_map(file("a.txt"));
  expect_same_grid(m, r, 0.0);
  for (std::size_t k = 0; k < m.size(); ++k) EXPECT_EQ(m.heights()[k], r.heights()[k]) << "k = " << k;
  EXPECT_EQ(r.metadata().at("generator"), "test");
  EXPECT_EQ(r.metadata_number("beta_x_over_dx"), 8.0);
}

TEST_F(HeightMapIo, AsciiHeaderUnitsConvertToMetres) {
  write_text("u.txt", "# measured\n# dx = 0.5 um\n# dy = 2e-3 mm\n# units = nm\n1 2 3\n4, 5, 6\n\n");
  const HeightMap r = read_height_map(file("u.txt"));
  EXPECT_EQ(r.nx(), 3u);
  EXPECT_EQ(r.ny(), 2u);
  EXPECT_DOUBLE_EQ(r.dx(), 0.5e-6);
  EXPECT_DOUBLE_EQ(r.dy(), 2e-6);
  EXPECT_DOUBLE_EQ(r(2, 1), 6e-9); // row j = y index j
}

TEST_F(HeightMapIo, XyzRoundTripAndShuffledInput) {
  const HeightMap m = sample_map(6, 4);
  write_height_map(m, file("a.xyz"));
  const HeightMap r = read_height_map(file("a.xyz"));
  expect_same_grid(m, r, 1e-14);
  for (std::size_t k = 0; k < m.size(); ++k) EXPECT_EQ(m.heights()[k], r.heights()[k]);
  EXPECT_EQ(r.metadata().at("generator"), "test");
  // Points in any order, in micrometres, with an offset origin.
  write_text("s.xyz", "# units = um\n11 5 0.3\n10 5 0.1\n11 6 0.4\n10 6 0.2\n12 6 0.6\n12 5 0.5\n");
  const HeightMap s = read_height_map(file("s.xyz"));
  EXPECT_EQ(s.nx(), 3u);
  EXPECT_EQ(s.ny(), 2u);
  EXPECT_DOUBLE_EQ(s.dx(), 1e-6);
  EXPECT_DOUBLE_EQ(s(0, 0), 0.1e-6);
  EXPECT_DOUBLE_EQ(s(2, 1), 0.6e-6);
  EXPECT_DOUBLE_EQ(*s.metadata_number("x_offset"), 10e-6);
}

TEST_F(HeightMapIo, GsfRoundTripIsBitExactForFloat32Values) {
  const HeightMap m = sample_map(9, 5);
  write_height_map(m, file("a.gsf"));
  const HeightMap r = read_height_map(file("a.gsf"));
  expect_same_grid(m, r, 1e-15);
  for (std::size_t k = 0; k < m.size(); ++k) EXPECT_EQ(m.heights()[k], r.heights()[k]) << "k = " << k;
  EXPECT_EQ(r.metadata().at("generator"), "test");
  // Header + padding is a multiple of 4 and the data fill the rest exactly.
  std::ifstream in(file("a.gsf"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes.rfind("Gwyddion Simple Field 1.0\n", 0), 0u);
  EXPECT_EQ((bytes.size() - 4 * m.size()) % 4, 0u);
  EXPECT_EQ(bytes[bytes.size() - 4 * m.size() - 1], '\0');
}

TEST_F(HeightMapIo, GsfReaderHonoursUnitsOffsetsAndTitle) {
  write_text("h.gsf", gsf_bytes("XRes = 2\nYRes = 3\nXReal = 4\nYReal = 9\nXYUnits = um\nZUnits = nm\n"
                                "XOffset = 1.5\nTitle = Al 2024 sheet\nLens = 50x\n",
                                {1, 2, 3, 4, 5, 6}));
  const HeightMap r = read_height_map(file("h.gsf"));
  EXPECT_EQ(r.nx(), 2u);
  EXPECT_EQ(r.ny(), 3u);
  EXPECT_DOUBLE_EQ(r.dx(), 2e-6); // XReal/XRes
  EXPECT_DOUBLE_EQ(r.dy(), 3e-6);
  EXPECT_DOUBLE_EQ(r(1, 2), 6e-9);
  EXPECT_DOUBLE_EQ(*r.metadata_number("x_offset"), 1.5e-6);
  EXPECT_EQ(r.metadata().at("title"), "Al 2024 sheet");
  EXPECT_EQ(r.metadata().at("gsf.Lens"), "50x");
}

TEST_F(HeightMapIo, TruncatedGsfDataIsReported) {
  std::string bytes = gsf_bytes("XRes = 4\nYRes = 4\nXReal = 1e-5\nYReal = 1e-5\n", std::vector<float>(16, 1.0f));
  bytes.resize(bytes.size() - 6);
  write_text("t.gsf", bytes);
  const std::string e = error_of(file("t.gsf"));
  EXPECT_NE(e.find("t.gsf"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated GSF data"), std::string::npos) << e;
  EXPECT_NE(e.find("64 bytes"), std::string::npos) << e;
  write_text("n.gsf", "Gwyddion Simple Field 1.0\nXRes = 4\n"); // cut inside the header
  EXPECT_NE(error_of(file("n.gsf")).find("no NUL byte"), std::string::npos);
}

TEST_F(HeightMapIo, GsfMissingOrBadKeysAreReported) {
  write_text("m.gsf", gsf_bytes("YRes = 2\nXReal = 1e-5\nYReal = 1e-5\n", std::vector<float>(4, 0.0f)));
  EXPECT_NE(error_of(file("m.gsf")).find("missing required header key XRes"), std::string::npos);
  write_text("b.gsf", gsf_bytes("XRes = two\nYRes = 2\nXReal = 1e-5\nYReal = 1e-5\n", std::vector<float>(4, 0.0f)));
  EXPECT_NE(error_of(file("b.gsf")).find("b.gsf:2: XRes = 'two'"), std::string::npos) << error_of(file("b.gsf"));
  write_text("w.gsf", "Gwyddion Simple Field 2.0\n" + std::string(2, '\0'));
  EXPECT_NE(error_of(file("w.gsf")).find("w.gsf:1: not a Gwyddion Simple Field file"), std::string::npos);
  write_text("u.gsf",
             gsf_bytes("XRes = 2\nYRes = 2\nXReal = 1\nYReal = 1\nZUnits = furlong\n", std::vector<float>(4, 0.0f)));
  EXPECT_NE(error_of(file("u.gsf")).find("unknown ZUnits 'furlong'"), std::string::npos) << error_of(file("u.gsf"));
}

TEST_F(HeightMapIo, InconsistentXyzGridsAreReported) {
  write_text("missing.xyz", "0 0 1\n1 0 1\n2 0 1\n0 1 1\n1 1 1\n");
  EXPECT_NE(error_of(file("missing.xyz")).find("5 points do not fill the 3 × 2 grid"), std::string::npos)
      << error_of(file("missing.xyz"));
  write_text("uneven.xyz", "0 0 1\n1 0 1\n3 0 1\n0 1 1\n1 1 1\n3 1 1\n");
  EXPECT_NE(error_of(file("uneven.xyz")).find("x values are not equally spaced"), std::string::npos);
  write_text("dup.xyz", "0 0 1\n1 0 1\n0 1 1\n1 1 1\n1 1 2\n0 0 3\n");
  EXPECT_NE(error_of(file("dup.xyz")).find("do not fill"), std::string::npos);
  write_text("twice.xyz", "0 0 1\n1 0 1\n0 0 1\n1 1 1\n");
  EXPECT_NE(error_of(file("twice.xyz")).find("twice.xyz:3: duplicate grid point"), std::string::npos)
      << error_of(file("twice.xyz"));
  write_text("cols.xyz", "0 0 1\n1 0\n");
  EXPECT_NE(error_of(file("cols.xyz")).find("cols.xyz:2: expected 3 columns"), std::string::npos);
}

TEST_F(HeightMapIo, MalformedAsciiFilesAreReportedWithLine) {
  write_text("nan.txt", "# dx = 1e-6 m\n# dy = 1e-6 m\n1 2 3\n4 5 6\n7 x8 9\n");
  EXPECT_NE(error_of(file("nan.txt")).find("nan.txt:5: value 2 'x8' is not a finite number"), std::string::npos)
      << error_of(file("nan.txt"));
  write_text("ragged.txt", "# dx = 1e-6 m\n# dy = 1e-6 m\n1 2 3\n4 5\n");
  EXPECT_NE(error_of(file("ragged.txt")).find("ragged.txt:4: row has 2 values, but the first row (line 3) has 3"),
            std::string::npos);
  write_text("nodx.txt", "# dy = 1e-6 m\n1 2\n3 4\n");
  EXPECT_NE(error_of(file("nodx.txt")).find("missing header line '# dx"), std::string::npos);
  write_text("short.txt", "# dx = 1e-6 m\n# dy = 1e-6 m\n# nx = 2\n# ny = 3\n1 2\n3 4\n");
  EXPECT_NE(error_of(file("short.txt")).find("truncated?"), std::string::npos);
  write_text("unit.txt", "# dx = 1e-6 parsec\n# dy = 1e-6 m\n1 2\n");
  EXPECT_NE(error_of(file("unit.txt")).find("unit.txt:1: unknown unit 'parsec'"), std::string::npos);
}

TEST_F(HeightMapIo, WritesAtomicallyAndRejectsUnknownExtensions) {
  const HeightMap m = sample_map(4, 4);
  write_text("a.gsf", "old content");
  write_height_map(m, file("a.gsf")); // replaces the old file
  EXPECT_EQ(read_height_map(file("a.gsf")).heights()[0], m.heights()[0]);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u); // no temporary file left behind
  EXPECT_THROW(write_height_map(m, file("no-such-dir/a.gsf")), HeightMapFileError);
  EXPECT_FALSE(fs::exists(file("no-such-dir")));
  EXPECT_THROW(write_height_map(m, file("a.png")), HeightMapFileError);
  EXPECT_THROW(read_height_map(file("absent.gsf")), HeightMapFileError);
}

TEST(HeightMap, RejectsBadGridsAndNonFiniteHeights) {
  EXPECT_THROW(HeightMap(0, 3, 1e-6, 1e-6), friction_law::InputError);
  EXPECT_THROW(HeightMap(3, 3, -1e-6, 1e-6), friction_law::InputError);
  EXPECT_THROW(HeightMap(2, 2, 1e-6, 1e-6, {0.0, 1.0, 2.0}), friction_law::InputError);
  EXPECT_THROW(HeightMap(2, 1, 1e-6, 1e-6, {0.0, std::nan("")}), friction_law::InputError);
}
