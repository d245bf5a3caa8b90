// fe_demo/contact/normal_penalty.hpp: the plain penalty, and the smoothed one that is C1 where a
// point closes (value and slope continuous at g = -s and g = 0) and parallel to the plain one,
// epsilon s/2 below it, once deeper than s.
#include "fe_demo/contact/dual.hpp"
#include "fe_demo/contact/normal_penalty.hpp"

#include <gtest/gtest.h>

namespace fc = fe_demo::contact;

namespace {

using D = fc::Dual<1>;
constexpr double epsilon = 5e12; // [Pa/m], the strip-bending penalty
constexpr double s = 2e-6;       // [m]
const fc::NormalPenalty plain{epsilon, 0.0};
const fc::NormalPenalty smoothed{epsilon, s};

D pressure_at(double gap, const fc::NormalPenalty& law) { return fc::normal_pressure(D::variable(gap, 0), law); }

TEST(FeNormalPenalty, PlainPenaltyIsLinearAlsoWhenHeldClosedAtAPositiveGap) {
  EXPECT_DOUBLE_EQ(fc::normal_pressure(-4e-6, plain), 2e7);
  EXPECT_DOUBLE_EQ(pressure_at(-4e-6, plain).grad[0], -epsilon);
  EXPECT_DOUBLE_EQ(fc::normal_pressure(1e-7, plain), -5e5); // tensile
  EXPECT_EQ(fc::normal_pressure(0.0, plain), 0.0);
}

TEST(FeNormalPenalty, SmoothedPenaltyIsC1WhereThePointCloses) {
  const double tiny = 1e-15; // [m]: p may change by about epsilon tiny across it
  const D below = pressure_at(-s - tiny, smoothed), above = pressure_at(-s + tiny, smoothed);
  EXPECT_NEAR(below.value, above.value, 4 * epsilon * tiny) << "p continuous at g = -s";
  EXPECT_NEAR(below.grad[0], above.grad[0], 1e-6 * epsilon) << "dp/dg continuous at g = -s";
  // Just closed, it meets the open point's p = 0 and dp/dg = 0 (open beyond g = 0, where a point
  // only the solver holds closed pulls: the last test).
  const D closing = pressure_at(-tiny, smoothed);
  EXPECT_NEAR(closing.value, 0.0, 4 * epsilon * tiny);
  EXPECT_NEAR(closing.grad[0], 0.0, 1e-6 * epsilon);
  EXPECT_EQ(pressure_at(0.0, smoothed).value, 0.0);
  EXPECT_EQ(pressure_at(0.0, smoothed).grad[0], 0.0); // no stiffness jump on closing
  EXPECT_DOUBLE_EQ(pressure_at(-s, smoothed).value, 0.5 * epsilon * s);
  EXPECT_DOUBLE_EQ(pressure_at(-s, smoothed).grad[0], -epsilon);
  EXPECT_DOUBLE_EQ(pressure_at(-0.5 * s, smoothed).value, epsilon * s / 8.0); // the quadratic
}

TEST(FeNormalPenalty, SmoothedPenaltyIsThePlainOneShiftedByHalfTheSmoothingWhenDeep) {
  for (const double d : {s, 3 * s, 1e-4}) {
    EXPECT_NEAR(fc::normal_pressure(-d, smoothed), fc::normal_pressure(-d + 0.5 * s, plain), 1e-9 * epsilon * d);
    EXPECT_DOUBLE_EQ(pressure_at(-d, smoothed).grad[0], -epsilon);
  }
}

TEST(FeNormalPenalty, SmoothedPressureIsCompressiveMonotoneAndBelowThePlainOne) {
  double previous = 0.0;
  for (int i = 1; i <= 400; ++i) {
    const double gap = -i * 1e-8; // 0 to 4 um of penetration, through the quadratic and beyond
    const double p = fc::normal_pressure(gap, smoothed);
    EXPECT_GT(p, previous) << "g = " << gap;
    const double slack = 1e-9 * fc::normal_pressure(gap, plain); // rounding
    EXPECT_LE(p, fc::normal_pressure(gap, plain) + slack) << "g = " << gap;
    EXPECT_GE(p, fc::normal_pressure(gap, plain) - 0.5 * epsilon * s - slack) << "g = " << gap;
    previous = p;
  }
}

TEST(FeNormalPenalty, HeldClosedAtAPositiveGapPullsContinuouslyWithThePenalty) {
  EXPECT_DOUBLE_EQ(fc::normal_pressure(1e-7, smoothed), -5e5);
  EXPECT_DOUBLE_EQ(pressure_at(1e-7, smoothed).grad[0], -epsilon);
  EXPECT_NEAR(fc::normal_pressure(1e-300, smoothed), 0.0, 1e-6);
}

} // namespace
