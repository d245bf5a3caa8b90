#include "friction_law/model/statistical_friction.hpp"

#include "friction_law/model/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace friction_law::model;

namespace {
const auto sls = ViscoelasticMaterial::standard_linear_solid(6.4e7, 2.3e8, 1.5e9);

// Table 5.1 with the Table 5.2 local law for β = 343 µm.
StatisticalFrictionInputs table_5_1(double load = 20.0, double t = 2.0) {
  return {gaussian_surface(343.4e-6, 1.41e10, 0.016e-6, 6e-4),
          sls,
          t,
          load,
          0.5,
          LocalFriction::power_law({6.1e-4, -0.61})};
}

// Chapter 4 at every summit: Table 4.6 bulk and layer, h = 50 nm (Table 5.1), F_t = 1e-5 t, with
// which the single-asperity model reproduces the Table 5.2 laws within a few per cent.
AsperityInputs summit_inputs(double beta) {
  AsperityInputs a = table_4_6_inputs(1.0);
  a.radius = beta;
  a.layer.thickness = 5e-8;
  a.loading = {1e-5, 1.0};
  return a;
}
} // namespace

TEST(StatisticalFriction, ConstantLocalCoefficientGivesCoulombGlobally) {
  auto in = table_5_1();
  in.local_friction = LocalFriction::power_law({0.3, 0.0});
  const auto r = solve_statistical_friction(in);
  EXPECT_NEAR(r.static_friction_coefficient, 0.3, 1e-9);
  EXPECT_NEAR(r.static_friction_force, 0.3 * 20.0, 1e-8);
}

TEST(StatisticalFriction, CurveRisesToStaticFrictionWhereStickForceVanishes) {
  const auto r = solve_statistical_friction(table_5_1(), 80);
  ASSERT_EQ(r.curve.size(), 80u);
  EXPECT_EQ(r.curve.front().tangential_displacement, 0.0);
  EXPECT_NEAR(r.curve.front().stick_force + r.curve.front().slip_force, 0.0, 1e-12);
  for (std::size_t i = 1; i < r.curve.size(); ++i) {
    const double prev = r.curve[i - 1].stick_force + r.curve[i - 1].slip_force;
    EXPECT_GE(r.curve[i].stick_force + r.curve[i].slip_force, prev);
    EXPECT_GE(r.curve[i].slip_force, r.curve[i - 1].slip_force);
  }
  EXPECT_EQ(r.curve.back().stick_force, 0.0);
  EXPECT_NEAR(r.curve.back().slip_force, r.static_friction_force, 1e-12 * r.static_friction_force);
  EXPECT_NEAR(r.curve.back().tangential_displacement, r.limiting_displacement, 0.0);
}

TEST(StatisticalFriction, ReproducesTable53MagnitudesAtTenNewton) {
  // Thesis Table 5.3 (t = 2 s): F_st,max = 10.2 N, μ_sg = 1.02, δ_lg = 2.35e-8 m.
  const auto r = solve_statistical_friction(table_5_1(10.0, 2.0));
  EXPECT_NEAR(r.static_friction_force, 10.2, 0.5);
  EXPECT_NEAR(r.static_friction_coefficient, 1.02, 0.05);
  EXPECT_NEAR(r.limiting_displacement, 2.35e-8, 0.3e-8);
}

TEST(StatisticalFriction, GlobalCoefficientFallsWithLoadFig53) {
  double previous_mu = INFINITY, previous_fs = 0.0;
  for (double load : {1.0, 5.0, 10.0, 20.0, 50.0}) {
    const auto r = solve_statistical_friction(table_5_1(load));
    EXPECT_LT(r.static_friction_coefficient, previous_mu) << load;
    EXPECT_GT(r.static_friction_force, previous_fs) << load; // Fig. 5.4
    previous_mu = r.static_friction_coefficient;
    previous_fs = r.static_friction_force;
  }
}

TEST(StatisticalFriction, RougherSurfacesGiveSmallerCoefficientFig55) {
  // Fig. 5.5: β and σ_s varied with η and β σ_s η fixed, local laws of Table 5.2.
  struct Row {
    double beta, c, k;
  };
  const Row rows[] = {{343e-6, 6.1e-4, -0.61}, {90e-6, 4.7e-4, -0.58}, {50e-6, 4.4e-4, -0.57}, {10e-6, 5.4e-4, -0.47}};
  double previous = INFINITY;
  for (const auto& row : rows) {
    auto in = table_5_1();
    in.surface = gaussian_surface(row.beta, 1.41e10, 0.016e-6 * 343.4e-6 / row.beta, 6e-4);
    in.local_friction = LocalFriction::power_law({row.c, row.k});
    const double mu = solve_statistical_friction(in).static_friction_coefficient;
    EXPECT_LT(mu, previous) << "beta = " << row.beta;
    previous = mu;
  }
}

TEST(StatisticalFriction, CreepRaisesStaticFrictionTable53) {
  const auto early = solve_statistical_friction(table_5_1(10.0, 2.0));
  const auto late = solve_statistical_friction(table_5_1(10.0, 10.0));
  EXPECT_GT(late.static_friction_force, early.static_friction_force);
  EXPECT_GT(late.static_friction_coefficient, early.static_friction_coefficient);
  EXPECT_GT(late.contact.real_area, early.contact.real_area);
}

TEST(StatisticalFriction, DirectLocalFrictionAgreesWithItsFittedPowerLaw) {
  auto direct = table_5_1();
  direct.local_friction = LocalFriction::direct(summit_inputs(343.4e-6));
  const auto a = solve_statistical_friction(direct);
  // Fit over the summit loads that carry the friction in this contact.
  const auto range = friction_carrying_summit_loads(direct);
  EXPECT_LT(range.lowest, 20.0 / a.contact.n_contacts); // the mean summit load lies inside
  EXPECT_GT(range.highest, 20.0 / a.contact.n_contacts);
  const auto fit = fit_local_power_law(direct);
  EXPECT_LT(fit.max_relative_error, 0.15);    // the single-asperity law bends: 1/g3 matters at small loads
  EXPECT_NEAR(fit.law.exponent, -0.61, 0.05); // Table 5.2
  auto fitted = table_5_1();
  fitted.local_friction = LocalFriction::power_law(fit.law);
  const auto b = solve_statistical_friction(fitted);
  EXPECT_NEAR(b.static_friction_coefficient, a.static_friction_coefficient, 0.05 * a.static_friction_coefficient);
  EXPECT_NEAR(b.limiting_displacement, a.limiting_displacement, 0.1 * a.limiting_displacement);
  // ... and both are close to the thesis's own law of Table 5.2.
  EXPECT_NEAR(a.static_friction_coefficient, solve_statistical_friction(table_5_1()).static_friction_coefficient, 0.1);
}

TEST(StatisticalFriction, ExtremeLoadsAndRoughnessGiveFiniteResults) {
  for (double sigma : {1e-9, 1e-7, 1e-5}) {
    for (double load : {1e-9, 1.0, 1e4}) {
      auto in = table_5_1(load);
      in.surface = gaussian_surface(343.4e-6, 1.41e10, sigma, 6e-4);
      const auto r = solve_statistical_friction(in, 10);
      EXPECT_TRUE(std::isfinite(r.static_friction_force) && r.static_friction_force > 0.0) << sigma << " " << load;
      EXPECT_TRUE(std::isfinite(r.limiting_displacement) && r.limiting_displacement > 0.0);
      EXPECT_TRUE(std::isfinite(r.contact.area_fraction));
    }
  }
}

TEST(StatisticalFriction, RejectsInvalidInputs) {
  auto in = table_5_1();
  in.total_load = 0.0;
  EXPECT_THROW(solve_statistical_friction(in), friction_law::InputError);
  in = table_5_1();
  in.poisson_ratio = -0.1;
  EXPECT_THROW(solve_statistical_friction(in), friction_law::InputError);
  EXPECT_THROW(LocalFriction::power_law({-1.0, 0.0}), friction_law::InputError);
}
