#include "friction_law/model/bem_contact.hpp"

#include "friction_law/model/input_error.hpp"
#include "friction_law/model/surface_analysis.hpp"
#include "friction_law/model/surface_generation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using friction_law::InputError;
using friction_law::NumericalError;
using namespace friction_law::model;
using std::numbers::pi;

namespace {

constexpr double e_star = 1e7; // [Pa], a rubber-like reduced modulus
constexpr double dx = 1e-6;    // [m]

// Paraboloid of radius R with its apex on cell (n/2, n/2): h = −r²/(2R), so max(h) = 0.
HeightMap paraboloid(std::size_t n, double radius) {
  HeightMap h(n, n, dx, dx);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      const double x = (static_cast<double>(i) - static_cast<double>(n / 2)) * dx;
      const double y = (static_cast<double>(j) - static_cast<double>(n / 2)) * dx;
      h(i, j) = -(x * x + y * y) / (2.0 * radius);
    }
  return h;
}

struct HertzErrors {
  double approach_ratio; // BEM approach / (a²/R)
  double radius_error;   // |sqrt(A/π) − a| [m]
  double pressure_error; // max |p − p_Hertz| over cells with r < 0.99 a [Pa]
  int iterations;
};

// Hertz (Johnson §4.2) for a rigid flat on an elastic paraboloid: P = 4E*a³/(3R), δ = a²/R,
// p = p0 sqrt(1 − r²/a²), p0 = 2E*a/(πR). The contact radius is a quarter of the grid, 32 cells
// or more, so the edge is resolved and the padded domain holds the whole contact.
HertzErrors hertz_errors(std::size_t n, double radius) {
  const double a = 0.25 * static_cast<double>(n) * dx;
  const double load = 4.0 * e_star * a * a * a / (3.0 * radius);
  BemOptions options;
  options.periodic = false;
  const auto s = solve_bem_under_load(paraboloid(n, radius), e_star, load, options);
  const double p0 = 2.0 * e_star * a / (pi * radius);
  double error = 0.0;
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      const double x = (static_cast<double>(i) - static_cast<double>(n / 2)) * dx;
      const double y = (static_cast<double>(j) - static_cast<double>(n / 2)) * dx;
      const double r = std::hypot(x, y);
      if (r < 0.99 * a)
        error = std::max(error, std::abs(s.pressure[j * n + i] - p0 * std::sqrt(1.0 - r * r / (a * a))));
    }
  EXPECT_NEAR(s.total_load, load, 1e-12 * load);
  return {s.approach / (a * a / radius), std::abs(std::sqrt(s.contact_area / pi) - a), error, s.iterations};
}

// Westergaard's wavy surface h = g0 cos(2πx/λ), uniform in y (Johnson §13.2), λ = the grid length.
HeightMap wavy(std::size_t nx, std::size_t ny, double amplitude) {
  HeightMap h(nx, ny, dx, dx);
  const double lambda = static_cast<double>(nx) * dx;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i)
      h(i, j) = amplitude * std::cos(2.0 * pi * static_cast<double>(i) * dx / lambda);
  return h;
}

// Band-limited self-affine surface with 16 points per shortest wavelength.
HeightMap self_affine(std::size_t n, std::uint64_t seed) {
  SelfAffineSurfaceSpec spec;
  spec.nx = spec.ny = n;
  spec.dx = spec.dy = dx;
  spec.rq = 1e-6;
  spec.hurst = 0.8;
  spec.lambda_short = 16.0 * dx;
  spec.lambda_long = 0.5 * static_cast<double>(n) * dx;
  spec.seed = seed;
  return generate_self_affine_surface(spec);
}

// h'_rms = sqrt(⟨|∇h|²⟩) from the grid's finite-difference slopes, m2x + m2y.
double rms_slope(const HeightMap& h) {
  const auto m = spectral_moments(h);
  return std::sqrt(m.m2x + m.m2y);
}

double nominal_area(const HeightMap& h) { return h.length_x() * h.length_y(); }

} // namespace

// Measured (n = 256, R = 1 mm, a = 64 cells, p0 = 0.041 E*): approach ratio 0.99999, a off by
// 0.14 cell, pressure error 2.4e-4 E* (0.6 % of p0), 50 iterations.
TEST(BemHertz, NonPeriodicDcFftMatchesHertzOn256Grid) {
  const auto e = hertz_errors(256, 1e-3);
  EXPECT_NEAR(e.approach_ratio, 1.0, 0.01);
  EXPECT_LE(e.radius_error, dx);
  EXPECT_LT(e.pressure_error, 1e-3 * e_star);
}

// The 512² check (about 1.3 s): a = 128 cells, p0 = 0.081 E*; measured approach ratio
// 1.000000, a off by 0.14 cell, pressure error 1.2e-4 E* (0.15 % of p0), 62 iterations.
TEST(BemHertz, NonPeriodicDcFftMatchesHertzOn512Grid) {
  const auto e = hertz_errors(512, 1e-3);
  EXPECT_NEAR(e.approach_ratio, 1.0, 0.01);
  EXPECT_LE(e.radius_error, dx);
  EXPECT_LT(e.pressure_error, 1e-3 * e_star);
}

// Full contact: p = p̄ + p* cos(2πx/λ) for p̄ >= p* = πE*g0/λ. The spectral kernel represents a
// grid sinusoid exactly, so the amplitude comes out to round-off; contact is complete just above
// p* and incomplete just below it.
TEST(BemWestergaard, FullContactPressureIsPiEStarG0OverLambda) {
  const std::size_t nx = 256, ny = 4;
  const double g0 = 1e-6, lambda = static_cast<double>(nx) * dx;
  const auto h = wavy(nx, ny, g0);
  const double p_star = pi * e_star * g0 / lambda;
  const auto full = solve_bem_under_load(h, e_star, 2.0 * p_star * nominal_area(h));
  const double p_min = *std::min_element(full.pressure.begin(), full.pressure.end());
  EXPECT_NEAR(0.5 * (full.max_pressure - p_min), p_star, 0.005 * p_star);
  EXPECT_EQ(solve_bem_under_load(h, e_star, 1.005 * p_star * nominal_area(h)).area_fraction, 1.0);
  EXPECT_LT(solve_bem_under_load(h, e_star, 0.995 * p_star * nominal_area(h)).area_fraction, 0.99);
}

// Partial contact: p̄/p* = sin²(πa/λ) for the half-width a (Johnson eq. 13.8). Measured: the
// contact width (an odd number of cells, symmetric about the crest) is within half a cell.
TEST(BemWestergaard, PartialContactHalfWidthFollowsJohnson) {
  const std::size_t nx = 256, ny = 4;
  const double g0 = 1e-6, lambda = static_cast<double>(nx) * dx;
  const auto h = wavy(nx, ny, g0);
  const double p_star = pi * e_star * g0 / lambda;
  BemSolver solver(nx, ny, dx, dx, true);
  for (double ratio : {0.05, 0.1, 0.3, 0.6, 0.9}) {
    const auto s = solver.solve_under_load(h, e_star, ratio * p_star * nominal_area(h));
    const double a = lambda / pi * std::asin(std::sqrt(ratio));
    EXPECT_NEAR(0.5 * s.area_fraction * lambda, a, dx) << "p/p* = " << ratio;
  }
}

// Persson / Hyun et al.: at small area fractions A_r/A_n = κ p̄/(E* h'_rms), κ ≈ 2. On 512² grids
// (λ_short = 16 Δx, λ_long = 256 Δx, H = 0.8) measured κ = 2.16–2.28 at 1–5 % for seeds 1–4.
// A narrower band scatters more: on 256² (λ_long = 128 Δx) seed 2 gives κ = 2.5–2.7, since a few
// asperities carry the load and Persson's κ assumes many scales of roughness.
TEST(BemSelfAffine, AreaIsProportionalToLoadWithKappaNearTwo) {
  for (std::uint64_t seed : {1u, 2u}) {
    const auto h = self_affine(512, seed);
    const double slope = rms_slope(h);
    BemSolver solver(512, 512, dx, dx, true);
    BemSolution previous;
    const BemSolution* warm = nullptr;
    for (double load_ratio : {0.005, 0.01, 0.02}) { // p̄/(E* h'_rms)
      const auto s = solver.solve_under_load(h, e_star, load_ratio * e_star * slope * nominal_area(h), {}, warm);
      ASSERT_LT(s.area_fraction, 0.05);
      const double kappa = s.area_fraction / load_ratio;
      EXPECT_GE(kappa, 1.7) << "seed " << seed << ", A/A0 = " << s.area_fraction;
      EXPECT_LE(kappa, 2.5) << "seed " << seed << ", A/A0 = " << s.area_fraction;
      previous = s;
      warm = &previous;
    }
  }
}

// From the first cell to (nearly) full contact along a load path, periodic and not, on every
// surface of a small set: each solve must converge within the tolerance (a failure would throw).
TEST(BemConvergence, WholeRangeOfAreaFractionsConverges) {
  std::vector<HeightMap> surfaces{self_affine(128, 3), self_affine(128, 4)};
  ExponentialSurfaceSpec exponential;
  exponential.nx = exponential.ny = 128;
  exponential.dx = exponential.dy = dx;
  exponential.beta_x = exponential.beta_y = 4.0 * dx;
  surfaces.push_back(generate_exponential_surface(exponential));
  for (bool periodic : {true, false}) {
    BemOptions options;
    options.periodic = periodic;
    for (std::size_t k = 0; k < surfaces.size(); ++k) {
      const auto& h = surfaces[k];
      BemSolver solver(h.nx(), h.ny(), dx, dx, periodic);
      const double unit = e_star * rms_slope(h) * nominal_area(h);
      BemSolution previous;
      const BemSolution* warm = nullptr;
      double first_fraction = -1.0, last_fraction = 0.0;
      for (double ratio = 1e-7; ratio < 20.0; ratio *= 4.0) {
        const auto s = solver.solve_under_load(h, e_star, ratio * unit, options, warm);
        EXPECT_TRUE(s.converged);
        EXPECT_LE(s.residual, options.relative_tolerance);
        if (first_fraction < 0.0) first_fraction = s.area_fraction;
        last_fraction = s.area_fraction;
        previous = s;
        warm = &previous;
      }
      EXPECT_DOUBLE_EQ(first_fraction * static_cast<double>(h.size()), 1.0)
          << "surface " << k << " periodic " << periodic;
      EXPECT_GT(last_fraction, 0.9) << "surface " << k << " periodic " << periodic;
    }
  }
}

TEST(BemConvergence, FailedSolveThrowsWithItsResidual) {
  const auto h = self_affine(64, 1);
  BemOptions options;
  options.max_iterations = 3;
  const double load = 0.05 * e_star * rms_slope(h) * nominal_area(h);
  try {
    solve_bem_under_load(h, e_star, load, options);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("residual"), std::string::npos) << e.what();
  }
}

TEST(BemWarmStart, ReducesIterationsAlongALoadPath) {
  const auto h = self_affine(128, 1);
  BemSolver solver(128, 128, dx, dx, true);
  const double load = 0.05 * e_star * rms_slope(h) * nominal_area(h);
  const auto first = solver.solve_under_load(h, e_star, load);
  const auto cold = solver.solve_under_load(h, e_star, 1.02 * load);
  const auto warm = solver.solve_under_load(h, e_star, 1.02 * load, {}, &first);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_NEAR(warm.total_load, cold.total_load, 1e-12 * load);
}

// The mean-gap solve (periodic: displacement control; non-periodic: root search on the approach)
// returns the load-controlled solution it was given the mean gap of. Measured: loads agree to
// 4e-9 (periodic) and 2e-10 (non-periodic), pressures to 3e-7 of the peak.
TEST(BemControl, LoadAndMeanGapControlAgree) {
  for (bool periodic : {true, false}) {
    const std::size_t n = periodic ? 128 : 64;
    const auto h = self_affine(n, 1);
    BemOptions options;
    options.periodic = periodic;
    const auto by_load = solve_bem_under_load(h, e_star, 0.05 * e_star * rms_slope(h) * nominal_area(h), options);
    const auto by_gap = solve_bem_at_mean_gap(h, e_star, by_load.mean_gap, options);
    EXPECT_NEAR(by_gap.total_load, by_load.total_load, 1e-6 * by_load.total_load) << "periodic " << periodic;
    EXPECT_NEAR(by_gap.approach, by_load.approach, 1e-6 * by_load.approach);
    EXPECT_NEAR(by_gap.mean_gap, by_load.mean_gap, 1e-6 * by_load.mean_gap);
    double worst = 0.0;
    for (std::size_t i = 0; i < h.size(); ++i)
      worst = std::max(worst, std::abs(by_gap.pressure[i] - by_load.pressure[i]));
    EXPECT_LT(worst, 1e-5 * by_load.max_pressure);
  }
}

TEST(BemSolution, FieldsAreConsistent) {
  const auto h = self_affine(64, 2);
  const auto s = solve_bem_under_load(h, e_star, 0.1 * e_star * rms_slope(h) * nominal_area(h));
  double load = 0.0, gap = 0.0;
  std::size_t contact = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    EXPECT_GE(s.pressure[i], 0.0);
    EXPECT_GE(s.gap[i], 0.0);
    if (s.pressure[i] > 0.0) {
      EXPECT_EQ(s.gap[i], 0.0);
      ++contact;
    }
    load += s.pressure[i] * dx * dx, gap += s.gap[i];
  }
  EXPECT_NEAR(load, s.total_load, 1e-12 * load);
  EXPECT_NEAR(gap / static_cast<double>(h.size()), s.mean_gap, 1e-12 * s.mean_gap);
  EXPECT_DOUBLE_EQ(s.contact_area, static_cast<double>(contact) * dx * dx);
  EXPECT_DOUBLE_EQ(s.area_fraction, static_cast<double>(contact) / static_cast<double>(h.size()));
  // Periodic: u has zero mean, so mean gap = z_f − mean(h) = max(h) − δ − mean(h).
  const double max_h = *std::max_element(h.heights().begin(), h.heights().end());
  EXPECT_NEAR(s.mean_gap, max_h - s.approach - mean_height(h), 1e-7 * s.mean_gap);
}

TEST(BemSolution, MeanGapBeyondTheSurfaceGivesNoContact) {
  const auto h = self_affine(64, 2);
  const double max_h = *std::max_element(h.heights().begin(), h.heights().end());
  const auto s = solve_bem_at_mean_gap(h, e_star, 1.1 * (max_h - mean_height(h)));
  EXPECT_EQ(s.total_load, 0.0);
  EXPECT_EQ(s.contact_area, 0.0);
  EXPECT_LT(s.approach, 0.0);
}

TEST(BemInput, RejectsInvalidArguments) {
  const auto h = self_affine(64, 1);
  EXPECT_THROW(solve_bem_under_load(h, 0.0, 1.0), InputError);
  EXPECT_THROW(solve_bem_under_load(h, e_star, -1.0), InputError);
  EXPECT_THROW(solve_bem_under_load(h, e_star, NAN), InputError);
  EXPECT_THROW(solve_bem_at_mean_gap(h, e_star, 0.0), InputError);
  BemOptions bad;
  bad.relative_tolerance = 0.0;
  EXPECT_THROW(solve_bem_under_load(h, e_star, 1.0, bad), InputError);
  bad = {};
  bad.max_iterations = 0;
  EXPECT_THROW(solve_bem_under_load(h, e_star, 1.0, bad), InputError);
  EXPECT_THROW(solve_bem_under_load(HeightMap(64, 64, dx, dx), e_star, 1.0), InputError); // flat
  BemSolver solver(32, 32, dx, dx, true);
  EXPECT_THROW(solver.solve_under_load(h, e_star, 1.0), InputError); // grid mismatch
  BemSolution wrong;
  wrong.nx = wrong.ny = 32;
  wrong.pressure.assign(32 * 32, 1.0);
  EXPECT_THROW(solve_bem_under_load(h, e_star, 1.0, {}, &wrong), InputError);
  EXPECT_THROW(BemSolver(1, 64, dx, dx, true), InputError);
  EXPECT_THROW(BemSolver(64, 64, 0.0, dx, false), InputError);
}

// One solver serves every modulus (the kernel is cached for E* = 1): contact scales with p̄/E*, so
// doubling E* and the load doubles the pressure and leaves gap, area and iterations unchanged.
TEST(BemSolver, ReusedAcrossModuliScalesWithLoadOverModulus) {
  const auto h = self_affine(64, 3);
  BemSolver solver(64, 64, dx, dx, false);
  const double load = 0.05 * e_star * rms_slope(h) * nominal_area(h);
  const auto soft = solver.solve_under_load(h, e_star, load);
  const auto stiff = solver.solve_under_load(h, 2.0 * e_star, 2.0 * load);
  const auto fresh = solve_bem_under_load(h, e_star, load, BemOptions{.periodic = false});
  EXPECT_EQ(soft.iterations, stiff.iterations);
  EXPECT_EQ(soft.area_fraction, stiff.area_fraction);
  EXPECT_NEAR(stiff.approach, soft.approach, 1e-9 * soft.approach);
  for (std::size_t i = 0; i < h.size(); ++i) {
    EXPECT_NEAR(stiff.pressure[i], 2.0 * soft.pressure[i], 1e-9 * soft.max_pressure);
    EXPECT_EQ(fresh.pressure[i], soft.pressure[i]); // same arithmetic, cached or not
  }
}
