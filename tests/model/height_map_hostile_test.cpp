// Height-map files built for the edges: coordinates near the largest double, spacings that
// underflow once converted to metres, control characters in metadata, rows of separators only.
// Every one must fail with HeightMapFileError naming the file (one error type per reader failure).
#include "friction_law/model/height_map_io.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

using friction_law::model::HeightMapFileError;

namespace {

enum class Reader { ascii, xyz, gsf };

// "(accepted)", or the HeightMapFileError text; any other exception fails the test.
std::string error_of(Reader reader, const std::string& bytes) {
  std::istringstream in(bytes);
  try {
    if (reader == Reader::ascii) friction_law::model::read_ascii_matrix(in, "h.txt");
    if (reader == Reader::xyz) friction_law::model::read_xyz(in, "h.xyz");
    if (reader == Reader::gsf) friction_law::model::read_gsf(in, "h.gsf");
  } catch (const HeightMapFileError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string gsf(const std::string& header_lines, std::size_t values) {
  std::string text = "Gwyddion Simple Field 1.0\n" + header_lines;
  text.append(4 - text.size() % 4, '\0');
  text.append(4 * values, '\0'); // float32 zeros
  return text;
}

} // namespace

TEST(HeightMapHostile, XyzCoordinatesNearTheLargestDoubleAreRefused) {
  const std::string e = error_of(Reader::xyz, "-1e308 0 1\n1e308 0 1\n-1e308 1 1\n1e308 1 1\n");
  EXPECT_NE(e.find("h.xyz: x coordinates from -1e+308 to 1e+308 m span more than the largest double"),
            std::string::npos)
      << e;
  // Half the range fits, but three columns of it do not: nx * dx must stay finite too.
  const std::string wide = error_of(Reader::xyz, "-8e307 0 1\n0 0 1\n8e307 0 1\n-8e307 1 1\n0 1 1\n8e307 1 1\n");
  EXPECT_NE(wide.find("overflows a double"), std::string::npos) << wide;
}

TEST(HeightMapHostile, ControlCharactersInMetadataNameTheLine) {
  const std::string cr = std::string("# dx = 1e-6 m\n# dy = 1e-6 m\n# meta.note = a\rb\n1 2\n3 4\n");
  EXPECT_NE(error_of(Reader::ascii, cr).find("h.txt:3: the value of 'meta.note' holds a carriage return"),
            std::string::npos)
      << error_of(Reader::ascii, cr);
  const std::string nul = std::string("# meta.note = a") + '\0' + "b\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n";
  EXPECT_NE(error_of(Reader::xyz, nul).find("h.xyz:1: the value of 'meta.note'"), std::string::npos)
      << error_of(Reader::xyz, nul);
  const std::string title = gsf("XRes = 2\nYRes = 2\nXReal = 1e-5\nYReal = 1e-5\nTitle = a\rb\n", 4);
  EXPECT_NE(error_of(Reader::gsf, title).find("h.gsf:6: the value of 'Title'"), std::string::npos)
      << error_of(Reader::gsf, title);
}

TEST(HeightMapHostile, RowOfSeparatorsOnlyIsAMalformedRow) {
  const std::string e = error_of(Reader::ascii, "# dx = 1e-6 m\n# dy = 1e-6 m\n,,,\n");
  EXPECT_NE(e.find("h.txt:3: row holds separators but no values"), std::string::npos) << e;
}

TEST(HeightMapHostile, SpacingsThatUnderflowInMetresAreRefused) {
  const std::string ascii = error_of(Reader::ascii, "# dx = 1e-320 nm\n# dy = 1e-6 m\n1 2\n");
  EXPECT_NE(ascii.find("h.txt:1: dx = '1e-320 nm' is below the smallest double once in metres"), std::string::npos)
      << ascii;
  // XReal passes the > 0 check; XReal / XRes underflows to 0.
  const std::string field = error_of(Reader::gsf, gsf("XRes = 1000\nYRes = 1\nXReal = 1e-321\nYReal = 1e-5\n", 1000));
  EXPECT_NE(field.find("h.gsf: grid spacing dx = 0 m after unit conversion"), std::string::npos) << field;
}
