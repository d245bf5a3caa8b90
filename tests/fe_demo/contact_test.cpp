// fe_demo/contact, the pieces under the kernels: dual numbers, the rigid tool surfaces, the
// friction update through the C API and the loading of law files with and without their
// limiting displacement.
#include "contact_support.hpp"

#include "fe_demo/contact/dual.hpp"
#include "fe_demo/contact/friction.hpp"
#include "fe_demo/contact/law_loader.hpp"
#include "fe_demo/contact/rigid_surface.hpp"
#include "fe_demo/contact/vec2.hpp"
#include "friction_law/errors/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>

#include <unistd.h>

namespace fc = fe_demo::contact;
using fc::Dual;
using fc::Vec2;
using namespace contact_test;

namespace {

using D2 = Dual<2>;

void expect_same(const D2& a, const D2& b, double tol = 1e-15) {
  EXPECT_NEAR(a.value, b.value, tol * std::max(1.0, std::abs(b.value)));
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(a.grad[i], b.grad[i], tol * std::max(1.0, std::abs(b.grad[i])));
}

// ---- dual numbers ----

TEST(FeContactDual, ArithmeticIdentities) {
  const D2 a = D2::variable(1.7, 0), b = D2::variable(-0.4, 1);
  expect_same((a + b) - b, a);
  expect_same(a * b / b, a);
  expect_same(-(-a), a);
  expect_same(a - a, D2::constant(0.0));
  expect_same(a / a, D2::constant(1.0));
  expect_same(2.0 * a - a * 2.0, D2::constant(0.0));
  expect_same((a + 3.0) - 3.0, a);
  expect_same(3.0 - (3.0 - a), a);
  expect_same(1.0 / (1.0 / a), a);
  expect_same(a * (b + 1.0), a * b + a);
}

TEST(FeContactDual, ProductAndQuotientRules) {
  const D2 a = D2::variable(1.7, 0), b = D2::variable(-0.4, 1);
  const D2 ab = a * b;
  EXPECT_DOUBLE_EQ(ab.grad[0], -0.4);
  EXPECT_DOUBLE_EQ(ab.grad[1], 1.7);
  const D2 q = a / b; // d/da = 1/b, d/db = -a/b^2
  EXPECT_DOUBLE_EQ(q.value, 1.7 / -0.4);
  EXPECT_NEAR(q.grad[0], 1.0 / -0.4, 1e-15);
  EXPECT_NEAR(q.grad[1], -1.7 / (0.4 * 0.4), 1e-14);
  const D2 r = 2.0 / a; // d/da = -2/a^2
  EXPECT_NEAR(r.grad[0], -2.0 / (1.7 * 1.7), 1e-15);
  EXPECT_EQ(r.grad[1], 0.0);
}

TEST(FeContactDual, SqrtDerivative) {
  const D2 x = D2::variable(2.25, 0);
  const D2 s = sqrt(x);
  EXPECT_DOUBLE_EQ(s.value, 1.5);
  EXPECT_DOUBLE_EQ(s.grad[0], 1.0 / 3.0); // 1/(2 sqrt x)
  expect_same(s * s, x);
  // sqrt(a^2 + b^2) is the norm: its gradient is the unit vector.
  const D2 a = D2::variable(3.0, 0), b = D2::variable(-4.0, 1);
  const D2 n = sqrt(a * a + b * b);
  EXPECT_DOUBLE_EQ(n.value, 5.0);
  EXPECT_DOUBLE_EQ(n.grad[0], 0.6);
  EXPECT_DOUBLE_EQ(n.grad[1], -0.8);
}

TEST(FeContactDual, CompositeMatchesCentralDifferences) {
  auto f = [](auto x, auto y) {
    using std::sqrt;
    return sqrt(x * x + y * y) / (1.0 + x * y) - 3.0 / x;
  };
  const double x0 = 0.7, y0 = 1.3, h = 1e-6;
  const D2 v = f(D2::variable(x0, 0), D2::variable(y0, 1));
  EXPECT_DOUBLE_EQ(v.value, f(x0, y0));
  EXPECT_NEAR(v.grad[0], (f(x0 + h, y0) - f(x0 - h, y0)) / (2 * h), 1e-8);
  EXPECT_NEAR(v.grad[1], (f(x0, y0 + h) - f(x0, y0 - h)) / (2 * h), 1e-8);
}

TEST(FeContactDual, ComparisonsUseTheValueOnly) {
  const D2 a = D2::variable(1.0, 0), b{1.0, {5.0, -2.0}}, c = D2::constant(2.0);
  EXPECT_TRUE(a == b);
  EXPECT_TRUE(a <= b && a >= b);
  EXPECT_TRUE(a < c && c > a && !(c < a));
  EXPECT_TRUE(a < 1.5 && a > 0.5 && a <= 1.0 && a == 1.0);
  EXPECT_TRUE(0.5 < a && 1.5 > a);
  const D2 nan = D2::constant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(nan <= 0.0 || nan > 0.0); // unordered, as for doubles
  EXPECT_FALSE(fc::all_finite(nan));
  EXPECT_TRUE(fc::all_finite(a));
}

// ---- rigid surfaces ----

using V2 = Vec2<D2>;
V2 dual_point(double x, double y) { return {D2::variable(x, 0), D2::variable(y, 1)}; }

// A signed distance has |grad g| = 1 and grad g = n; the tangent is n turned clockwise.
template <class Surface> void expect_distance_function(const Surface& s, double x, double y) {
  const fc::SurfacePoint<D2> p = fc::closest_point(s, dual_point(x, y));
  EXPECT_NEAR(p.gap.grad[0], p.normal.x.value, 1e-12);
  EXPECT_NEAR(p.gap.grad[1], p.normal.y.value, 1e-12);
  EXPECT_NEAR(p.normal.x.value * p.normal.x.value + p.normal.y.value * p.normal.y.value, 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(p.tangent.x.value, p.normal.y.value);
  EXPECT_DOUBLE_EQ(p.tangent.y.value, -p.normal.x.value);
}

const fc::PunchSurface punch{5e-3, 0.01}; // R = 5 mm, tip at y = 10 mm, centre (0, 15 mm)

TEST(FeContactSurface, PunchBelowTheNose) {
  // Straight under the tip, 1 mm below: on the axis the normal points down.
  const auto under = fc::closest_point(punch, Vec2<double>{0.0, 0.009});
  EXPECT_NEAR(under.gap, 1e-3, 1e-15);
  EXPECT_DOUBLE_EQ(under.normal.x, 0.0);
  EXPECT_DOUBLE_EQ(under.normal.y, -1.0);
  EXPECT_DOUBLE_EQ(under.tangent.x, -1.0);
  // 0.2 mm inside the nose at 40 degrees from the tip.
  const double a = 40.0 * std::numbers::pi / 180.0, r = 4.8e-3;
  const auto inside = fc::closest_point(punch, Vec2<double>{r * std::sin(a), 0.015 - r * std::cos(a)});
  EXPECT_NEAR(inside.gap, -2e-4, 1e-15);
  EXPECT_NEAR(inside.normal.x, std::sin(a), 1e-14);
  EXPECT_NEAR(inside.normal.y, -std::cos(a), 1e-14);
  expect_distance_function(punch, r * std::sin(a), 0.015 - r * std::cos(a));
}

TEST(FeContactSurface, PunchBesideTheFlank) {
  const auto beside = fc::closest_point(punch, Vec2<double>{7e-3, 0.019});
  EXPECT_DOUBLE_EQ(beside.gap, 2e-3);
  EXPECT_DOUBLE_EQ(beside.normal.x, 1.0);
  EXPECT_DOUBLE_EQ(beside.normal.y, 0.0);
  EXPECT_DOUBLE_EQ(beside.tangent.y, -1.0); // t = (n_y, -n_x): down the flank
  const auto into = fc::closest_point(punch, Vec2<double>{4.9e-3, 0.03});
  EXPECT_NEAR(into.gap, -1e-4, 1e-17);
  expect_distance_function(punch, 4.9e-3, 0.03);
}

TEST(FeContactSurface, PunchIsContinuousAcrossTheSeam) {
  // y = centre_y: the flank side and the circle side give the same gap and normal.
  const double cy = punch.centre_y(), eps = 1e-12;
  for (const double x : {4.5e-3, 5e-3, 6e-3}) {
    const auto below = fc::closest_point(punch, Vec2<double>{x, cy - eps});
    const auto on = fc::closest_point(punch, Vec2<double>{x, cy});
    const auto above = fc::closest_point(punch, Vec2<double>{x, cy + eps});
    EXPECT_NEAR(on.gap, x - punch.nose_radius, 1e-18);
    EXPECT_NEAR(below.gap, above.gap, 1e-15);
    EXPECT_NEAR(below.normal.x, above.normal.x, 1e-9);
    EXPECT_NEAR(below.normal.y, above.normal.y, 1e-9);
    EXPECT_NEAR(on.normal.x, 1.0, 1e-15);
  }
}

TEST(FeContactSurface, CylinderAndPlane) {
  const fc::CylinderSurface roller{{0.02, -0.01}, 4e-3};
  const auto out = fc::closest_point(roller, Vec2<double>{0.02 + 3e-3, -0.01 + 4e-3});
  EXPECT_NEAR(out.gap, 1e-3, 1e-15); // |(3, 4)| mm = 5 mm
  EXPECT_NEAR(out.normal.x, 0.6, 1e-15);
  EXPECT_NEAR(out.normal.y, 0.8, 1e-15);
  expect_distance_function(roller, 0.021, -0.012);

  const fc::PlaneSurface die{-2e-3};
  const auto above = fc::closest_point(die, Vec2<double>{0.3, -1.5e-3});
  EXPECT_NEAR(above.gap, 5e-4, 1e-18);
  EXPECT_EQ(above.normal.x, 0.0);
  EXPECT_EQ(above.normal.y, 1.0);
  EXPECT_EQ(above.tangent.x, 1.0);
  EXPECT_EQ(above.tangent.y, 0.0);
  expect_distance_function(die, 0.3, -2.5e-3);
}

TEST(FeContactSurface, ACircleCentreHasNoNormal) {
  const fc::CylinderSurface roller{{0.02, -0.01}, 4e-3};
  EXPECT_THROW(fc::closest_point(roller, Vec2<double>{0.02, -0.01}), friction_law::NumericalError);
  EXPECT_THROW(fc::closest_point(punch, Vec2<double>{std::nan(""), 0.0}), friction_law::InputError);
  EXPECT_THROW(fc::closest_point(fc::PlaneSurface{0.0}, Vec2<double>{0.0, INFINITY}), friction_law::InputError);
  EXPECT_THROW(fc::closest_point(roller, Vec2<double>{1e308, 1e308}), friction_law::NumericalError);
  EXPECT_THROW(fc::validate(fc::PunchSurface{0.0, 0.0}), friction_law::InputError);
  EXPECT_THROW(fc::validate(fc::CylinderSurface{{0.0, std::nan("")}, 1.0}), friction_law::InputError);
}

// ---- laws through the C API ----

TEST(FeContactLaw, WithoutLimitingDisplacementTheLawHasNone) {
  friction_law_description d{};
  const fc::LawHandle with = fc::load_law(power_law_file, true);
  ASSERT_EQ(friction_law_describe(with.get(), &d), FRICTION_LAW_OK);
  EXPECT_EQ(d.has_limiting_displacement, 1);
  const fc::LawHandle without = fc::load_law(power_law_file, false);
  ASSERT_EQ(friction_law_describe(without.get(), &d), FRICTION_LAW_OK);
  EXPECT_EQ(d.has_limiting_displacement, 0);
  EXPECT_EQ(d.kind, FRICTION_LAW_KIND_POWER_LAW);
  // tau_s is untouched, delta_l is gone.
  const friction_law_evaluation a = evaluate(with.get(), 1e5), b = evaluate(without.get(), 1e5);
  EXPECT_EQ(a.tau_s, b.tau_s);
  EXPECT_GT(a.delta_l, 0.0);
  EXPECT_EQ(b.delta_l, 0.0);

  const fc::LawHandle coulomb = fc::load_law(coulomb_file, false);
  ASSERT_EQ(friction_law_describe(coulomb.get(), &d), FRICTION_LAW_OK);
  EXPECT_EQ(d.has_limiting_displacement, 0);
  EXPECT_EQ(d.kind, FRICTION_LAW_KIND_COULOMB);
}

TEST(FeContactLaw, AMissingFileIsNamed) {
  const std::string missing = "/nonexistent/contact/law.json";
  for (const bool with : {true, false}) {
    try {
      fc::load_law(missing, with);
      ADD_FAILURE() << "no exception";
    } catch (const fc::LawLoadError& e) {
      EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    }
  }
}

TEST(FeContactLaw, ABrokenFileIsNamedWithTheReason) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("fe_contact_broken_" + std::to_string(::getpid()) + ".json")).string();
  {
    std::ofstream out(path);
    out << R"({"schema": "static-friction-law", "version": 1, "kind": "coulomb", "mu_s": -1})";
  }
  for (const bool with : {true, false}) {
    try {
      fc::load_law(path, with);
      ADD_FAILURE() << "no exception";
    } catch (const fc::LawLoadError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("law file error"), std::string::npos) << e.what();
    }
  }
  { std::ofstream(path) << "{ not json"; }
  EXPECT_THROW(fc::load_law(path, false), fc::LawLoadError);
  std::remove(path.c_str());
}

// ---- the friction update ----

TEST(FeContactFriction, TractionHasTheSignOfTheSlipAndDissipates) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  const fc::FrictionSettings s = settings_for(law.get());
  const friction_law_slip_state start{};
  const double p = 2e5;
  for (const double slip : {1e-5, -1e-5}) {
    const fc::FrictionResponse r = fc::update_friction(s, p, slip, start);
    EXPECT_EQ(r.branch, FRICTION_LAW_BRANCH_SLIP);
    EXPECT_GT(r.traction * slip, 0.0); // tau along the slip: the slave is pushed back by -tau t
    EXPECT_GT(r.dissipation_increment, 0.0);
    EXPECT_NEAR(r.dissipation_increment, 0.3 * p * (std::abs(slip) - 1e-9), 1e-12 * 0.3 * p * std::abs(slip));
    EXPECT_EQ(r.state.sliding, 1);
  }
}

TEST(FeContactFriction, CoulombGrossSlip) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  const fc::FrictionSettings s = settings_for(law.get());
  for (const double p : {1e3, 3.7e5, 8e7}) { // inside and far above the box (extrapolate)
    const fc::FrictionResponse r = fc::update_friction(s, p, -2e-6, friction_law_slip_state{});
    EXPECT_NEAR(std::abs(r.traction) / p, 0.3, 0.3 * 1e-12);
    EXPECT_NEAR(r.dtraction_dpressure, -0.3, 1e-15); // d(mu p sign)/dp
    EXPECT_EQ(r.dtraction_dslip, 0.0);               // 1D radial return: flat
    EXPECT_DOUBLE_EQ(r.mu, 0.3);
  }
}

TEST(FeContactFriction, StickIsTheSpringOfTheLimitingDisplacement) {
  const double p = 1e5;
  const fc::LawHandle law = fc::load_law(power_law_file, true);
  const friction_law_evaluation e = evaluate(law.get(), p);
  ASSERT_GT(e.delta_l, 1e-8);
  const double slip = 0.25 * e.delta_l;
  const fc::FrictionResponse r = fc::update_friction(settings_for(law.get()), p, slip, friction_law_slip_state{});
  EXPECT_EQ(r.branch, FRICTION_LAW_BRANCH_STICK);
  EXPECT_NEAR(r.traction, e.tau_s / e.delta_l * slip, 1e-12 * r.traction);
  EXPECT_NEAR(r.dtraction_dslip, e.tau_s / e.delta_l, 1e-12 * r.dtraction_dslip);
  EXPECT_NEAR(r.mu, e.mu_s, 1e-15);
  EXPECT_EQ(r.dissipation_increment, 0.0);

  // Without delta_l the spring is that of delta_min.
  const fc::LawHandle bare = fc::load_law(power_law_file, false);
  const double delta_min = 2e-6;
  const fc::FrictionResponse b =
      fc::update_friction(settings_for(bare.get(), delta_min), p, 0.5e-6, friction_law_slip_state{});
  EXPECT_EQ(b.branch, FRICTION_LAW_BRANCH_STICK);
  EXPECT_NEAR(b.traction, e.tau_s / delta_min * 0.5e-6, 1e-12 * b.traction);
  // ... and the same slip slides with the law's own delta_l.
  EXPECT_EQ(fc::update_friction(settings_for(law.get()), p, 0.5e-6, friction_law_slip_state{}).branch,
            FRICTION_LAW_BRANCH_SLIP);
}

TEST(FeContactFriction, OpenAndFrictionless) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  friction_law_slip_state start{};
  start.elastic_slip[0] = 1e-9;
  start.accumulated_slip = 3e-6;
  const fc::FrictionResponse open = fc::update_friction(settings_for(law.get()), 0.0, 1e-6, start);
  EXPECT_EQ(open.branch, FRICTION_LAW_BRANCH_OPEN);
  EXPECT_EQ(open.traction, 0.0);
  EXPECT_EQ(open.state.elastic_slip[0], 0.0);

  const fc::FrictionSettings none{};
  const fc::FrictionResponse free = fc::update_friction(none, 1e5, -1e-6, start);
  EXPECT_EQ(free.traction, 0.0);
  EXPECT_EQ(free.dtraction_dpressure, 0.0);
  EXPECT_EQ(free.state.elastic_slip[0], 0.0);
  EXPECT_DOUBLE_EQ(free.state.accumulated_slip, 4e-6);
  EXPECT_EQ(free.dissipation_increment, 0.0);
}

TEST(FeContactFriction, RefusedUpdatesThrowWithTheStatusName) {
  const fc::LawHandle law = fc::load_law(power_law_file);
  fc::FrictionSettings s = settings_for(law.get());
  s.contact.policy = FRICTION_LAW_POLICY_ERROR;
  try {
    fc::update_friction(s, 1e8, 1e-7, friction_law_slip_state{}); // above the box
    ADD_FAILURE() << "no exception";
  } catch (const friction_law::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
  }
  s.contact.policy = FRICTION_LAW_POLICY_DEFAULT;
  s.contact.delta_min = -1.0;
  try {
    fc::update_friction(s, 1e5, 1e-7, friction_law_slip_state{});
    ADD_FAILURE() << "no exception";
  } catch (const friction_law::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(friction_law_status_name(FRICTION_LAW_INVALID_ARGUMENT)), std::string::npos)
        << e.what();
  }
  s.contact.delta_min = 1e-9;
  EXPECT_THROW(fc::update_friction(s, std::nan(""), 0.0, friction_law_slip_state{}), friction_law::InputError);
  EXPECT_THROW(fc::update_friction(s, 1e5, INFINITY, friction_law_slip_state{}), friction_law::InputError);
  friction_law_slip_state bad{};
  bad.accumulated_slip = -1.0;
  EXPECT_THROW(fc::update_friction(s, 1e5, 0.0, bad), friction_law::InputError);
}

} // namespace
