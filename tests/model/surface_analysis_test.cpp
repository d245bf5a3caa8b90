#include "friction_law/model/surface_analysis.hpp"

#include "friction_law/model/form_removal.hpp"
#include "friction_law/model/input_error.hpp"
#include "friction_law/model/random_surface_theory.hpp"
#include "friction_law/model/surface_generation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace friction_law::model;
using std::numbers::pi;

namespace {

// z = A sin(2πx/λ): varies along x only, an integer number of periods across the map.
HeightMap sinusoid(double amplitude, std::size_t points_per_period, std::size_t periods, double dx) {
  const std::size_t nx = points_per_period * periods, ny = 8;
  HeightMap m(nx, ny, dx, dx);
  const double q = 2.0 * pi / (static_cast<double>(points_per_period) * dx);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) m(i, j) = amplitude * std::sin(q * static_cast<double>(i) * dx);
  return m;
}

template <class F> HeightMap sampled(std::size_t nx, std::size_t ny, double dx, double dy, F f) {
  HeightMap m(nx, ny, dx, dy);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) m(i, j) = f(static_cast<double>(i) * dx, static_cast<double>(j) * dy);
  return m;
}

} // namespace

TEST(SurfaceAnalysis, SinusoidHeightParameters) {
  const double a = 0.5e-6;
  const auto h = height_statistics(sinusoid(a, 32, 16, 1e-6));
  EXPECT_NEAR(h.rq, a / std::sqrt(2.0), 1e-12 * a); // exact for whole periods
  // R_a = 2A/π in the continuum; 32 samples per period give cot(π/32)/16·A exactly (0.32 % lower).
  EXPECT_NEAR(h.ra, a / std::tan(pi / 32.0) / 16.0, 1e-12 * a);
  EXPECT_NEAR(h.ra, 2.0 * a / pi, 0.005 * h.ra);
  EXPECT_NEAR(h.skewness, 0.0, 1e-10);
  EXPECT_NEAR(h.kurtosis, 1.5, 1e-10); // ⟨sin⁴⟩/⟨sin²⟩² = (3/8)/(1/4)
}

TEST(SurfaceAnalysis, SinusoidSpectralMomentsMatchClosedForm) {
  const double a = 0.5e-6, dx = 1e-6, lambda = 64 * dx, q = 2 * pi / lambda;
  const auto m = spectral_moments(sinusoid(a, 64, 8, dx));
  // Forward differences: ⟨(Δz/Δx)²⟩ = 2A² sin²(qΔx/2)/Δx²; three-point second differences:
  // ⟨(Δ²z/Δx²)²⟩ = 8A² sin⁴(qΔx/2)/Δx⁴. Both → A²q²/2, A²q⁴/2 as Δx → 0. The sums run over
  // all but one or two columns, hence 0.5 % rather than round-off.
  const double s = std::sin(q * dx / 2);
  EXPECT_NEAR(m.m2x, 2 * a * a * s * s / (dx * dx), 0.005 * m.m2x);
  EXPECT_NEAR(m.m4x, 8 * a * a * std::pow(s, 4) / std::pow(dx, 4), 0.005 * m.m4x);
  EXPECT_NEAR(m.m2x, a * a * q * q / 2, 0.005 * m.m2x);
  EXPECT_EQ(m.m2y, 0.0);
  EXPECT_NEAR(m.m2, 0.5 * m.m2x, 1e-15); // isotropic average of the two directions
  EXPECT_NEAR(m.m0, a * a / 2, 1e-12 * a * a);
  EXPECT_NEAR(m.alpha, m.m0 * m.m4 / (m.m2 * m.m2), 1e-12 * m.alpha);
}

TEST(SurfaceAnalysis, ParaboloidBumpHasExactCurvature) {
  // z = −(x−xc)²/(2Rx) − (y−yc)²/(2Ry): the three-point rule is exact for a quadratic.
  const double rx = 2e-3, ry = 5e-4, dx = 1e-6, dy = 2e-6;
  const auto m = sampled(21, 21, dx, dy, [&](double x, double y) {
    return -std::pow(x - 10 * dx, 2) / (2 * rx) - std::pow(y - 10 * dy, 2) / (2 * ry);
  });
  const auto summits = find_summits(m);
  ASSERT_EQ(summits.size(), 1u);
  EXPECT_EQ(summits[0].i, 10u);
  EXPECT_EQ(summits[0].j, 10u);
  EXPECT_NEAR(summits[0].curvature_x, 1 / rx, 1e-9 / rx);
  EXPECT_NEAR(summits[0].curvature_y, 1 / ry, 1e-9 / ry);
  const auto st = summit_statistics(m, summits);
  EXPECT_NEAR(st.radius, 1.0 / (0.5 * (1 / rx + 1 / ry)), 1e-9 * st.radius);
  EXPECT_NEAR(st.mean_height, -mean_height(m), 1e-18); // the apex z = 0, relative to the mean plane
  EXPECT_EQ(st.sigma, 0.0);
  EXPECT_DOUBLE_EQ(st.density, 1.0 / (19 * 19 * dx * dy));
}

TEST(SurfaceAnalysis, EggCrateSummitDensityAndHeights) {
  // z = A cos(qx) cos(qy) has maxima at (0,0) and (λ/2, λ/2) of each λ × λ cell: 2/λ² summits.
  const double a = 1e-7, dx = 1e-6, lambda = 16 * dx, q = 2 * pi / lambda;
  const auto m = sampled(16 * 16 + 2, 16 * 16 + 2, dx, dx,
                         [&](double x, double y) { return a * std::cos(q * (x - dx)) * std::cos(q * (y - dx)); });
  const auto st = summit_statistics(m);
  EXPECT_EQ(st.count, 2u * 16 * 16); // the interior spans exactly 16 × 16 cells
  EXPECT_NEAR(st.density, 2.0 / (lambda * lambda), 1e-9 * st.density);
  EXPECT_NEAR(st.mean_height, a - mean_height(m), 1e-15);
  EXPECT_NEAR(st.sigma, 0.0, 1e-15);
  // Three-point curvature of cos: A·(2 − 2cos qΔ)/Δ² in each direction.
  EXPECT_NEAR(st.mean_curvature, a * (2 - 2 * std::cos(q * dx)) / (dx * dx), 1e-9 * st.mean_curvature);
}

TEST(SurfaceAnalysis, HistogramIsANormalisedDensity) {
  const auto m = generate_exponential_surface({});
  const auto h = height_histogram(m, 40);
  std::size_t total = 0;
  for (auto c : h.counts) total += c;
  EXPECT_EQ(total, m.size());
  double integral = 0.0;
  for (double d : h.density()) integral += d * h.bin_width;
  EXPECT_NEAR(integral, 1.0, 1e-12);
}

TEST(SurfaceAnalysis, SummitStatisticsAgreeWithNayakForABandLimitedGaussianSurface) {
  // A smooth, band-limited surface sampled finely (shortest wavelength = 8Δx), so the discrete
  // nine-point summits approach the continuous theory. The moments are the finite-difference ones
  // (the same stencils as the summit test), which absorbs most of the sampling bias.
  // Measured over seeds 1–8 (1024², λ_long = 8 λ_short, α = 5.1, ~4200 summits): η/η_Nayak
  // 1.00–1.022, κ̄ 0.988–1.005, s_a 0.975–1.007, σ_s 0.991–1.018. Sampling error: 1/√n ≈ 1.5 %
  // on the means; the discrete rule adds a bias of up to ~2 % on η (marginal extra summits on the
  // grid). Tolerances are about twice the worst seed: 6 % on η, 4 % on the others.
  SelfAffineSurfaceSpec s;
  s.nx = s.ny = 1024;
  s.dx = s.dy = 1e-6;
  s.rq = 1e-6;
  s.hurst = 0.8;
  s.lambda_short = 8e-6;
  s.lambda_long = 64e-6;
  s.seed = 3;
  const auto m = generate_self_affine_surface(s);
  const auto st = summit_statistics(m);
  const auto mo = spectral_moments(m);
  const auto p = nayak_summit_prediction(mo);
  EXPECT_GT(st.count, 3000u);
  EXPECT_NEAR(st.density / p.density, 1.0, 0.06);
  EXPECT_NEAR(st.mean_curvature / p.mean_curvature, 1.0, 0.04);
  EXPECT_NEAR(st.mean_height / p.mean_height, 1.0, 0.04);
  EXPECT_NEAR(st.sigma / p.sigma, 1.0, 0.04);
}

TEST(SurfaceAnalysis, NayakPredictionsAreSelfConsistent) {
  // s_a = (3 m2/(2 m4))·κ̄ holds exactly because the summit condition involves only the Hessian.
  SpectralMoments mo{};
  mo.m0 = 1e-12;
  mo.m2 = 0.04;
  mo.m4 = 5e9;
  const auto p = nayak_summit_prediction(mo);
  EXPECT_NEAR(p.mean_height, 1.5 * mo.m2 / mo.m4 * p.mean_curvature, 1e-12 * p.mean_height);
  EXPECT_NEAR(p.density, mo.m4 / (6 * pi * std::sqrt(3.0) * mo.m2), 1e-9 * p.density);
  mo.m4 = 0.5 * mo.m2 * mo.m2 / mo.m0; // α = 0.5 < 0.8968
  EXPECT_THROW(nayak_summit_prediction(mo), friction_law::InputError);
}

TEST(SurfaceAnalysis, FlatMapIsANumericalErrorNotANan) {
  const HeightMap flat(8, 8, 1e-6, 1e-6);
  EXPECT_THROW(height_statistics(flat), friction_law::NumericalError);
  EXPECT_THROW(summit_statistics(flat), friction_law::NumericalError);
  EXPECT_THROW(summit_statistics(HeightMap(2, 8, 1e-6, 1e-6)), friction_law::InputError);
}

TEST(FormRemoval, RemovesAnExactPlane) {
  const auto rough = sinusoid(1e-8, 16, 4, 1e-6);
  HeightMap tilted = rough;
  for (std::size_t j = 0; j < tilted.ny(); ++j)
    for (std::size_t i = 0; i < tilted.nx(); ++i) tilted(i, j) += 3e-6 + 0.01 * i * 1e-6 - 0.02 * j * 1e-6;
  const auto plane_only =
      remove_plane(sampled(30, 20, 1e-6, 1e-6, [](double x, double y) { return 1e-6 + 0.05 * x - 0.1 * y; }));
  for (double z : plane_only.heights()) EXPECT_NEAR(z, 0.0, 1e-18);
  // The sinusoid itself has zero mean and no tilt over whole periods along x, so it survives.
  const auto back = remove_plane(tilted);
  const double rq0 = height_statistics(rough).rq;
  EXPECT_NEAR(height_statistics(back).rq, rq0, 0.02 * rq0);
}

TEST(FormRemoval, RemovesAnExactSphereUpOrDown) {
  const double r = 5e-3, dx = 1e-6;
  for (double sign : {1.0, -1.0}) {
    const auto cap = sampled(101, 81, dx, dx, [&](double x, double y) {
      return 2e-6 + sign * std::sqrt(r * r - std::pow(x - 40e-6, 2) - std::pow(y - 50e-6, 2));
    });
    const auto flat = remove_sphere(cap);
    for (double z : flat.heights()) EXPECT_NEAR(z, 0.0, 1e-12); // sag is ~0.4 µm
    EXPECT_NEAR(*flat.metadata_number("form_radius"), r, 1e-6 * r);
  }
}

TEST(FormRemoval, RemovesACylinderAlongEitherAxis) {
  const double r = 2e-3, dx = 1e-6;
  const auto along_x =
      sampled(50, 60, dx, dx, [&](double, double y) { return std::sqrt(r * r - std::pow(y - 20e-6, 2)); });
  for (double z : remove_cylinder(along_x, CylinderAxis::x).heights()) EXPECT_NEAR(z, 0.0, 1e-12);
  const auto along_y =
      sampled(60, 50, dx, dx, [&](double x, double) { return -std::sqrt(r * r - std::pow(x - 35e-6, 2)); });
  for (double z : remove_cylinder(along_y, CylinderAxis::y).heights()) EXPECT_NEAR(z, 0.0, 1e-12);
}

TEST(FormRemoval, SphereFitKeepsTheRoughness) {
  // A rough sphere: the least-squares fit removes the form and leaves the roughness almost intact.
  ExponentialSurfaceSpec s;
  s.nx = s.ny = 128;
  s.rq = 2e-8;
  s.beta_x = s.beta_y = 4e-6;
  const auto rough = generate_exponential_surface(s);
  const double r = 1e-3;
  HeightMap m = rough;
  for (std::size_t j = 0; j < m.ny(); ++j)
    for (std::size_t i = 0; i < m.nx(); ++i)
      m(i, j) += std::sqrt(r * r - std::pow(i * 1e-6 - 64e-6, 2) - std::pow(j * 1e-6 - 64e-6, 2));
  const auto back = remove_sphere(m);
  EXPECT_NEAR(height_statistics(back).rq, s.rq, 0.05 * s.rq);
  EXPECT_NEAR(*back.metadata_number("form_radius"), r, 0.01 * r);
}
