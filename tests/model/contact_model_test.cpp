// One interface for the contact models (thesis ch. 5) on generated surfaces, and the orderings
// the thesis reports that need no bulk deformation (Fig. 5.16–5.22).
#include "friction_law/model/contact_model.hpp"
#include "friction_law/model/input_error.hpp"
#include "friction_law/model/surface_analysis.hpp"
#include "friction_law/model/surface_generation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace friction_law::model;
using friction_law::InputError;

namespace {

// 384 µm square, about the nominal area of Table 5.4 (1.5e-7 m²), exponential ACF.
HeightMap surface(double rq, std::uint64_t seed = 3) {
  return generate_exponential_surface({128, 128, 3e-6, 3e-6, rq, 15e-6, 15e-6, seed});
}

ContactInputs at_pressure(const HeightMap& m, double p) {
  ContactInputs in;
  in.total_load = p * m.length_x() * m.length_y();
  in.spots.periodic = true; // generated surfaces are periodic
  in.friction.curve_points = 0;
  return in;
}

} // namespace

TEST(ContactModel, NamesRoundTrip) {
  for (auto k : {ContactModelKind::statistical, ContactModelKind::deterministic, ContactModelKind::bem})
    EXPECT_EQ(contact_model_from_name(contact_model_name(k)), k);
  EXPECT_FALSE(contact_model_from_name("gw").has_value());
}

TEST(ContactModel, CommonOutputsAreConsistentForEveryModel) {
  const HeightMap m = surface(1.6e-8);
  const ContactInputs in = at_pressure(m, 1e4);
  for (auto k : {ContactModelKind::statistical, ContactModelKind::deterministic}) {
    const ContactResult r = solve_contact(k, m, in);
    EXPECT_EQ(r.model, k);
    EXPECT_NEAR(r.nominal_area, m.length_x() * m.length_y(), 1e-20);
    EXPECT_NEAR(r.nominal_pressure, 1e4, 1e-6);
    EXPECT_GT(r.n_spots, 10.0);
    EXPECT_NEAR(r.area_fraction, r.real_area / r.nominal_area, 1e-15);
    EXPECT_NEAR(r.mean_pressure, r.total_load / r.real_area, 1e-9 * r.mean_pressure);
    EXPECT_GT(r.peak_pressure, r.mean_pressure);
    EXPECT_GT(r.friction.static_friction_force, 0.0);
    EXPECT_NEAR(r.friction.static_friction_coefficient, r.friction.static_friction_force / r.total_load, 1e-6);
    EXPECT_NEAR(r.friction.total_normal_load / r.total_load, 1.0, 1e-6); // the spots carry the load
    EXPECT_TRUE(r.warnings.empty());
  }
}

TEST(ContactModel, StatisticalUsesTheSummitsOfTheMap) {
  const HeightMap m = surface(1.6e-8);
  ContactInputs in = at_pressure(m, 1e4);
  const SummitStatistics st = summit_statistics(m);
  const ContactResult g = solve_contact(ContactModelKind::statistical, m, in);
  EXPECT_DOUBLE_EQ(g.summit_radius, st.radius);
  EXPECT_DOUBLE_EQ(g.summit_density, st.density);
  EXPECT_DOUBLE_EQ(g.summit_sigma, st.sigma);
  // The per-summit table lists the map's summits above the flat: about the expected number.
  EXPECT_NEAR(static_cast<double>(g.spots.size()) / g.n_spots, 1.0, 0.3);
  for (const auto& sp : g.spots) EXPECT_DOUBLE_EQ(sp.friction.radius, st.radius);
  in.summit_heights = SummitHeightModel::empirical;
  const ContactResult e = solve_contact(ContactModelKind::statistical, m, in);
  EXPECT_NEAR(e.real_area / g.real_area, 1.0, 0.5); // same summits, measured instead of Gaussian heights
  in.nominal_area = 2.0 * m.length_x() * m.length_y();
  EXPECT_NEAR(solve_contact(ContactModelKind::statistical, m, in).nominal_pressure, in.total_load / *in.nominal_area,
              1e-9);
}

TEST(ContactModel, DeterministicReportsItsSpotsAndFields) {
  const HeightMap m = surface(1.6e-8);
  ContactInputs in = at_pressure(m, 3e3);
  in.keep_fields = true;
  const ContactResult r = solve_contact(ContactModelKind::deterministic, m, in);
  ASSERT_EQ(r.spots.size(), static_cast<std::size_t>(r.n_spots));
  double area = 0.0, load = 0.0;
  for (const auto& s : r.spots) area += s.contact_area, load += s.friction.normal_load;
  EXPECT_NEAR(area, r.real_area, 1e-12 * area);
  EXPECT_NEAR(load / r.total_load, 1.0, 1e-8);
  ASSERT_TRUE(r.spot_map && r.pressure_field);
  EXPECT_EQ(r.spot_map->size(), m.size());
  double highest_label = 0.0, highest_p = 0.0;
  for (double v : r.spot_map->heights()) highest_label = std::max(highest_label, v);
  for (double v : r.pressure_field->heights()) highest_p = std::max(highest_p, v);
  EXPECT_EQ(highest_label, r.n_spots);
  EXPECT_LE(highest_p, r.peak_pressure * (1 + 1e-12));
  EXPECT_GT(r.iterations, 0);
}

// Fig. 5.16/5.21: equivalent asperities give a larger static friction force than summits.
TEST(ContactModel, StatisticalGivesTheSmallestStaticFrictionAtLowLoads) {
  for (double rq : {1.6e-8, 8.5e-8}) {
    const HeightMap m = surface(rq);
    for (double p : {3e3, 1e4}) {
      const ContactInputs in = at_pressure(m, p);
      const double stat = solve_contact(ContactModelKind::statistical, m, in).friction.static_friction_force;
      const double det = solve_contact(ContactModelKind::deterministic, m, in).friction.static_friction_force;
      EXPECT_LT(stat, det) << "Rq = " << rq << ", p_n = " << p;
    }
  }
}

// End of §5.2.2: at the same nominal pressure the smoother surface has the larger μ_s.
TEST(ContactModel, SmootherSurfacesGiveLargerStaticFrictionCoefficients) {
  const HeightMap smooth = surface(1.6e-8), rough = surface(8.5e-8);
  for (auto k : {ContactModelKind::statistical, ContactModelKind::deterministic})
    for (double p : {3e3, 1e4}) {
      const double mu_smooth = solve_contact(k, smooth, at_pressure(smooth, p)).friction.static_friction_coefficient;
      const double mu_rough = solve_contact(k, rough, at_pressure(rough, p)).friction.static_friction_coefficient;
      EXPECT_GT(mu_smooth, mu_rough) << contact_model_name(k) << ", p_n = " << p;
    }
}

// Fig. 5.20: μ_s falls with load for summits and rises for equivalent asperities (smooth surface).
TEST(ContactModel, FrictionCoefficientTrendsWithLoadFollowFig520) {
  const HeightMap m = surface(1.6e-8);
  auto mu = [&](ContactModelKind k, double p) {
    return solve_contact(k, m, at_pressure(m, p)).friction.static_friction_coefficient;
  };
  EXPECT_GT(mu(ContactModelKind::statistical, 3e3), mu(ContactModelKind::statistical, 1e4));
  EXPECT_LT(mu(ContactModelKind::deterministic, 3e3), mu(ContactModelKind::deterministic, 1e4));
}

TEST(ContactModel, PercolatingEquivalentAsperitiesAreFlagged) {
  const HeightMap m = surface(1.6e-8);
  const ContactResult r = solve_contact(ContactModelKind::deterministic, m, at_pressure(m, 3e4));
  EXPECT_FALSE(r.warnings.empty());
}

TEST(ContactModel, InvalidInputIsRejected) {
  const HeightMap m = surface(1.6e-8);
  ContactInputs in = at_pressure(m, 1e4);
  in.total_load = 0.0;
  EXPECT_THROW(solve_contact(ContactModelKind::deterministic, m, in), InputError);
  in = at_pressure(m, 1e4);
  in.nominal_area = -1.0;
  EXPECT_THROW(solve_contact(ContactModelKind::statistical, m, in), InputError);
  in = at_pressure(m, 1e4);
  in.time = -1.0;
  EXPECT_THROW(solve_contact(ContactModelKind::deterministic, m, in), InputError);
  in = at_pressure(m, 1e4);
  in.friction.displacement_rate = -1.0;
  EXPECT_THROW(solve_contact(ContactModelKind::statistical, m, in), InputError);
}
