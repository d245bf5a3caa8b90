#include "friction_law/model/partial_slip.hpp"

#include "friction_law/model/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace friction_law::model;
using std::numbers::pi;

namespace {
constexpr double a = 1e-4, limit = 2e-3, nu = 0.5;
const double compliance = elastic_shear_compliance(2e7);
} // namespace

TEST(Mindlin, AtGrossSlidingStickZoneVanishesAndDisplacementIsTwiceEdgeSlip) {
  EXPECT_DOUBLE_EQ(stick_radius(a, limit, limit), 0.0);
  const double delta = tangential_displacement(a, limit, limit, compliance, nu);
  EXPECT_NEAR(delta, 2.0 * partial_slip(a, a, 0.0, limit, compliance, nu), 1e-12 * delta);
  EXPECT_NEAR(delta, 3.0 * limit * compliance * (2.0 - nu) / (16.0 * a), 1e-12 * delta);
}

TEST(Mindlin, SmallLoadSlopeMatchesEq430) {
  const double ft = 1e-9 * limit;
  const double slope = tangential_displacement(a, ft, limit, compliance, nu) / ft;
  const double expected = initial_tangential_compliance(a, compliance, nu);
  EXPECT_NEAR(slope, expected, 1e-8 * expected);
  EXPECT_NEAR(expected, (2.0 - nu) / (8.0 * a * 2e7), 1e-12 * expected);
}

TEST(Mindlin, ShearStressIntegratesToTangentialLoad) {
  for (double fraction : {0.1, 0.5, 0.9}) {
    const double ft = fraction * limit;
    const double c = stick_radius(a, ft, limit);
    EXPECT_NEAR(c, a * std::cbrt(1.0 - fraction), 1e-15);
    const int n = 200000;
    double load = 0.0;
    for (int i = 0; i < n; ++i) {
      const double r = (i + 0.5) * a / n;
      load += 2.0 * pi * r * partial_slip_shear_stress(r, a, c, limit) * a / n;
    }
    EXPECT_NEAR(load, ft, 1e-4 * limit) << "fraction " << fraction;
  }
}

TEST(Mindlin, SlipIsZeroInStickZoneAndGrowsOutward) {
  const double c = stick_radius(a, 0.6 * limit, limit);
  EXPECT_EQ(partial_slip(0.5 * c, a, c, limit, compliance, nu), 0.0);
  double previous = 0.0;
  for (double r = c * 1.01; r <= a; r += (a - c) / 10.0) {
    const double s = partial_slip(r, a, c, limit, compliance, nu);
    EXPECT_GE(s, previous);
    previous = s;
  }
}

TEST(Mindlin, DisplacementRisesMonotonicallyAndConcavelyToTheLimit) {
  double previous = 0.0, previous_step = 0.0;
  for (int i = 1; i <= 100; ++i) {
    const double d = tangential_displacement(a, limit * i / 100.0, limit, compliance, nu);
    EXPECT_GT(d, previous);
    EXPECT_GE(d - previous, previous_step * (1.0 - 1e-9) - 1e-30); // slope grows: softening toward sliding
    previous_step = d - previous;
    previous = d;
  }
}

TEST(Mindlin, ViscoelasticComplianceIsTwicePhi) {
  const auto m = ViscoelasticMaterial::standard_linear_solid(6.4e7, 2.3e8, 1.5e9);
  EXPECT_DOUBLE_EQ(load_controlled_shear_compliance(m, 3.0), 2.0 * m.creep_compliance(3.0));
  EXPECT_DOUBLE_EQ(displacement_controlled_shear_compliance(m, 0.0), 2.0 / 6.4e7);
  // Eq. 4.44 at gross sliding: 3 μ F_n φ (2 − ν)/(8 a).
  const double d = tangential_displacement(a, limit, limit, load_controlled_shear_compliance(m, 3.0), nu);
  EXPECT_NEAR(d, 3.0 * limit * m.creep_compliance(3.0) * (2.0 - nu) / (8.0 * a), 1e-12 * d);
}

TEST(Mindlin, NoSlipStressIsSingularAtTheEdge) {
  EXPECT_NEAR(no_slip_shear_stress(0.0, a, limit), limit / (2.0 * pi * a * a), 1e-6);
  EXPECT_GT(no_slip_shear_stress(0.999 * a, a, limit), 20.0 * no_slip_shear_stress(0.0, a, limit));
}

TEST(Mindlin, RejectsLoadBeyondTheLimit) {
  EXPECT_THROW(stick_radius(a, 1.1 * limit, limit), friction_law::InputError);
  EXPECT_THROW(tangential_displacement(a, -1e-9, limit, compliance, nu), friction_law::InputError);
}
