// Inputs built to break the runtime (issue "hostile inputs"): law texts that nest deep enough to
// overflow a stack, table grids whose nodes have equal logarithms, and a stick stiffness so small
// that it is subnormal. Each must end in a LawError or a bounded result, never a crash or UB.
#include "law_test_support.hpp"

#include "friction_law/runtime/json_limits.hpp"
#include "friction_law/runtime/stick_slip.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

using namespace law_test;

namespace {

std::string error_of(const std::string& text) {
  try {
    Law::from_string(text, "hostile");
  } catch (const LawError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string nested(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

} // namespace

TEST(JsonLimits, DeepNestingIsRefusedBeforeParsing) {
  // 70 000 levels overflowed the stack in the parser's copies; now it is one error line.
  const std::string e = error_of("{\"schema\": " + nested(70000) + "}");
  EXPECT_NE(e.find("hostile: refused: the text nests deeper than 64 levels"), std::string::npos) << e;
  EXPECT_TRUE(json_limits_violation(nested(json_max_depth)).empty());
  EXPECT_FALSE(json_limits_violation(nested(json_max_depth + 1)).empty());
}

TEST(JsonLimits, BracketsInsideStringsDoNotCount) {
  const std::string deep_text = "[\"" + std::string(1000, '[') + "\\\"" + std::string(1000, '{') + "\"]";
  EXPECT_TRUE(json_limits_violation(deep_text).empty());
  // A closing quote after an escaped backslash ends the string: the brackets after it count.
  EXPECT_FALSE(json_limits_violation("[\"\\\\\"" + nested(100) + "]").empty());
}

TEST(JsonLimits, OversizedTextIsRefusedWithTheLimit) {
  const std::string big(json_max_bytes + 1, ' ');
  const std::string e = error_of(big);
  EXPECT_NE(e.find("bytes long; the limit is 67108864 bytes"), std::string::npos) << e;
}

TEST(TableGridSpacing, NodesWithEqualLogarithmsAreRefusedAtLoad) {
  // Two adjacent doubles near 3e-7: strictly increasing, but ln x_1 - ln x_0 is 0 or one ulp.
  const double a = 3e-7, b = std::nextafter(a, 1.0);
  try {
    TableLaw t(TableGrid{{1e3, 1e4}, {a, b}, {1e7}}, {1, 2, 3, 4});
    FAIL() << "accepted";
  } catch (const LawError& e) {
    EXPECT_EQ(e.field(), "grid.R_a[1]");
    EXPECT_NE(std::string(e.what()).find("minimum node spacing in log space"), std::string::npos) << e.what();
  }
  // A relative spacing of 1e-5 is accepted and interpolates to finite values.
  const TableLaw ok(TableGrid{{1e3, 1e4}, {a, a * (1 + 1e-5)}, {1e7}}, {1, 2, 3, 4});
  const PointValues v = ok.at(5e3, a * (1 + 0.5e-5), 1e7);
  EXPECT_TRUE(std::isfinite(v.tau_s) && v.tau_s > 0.0);
}

TEST(StickTractionBound, HoldsWhenTheStiffnessIsSubnormal) {
  // k = tau_s/delta_l is subnormal and keeps few significant bits: k * delta_l exceeded tau_s by
  // up to 6 % for these pairs (1.3e-316 Pa over 7e6 m) before the traction was limited.
  const StickSlipSettings settings{1.0, 1e-9};
  for (double tau_s : {4.9e-321, 1.3e-316, 2e-305}) {
    for (double delta : {1e3, 7e6}) {
      for (int n : {1, 2}) {
        StickSlipInput in;
        in.pressure = 1.0;
        in.law = {tau_s, 0.0, delta, 0.0};
        for (double f : {0.999999, 1.0}) {
          const double each = n == 1 ? f * delta : f * delta / std::sqrt(2.0);
          in.slip_increment = {each, n == 2 ? each : 0.0};
          StickSlipResult r;
          ASSERT_EQ(update_stick_slip(n, in, SlipState{}, r, settings), UpdateStatus::ok);
          if (n == 1) {
            EXPECT_EQ(r.branch, Branch::stick);
          }
          const double magnitude = std::hypot(r.traction[0], r.traction[1]);
          EXPECT_LE(magnitude, r.traction_limit * (1.0 + 4 * std::numeric_limits<double>::epsilon()))
              << "tau_s " << tau_s << " delta " << delta << " n " << n << " f " << f;
          if (n == 1) {
            EXPECT_LE(std::fabs(r.traction[0]), r.traction_limit);
          }
        }
      }
    }
  }
}
