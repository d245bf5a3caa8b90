// Spots of a pressure field (the BEM route, Fig. 5.19): load, area and the Hertz radius
// R = 8 a³ / (3 F φ) of each connected region with p > 0.
#include "friction_law/model/input_error.hpp"
#include "friction_law/model/pressure_spots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace friction_law::model;

namespace {

// Hertz pressure p0 sqrt(1 − r²/a²) of a sphere of radius r_sphere under load f, centred at (x0, y0).
void add_hertz(std::vector<double>& p, std::size_t n, double dx, double x0, double y0, double r_sphere, double f,
               double phi) {
  const double a = std::cbrt(3.0 * r_sphere * f * phi / 8.0), p0 = 1.5 * f / (std::numbers::pi * a * a);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      const double x = static_cast<double>(i) * dx - x0, y = static_cast<double>(j) * dx - y0;
      const double s = 1.0 - (x * x + y * y) / (a * a);
      if (s > 0.0) p[j * n + i] += p0 * std::sqrt(s);
    }
}

} // namespace

TEST(PressureSpots, HertzianSpotsGiveBackTheirLoadAndRadius) {
  const std::size_t n = 256;
  const double dx = 0.25e-6, phi = 1.0 / 6.4e7;
  std::vector<double> p(n * n, 0.0);
  add_hertz(p, n, dx, 16e-6, 32e-6, 1e-3, 2e-4, phi); // a ≈ 10.5 µm, 42 cells
  add_hertz(p, n, dx, 46e-6, 32e-6, 3e-4, 1e-4, phi); // a ≈ 5.6 µm
  const PressureSpots s = spots_from_pressure({n, n, dx, dx, p}, phi);
  ASSERT_EQ(s.spots.size(), 2u);
  const double expected_r[] = {1e-3, 3e-4}, expected_f[] = {2e-4, 1e-4};
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_NEAR(s.spots[k].load / expected_f[k], 1.0, 0.01) << k;
    EXPECT_NEAR(s.spots[k].equivalent_radius / expected_r[k], 1.0, 0.05) << k;
  }
  EXPECT_NEAR(s.spots[0].moments.centroid_x, 16e-6, 0.1 * dx);
  EXPECT_EQ(s.labels[0], -1);
  EXPECT_THROW(spots_from_pressure({n, n, dx, dx, p}, 0.0), friction_law::InputError);
}
