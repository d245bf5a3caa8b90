#include "friction_law/model/elastic_contact.hpp"

#include "friction_law/model/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace friction_law::model;
using std::numbers::pi;

TEST(Hertz, ApproachIsRadiusSquaredOverR) {
  for (double f : {1e-9, 1e-3, 1.0, 1e3}) {
    const auto c = hertz_contact(2e-3, f, 1.3e8);
    EXPECT_NEAR(c.approach, c.contact_radius * c.contact_radius / 2e-3, 1e-14 * c.approach);
    EXPECT_NEAR(c.contact_radius, std::cbrt(3.0 * f * 2e-3 / (4.0 * 1.3e8)), 1e-15);
  }
}

TEST(Hertz, PressureIntegratesToLoad) {
  const double f = 0.7;
  const auto c = hertz_contact(1e-3, f, 2e8);
  const int n = 20000;
  double load = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * c.contact_radius / n;
    load += 2.0 * pi * r * hertz_pressure(c, f, r) * c.contact_radius / n;
  }
  EXPECT_NEAR(load, f, 1e-4 * f);
  EXPECT_NEAR(hertz_pressure(c, f, 0.0), c.peak_pressure, 1e-9 * c.peak_pressure);
}

TEST(Jkr, TendsToHertzAsWorkOfAdhesionVanishes) {
  const double r = 5e-5, f = 1e-4, e = 1.33e8;
  const auto hertz = hertz_contact(r, f, e);
  double previous = INFINITY;
  for (double w : {1e-1, 1e-3, 1e-5, 1e-7, 0.0}) {
    const auto jkr = jkr_contact(r, f, e, w);
    const double excess = jkr.contact_radius - hertz.contact_radius;
    EXPECT_GE(excess, 0.0);
    EXPECT_LT(excess, previous); // the excess over Hertz shrinks with W12
    previous = excess;
  }
  const auto jkr0 = jkr_contact(r, f, e, 0.0);
  EXPECT_DOUBLE_EQ(jkr0.contact_radius, hertz.contact_radius);
  EXPECT_NEAR(jkr0.approach, hertz.approach, 1e-12 * hertz.approach);
  EXPECT_NEAR(jkr0.compressive_radius, hertz.contact_radius, 1e-15);
}

TEST(Jkr, PullOffIsOneAndAHalfPiWR) {
  const double r = 1e-4, w = 0.07, e = 1e8;
  const double pull_off = jkr_pull_off_force(r, w);
  EXPECT_DOUBLE_EQ(pull_off, 1.5 * pi * w * r);
  EXPECT_DOUBLE_EQ(dmt_pull_off_force(r, w), 2.0 * pi * w * r);
  // At F_n = −1.5 π W R the square root of eq. 4.6 vanishes: the last equilibrium under load control.
  const auto at_pull_off = jkr_contact(r, -pull_off, e, w);
  EXPECT_NEAR(at_pull_off.apparent_load, pull_off, 1e-12 * pull_off);
  EXPECT_GT(at_pull_off.contact_radius, 0.0);
  EXPECT_THROW(jkr_contact(r, -1.01 * pull_off, e, w), friction_law::InputError);
}

TEST(Jkr, CompressiveRadiusIsWherePressureChangesSign) {
  const double r = 5e-5, f = 1e-5, e = 1.33e8, w = 0.071;
  const auto c = jkr_contact(r, f, e, w);
  EXPECT_LT(c.compressive_radius, c.contact_radius);
  EXPECT_GT(jkr_pressure(c, f, 0.99 * c.compressive_radius), 0.0);
  EXPECT_LT(jkr_pressure(c, f, 1.01 * c.compressive_radius), 0.0);
}

TEST(Hertz, RejectsInvalidInput) {
  EXPECT_THROW(hertz_contact(0.0, 1.0, 1e8), friction_law::InputError);
  EXPECT_THROW(hertz_contact(1e-3, -1.0, 1e8), friction_law::InputError);
  EXPECT_THROW(hertz_contact(1e-3, 1.0, std::nan("")), friction_law::InputError);
}
