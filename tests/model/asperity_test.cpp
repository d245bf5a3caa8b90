#include "friction_law/model/asperity.hpp"

#include "friction_law/model/input_error.hpp"
#include "friction_law/model/interfacial_layer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

using namespace friction_law::model;
using std::numbers::pi;

namespace {

// Table 4.7: a rubber-sized asperity, F_t = 1e-7 t.
AsperityInputs table_4_7_inputs(double normal_load = 1e-5) {
  AsperityInputs in = table_4_6_inputs(normal_load);
  in.radius = 5e-5;
  in.layer.thickness = 1e-8;
  in.loading = {1e-7, 1.0};
  return in;
}

StaticFriction solve(const AsperityInputs& in) { return solve_static_friction(in); }

double residual_of_eq_4_61(const AsperityInputs& in, const StaticFriction& r) {
  const auto s = asperity_contact_state(in, r.t_max);
  const double lhs = layer_compliance(in.layer, r.t_max);
  const double rhs = 3.0 * pi * s.contact_radius * s.tangential_compliance * (2.0 - in.poisson_ratio) / 16.0;
  return std::abs(lhs - rhs) / lhs;
}

// Sweeps one input over values and returns the results.
std::vector<StaticFriction> sweep(const AsperityInputs& base, const std::vector<double>& values,
                                  const std::function<void(AsperityInputs&, double)>& set) {
  std::vector<StaticFriction> out;
  for (double v : values) {
    AsperityInputs in = base;
    set(in, v);
    out.push_back(solve(in));
  }
  return out;
}

std::vector<double> log_space(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1)));
  return v;
}

enum class Trend { rising, falling };

void expect_trend(const std::vector<StaticFriction>& r, double StaticFriction::*field, Trend trend, const char* what) {
  for (std::size_t i = 1; i < r.size(); ++i) {
    if (trend == Trend::rising)
      EXPECT_GT(r[i].*field, r[i - 1].*field) << what << " at step " << i;
    else
      EXPECT_LT(r[i].*field, r[i - 1].*field) << what << " at step " << i;
  }
}

} // namespace

TEST(Asperity, ReproducesTheHandCheckOfTable46AtOneNewton) {
  const auto r = solve(table_4_6_inputs(1.0));
  EXPECT_FALSE(r.sliding_at_start);
  EXPECT_NEAR(r.t_max, 21.4, 0.1);
  EXPECT_NEAR(r.static_friction_force, 0.031, 0.001);
  EXPECT_NEAR(r.limiting_displacement, 1.4e-6, 0.05e-6);
  EXPECT_NEAR(r.static_friction_force, std::pow(10.0, -3.5) * std::pow(r.t_max, 1.5), 1e-15);
  EXPECT_DOUBLE_EQ(r.static_friction_coefficient, r.static_friction_force / 1.0);
}

TEST(Asperity, PeakPressuresSpanTheThesisRangeForTable46Loads) {
  // §4.6.3: "The pressure range (maximum pressure) ... is from 2 to 9 MPa" for its loads.
  const auto low = solve(table_4_6_inputs(0.1)), high = solve(table_4_6_inputs(2.0));
  EXPECT_GT(low.peak_pressure, 2e6);
  EXPECT_LT(high.peak_pressure, 11e6);
}

TEST(Asperity, ResidualOfEq461BelowTolerance) {
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    for (double f : {1e-3, 0.1, 1.0, 10.0}) {
      const auto in = table_4_6_inputs(f);
      const auto r = solve_static_friction(in, {.relative_tolerance = tol});
      EXPECT_LT(residual_of_eq_4_61(in, r), std::max(tol, 1e-14)) << "F_n = " << f << " tol = " << tol;
      EXPECT_LE(r.relative_residual, std::max(tol, 1e-14));
    }
  }
}

TEST(Asperity, ElasticBulkHasClosedFormTimeOfSliding) {
  // Without creep a and φ are constant, so eq. 4.61 is linear in t:
  // t_max = η2 (3π a φ (2−ν)/(16 h) − 1/g3).
  AsperityInputs in = table_4_6_inputs(1.0);
  in.material = ViscoelasticMaterial::elastic(6.4e7);
  const double phi = 1.0 / 6.4e7;
  const double a = std::cbrt(3.0 * in.radius * 1.0 * phi / 8.0);
  const double expected =
      in.layer.viscosity * (3.0 * pi * a * phi * 1.5 / (16.0 * in.layer.thickness) - 1.0 / in.layer.shear_modulus);
  const auto r = solve(in);
  EXPECT_NEAR(r.t_max, expected, 1e-10 * expected);
  EXPECT_NEAR(r.contact_radius, a, 1e-15);
  EXPECT_NEAR(r.limiting_displacement, 3.0 * r.static_friction_force * phi * 1.5 / (8.0 * a), 1e-18);
}

TEST(Asperity, SlsWithoutCreepEqualsElasticResult) {
  AsperityInputs creepless = table_4_6_inputs(1.0), elastic = creepless;
  creepless.material = ViscoelasticMaterial::standard_linear_solid(6.4e7, 1e30, 1.5e9);
  elastic.material = ViscoelasticMaterial::elastic(6.4e7);
  const auto a = solve(creepless), b = solve(elastic);
  EXPECT_NEAR(a.t_max, b.t_max, 1e-9 * b.t_max);
  EXPECT_NEAR(a.static_friction_force, b.static_friction_force, 1e-9 * b.static_friction_force);
  EXPECT_NEAR(a.limiting_displacement, b.limiting_displacement, 1e-9 * b.limiting_displacement);
}

TEST(Asperity, LimitingDisplacementIsTwiceEdgeSlipEq460) {
  const auto in = table_4_6_inputs(1.0);
  const auto r = solve(in);
  const auto s = asperity_contact_state(in, r.t_max);
  const double edge_slip = 3.0 * r.static_friction_force * s.tangential_compliance * 1.5 / (16.0 * s.contact_radius);
  EXPECT_NEAR(r.limiting_displacement, 2.0 * edge_slip, 1e-12 * r.limiting_displacement);
  // ... and that slip sheared through the layer carries the mean shear stress (eq. 4.56, 4.58).
  EXPECT_NEAR(layer_shear_stress_at_time(in.layer, edge_slip, r.t_max), r.mean_shear_strength,
              1e-9 * r.mean_shear_strength);
}

TEST(Asperity, NormalLoadTrendsOfSection463) {
  for (const auto& base : {table_4_6_inputs(1.0), table_4_7_inputs()}) {
    const double f0 = base.normal.normal_load;
    const auto r =
        sweep(base, log_space(0.1 * f0, 10.0 * f0, 7), [](AsperityInputs& in, double v) { in.normal.normal_load = v; });
    expect_trend(r, &StaticFriction::static_friction_force, Trend::rising, "F_s vs F_n");
    expect_trend(r, &StaticFriction::limiting_displacement, Trend::rising, "delta_l vs F_n");
    expect_trend(r, &StaticFriction::static_friction_coefficient, Trend::falling, "mu_s vs F_n");
  }
}

TEST(Asperity, StifferBulkGivesLessFrictionFig433To436) {
  const auto base = table_4_6_inputs(1.0);
  const auto by_g1 = sweep(base, log_space(1e7, 1e9, 6), [](AsperityInputs& in, double v) {
    in.material = ViscoelasticMaterial::standard_linear_solid(v, 2.3e8, 1.5e9);
  });
  expect_trend(by_g1, &StaticFriction::static_friction_force, Trend::falling, "F_s vs g1");
  expect_trend(by_g1, &StaticFriction::limiting_displacement, Trend::falling, "delta_l vs g1");
  const auto by_g2 = sweep(base, log_space(1e7, 1e9, 6), [](AsperityInputs& in, double v) {
    in.material = ViscoelasticMaterial::standard_linear_solid(6.4e7, v, 1.5e9);
  });
  expect_trend(by_g2, &StaticFriction::static_friction_force, Trend::falling, "F_s vs g2");
  expect_trend(by_g2, &StaticFriction::limiting_displacement, Trend::falling, "delta_l vs g2");
  // g1 matters more than g2 (§4.6.3): compare the relative change over the same factor.
  const double change_g1 = by_g1.front().static_friction_force / by_g1.back().static_friction_force;
  const double change_g2 = by_g2.front().static_friction_force / by_g2.back().static_friction_force;
  EXPECT_GT(change_g1, change_g2);
}

TEST(Asperity, ThickerLayerGivesLessFrictionFig439To440) {
  const auto r =
      sweep(table_4_7_inputs(), log_space(1e-9, 1e-8, 5), [](AsperityInputs& in, double v) { in.layer.thickness = v; });
  expect_trend(r, &StaticFriction::static_friction_force, Trend::falling, "F_s vs h");
  expect_trend(r, &StaticFriction::limiting_displacement, Trend::falling, "delta_l vs h");
  expect_trend(r, &StaticFriction::static_friction_coefficient, Trend::falling, "mu_s vs h");
}

TEST(Asperity, LargerRadiusGivesMoreFrictionFig441To442) {
  const auto r =
      sweep(table_4_7_inputs(), log_space(1e-5, 1e-3, 6), [](AsperityInputs& in, double v) { in.radius = v; });
  expect_trend(r, &StaticFriction::static_friction_force, Trend::rising, "F_s vs R");
  expect_trend(r, &StaticFriction::limiting_displacement, Trend::rising, "delta_l vs R");
  expect_trend(r, &StaticFriction::static_friction_coefficient, Trend::rising, "mu_s vs R");
}

TEST(Asperity, AdhesionRaisesForceAndDisplacementButLowersCoefficientFig443To444) {
  for (double f : {1e-6, 1e-5, 1e-4}) {
    AsperityInputs plain = table_4_7_inputs(f), adhesive = plain;
    adhesive.adhesion = Adhesion{0.071, -1.0};
    const auto a = solve(plain), b = solve(adhesive);
    EXPECT_GT(b.static_friction_force, a.static_friction_force) << "F_n = " << f;
    EXPECT_GT(b.limiting_displacement, a.limiting_displacement) << "F_n = " << f;
    EXPECT_LT(b.static_friction_coefficient, a.static_friction_coefficient) << "F_n = " << f;
    EXPECT_GT(b.adhesion_force, 0.0);
    EXPECT_DOUBLE_EQ(b.total_normal_load, f + b.adhesion_force);
  }
}

TEST(Asperity, ThinContactSlidesAtOnce) {
  // A layer as thick as the contact is wide cannot hold: eq. 4.61 has no positive root.
  AsperityInputs in = table_4_7_inputs(1e-9);
  in.radius = 1e-7;
  in.layer.thickness = 1e-5;
  const auto r = solve(in);
  EXPECT_TRUE(r.sliding_at_start);
  EXPECT_EQ(r.static_friction_force, 0.0);
  EXPECT_EQ(r.limiting_displacement, 0.0);
  EXPECT_EQ(r.t_max, 0.0);
}

TEST(Asperity, RampedLoadTendsToStepAndRaisesFriction) {
  const auto step = solve(table_4_6_inputs(1.0));
  AsperityInputs quick = table_4_6_inputs(1.0), slow = quick;
  quick.normal.ramp_time = 1e-8;
  slow.normal.ramp_time = 20.0;
  const auto a = solve(quick), b = solve(slow);
  EXPECT_NEAR(a.t_max, step.t_max, 1e-6 * step.t_max);
  // The ramp lets the bulk creep before tangential loading starts: larger contact, later sliding.
  EXPECT_GT(b.contact_radius, step.contact_radius);
  EXPECT_GT(b.static_friction_force, step.static_friction_force);
  EXPECT_LT(b.relative_residual, 1e-12);
}

TEST(Asperity, PreSlidingCurveEndsAtSlidingPoint) {
  const auto in = table_4_6_inputs(1.0);
  const auto r = solve(in);
  const auto curve = pre_sliding_curve(in, r, 50);
  ASSERT_EQ(curve.size(), 50u);
  EXPECT_EQ(curve.front().tangential_displacement, 0.0);
  EXPECT_NEAR(curve.back().tangential_load, r.static_friction_force, 1e-12);
  EXPECT_NEAR(curve.back().tangential_displacement, r.limiting_displacement, 1e-9 * r.limiting_displacement);
  EXPECT_NEAR(curve.back().stick_radius, 0.0, 1e-3 * r.contact_radius);
  for (std::size_t i = 1; i < curve.size(); ++i)
    EXPECT_GT(curve[i].tangential_displacement, curve[i - 1].tangential_displacement);
}

TEST(Asperity, RejectsInvalidInputsNamingTheParameter) {
  AsperityInputs in = table_4_6_inputs(1.0);
  in.radius = -1.0;
  try {
    solve(in);
    FAIL() << "no exception";
  } catch (const friction_law::InputError& e) {
    EXPECT_EQ(e.parameter(), "R");
    EXPECT_EQ(e.value(), -1.0);
  }
  in = table_4_6_inputs(std::nan(""));
  EXPECT_THROW(solve(in), friction_law::InputError);
  in = table_4_6_inputs(1.0);
  in.poisson_ratio = 0.7;
  EXPECT_THROW(solve(in), friction_law::InputError);
}

// Extremes of every input (issue list): finite outputs, monotone in F_n, or the immediate-sliding flag.
namespace {
void expect_finite(const StaticFriction& r) {
  for (double v : {r.t_max, r.static_friction_force, r.static_friction_coefficient, r.limiting_displacement,
                   r.contact_radius, r.peak_pressure, r.mean_shear_strength, r.total_normal_load})
    EXPECT_TRUE(std::isfinite(v));
  EXPECT_GE(r.static_friction_force, 0.0);
  if (r.sliding_at_start) {
    EXPECT_EQ(r.static_friction_force, 0.0);
  }
}

void check_extremes(const std::function<void(AsperityInputs&, double)>& set, double lo, double hi, bool adhesion,
                    Trend fs_trend) {
  AsperityInputs base = table_4_6_inputs(1.0);
  if (adhesion) base.adhesion = Adhesion{0.071, -1.0};
  double previous = fs_trend == Trend::rising ? -1.0 : INFINITY;
  for (double v : log_space(lo, hi, 61)) {
    AsperityInputs in = base;
    set(in, v);
    StaticFriction r{};
    ASSERT_NO_THROW(r = solve(in)) << "value " << v;
    expect_finite(r);
    if (fs_trend == Trend::rising)
      EXPECT_GE(r.static_friction_force, previous) << "value " << v;
    else
      EXPECT_LE(r.static_friction_force, previous) << "value " << v;
    previous = r.static_friction_force;
  }
}
} // namespace

TEST(AsperityExtremes, NormalLoadFrom1e12To1e3Newton) {
  for (bool adhesion : {false, true})
    check_extremes([](AsperityInputs& in, double v) { in.normal.normal_load = v; }, 1e-12, 1e3, adhesion,
                   Trend::rising);
}

TEST(AsperityExtremes, RadiusFrom1e7To0p1Metre) {
  for (bool adhesion : {false, true})
    check_extremes([](AsperityInputs& in, double v) { in.radius = v; }, 1e-7, 0.1, adhesion, Trend::rising);
}

TEST(AsperityExtremes, LayerThicknessFrom1e10To1e5Metre) {
  for (bool adhesion : {false, true})
    check_extremes([](AsperityInputs& in, double v) { in.layer.thickness = v; }, 1e-10, 1e-5, adhesion, Trend::falling);
}

TEST(AsperityExtremes, SpringG1From1e5To1e10Pascal) {
  for (bool adhesion : {false, true})
    check_extremes([](AsperityInputs& in,
                      double v) { in.material = ViscoelasticMaterial::standard_linear_solid(v, 2.3e8, 1.5e9); },
                   1e5, 1e10, adhesion, Trend::falling);
}

TEST(AsperityExtremes, ThinLayersOnLargeStiffAsperitiesStayFinite) {
  AsperityInputs in = table_4_6_inputs(1e3);
  in.radius = 0.1;
  in.layer.thickness = 1e-10;
  in.material = ViscoelasticMaterial::standard_linear_solid(1e5, 1e5, 1e5);
  const auto r = solve(in);
  expect_finite(r);
  EXPECT_LT(r.relative_residual, 1e-10);
}
