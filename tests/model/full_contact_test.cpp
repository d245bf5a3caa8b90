// The contact models as the real area approaches the nominal one (docs/theory/full-contact.md):
// the closed form of eq. 4.61 with eq. 5.16 per spot, its full-contact limit τ_s → c η2 / (2h),
// continuity and the thesis's trends from 1e3 to 1e8 Pa, and the validity fences.
#include "friction_law/model/contact_model.hpp"
#include "friction_law/model/surface_generation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace friction_law::model;
using std::numbers::pi;

namespace {

constexpr double e_star = 18e6; // E = 13.5 MPa, ν = 0.5

// 128 µm square, R_q = 0.75 µm (R_a ≈ 0.6 µm), exponential ACF with β = 4 Δx: the sweep's family.
HeightMap forming_surface() { return generate_exponential_surface({128, 128, 1e-6, 1e-6, 0.75e-6, 4e-6, 4e-6, 11}); }

ContactInputs elastic_at_pressure(const HeightMap& m, double p) {
  ContactInputs in;
  in.total_load = p * m.length_x() * m.length_y();
  in.spots.periodic = true;
  in.friction.material = ViscoelasticMaterial::elastic(0.5 * e_star);
  in.friction.curve_points = 0;
  return in;
}

// F_s of one spot from its contact radius at sliding, a(t_s): eq. 4.61 gives
// t_s = η2 (3π a φ (2 − ν)/(16 h) − 1/g3) and eq. 5.16 F_s = 8 c t_s a / (3 φ (2 − ν)).
double closed_form_force(double a, double phi, const MultiAsperityFrictionInputs& in) {
  const double nu = in.poisson_ratio, h = in.layer.thickness, g3 = in.layer.shear_modulus, eta2 = in.layer.viscosity;
  const double a_star = 16.0 * h / (3.0 * pi * phi * (2.0 - nu) * g3);
  return in.displacement_rate * eta2 * pi * a * a / (2.0 * h) * (1.0 - a_star / a);
}

std::vector<double> pressures() { // 1e3 to 1e8 Pa, half a decade apart
  std::vector<double> p;
  for (int k = 0; k <= 10; ++k) p.push_back(1e3 * std::pow(10.0, 0.5 * k));
  return p;
}

} // namespace

// The identity behind the full-contact limit, for a creeping (SLS) spot as well as an elastic one.
TEST(FullContact, SpotForceFollowsTheClosedFormOfEq461And516) {
  MultiAsperityFrictionInputs in;
  for (const auto& material : {ViscoelasticMaterial::elastic(9e6), in.material}) {
    in.material = material;
    for (double radius : {2e-6, 2e-5, 2e-3})
      for (double load : {1e-4, 1e-2}) {
        const SpotFriction s = spot_friction({radius, load, 1.0}, in);
        ASSERT_FALSE(s.sliding_at_start);
        const double phi = material.creep_compliance(s.t_max);
        EXPECT_NEAR(s.static_friction_force / closed_form_force(s.contact_radius, phi, in), 1.0, 1e-6)
            << "R " << radius << " F_n " << load;
      }
  }
}

// Full contact: one spot over the whole map, τ_s = F_s / A_n → (c η2 / (2h)) (1 − a*/a) with
// a = √(A_n/π); the load no longer enters.
TEST(FullContact, BemShearStrengthReachesTheLayerLimit) {
  const HeightMap m = forming_surface();
  const double area = m.length_x() * m.length_y();
  const ContactInputs in = elastic_at_pressure(m, 1e8);
  const ContactResult r = solve_contact(ContactModelKind::bem, m, in);
  ASSERT_GT(r.area_fraction, 0.999);
  const double expected = closed_form_force(std::sqrt(area / pi), 2.0 / e_star, in.friction) / area;
  EXPECT_NEAR(r.friction.static_friction_force / area / expected, 1.0, 2e-3);
  EXPECT_NEAR(expected,
              in.friction.displacement_rate * in.friction.layer.viscosity / (2.0 * in.friction.layer.thickness),
              1e-3 * expected);
  EXPECT_TRUE(r.validity.friction_force);
  EXPECT_FALSE(r.validity.limiting_displacement); // δ_l = c t_s of a map-sized spot
}

// From 1e3 to 1e8 Pa the BEM model gives finite, continuous F_s: it never falls as p_n rises and
// never jumps by more than the pressure step, and μ_s falls with p_n (thesis §7.1: F_s grows
// slower than p_n, eq. 7.1 exponent 0.71 < 1).
TEST(FullContact, BemFrictionIsContinuousAndFollowsTheTrendsTo1e8Pa) {
  const HeightMap m = forming_surface();
  double previous_force = 0.0, previous_mu = INFINITY;
  for (double p : pressures()) {
    const ContactResult r = solve_contact(ContactModelKind::bem, m, elastic_at_pressure(m, p));
    const double f = r.friction.static_friction_force, mu = r.friction.static_friction_coefficient;
    ASSERT_TRUE(std::isfinite(f) && std::isfinite(mu) && std::isfinite(r.friction.limiting_displacement)) << p;
    EXPECT_TRUE(r.validity.friction_force) << p;
    if (previous_force > 0.0) {
      EXPECT_GE(f, previous_force) << "p_n " << p;
      EXPECT_LE(f / previous_force, std::sqrt(10.0) * 1.001) << "p_n " << p;
      if (p >= 1e5) {
        EXPECT_LT(mu, previous_mu) << "p_n " << p;
      }
    }
    previous_force = f, previous_mu = mu;
  }
}

// A creeping (SLS) bulk: the spots would grow beyond A_n by t_s; they share it instead, and F_s
// stays valid, continuous and rising up to full contact, where τ_s → c η2 / (2h) again.
TEST(FullContact, CreepingSpotsShareTheNominalAreaInFullContact) {
  const HeightMap m = forming_surface();
  const double area = m.length_x() * m.length_y();
  double previous = 0.0;
  bool capped = false;
  for (double p : {1e6, 3e6, 1e7, 3e7, 1e8}) {
    ContactInputs in = elastic_at_pressure(m, p);
    in.friction.material = ViscoelasticMaterial::standard_linear_solid(9e6, 1e8, 1e9); // Table 7.1, E = 13.5 MPa
    const ContactResult r = solve_contact(ContactModelKind::bem, m, in);
    EXPECT_TRUE(r.validity.friction_force) << p;
    EXPECT_LE(r.validity.sliding_area_fraction, 1.0) << p;
    EXPECT_GT(r.friction.static_friction_force, previous) << p;
    previous = r.friction.static_friction_force;
    capped = capped || r.validity.creep_area_cap < 1.0;
    if (p == 1e8) {
      const double limit =
          in.friction.displacement_rate * in.friction.layer.viscosity / (2.0 * in.friction.layer.thickness);
      EXPECT_NEAR(r.friction.static_friction_force / area / limit, 1.0, 2e-3);
      EXPECT_LT(r.validity.creep_area_cap, 1.0);
    }
  }
  EXPECT_TRUE(capped);
}

// δ_l is fenced once a spot spans a fifth of the map, and only then.
TEST(FullContact, BemLimitingDisplacementIsFencedWhenASpotSpansTheMap) {
  const HeightMap m = forming_surface();
  const ContactResult low = solve_contact(ContactModelKind::bem, m, elastic_at_pressure(m, 1e5));
  const ContactResult high = solve_contact(ContactModelKind::bem, m, elastic_at_pressure(m, 1e7));
  EXPECT_TRUE(low.validity.valid());
  EXPECT_LT(low.validity.largest_spot_fraction, spanning_spot_fraction);
  EXPECT_GT(high.validity.largest_spot_fraction, spanning_spot_fraction);
  EXPECT_FALSE(high.validity.limiting_displacement);
  EXPECT_FALSE(high.validity.limits.empty());
}

// The deterministic model's real area is half its overlap area (Hertz: a² = R d, overlap radius²
// = 2 R d), so A_r/A_n stops at 1/2; past its load maximum one percolated spot carries any load
// and F_s no longer changes with p_n. Both are fenced.
TEST(FullContact, DeterministicPercolatedSpotIsFenced) {
  const HeightMap m = forming_surface();
  const ContactResult low = solve_contact(ContactModelKind::deterministic, m, elastic_at_pressure(m, 1e4));
  EXPECT_TRUE(low.validity.valid());
  const ContactResult a = solve_contact(ContactModelKind::deterministic, m, elastic_at_pressure(m, 1e7));
  const ContactResult b = solve_contact(ContactModelKind::deterministic, m, elastic_at_pressure(m, 1e8));
  EXPECT_LE(a.area_fraction, 0.5 + 1e-9);
  EXPECT_NEAR(b.friction.static_friction_force / a.friction.static_friction_force, 1.0, 1e-6);
  for (const auto* r : {&a, &b}) {
    EXPECT_FALSE(r->validity.friction_force);
    EXPECT_FALSE(r->validity.limiting_displacement);
  }
}

// Greenwood–Williamson summits do not interact: their areas can add up beyond A_n, where the
// model stops being valid.
TEST(FullContact, StatisticalAreaBeyondTheNominalIsFenced) {
  const HeightMap m = forming_surface();
  const ContactResult low = solve_contact(ContactModelKind::statistical, m, elastic_at_pressure(m, 1e5));
  const ContactResult high = solve_contact(ContactModelKind::statistical, m, elastic_at_pressure(m, 1e8));
  EXPECT_TRUE(low.validity.valid());
  EXPECT_GT(high.validity.sliding_area_fraction, 1.0);
  EXPECT_FALSE(high.validity.friction_force);
  EXPECT_FALSE(high.validity.limiting_displacement);
}

TEST(ContactValidity, FencesAtTheStatedLimits) {
  EXPECT_TRUE(assess_validity({1.0, 1.0, 0.2, false}).valid());
  const auto overfull = assess_validity({1.0, 1.01, 0.1, false});
  EXPECT_FALSE(overfull.friction_force);
  EXPECT_FALSE(overfull.limiting_displacement);
  const auto spanning = assess_validity({1.0, 0.5, 0.21, false});
  EXPECT_TRUE(spanning.friction_force);
  EXPECT_FALSE(spanning.limiting_displacement);
  EXPECT_FALSE(assess_validity({1.0, 0.1, 0.0, true}).friction_force);
  EXPECT_EQ(spanning.limits.size(), 1u);
}
