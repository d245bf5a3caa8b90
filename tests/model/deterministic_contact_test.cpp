// Deterministic contact without bulk deformation (thesis §5.2.1, app. A): spot detection and the
// equivalent asperities on constructed maps.
#include "friction_law/model/deterministic_contact.hpp"
#include "friction_law/model/input_error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace friction_law::model;
using friction_law::InputError;

namespace {

constexpr double phi = 1.0 / 6.4e7; // SLS instantaneous compliance [1/Pa]

// Elliptic paraboloid caps z = top − (x−x0)²/(2Rx) − (y−y0)²/(2Ry), the highest cap wins.
struct Cap {
  double x0, y0, rx, ry, top;
};
HeightMap caps(std::size_t n, double dx, std::initializer_list<Cap> list, double floor = -1.0) {
  HeightMap m(n, n, dx, dx);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      double z = floor;
      const double x = static_cast<double>(i) * dx, y = static_cast<double>(j) * dx;
      for (const auto& c : list)
        z = std::max(z, c.top - (x - c.x0) * (x - c.x0) / (2 * c.rx) - (y - c.y0) * (y - c.y0) / (2 * c.ry));
      m(i, j) = z;
    }
  return m;
}

// Separation from the mean plane that leaves the highest point δ above the flat.
double cut_below_top(const HeightMap& m, double delta) {
  const auto h = m.heights();
  return *std::max_element(h.begin(), h.end()) - mean_height(m) - delta;
}

} // namespace

TEST(DeterministicContact, SingleParaboloidHasItsOwnRadius) {
  const double r = 1e-3, dx = 1e-6, delta = 1.8e-6; // overlap radius sqrt(2 R δ) = 60 cells
  const HeightMap m = caps(201, dx, {{100e-6, 100e-6, r, r, 0.0}});
  const auto c = deterministic_contact_at_separation(m, cut_below_top(m, delta), phi);
  ASSERT_EQ(c.asperities.size(), 1u);
  const auto& e = c.asperities[0];
  EXPECT_NEAR(e.radius_x / r, 1.0, 0.01);
  EXPECT_NEAR(e.radius_y / r, 1.0, 0.01);
  EXPECT_NEAR(e.ellipticity, 1.0, 0.005);
  EXPECT_NEAR(e.indentation / delta, 1.0, 0.01);
  // Hertz under load control: F = (8/3) R^1/2 δ^3/2 / φ, a² = R δ, half the geometric overlap area.
  EXPECT_NEAR(e.load / (8.0 / 3.0 * std::sqrt(r) * std::pow(delta, 1.5) / phi), 1.0, 0.02);
  EXPECT_NEAR(e.contact_area / e.overlap_area, 0.5, 1e-12);
  EXPECT_NEAR(e.centroid_x, 100e-6, 0.05e-6);
  EXPECT_NEAR(e.height - c.separation, e.indentation, 1e-18);
  EXPECT_NEAR(e.peak_pressure, 1.5 * e.load / e.contact_area, 1e-9 * e.peak_pressure);
}

TEST(DeterministicContact, EllipticParaboloidGivesBothRadiiAndTheEllipticity) {
  const double rx = 2e-3, ry = 0.5e-3, dx = 1e-6, delta = 0.9e-6; // semi-axes 60 and 30 cells
  const HeightMap m = caps(201, dx, {{100e-6, 100e-6, rx, ry, 0.0}});
  const auto c = deterministic_contact_at_separation(m, cut_below_top(m, delta), phi);
  ASSERT_EQ(c.asperities.size(), 1u);
  const auto& e = c.asperities[0];
  EXPECT_NEAR(e.ellipticity, std::sqrt(ry / rx), 0.01); // λ = L_y/L_x = sqrt(R_y/R_x)
  EXPECT_NEAR(e.radius_x / rx, 1.0, 0.02);              // eq. A.1
  EXPECT_NEAR(e.radius_y / ry, 1.0, 0.02);              // eq. A.2
  EXPECT_NEAR(e.equivalent_radius / std::sqrt(rx * ry), 1.0, 0.02);
  EXPECT_NEAR(e.indentation / delta, 1.0, 0.02); // eq. A.3
}

TEST(DeterministicContact, TwoBumpsMergeIntoOneEquivalentAsperityAsTheFlatComesDown) {
  const double r = 1e-3, dx = 1e-6;
  // Two equal caps 80 µm apart: their overlaps touch when sqrt(2 R δ) = 40 µm, δ = 0.8 µm.
  const HeightMap m = caps(200, dx, {{60e-6, 100e-6, r, r, 0.0}, {140e-6, 100e-6, r, r, 0.0}});
  const auto before = deterministic_contact_at_separation(m, cut_below_top(m, 0.7e-6), phi);
  const auto after = deterministic_contact_at_separation(m, cut_below_top(m, 0.9e-6), phi);
  ASSERT_EQ(before.asperities.size(), 2u);
  ASSERT_EQ(after.asperities.size(), 1u);
  const auto& e = after.asperities[0];
  EXPECT_NEAR(e.centroid_x, 100e-6, 0.05e-6);
  EXPECT_GT(e.radius_x, 2.0 * r); // the merged spot is long along x ...
  EXPECT_LT(e.ellipticity, 0.8);  // ... and narrow along y
  // The load of an equivalent asperity goes as V/sqrt(A): merging loses load (1/sqrt 2 for two
  // equal circles), so the total load drops at the merge although the flat came down.
  const auto just_before = deterministic_contact_at_separation(m, cut_below_top(m, 0.79e-6), phi);
  const auto just_after = deterministic_contact_at_separation(m, cut_below_top(m, 0.81e-6), phi);
  ASSERT_EQ(just_before.asperities.size(), 2u);
  ASSERT_EQ(just_after.asperities.size(), 1u);
  EXPECT_NEAR(just_after.load / just_before.load, 1.0 / std::sqrt(2.0), 0.05);
}

TEST(DeterministicContact, LoadRisesAsTheFlatComesDownWhileNoSpotsMerge) {
  const HeightMap m = caps(161, 1e-6, {{80e-6, 80e-6, 1e-3, 1e-3, 0.0}});
  double previous = 0.0;
  for (double delta = 0.05e-6; delta < 2.5e-6; delta += 0.1e-6) {
    const auto c = deterministic_contact_at_separation(m, cut_below_top(m, delta), phi);
    EXPECT_GT(c.load, previous) << delta;
    previous = c.load;
  }
}

TEST(DeterministicContact, SeparationUnderLoadCarriesTheLoad) {
  const HeightMap m = caps(201, 1e-6, {{100e-6, 100e-6, 1e-3, 1e-3, 0.0}, {40e-6, 50e-6, 5e-4, 5e-4, -0.3e-6}});
  for (double load : {1e-5, 1e-4, 1e-3}) {
    const auto c = deterministic_contact_under_load(m, load, phi);
    EXPECT_NEAR(c.load / load, 1.0, 1e-8) << load;
    EXPECT_GT(c.iterations, 0);
    const auto again = deterministic_contact_at_separation(m, c.separation, phi);
    EXPECT_DOUBLE_EQ(again.load, c.load);
  }
  // More load, lower flat.
  EXPECT_LT(deterministic_contact_under_load(m, 1e-3, phi).separation,
            deterministic_contact_under_load(m, 1e-4, phi).separation);
}

TEST(DeterministicContact, PeriodicWrapJoinsASpotCutByTheEdges) {
  // A cap centred on the corner of the map: four pieces, or one spot when the map is periodic.
  const double n = 100, dx = 1e-6;
  HeightMap m(100, 100, dx, dx);
  for (std::size_t j = 0; j < 100; ++j)
    for (std::size_t i = 0; i < 100; ++i) {
      const double x = std::min<double>(i, n - i) * dx, y = std::min<double>(j, n - j) * dx;
      m(i, j) = -(x * x + y * y) / 2e-3;
    }
  const double d = cut_below_top(m, 0.4e-6);
  EXPECT_EQ(deterministic_contact_at_separation(m, d, phi).asperities.size(), 4u);
  const auto p = deterministic_contact_at_separation(m, d, phi, {Connectivity::four, true});
  ASSERT_EQ(p.asperities.size(), 1u);
  EXPECT_NEAR(p.asperities[0].equivalent_radius / 1e-3, 1.0, 0.05);
  EXPECT_FALSE(p.asperities[0].wraps);
}

TEST(ContactSpots, FourNeighboursKeepDiagonalCellsApartEightJoinThem) {
  // Two raised cells touching at a corner only.
  std::vector<double> z(16, 0.0);
  z[1 * 4 + 1] = 1.0, z[2 * 4 + 2] = 1.0;
  const SpotField f{4, 4, 1.0, 1.0, z};
  EXPECT_EQ(find_spots(f, 0.5).spots.size(), 2u);
  EXPECT_EQ(find_spots(f, 0.5, {Connectivity::eight, false}).spots.size(), 1u);
}

TEST(ContactSpots, AStripAcrossAPeriodicMapWraps) {
  std::vector<double> z(25, 0.0);
  for (std::size_t i = 0; i < 5; ++i) z[2 * 5 + i] = 1.0;
  const auto s = find_spots({5, 5, 1.0, 1.0, z}, 0.5, {Connectivity::four, true});
  ASSERT_EQ(s.spots.size(), 1u);
  EXPECT_TRUE(s.spots[0].wraps);
  EXPECT_FALSE(find_spots({5, 5, 1.0, 1.0, z}, 0.5).spots[0].wraps);
  EXPECT_EQ(s.labels[2 * 5 + 3], 0);
  EXPECT_EQ(s.labels[0], -1);
}

TEST(DeterministicContact, InvalidInputIsRejected) {
  const HeightMap m = caps(20, 1e-6, {{10e-6, 10e-6, 1e-3, 1e-3, 0.0}});
  EXPECT_THROW(deterministic_contact_under_load(m, 0.0, phi), InputError);
  EXPECT_THROW(deterministic_contact_under_load(m, 1e-3, -1.0), InputError);
  EXPECT_THROW(deterministic_contact_at_separation(m, NAN, phi), InputError);
  std::vector<double> z(3, 0.0);
  EXPECT_THROW(find_spots({2, 2, 1.0, 1.0, z}, 0.0), InputError);
}
