// Multi-asperity static friction under δ_t = c t (thesis §5.2.2, eq. 5.16–5.17).
#include "friction_law/model/deterministic_contact.hpp"
#include "friction_law/model/deterministic_friction.hpp"
#include "friction_law/model/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace friction_law::model;
using friction_law::InputError;

namespace {

MultiAsperityFrictionInputs table_5_5() { return {}; } // SLS of Table 5.4, layer and c of Table 5.5

// A spherical cap of radius r on a fine grid.
HeightMap cap(double r) {
  HeightMap m(201, 201, 1e-6, 1e-6);
  for (std::size_t j = 0; j < 201; ++j)
    for (std::size_t i = 0; i < 201; ++i) {
      const double x = (static_cast<double>(i) - 100.0) * 1e-6, y = (static_cast<double>(j) - 100.0) * 1e-6;
      m(i, j) = -(x * x + y * y) / (2.0 * r);
    }
  return m;
}

} // namespace

TEST(DeterministicFriction, ASingleSphericalCapReproducesTheSingleAsperityModel) {
  const auto in = table_5_5();
  const double r = 1e-3, t = 2.0, load = 2e-3;
  const double phi = in.material.creep_compliance(t);
  const auto contact = deterministic_contact_under_load(cap(r), load, phi);
  ASSERT_EQ(contact.asperities.size(), 1u);
  const auto& e = contact.asperities[0];
  EXPECT_NEAR(e.equivalent_radius / r, 1.0, 0.01);
  const FrictionSpot spot{e.equivalent_radius, e.load};
  const auto f = solve_multi_asperity_friction({&spot, 1}, in);
  ASSERT_EQ(f.spots.size(), 1u);
  // Chapter 4 on the same sphere and load: the same t_max (eq. 4.61) ...
  AsperityInputs one = table_4_6_inputs(load);
  one.radius = e.equivalent_radius;
  one.material = in.material;
  one.layer = in.layer;
  const StaticFriction ch4 = solve_static_friction(one);
  ASSERT_FALSE(ch4.sliding_at_start);
  EXPECT_NEAR(f.sliding_time / ch4.t_max, 1.0, 1e-12);
  EXPECT_NEAR(f.spots[0].contact_radius / ch4.contact_radius, 1.0, 1e-12);
  // ... and, loaded tangentially so that it reaches the same F_s, the same limiting displacement
  // (eq. 4.59), which the multi-asperity model imposes as δ_l = c t_max.
  one.loading = {f.static_friction_force / ch4.t_max, 1.0};
  const StaticFriction same = solve_static_friction(one);
  EXPECT_NEAR(same.static_friction_force / f.static_friction_force, 1.0, 1e-12);
  EXPECT_NEAR(same.limiting_displacement / f.limiting_displacement, 1.0, 1e-10);
  EXPECT_NEAR(f.static_friction_coefficient, same.static_friction_coefficient, 1e-10);
  // And against the true radius to discretisation accuracy.
  one.radius = r;
  EXPECT_NEAR(solve_static_friction(one).t_max / ch4.t_max, 1.0, 0.01);
}

TEST(DeterministicFriction, TheCurveRisesFromZeroToTheSumOfTheSpotForces) {
  const auto in = table_5_5();
  const std::vector<FrictionSpot> spots{{1e-3, 1e-3}, {3e-4, 2e-4, 3.0}, {5e-3, 4e-3}};
  const auto f = solve_multi_asperity_friction(spots, in);
  double sum = 0.0;
  for (const auto& s : f.spots) sum += s.multiplicity * s.static_friction_force;
  EXPECT_NEAR(f.static_friction_force, sum, 1e-12 * sum); // held at sliding: F_st,max = Σ F_s,i
  EXPECT_NEAR(f.total_normal_load, 1e-3 + 6e-4 + 4e-3, 1e-15);
  ASSERT_EQ(f.curve.size(), 60u);
  EXPECT_EQ(f.curve.front().stick_force + f.curve.front().slip_force, 0.0);
  EXPECT_EQ(f.curve.back().stick_force, 0.0); // eq. 5.13: every spot slides at δ_lg
  EXPECT_NEAR(f.curve.back().slip_force, f.static_friction_force, 1e-12 * sum);
  EXPECT_NEAR(f.curve.back().sliding_spots, 5.0, 1e-12);
  EXPECT_GE(f.peak_tangential_load, f.static_friction_force);
  EXPECT_LT(f.peak_tangential_load, 1.05 * f.static_friction_force);
  EXPECT_DOUBLE_EQ(f.limiting_displacement, in.displacement_rate * f.sliding_time);
}

TEST(DeterministicFriction, PartialSlipLoadMeetsTheSlidingForceAtTheSlidingTime) {
  const auto in = table_5_5();
  const SpotFriction s = spot_friction({1e-3, 1e-3}, in);
  ASSERT_FALSE(s.sliding_at_start);
  EXPECT_NEAR(spot_tangential_load(s, in, s.t_max * (1 - 1e-9)) / s.static_friction_force, 1.0,
              1e-6); // eq. 5.17 → 5.16
  EXPECT_NEAR(spot_tangential_load(s, in, 2 * s.t_max), s.static_friction_force, 0.0);
  EXPECT_LT(spot_tangential_load(s, in, 0.3 * s.t_max), s.static_friction_force);
  // Eq. 5.16 read with the current δ_t keeps growing after sliding.
  auto literal = in;
  literal.sliding = SlidingSpotLoad::current_displacement;
  EXPECT_GT(spot_tangential_load(s, literal, 2 * s.t_max), 1.5 * s.static_friction_force);
  EXPECT_NEAR(s.friction_coefficient, s.limiting_displacement / ((2.0 - in.poisson_ratio) * s.indentation), 1e-12);
}

TEST(DeterministicFriction, LargerRadiusAndLoadSlideLaterAndCarryMore) {
  const auto in = table_5_5();
  const auto small = spot_friction({1e-4, 1e-4}, in), large_r = spot_friction({1e-3, 1e-4}, in),
             large_f = spot_friction({1e-4, 1e-3}, in);
  EXPECT_GT(large_r.t_max, small.t_max);
  EXPECT_GT(large_r.static_friction_force, small.static_friction_force);
  EXPECT_GT(large_f.static_friction_force, small.static_friction_force);
}

TEST(DeterministicFriction, ATinySpotSlidesAtOnceAndCarriesNothing) {
  const auto in = table_5_5();
  const auto s = spot_friction({1e-7, 1e-9}, in); // contact radius far below h g3-limit of eq. 4.61
  EXPECT_TRUE(s.sliding_at_start);
  EXPECT_EQ(s.static_friction_force, 0.0);
  EXPECT_EQ(spot_tangential_load(s, in, 1.0), 0.0);
}

TEST(DeterministicFriction, InvalidInputIsRejected) {
  auto in = table_5_5();
  const std::vector<FrictionSpot> none;
  EXPECT_THROW(solve_multi_asperity_friction(none, in), InputError);
  const std::vector<FrictionSpot> bad{{-1e-3, 1e-3}};
  EXPECT_THROW(solve_multi_asperity_friction(bad, in), InputError);
  in.displacement_rate = 0.0;
  const std::vector<FrictionSpot> good{{1e-3, 1e-3}};
  EXPECT_THROW(solve_multi_asperity_friction(good, in), InputError);
  in = table_5_5();
  in.poisson_ratio = 0.7;
  EXPECT_THROW(solve_multi_asperity_friction(good, in), InputError);
}
