// Reading relaxation curves: units at the edge, clear errors naming file and line.
#include "friction_law/model/input_error.hpp"
#include "friction_law/model/relaxation_curve.hpp"
#include "relaxation_synthetic.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

using friction_law::model::DataFileError;
using friction_law::model::read_relaxation_csv;
using friction_law::model::RelaxationCurve;

namespace {

RelaxationCurve parse(const std::string& text) {
  std::istringstream in(text);
  return read_relaxation_csv(in, "curve.csv");
}

// The message of the DataFileError thrown for `text` (fails the test if none is thrown).
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const DataFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no DataFileError for:\n" << text;
  return {};
}

} // namespace

TEST(RelaxationCsv, ReadsSiWithoutHeaderAndSkipsComments) {
  const auto c = parse("# a comment\n\n0, 6.4e7\n1.5,5.9e7  # trailing comment\n  3 , 5.5e7\n");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_DOUBLE_EQ(c.time[1], 1.5);
  EXPECT_DOUBLE_EQ(c.modulus[2], 5.5e7);
}

TEST(RelaxationCsv, ConvertsHeaderDeclaredUnitsToSi) {
  const auto a = parse("time_s,psi_MPa\n0,64.3\n2,60\n");
  EXPECT_DOUBLE_EQ(a.modulus[0], 64.3e6);
  const auto b = parse("t [ms], psi (kPa)\n500,64300\n1000,60000\n");
  EXPECT_DOUBLE_EQ(b.time[0], 0.5);
  EXPECT_DOUBLE_EQ(b.modulus[0], 64.3e6);
  const auto c = parse("time_min,psi_N/mm^2\n1,64.3\n");
  EXPECT_DOUBLE_EQ(c.time[0], 60.0);
  EXPECT_DOUBLE_EQ(c.modulus[0], 64.3e6);
  const auto d = parse("time,relaxation_modulus\n1,64.3e6\n"); // no unit declared: SI
  EXPECT_DOUBLE_EQ(d.modulus[0], 64.3e6);
  const auto e = parse("t (s),psi(t)_MPa\n1,64.3\n"); // a bracket inside the name is not a unit
  EXPECT_DOUBLE_EQ(e.modulus[0], 64.3e6);
}

TEST(RelaxationCsv, RejectsUnknownBracketedUnit) {
  EXPECT_NE(error_of("time [s], psi [psi]\n0,1\n").find("curve.csv:1: unknown modulus unit 'psi'"), std::string::npos);
}

TEST(RelaxationCsv, TruncatedLineNamesFileAndLine) {
  const std::string e = error_of("time_s,psi_Pa\n0,6.4e7\n1,6.0e7\n2\n");
  EXPECT_NE(e.find("curve.csv:4: expected 2 columns (time, modulus), found 1"), std::string::npos) << e;
  const std::string empty = error_of("0,6.4e7\n1,\n");
  EXPECT_NE(empty.find("curve.csv:2: empty modulus field"), std::string::npos) << empty;
}

TEST(RelaxationCsv, TextInANumberNamesTheField) {
  const std::string e = error_of("0,6.4e7\n1,6.0e7x\n");
  EXPECT_NE(e.find("curve.csv:2: modulus '6.0e7x' is not a number"), std::string::npos) << e;
  const std::string late_header = error_of("0,6.4e7\ntime,psi\n");
  EXPECT_NE(late_header.find("curve.csv:2: time 'time' is not a number"), std::string::npos) << late_header;
}

TEST(RelaxationCsv, NonMonotonicTimeNamesBothLines) {
  const std::string e = error_of("0,6.4e7\n# gap\n2,6.0e7\n1.5,5.9e7\n");
  EXPECT_NE(e.find("curve.csv:4: time 1.5 is not greater than the time on line 3"), std::string::npos) << e;
  EXPECT_NE(error_of("0,6.4e7\n0,6.3e7\n").find("curve.csv:2"), std::string::npos);
}

TEST(RelaxationCsv, RejectsNegativeAndNonFiniteValues) {
  EXPECT_NE(error_of("-1,6.4e7\n").find("curve.csv:1: time -1 is negative"), std::string::npos);
  EXPECT_NE(error_of("0,-6.4e7\n").find("curve.csv:1: modulus -6.4e7 is not positive"), std::string::npos);
  EXPECT_NE(error_of("0,inf\n").find("curve.csv:1: modulus 'inf' is not finite"), std::string::npos);
  EXPECT_NE(error_of("# only comments\n").find("curve.csv: no data rows"), std::string::npos);
}

TEST(RelaxationCsv, MissingFileIsADataFileError) {
  EXPECT_THROW(read_relaxation_csv(std::filesystem::path("/nonexistent/curve.csv")), DataFileError);
}

TEST(RelaxationCsv, ValidateRejectsInconsistentCurves) {
  RelaxationCurve c{{0.0, 1.0}, {1.0}};
  EXPECT_THROW(friction_law::model::validate_relaxation_curve(c), friction_law::InputError);
  c = {{0.0, 0.0}, {1.0, 1.0}};
  EXPECT_THROW(friction_law::model::validate_relaxation_curve(c), friction_law::InputError);
}

// The checked-in CSV is exactly what the generator writes (and can be regenerated from it).
TEST(SyntheticData, FileMatchesGenerator) {
  const std::string path = std::string(TEST_DATA_DIR) + "/relaxation_pu95_synthetic.csv";
  std::ostringstream expected;
  synthetic::write_csv(expected);
  if (std::getenv("FRICTION_LAW_WRITE_TEST_DATA")) {
    std::ofstream(path) << expected.str();
  }
  std::ifstream in(path);
  std::stringstream actual;
  actual << in.rdbuf();
  EXPECT_TRUE(actual.str() == expected.str()) << path << " differs from synthetic::write_csv (" << actual.str().size()
                                              << " vs " << expected.str().size() << " bytes)";
  const auto curve = read_relaxation_csv(std::filesystem::path(path));
  const auto generated = synthetic::make_curve();
  ASSERT_EQ(curve.size(), generated.size());
  for (std::size_t i = 0; i < curve.size(); ++i) EXPECT_NEAR(curve.modulus[i], generated.modulus[i], 1.0); // 1e-6 MPa
}
