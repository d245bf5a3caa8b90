#include "friction_law/model/viscoelastic_contact.hpp"

#include "friction_law/model/elastic_contact.hpp"
#include "friction_law/model/viscoelastic_adhesion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace friction_law::model;
using std::numbers::pi;

namespace {
const auto sls = ViscoelasticMaterial::standard_linear_solid(6.4e7, 2.3e8, 1.5e9);
}

TEST(ViscoelasticContact, NoCreepGivesHertzWithReducedModulusTwoOverPhi) {
  const auto elastic = ViscoelasticMaterial::elastic(6.4e7);
  const double r = 2e-3, f = 1.0;
  const auto hertz = hertz_contact(r, f, 2.0 * 6.4e7); // E* = 2/φ
  for (double t : {0.0, 1.0, 100.0}) {
    const auto c = viscoelastic_contact_under_load(r, {f, 0.0}, elastic, t);
    EXPECT_NEAR(c.contact_radius, hertz.contact_radius, 1e-14);
    EXPECT_NEAR(c.peak_pressure, hertz.peak_pressure, 1e-8 * hertz.peak_pressure);
  }
}

TEST(ViscoelasticContact, ContactGrowsByCreepUnderStepLoad) {
  const double r = 5e-5, f = 1e-5;
  double previous = 0.0;
  for (double t : {0.0, 1.0, 5.0, 20.0, 100.0}) {
    const auto c = viscoelastic_contact_under_load(r, {f, 0.0}, sls, t);
    EXPECT_GT(c.contact_radius, previous);
    previous = c.contact_radius;
  }
  const auto late = viscoelastic_contact_under_load(r, {f, 0.0}, sls, 1e4);
  EXPECT_NEAR(late.contact_radius, std::cbrt(3.0 * r * f * sls.relaxed_compliance() / 8.0), 1e-15);
}

TEST(ViscoelasticContact, PeakPressureMatchesLoadOverArea) {
  const auto c = viscoelastic_contact_under_load(2e-3, {1.0, 0.0}, sls, 10.0);
  EXPECT_NEAR(c.peak_pressure, 3.0 * 1.0 / (2.0 * pi * c.contact_radius * c.contact_radius), 1e-6 * c.peak_pressure);
}

TEST(ViscoelasticContact, DisplacementControlRelaxesTheLoad) {
  const double r = 2e-3, delta = 1e-6;
  const auto c0 = viscoelastic_contact_under_displacement(r, delta, sls, 0.0);
  const auto c1 = viscoelastic_contact_under_displacement(r, delta, sls, 50.0);
  EXPECT_DOUBLE_EQ(c0.contact_radius, std::sqrt(r * delta));
  EXPECT_DOUBLE_EQ(c0.contact_radius, c1.contact_radius);
  EXPECT_GT(c0.normal_load, c1.normal_load);
  EXPECT_NEAR(c0.normal_load, 8.0 / (3.0 * r) * 6.4e7 * std::pow(c0.contact_radius, 3), 1e-9 * c0.normal_load);
}

TEST(RampedLoad, ShortRampTendsToStep) {
  for (double t : {0.0, 2.0, 30.0}) {
    EXPECT_NEAR(effective_compliance(sls, 1e-9, t), sls.creep_compliance(t), 1e-9 * sls.creep_compliance(t));
  }
}

TEST(RampedLoad, EffectiveComplianceEqualsHereditaryIntegralNumerically) {
  const double tr = 8.0, t = 3.0;
  const int n = 100000;
  double integral = 0.0; // (1/t_r) ∫_0^{t_r} φ(t + t_r − t') dt', midpoint rule
  for (int i = 0; i < n; ++i) integral += sls.creep_compliance(t + tr - (i + 0.5) * tr / n);
  integral /= n;
  EXPECT_NEAR(effective_compliance(sls, tr, t), integral, 1e-9 * integral);
}

TEST(RampedLoad, LoadedLongerThanStepAtTheSameHoldTimeMeansMoreCreep) {
  // Measured from the end of the ramp the material has been loaded for longer, so the contact is
  // larger than for a step applied at that moment, but smaller than a step applied at the ramp start.
  const double tr = 10.0, t = 2.0;
  const double phi = effective_compliance(sls, tr, t);
  EXPECT_GT(phi, sls.creep_compliance(t));
  EXPECT_LT(phi, sls.creep_compliance(t + tr));
}

TEST(ViscoelasticJkr, EquivalentHertzCarriesTheCompressiveLoad) {
  const double r = 5e-5, f = 1e-5, w = 0.071;
  const double phi = sls.creep_compliance(50.0);
  const auto c = viscoelastic_jkr_contact(r, f, phi, w, w);
  // Integrate the compressive part of p_1v (eq. B.11, compression positive) numerically.
  const double a = c.contact_radius;
  const int n = 200000;
  double load = 0.0;
  for (int i = 0; i < n; ++i) {
    const double rr = (i + 0.5) * c.compressive_radius / n;
    const double s = std::sqrt(a * a - rr * rr);
    const double p = 3.0 * c.apparent_load / (2.0 * pi * a * a * a) * s - (c.apparent_load - f) / (2.0 * pi * a) / s;
    load += 2.0 * pi * rr * p * c.compressive_radius / n;
  }
  EXPECT_NEAR(c.compressive_load, load, 1e-4 * load);
  // p_e of eq. 4.27 over a_cv carries the same load (definition of R_e, eq. 4.28).
  EXPECT_NEAR(2.0 * pi / 3.0 * c.peak_pressure * std::pow(c.compressive_radius, 2), c.compressive_load,
              1e-10 * c.compressive_load);
}

TEST(ViscoelasticJkr, ReducesToHertzWithoutAdhesion) {
  const double r = 5e-5, f = 1e-5, phi = sls.creep_compliance(1.0);
  const auto c = viscoelastic_jkr_contact(r, f, phi, 0.0, 0.0);
  EXPECT_NEAR(c.contact_radius, std::cbrt(3.0 * r * f * phi / 8.0), 1e-18);
  EXPECT_NEAR(c.compressive_radius, c.contact_radius, 1e-18);
  EXPECT_NEAR(c.equivalent_radius, r, 1e-9 * r);
  EXPECT_DOUBLE_EQ(c.apparent_load, f);
}

TEST(ViscoelasticJkr, LoadingWorkOfAdhesionIsReducedByKv) {
  const double kv = viscoelastic_adhesion_factor(sls);
  EXPECT_NEAR(kv, 1.0 + 6.4e7 / 2.3e8, 1e-12); // E0/E∞ for the SLS
  EXPECT_NEAR(loading_work_of_adhesion({0.071, -1.0}, sls), 0.071 / kv, 1e-15);
  EXPECT_DOUBLE_EQ(loading_work_of_adhesion({0.071, 0.34}, sls), 0.34);
}

TEST(ViscoelasticContact, PressureDistributionCarriesTheLoadEqB4) {
  const auto c = viscoelastic_contact_under_load(2e-3, {1.0, 0.0}, sls, 10.0);
  const int n = 20000;
  double load = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * c.contact_radius / n;
    load += 2.0 * pi * r * viscoelastic_pressure(c, r) * c.contact_radius / n;
  }
  EXPECT_NEAR(load, 1.0, 1e-4);
  EXPECT_DOUBLE_EQ(viscoelastic_pressure(c, 0.0), c.peak_pressure);
  EXPECT_EQ(viscoelastic_pressure(c, 1.01 * c.contact_radius), 0.0);
}
