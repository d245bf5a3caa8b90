#include "friction_law/model/statistical_contact.hpp"

#include "friction_law/model/gw_integrals.hpp"
#include "friction_law/model/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace friction_law::model;
using std::numbers::pi;

namespace {
// Table 5.1 surface.
constexpr double beta = 343.4e-6, eta = 1.41e10, sigma = 0.016e-6, area = 6e-4;
const auto sls = ViscoelasticMaterial::standard_linear_solid(6.4e7, 2.3e8, 1.5e9);

StatisticalSurface wide_gaussian() { // truncated far out, to compare with the untruncated closed forms
  return {beta, eta, SummitHeights::gaussian(sigma, 12.0), area};
}
} // namespace

TEST(StatisticalContact, MatchesGreenwoodWilliamsonClosedForms) {
  const auto s = wide_gaussian();
  const double phi = sls.creep_compliance(2.0);
  for (double hbar : {-2.0, -0.5, 0.0, 0.7, 1.5, 3.0}) {
    const auto c = statistical_contact_at_separation(s, sls, 2.0, hbar * sigma);
    const double n = area * eta;
    EXPECT_NEAR(c.n_contacts, n * gw_integral(0.0, hbar), 1e-8 * n * gw_integral(0.0, hbar));
    const double ar = n * pi * beta * sigma * gw_integral(1.0, hbar);
    EXPECT_NEAR(c.real_area, ar, 1e-8 * ar);
    const double load = n * std::sqrt(beta) * std::pow(sigma, 1.5) * 8.0 / (3.0 * phi) * gw_integral(1.5, hbar);
    EXPECT_NEAR(c.load, load, 1e-8 * load) << "h = " << hbar;
  }
}

TEST(StatisticalContact, LoadSeparationIsMonotoneOverTheWholeRange) {
  const auto s = gaussian_surface(beta, eta, sigma, area);
  double previous = INFINITY;
  for (double hbar = -30.0; hbar < s.heights.highest() / sigma; hbar += 0.05) {
    const double load = statistical_contact_at_separation(s, sls, 2.0, hbar * sigma).load;
    EXPECT_LT(load, previous) << "h = " << hbar;
    previous = load;
  }
}

TEST(StatisticalContact, SeparationForLoadRoundTripsFromVanishingToCollapsingLoads) {
  const auto s = gaussian_surface(beta, eta, sigma, area);
  double previous_h = INFINITY;
  for (double load : {1e-9, 1e-6, 1e-3, 1.0, 20.0, 1e3, 1e4}) {
    const auto c = statistical_contact_under_load(s, sls, 2.0, load);
    EXPECT_NEAR(c.load, load, 1e-8 * load) << "F = " << load;
    EXPECT_LT(c.separation, previous_h);
    previous_h = c.separation;
    EXPECT_TRUE(std::isfinite(c.area_fraction));
  }
  // 1e4 N over 6 cm² pushes the flat below every summit: negative separation beyond the lowest summit.
  EXPECT_LT(statistical_contact_under_load(s, sls, 2.0, 1e4).separation, s.heights.lowest());
}

TEST(StatisticalContact, AreaFractionProportionalToNominalPressureAtLowLoad) {
  // GW at large separation: A_r ∝ F (F_1/F_3/2 varies slowly); check the ratio drifts only a little
  // per decade, and grows more slowly than the load.
  const auto s = wide_gaussian();
  const auto low = statistical_contact_under_load(s, sls, 2.0, 1e-3);
  const auto high = statistical_contact_under_load(s, sls, 2.0, 1e-2);
  const double ratio = (high.area_fraction / 1e-2) / (low.area_fraction / 1e-3);
  EXPECT_GT(ratio, 0.8);
  EXPECT_LT(ratio, 1.0);
}

TEST(StatisticalContact, SmoothSurfaceHasLargerAreaFractionFig51) {
  const auto rough = gaussian_surface(0.6e-6, 4e10, 1.9e-6, area);
  const auto smooth = gaussian_surface(343.4e-6, 1.4e10, 0.016e-6, area);
  for (double p : {1e4, 1e5, 1e6}) {
    const double load = p * area;
    EXPECT_GT(statistical_contact_under_load(smooth, sls, 2.0, load).area_fraction,
              statistical_contact_under_load(rough, sls, 2.0, load).area_fraction);
  }
}

TEST(StatisticalContact, CreepEnlargesTheRealAreaAtFixedLoad) {
  const auto s = gaussian_surface(beta, eta, sigma, area);
  EXPECT_GT(statistical_contact_under_load(s, sls, 10.0, 10.0).real_area,
            statistical_contact_under_load(s, sls, 2.0, 10.0).real_area);
}

TEST(StatisticalContact, EmpiricalHeightsOfAGaussianSampleAgreeWithTheGaussianModel) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> heights(200000);
  for (double& z : heights) z = normal(rng);
  const StatisticalSurface empirical{beta, eta, SummitHeights::empirical(heights), area};
  const auto gauss = wide_gaussian();
  const auto a = statistical_contact_under_load(empirical, sls, 2.0, 10.0);
  const auto b = statistical_contact_under_load(gauss, sls, 2.0, 10.0);
  EXPECT_NEAR(a.real_area, b.real_area, 0.02 * b.real_area);
  EXPECT_NEAR(a.separation, b.separation, 0.02 * sigma);
}

TEST(StatisticalContact, ExtremeSummitHeightDeviationsStayFinite) {
  for (double s_sigma : {1e-9, 1e-8, 1e-7, 1e-6, 1e-5}) {
    const auto s = gaussian_surface(beta, eta, s_sigma, area);
    for (double load : {1e-9, 1.0, 1e4}) {
      const auto c = statistical_contact_under_load(s, sls, 2.0, load);
      EXPECT_TRUE(std::isfinite(c.separation) && std::isfinite(c.real_area)) << s_sigma << " " << load;
      EXPECT_NEAR(c.load, load, 1e-8 * load);
    }
  }
}

TEST(StatisticalContact, RejectsInvalidSurfaces) {
  EXPECT_THROW(gaussian_surface(-1.0, eta, sigma, area), friction_law::InputError);
  EXPECT_THROW(gaussian_surface(beta, eta, 0.0, area), friction_law::InputError);
  EXPECT_THROW(statistical_contact_under_load(gaussian_surface(beta, eta, sigma, area), sls, 2.0, -1.0),
               friction_law::InputError);
}
