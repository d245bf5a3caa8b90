// fe_demo/measure: circle fits against exact and noisy arcs, arc selection on strip-like
// mid-lines, the bending reference against hand-computed values, and the gmsh sources.
#include "fe_demo/measure/bend_measurement.hpp"
#include "fe_demo/measure/bending_reference.hpp"
#include "fe_demo/measure/circle_fit.hpp"
#include "fe_demo/measure/springback.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fm = fe_demo::measure;
using fm::FitError;
using fm::Points;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

// N points evenly spread over [phi0, phi0 + span] of a circle, with optional Gaussian noise
// of standard deviation sigma on each coordinate (isotropic, so σ along the normal too).
Points arc_points(const Eigen::Vector2d& centre, double radius, double phi0, double span, int n, double sigma = 0.0,
                  std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Points p(2, n);
  for (int i = 0; i < n; ++i) {
    const double phi = phi0 + span * i / (n - 1);
    p.col(i) = centre + radius * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    if (sigma > 0.0) p.col(i) += sigma * Eigen::Vector2d(noise(rng), noise(rng));
  }
  return p;
}

// Standard deviation of the fitted radius to first order in σ (the Cramér–Rao bound for the
// orthogonal-distance fit, which it attains): σ² [(JᵀJ)⁻¹]_RR with J the Jacobian of the
// distances at the exact circle, rows (−cos φ, −sin φ, −1), or (−sin φ, −1) with the centre
// on the axis x = x_c. It grows like σ/(√N θ²) on short arcs and is σ/√N on a full circle.
double radius_std(double phi0, double span, int n, double sigma, bool centre_on_axis) {
  const int k = centre_on_axis ? 2 : 3;
  Eigen::MatrixXd jac(n, k);
  for (int i = 0; i < n; ++i) {
    const double phi = phi0 + span * i / (n - 1);
    if (centre_on_axis)
      jac.row(i) << -std::sin(phi), -1.0;
    else
      jac.row(i) << -std::cos(phi), -std::sin(phi), -1.0;
  }
  const Eigen::MatrixXd cov = (jac.transpose() * jac).inverse();
  return sigma * std::sqrt(cov(k - 1, k - 1));
}

// The fit's own O(σ²/R) bias is far below 5 σ_R in every case here; it is added for honesty.
double radius_tolerance(double radius, double phi0, double span, int n, double sigma, bool on_axis) {
  return 5.0 * radius_std(phi0, span, n, sigma, on_axis) + sigma * sigma / radius + 1e-10 * radius;
}

const std::vector<double> arc_angles_deg{10, 30, 60, 90, 120, 180};
const std::vector<double> radii{5e-3, 28.1e-3, 1.0};

} // namespace

// ---------------------------------------------------------------- circle fits, exact data

TEST(FeMeasureCircleFit, ExactArcsAreRecoveredToRoundingByTaubinAndByTheGeometricFit) {
  for (double r : radii) {
    for (double a : arc_angles_deg) {
      const Eigen::Vector2d c(0.3 * r, -0.7 * r);
      const Points p = arc_points(c, r, 0.4, a * deg, 40);
      const fm::Circle taubin = fm::taubin_fit(p);
      EXPECT_NEAR(taubin.radius, r, 1e-9 * r) << "Taubin, R " << r << ", arc " << a;
      const fm::CircleFit fit = fm::fit_circle(p);
      EXPECT_NEAR(fit.circle.radius, r, 1e-9 * r) << "R " << r << ", arc " << a;
      EXPECT_NEAR((fit.circle.centre - c).norm(), 0.0, 1e-9 * r);
      EXPECT_LT(fit.rms_residual, 1e-10 * r);
      EXPECT_NEAR(fit.arc_angle, a * deg, 1e-9);
      EXPECT_EQ(fit.points_used, 40u);
    }
  }
}

TEST(FeMeasureCircleFit, ThreePointsGiveTheCircleThroughThem) {
  Points p(2, 3);
  p << 1.0, 0.0, -1.0, 0.0, 1.0, 0.0;
  const fm::CircleFit fit = fm::fit_circle(p);
  EXPECT_NEAR(fit.circle.radius, 1.0, 1e-12);
  EXPECT_NEAR(fit.circle.centre.norm(), 0.0, 1e-12);
  EXPECT_NEAR(fit.arc_angle, pi, 1e-12);
}

TEST(FeMeasureCircleFit, FullCircleArcAngleIsNearlyTwoPi) {
  const Points p = arc_points({0, 0}, 1.0, 0.0, 2 * pi * 35 / 36, 36); // 36 points, 10° apart
  EXPECT_NEAR(fm::fit_circle(p).arc_angle, 2 * pi * 35 / 36, 1e-9);
}

// ---------------------------------------------------------------- circle fits, noisy data

TEST(FeMeasureCircleFit, NoisyArcsWithinTheToleranceDerivedFromNoiseAndArcLength) {
  const int n = 60;
  for (double r : radii) {
    const double sigma = 1e-3 * r; // 28 µm at R = 28.1 mm: far rougher than any FE mid-line
    for (double a : arc_angles_deg) {
      const Points p = arc_points({0.1 * r, 0.2 * r}, r, 1.0, a * deg, n, sigma, 42 + static_cast<int>(a));
      const double tol = radius_tolerance(r, 1.0, a * deg, n, sigma, false);
      const fm::CircleFit fit = fm::fit_circle(p);
      EXPECT_NEAR(fit.circle.radius, r, tol) << "R " << r << ", arc " << a << "°, tol/R " << tol / r;
      EXPECT_NEAR(fit.rms_residual, sigma, 0.3 * sigma); // the residual estimates the noise
      EXPECT_GT(fit.iterations, 0);
    }
  }
}

// The tolerance above rests on σ_R; check that the fit's scatter over many seeds really is σ_R.
TEST(FeMeasureCircleFit, ScatterOfTheGeometricFitMatchesTheDerivedStandardDeviation) {
  const int n = 40, trials = 400;
  const double r = 28.1e-3, sigma = 1e-5, span = 45 * deg;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < trials; ++k) {
    const double e = fm::fit_circle(arc_points({0, 0}, r, 0.0, span, n, sigma, 1000 + k)).circle.radius - r;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / trials, sd = std::sqrt(sum2 / trials - mean * mean);
  const double expected = radius_std(0.0, span, n, sigma, false);
  std::cout << "45 deg arc, R 28.1 mm, sigma 10 um, N 40: scatter " << sd * 1e6 << " um, derived sigma_R "
            << expected * 1e6 << " um, mean error " << mean * 1e6 << " um\n";
  EXPECT_NEAR(sd / expected, 1.0, 0.15) << "sd " << sd << ", expected " << expected;
  EXPECT_LT(std::abs(mean), 3.0 * expected / std::sqrt(trials) + sigma * sigma / r);
}

// Kasa weights each point's residual by (d + R), which on a short noisy arc pulls the radius
// low; the geometric fit (started from Taubin) does not.
TEST(FeMeasureCircleFit, KasaIsBiasedLowOnAShortNoisyArcAndTheGeometricFitIsNot) {
  const int n = 30, trials = 400;
  const double r = 28.1e-3, sigma = 5e-5, span = 20 * deg;
  double kasa_sum = 0, lm_sum = 0, lm_sum2 = 0;
  for (int k = 0; k < trials; ++k) {
    const Points p = arc_points({0, 0}, r, 0.3, span, n, sigma, 7000 + k);
    kasa_sum += fm::kasa_fit(p).radius - r;
    const double e = fm::fit_circle(p).circle.radius - r;
    lm_sum += e;
    lm_sum2 += e * e;
  }
  const double kasa_bias = kasa_sum / trials, lm_bias = lm_sum / trials;
  const double lm_sd = std::sqrt(lm_sum2 / trials - lm_bias * lm_bias);
  const double standard_error = lm_sd / std::sqrt(trials);
  std::cout << "Kasa mean error " << kasa_bias * 1e3 << " mm, geometric " << lm_bias * 1e3 << " mm, SE "
            << standard_error * 1e3 << " mm (R = 28.1 mm, 20° arc, sigma = 50 um)\n";
  EXPECT_LT(kasa_bias, -10.0 * standard_error);
  EXPECT_LT(kasa_bias, -0.01 * r);
  EXPECT_LT(std::abs(lm_bias), 3.0 * standard_error);
}

// ---------------------------------------------------------------- centre on the symmetry axis

TEST(FeMeasureCircleFit, CentreOnAxisExactArcsLinearAndRefined) {
  for (double r : radii) {
    for (double a : arc_angles_deg) {
      // Arc starting at the axis (lowest point) and running towards +x, as a half-model strip.
      const Points p = arc_points({0.0, r + 0.01}, r, -pi / 2, a * deg, 30);
      const fm::CircleFit linear = fm::fit_circle_centre_on_axis(p, 0.0, false);
      const fm::CircleFit refined = fm::fit_circle_centre_on_axis(p);
      EXPECT_NEAR(linear.circle.radius, r, 1e-9 * r) << "R " << r << ", arc " << a;
      EXPECT_NEAR(refined.circle.radius, r, 1e-9 * r);
      EXPECT_DOUBLE_EQ(refined.circle.centre(0), 0.0);
      EXPECT_NEAR(refined.circle.centre(1), r + 0.01, 1e-9 * r);
      EXPECT_NEAR(refined.arc_angle, a * deg, 1e-9);
    }
  }
}

TEST(FeMeasureCircleFit, CentreOnAxisNoisyArcsWithinDerivedTolerance) {
  const int n = 40;
  for (double a : arc_angles_deg) {
    const double r = 28.1e-3, sigma = 2e-5;
    const Points p = arc_points({0.0, r}, r, -pi / 2, a * deg, n, sigma, 300 + static_cast<int>(a));
    const double tol = radius_tolerance(r, -pi / 2, a * deg, n, sigma, true);
    EXPECT_NEAR(fm::fit_circle_centre_on_axis(p).circle.radius, r, tol) << "arc " << a;
    // Knowing the axis is worth a lot on a short arc: the bound is far tighter than the free fit's.
    EXPECT_LT(radius_std(-pi / 2, a * deg, n, sigma, true), radius_std(-pi / 2, a * deg, n, sigma, false));
  }
}

TEST(FeMeasureCircleFit, CentreOnAShiftedAxis) {
  const Points p = arc_points({0.02, -0.01}, 0.03, -pi / 2, 70 * deg, 25);
  const fm::CircleFit fit = fm::fit_circle_centre_on_axis(p, 0.02);
  EXPECT_NEAR(fit.circle.radius, 0.03, 1e-12);
  EXPECT_NEAR(fit.circle.centre(1), -0.01, 1e-12);
}

// ---------------------------------------------------------------- degenerate input

namespace {
template <class F> std::string error_of(F&& f) {
  try {
    f();
  } catch (const FitError& e) {
    return e.what();
  }
  return "(no FitError thrown)";
}
} // namespace

TEST(FeMeasureCircleFit, FewerThanThreePointsAreRejected) {
  Points two(2, 2);
  two << 0.0, 1.0, 0.0, 1.0;
  EXPECT_NE(error_of([&] { fm::fit_circle(two); }).find("at least 3 points, got 2"), std::string::npos);
  EXPECT_NE(error_of([&] { fm::kasa_fit(Points(2, 0)); }).find("got 0"), std::string::npos);
  EXPECT_NE(error_of([&] { fm::fit_circle_centre_on_axis(two); }).find("at least 3"), std::string::npos);
}

TEST(FeMeasureCircleFit, CollinearCoincidentAndNonFinitePointsAreRejected) {
  Points line(2, 10);
  for (int i = 0; i < 10; ++i) line.col(i) = Eigen::Vector2d(0.001 * i, 0.5 + 0.002 * i);
  EXPECT_NE(error_of([&] { fm::fit_circle(line); }).find("collinear"), std::string::npos);
  EXPECT_NE(error_of([&] { fm::taubin_fit(line); }).find("collinear"), std::string::npos);
  EXPECT_NE(error_of([&] { fm::fit_circle_centre_on_axis(line); }).find("collinear"), std::string::npos);
  const Points same = Points::Constant(2, 5, 0.25);
  EXPECT_NE(error_of([&] { fm::fit_circle(same); }).find("coincide"), std::string::npos);
  Points nan = arc_points({0, 0}, 1.0, 0.0, 1.0, 5);
  nan(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of([&] { fm::fit_circle(nan); }).find("non-finite"), std::string::npos);
}

// ---------------------------------------------------------------- arc selection

namespace {
// A half-model strip mid-line: an arc of radius r from the axis (lowest point at x = 0) over
// `wrap`, then `transition` of linearly falling curvature (a clothoid, integrated numerically),
// then a straight flange of length `flange`. Nodes every h along the strip.
Points strip_midline(double r, double wrap, double transition, double flange, double h) {
  std::vector<Eigen::Vector2d> pts;
  Eigen::Vector2d p(0.0, 0.0);
  double theta = 0.0; // tangent angle, 0 along +x at the axis
  const double arc_length = r * wrap, total = arc_length + transition + flange;
  const int steps_per_node = 50;
  const int nodes = static_cast<int>(std::round(total / h));
  pts.push_back(p);
  for (int i = 0; i < nodes; ++i) {
    for (int k = 0; k < steps_per_node; ++k) {
      const double ds = h / steps_per_node;
      const double s = (i * steps_per_node + k + 0.5) * ds;
      double kappa = 0.0;
      if (s < arc_length)
        kappa = 1.0 / r;
      else if (s < arc_length + transition)
        kappa = (1.0 - (s - arc_length) / transition) / r;
      // midpoint rule on the tangent angle, exact for the arc and second order elsewhere
      p += ds * Eigen::Vector2d(std::cos(theta + 0.5 * kappa * ds), std::sin(theta + 0.5 * kappa * ds));
      theta += kappa * ds;
    }
    pts.push_back(p);
  }
  Points out(2, static_cast<Eigen::Index>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = pts[i];
  return out;
}
} // namespace

TEST(FeMeasureArcSelection, ArcThenTangentFlangeSelectsExactlyTheArc) {
  const double r = 28.1e-3, wrap = 60 * deg, h = r * wrap / 120; // node 120 is the tangent point
  const Points mid = strip_midline(r, wrap, 0.0, 20e-3, h);
  const std::size_t arc_nodes = 120;
  for (int stencil : {1, 2, 4}) {
    fm::BendMeasurementOptions o;
    o.arc.stencil = stencil;
    const fm::BendMeasurement m = fm::measure_bend_radius(mid, o);
    EXPECT_EQ(m.arc.first, 0u);
    std::cout << "stencil " << stencil << ": last " << m.arc.last << " of tangent " << arc_nodes << ", R error "
              << (m.fit.circle.radius - r) / r << "\n";
    // A wide stencil lets the first flange node in: its circle (two arc nodes, one flange node)
    // still lies within the band. The radius error that costs is ~4e-6 relative at s = 4.
    EXPECT_GE(m.arc.last, arc_nodes);
    EXPECT_LE(m.arc.last, stencil <= 2 ? arc_nodes : arc_nodes + 1) << "stencil " << stencil;
    const double tol = stencil <= 2 ? 1e-8 * r : 1e-5 * r;
    EXPECT_NEAR(m.fit.circle.radius, r, tol);
    EXPECT_NEAR(m.fit.circle.centre(1), r, tol);
    EXPECT_NEAR(m.fit.arc_angle, wrap, 2 * h / r);
    EXPECT_NEAR(1.0 / m.arc.median_curvature, r, 1e-6 * r); // the median sits inside the arc
  }
  fm::BendMeasurementOptions free_centre;
  free_centre.centre_on_axis = false;
  EXPECT_NEAR(fm::measure_bend_radius(mid, free_centre).fit.circle.radius, r, 1e-6 * r);
}

TEST(FeMeasureArcSelection, TransitionZoneIsCutWhereCurvatureLeavesTheTolerance) {
  const double r = 28.1e-3, h = 0.25e-3, wrap = 45 * deg, transition = 10e-3;
  const Points mid = strip_midline(r, wrap, transition, 15e-3, h);
  for (double tol : {0.01, 0.05, 0.10}) {
    fm::BendMeasurementOptions o;
    o.arc.curvature_tolerance = tol;
    const fm::BendMeasurement m = fm::measure_bend_radius(mid, o);
    // The run reaches into the transition until κ has fallen by 2·tol (the band is ±tol about
    // its midrange), i.e. a distance 2·tol·transition past the tangent point, within a stencil.
    const double expected_end = r * wrap + 2.0 * tol / (1.0 + tol) * transition;
    double s_end = 0.0;
    for (std::size_t i = 0; i < m.arc.last; ++i)
      s_end += (mid.col(static_cast<Eigen::Index>(i) + 1) - mid.col(static_cast<Eigen::Index>(i))).norm();
    EXPECT_NEAR(s_end, expected_end, 3 * h) << "tol " << tol;
    EXPECT_LE(m.arc.max_curvature - m.arc.min_curvature,
              2 * tol * std::abs(0.5 * (m.arc.max_curvature + m.arc.min_curvature)) + 1e-12);
    EXPECT_NEAR(m.fit.circle.radius, r, 2.0 * tol * r) << "tol " << tol;
  }
}

// After springback the strip is fitted over the nodes of the loaded arc (fit_bend_arc): over the
// selection's own nodes it is the same fit, over the arc's nodes of a wider polyline the exact
// radius, and a range that is too short or beyond the polyline is refused.
TEST(FeMeasureArcSelection, GivenArcIsFittedOverExactlyItsNodes) {
  const double r = 28.1e-3, wrap = 60 * deg, h = r * wrap / 120; // node 120 is the tangent point
  const Points mid = strip_midline(r, wrap, 5e-3, 15e-3, h);
  const fm::BendMeasurement selected = fm::measure_bend_radius(mid);
  EXPECT_EQ(fm::fit_bend_arc(mid, selected.arc.first, selected.arc.last).circle.radius, selected.fit.circle.radius);
  const fm::CircleFit arc_only = fm::fit_bend_arc(mid, 0, 120);
  EXPECT_NEAR(arc_only.circle.radius, r, 1e-8 * r);
  EXPECT_NEAR(arc_only.arc_angle, wrap, 1e-6);
  EXPECT_EQ(arc_only.points_used, 121u);
  // Taking in the transition beyond the tangent point raises the fitted radius.
  EXPECT_GT(fm::fit_bend_arc(mid, 0, 140).circle.radius, r * (1 + 1e-4));
  EXPECT_THROW(fm::fit_bend_arc(mid, 10, 11), fm::FitError);
  EXPECT_THROW(fm::fit_bend_arc(mid, 0, static_cast<std::size_t>(mid.cols())), fm::FitError);
}

// The springback measurement: the loaded strip's arc is selected, and the released strip is
// fitted over the same nodes. Here the released strip keeps a constant curvature over the nodes of
// the loaded arc (the same arc length at a larger radius), then opens in a transition, so the
// radius over the loaded arc is exact while an arc selected afresh also takes part of the transition.
TEST(FeMeasureSpringback, TheReleasedStripIsFittedOverTheNodesOfTheLoadedArc) {
  auto as_midline = [](const Points& pts) {
    fm::Midline m;
    for (Eigen::Index i = 0; i < pts.cols(); ++i) m.push_back(pts.col(i));
    return m;
  };
  const double r_loaded = 19.35e-3, wrap = 80 * deg, h = r_loaded * wrap / 100; // node 100 ends the arc
  const double r_released = 25.6e-3;
  fm::Springback sb;
  EXPECT_EQ(sb.radius(), 0.0); // nothing measured yet
  sb.measure_loaded(as_midline(strip_midline(r_loaded, wrap, 0.0, 20e-3, h)));
  ASSERT_TRUE(sb.loaded_arc().found);
  EXPECT_NEAR(sb.loaded_arc().radius, r_loaded, 1e-8 * r_loaded);
  EXPECT_EQ(sb.loaded_arc().first, 0u);
  EXPECT_NEAR(static_cast<double>(sb.loaded_arc().last), 100.0, 1.0);
  sb.measure_released(as_midline(strip_midline(r_released, wrap * r_loaded / r_released, 8e-3, 12e-3, h)));
  EXPECT_NEAR(sb.radius(), r_released, 1e-6 * r_released);
  EXPECT_EQ(sb.released_midline().size(), sb.loaded_midline().size());
  EXPECT_GT(sb.reselected_radius(), 0.0);
  // A straight strip has no formed arc, and the radius over a missing arc is not a number.
  const fm::FormedArc none = fm::formed_arc(as_midline(strip_midline(r_loaded, 0.0, 0.0, 30e-3, h)));
  EXPECT_FALSE(none.found);
  EXPECT_TRUE(std::isnan(fm::radius_over(none, sb.released_midline())));
}

// The rule does not depend on which way the strip bends or in which order its nodes come.
TEST(FeMeasureArcSelection, MirroredAndReversedMidlinesGiveTheSameRadius) {
  const double r = 28.1e-3, wrap = 60 * deg, h = r * wrap / 120;
  const Points mid = strip_midline(r, wrap, 5e-3, 15e-3, h);
  const double reference = fm::measure_bend_radius(mid).fit.circle.radius;
  Points mirrored = mid;
  mirrored.row(1) *= -1.0; // bent the other way: negative curvature, centre below
  const fm::BendMeasurement m = fm::measure_bend_radius(mirrored);
  EXPECT_LT(m.arc.median_curvature, 0.0);
  EXPECT_NEAR(m.fit.circle.radius, reference, 1e-12);
  EXPECT_NEAR(m.fit.circle.centre(1), -r, 1e-3 * r);
  const Points reversed = mid.rowwise().reverse();
  const fm::BendMeasurement back = fm::measure_bend_radius(reversed);
  EXPECT_NEAR(back.fit.circle.radius, reference, 1e-12);
  EXPECT_EQ(back.arc.last, static_cast<std::size_t>(mid.cols()) - 1); // the axis end, now last
}

TEST(FeMeasureArcSelection, StraightOrTooShortPolylinesAreRejected) {
  Points line(2, 50);
  for (int i = 0; i < 50; ++i) line.col(i) = Eigen::Vector2d(1e-3 * i, 0.0);
  EXPECT_NE(error_of([&] { fm::select_constant_curvature_arc(line); }).find("no run"), std::string::npos);
  EXPECT_NE(error_of([&] {
              fm::select_constant_curvature_arc(arc_points({0, 0}, 1.0, 0.0, 0.1, 4));
            }).find("too few"),
            std::string::npos);
  fm::ArcSelectionOptions bad;
  bad.stencil = 0;
  EXPECT_NE(error_of([&] { fm::select_constant_curvature_arc(line, bad); }).find("stencil"), std::string::npos);
}

TEST(FeMeasureArcSelection, LocalCurvatureIsSignedAndUndefinedAtTheEnds) {
  const Points ccw = arc_points({0, 0}, 0.5, 0.0, 1.0, 11);
  const Eigen::VectorXd k = fm::local_curvatures(ccw, 2);
  EXPECT_TRUE(std::isnan(k(0)) && std::isnan(k(1)) && std::isnan(k(9)) && std::isnan(k(10)));
  EXPECT_NEAR(k(5), 2.0, 1e-12);
  const Points cw = ccw.rowwise().reverse();
  EXPECT_NEAR(fm::local_curvatures(cw, 2)(5), -2.0, 1e-12);
}

// ---------------------------------------------------------------- bending reference (REFERENCES §1)
// Hand values for Al 2024, E = 72 GPa, ν = 0.33, σ_y = 270 MPa, t = 0.7 mm:
//   E' = 72e9/(1 − 0.1089) = 80.799 GPa, σ' = 540e6/√3 = 311.77 MPa,
//   ρ_e = E' t/(2σ') = 90.707 mm,
//   ρ = 19 mm:    x = 0.104733, 1 − 3x + 4x³ = 0.690397, ρ_f = 27.520 mm;
//   ρ = 19.35 mm (a 19 mm punch plus t/2): x = 0.106662, ratio 0.684865, ρ_f = 28.254 mm;
//   ρ_f = 28.1 mm needs ρ = 19.277 mm, i.e. a punch of 18.927 mm.

TEST(FeMeasureBending, PlaneStrainConstantsOfAl2024) {
  const auto& m = fm::alclad_2024;
  EXPECT_NEAR(fm::plane_strain_modulus(m), 80.79901e9, 1e4);
  EXPECT_NEAR(fm::plane_strain_yield_stress(m), 311.7691e6, 1e2);
  EXPECT_NEAR(fm::elastic_limit_radius(fm::alclad_2024_thickness, m), 90.7070e-3, 1e-7);
}

TEST(FeMeasureBending, SpringbackRadiusAgainstHandValues) {
  const auto& m = fm::alclad_2024;
  const double t = fm::alclad_2024_thickness;
  EXPECT_NEAR(fm::bending_parameter(19e-3, t, m), 0.1047328, 1e-6);
  EXPECT_NEAR(fm::springback_ratio(0.1047328), 0.6903968, 1e-6);
  EXPECT_NEAR(fm::springback_radius(19e-3, t, m), 27.5204e-3, 1e-7);
  // The thesis's 28.1 mm: a strip wrapped round a ~19 mm punch (mid-surface at R_p + t/2).
  EXPECT_NEAR(fm::springback_radius_for_punch(19e-3, t, m), 28.2536e-3, 1e-7);
  EXPECT_NEAR(fm::punch_radius_for_springback(28.1e-3, t, m), 18.9271e-3, 1e-7);
  EXPECT_NEAR(fm::loaded_radius_for_springback(28.1e-3, t, m), 19.2771e-3, 1e-7);
}

TEST(FeMeasureBending, InverseRoundTripsOverTheWholeValidRange) {
  const auto& m = fm::alclad_2024;
  const double t = fm::alclad_2024_thickness;
  for (double rho : {1e-3, 5e-3, 19e-3, 50e-3, 90e-3}) {
    const double rf = fm::springback_radius(rho, t, m);
    EXPECT_GT(rf, rho); // springback always opens the bend
    EXPECT_NEAR(fm::loaded_radius_for_springback(rf, t, m), rho, 1e-12) << rho;
  }
}

TEST(FeMeasureBending, ElasticLimitAndValidityRange) {
  const auto& m = fm::alclad_2024;
  const double t = fm::alclad_2024_thickness;
  EXPECT_DOUBLE_EQ(fm::springback_ratio(0.0), 1.0); // fully plastic: no springback
  EXPECT_DOUBLE_EQ(fm::springback_ratio(0.5), 0.0); // first yield: springs back flat
  EXPECT_DOUBLE_EQ(fm::springback_ratio(0.7), 0.0);
  const double rho_e = fm::elastic_limit_radius(t, m);
  EXPECT_TRUE(std::isinf(fm::springback_radius(rho_e, t, m)));
  EXPECT_TRUE(std::isinf(fm::springback_radius(2 * rho_e, t, m)));
  // Just inside the limit the permanent curvature vanishes quadratically: ρ/ρ_f ≈ 6 (x − ½)².
  const double x = 0.49;
  EXPECT_NEAR(fm::springback_ratio(x), 6 * 0.01 * 0.01, 1e-5);
  EXPECT_THROW(fm::springback_ratio(-0.1), std::invalid_argument);
  EXPECT_THROW(fm::springback_radius(-1e-3, t, m), std::invalid_argument);
  EXPECT_THROW(fm::loaded_radius_for_springback(0.0, t, m), std::invalid_argument);
  EXPECT_THROW(fm::elastic_limit_radius(t, fm::BendingMaterial{72e9, 0.5, 270e6}), std::invalid_argument);
}

// ---------------------------------------------------------------- gmsh sources (meshes/*.geo)
// gmsh is not installed: these check the .geo text the demo's meshes will be made from. Every
// surface is meshed in quads and carries one material id; every curve on the outside of a body
// carries exactly one boundary id and no interior curve carries one; ids and names are unique
// and are the ones meshes/README.md lists.

namespace {

struct GeoFile {
  std::map<int, std::vector<int>> loops; // Curve Loop(id) = {signed curves}
  std::map<int, int> surfaces;           // Plane Surface(id) = {loop}
  std::set<int> curves;                  // Line(id)
  std::set<int> recombined;              // Recombine Surface {…}
  struct Group {
    int dim;
    std::string name;
    int id;
    std::vector<int> entities;
  };
  std::vector<Group> groups;
};

std::vector<int> int_list(const std::string& text) {
  std::vector<int> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stoi(item));
  return out;
}

std::string strip_comments(const std::string& text) {
  return std::regex_replace(std::regex_replace(text, std::regex(R"(/\*[\s\S]*?\*/)"), ""), std::regex("//[^\n]*"), "");
}

GeoFile parse_geo(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = strip_comments(buffer.str());
  GeoFile g;
  const auto each = [&text](const char* pattern, auto&& f) {
    const std::regex re(pattern);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) f(*it);
  };
  each(R"(Curve Loop\((\d+)\)\s*=\s*\{([^}]*)\})",
       [&](const std::smatch& m) { g.loops[std::stoi(m[1])] = int_list(m[2]); });
  each(R"(Plane Surface\((\d+)\)\s*=\s*\{\s*(\d+)\s*\})",
       [&](const std::smatch& m) { g.surfaces[std::stoi(m[1])] = std::stoi(m[2]); });
  each(R"((?:^|\n)\s*Line\((\d+)\)\s*=)", [&](const std::smatch& m) { g.curves.insert(std::stoi(m[1])); });
  each(R"(Recombine Surface\s*\{([^}]*)\})", [&](const std::smatch& m) {
    for (int s : int_list(m[1])) g.recombined.insert(s);
  });
  each(R"(Physical (Surface|Curve)\(\"([A-Za-z_]+)\",\s*(\d+)\)\s*=\s*\{([^}]*)\})", [&](const std::smatch& m) {
    g.groups.push_back({m[1] == "Surface" ? 2 : 1, m[2], std::stoi(m[3]), int_list(m[4])});
  });
  // The braces balance: a cheap guard against a truncated edit.
  EXPECT_EQ(std::count(text.begin(), text.end(), '{'), std::count(text.begin(), text.end(), '}')) << path;
  return g;
}

// Checks the structural rules above; returns the groups as name → (dim, id).
std::map<std::string, std::pair<int, int>> check_geo(const std::string& file) {
  const GeoFile g = parse_geo(std::string(MESHES_DIR) + "/" + file);
  EXPECT_FALSE(g.surfaces.empty()) << file;
  std::map<int, int> curve_uses; // how many loops use each curve: 1 = on the outside of a body
  for (const auto& [surface, loop] : g.surfaces) {
    EXPECT_TRUE(g.loops.count(loop)) << file << ": surface " << surface << " has no loop " << loop;
    EXPECT_TRUE(g.recombined.count(surface)) << file << ": surface " << surface << " would be meshed in triangles";
    for (int c : g.loops.at(loop)) ++curve_uses[std::abs(c)];
  }
  std::map<int, int> material_of, boundary_of;
  std::set<int> ids;
  std::map<std::string, std::pair<int, int>> out;
  for (const auto& grp : g.groups) {
    EXPECT_TRUE(ids.insert(grp.id).second) << file << ": id " << grp.id << " used twice";
    EXPECT_TRUE(out.emplace(grp.name, std::pair{grp.dim, grp.id}).second) << file << ": name " << grp.name << " twice";
    for (int e : grp.entities) {
      if (grp.dim == 2) {
        EXPECT_TRUE(g.surfaces.count(e)) << file << ": " << grp.name << " names undefined surface " << e;
        EXPECT_TRUE(material_of.emplace(e, grp.id).second) << file << ": surface " << e << " has two material ids";
      } else {
        EXPECT_TRUE(g.curves.count(e)) << file << ": " << grp.name << " names undefined curve " << e;
        EXPECT_EQ(curve_uses[e], 1) << file << ": curve " << e << " in " << grp.name << " is not on a body's outside";
        EXPECT_TRUE(boundary_of.emplace(e, grp.id).second) << file << ": curve " << e << " has two boundary ids";
      }
    }
  }
  for (const auto& [surface, loop] : g.surfaces)
    EXPECT_TRUE(material_of.count(surface)) << file << ": surface " << surface << " has no material id";
  for (const auto& [curve, uses] : curve_uses) {
    if (uses == 1) {
      EXPECT_TRUE(boundary_of.count(curve)) << file << ": outer curve " << curve << " has no boundary id";
    }
  }
  return out;
}

using Ids = std::map<std::string, std::pair<int, int>>;

} // namespace

TEST(FeMeasureGeo, StripBendingHasTheDocumentedIds) {
  const Ids expected{
      {"strip", {2, 1}},           {"pad", {2, 2}},        {"symmetry", {1, 10}},     {"container_floor", {1, 11}},
      {"container_wall", {1, 12}}, {"strip_top", {1, 13}}, {"strip_bottom", {1, 14}}, {"pad_top", {1, 15}},
      {"free_edge", {1, 16}}};
  EXPECT_EQ(check_geo("strip_bending.geo"), expected);
}

TEST(FeMeasureGeo, HertzCylinderHasTheDocumentedIds) {
  const Ids expected{{"pad", {2, 2}},
                     {"symmetry", {1, 10}},
                     {"container_floor", {1, 11}},
                     {"container_wall", {1, 12}},
                     {"pad_top", {1, 15}}};
  EXPECT_EQ(check_geo("hertz_cylinder.geo"), expected);
}

// The full-width block of the Cattaneo-Mindlin scene: no symmetry line, both walls id 12.
TEST(FeMeasureGeo, MindlinCylinderHasTheDocumentedIds) {
  const Ids expected{{"pad", {2, 2}}, {"container_floor", {1, 11}}, {"container_wall", {1, 12}}, {"pad_top", {1, 15}}};
  EXPECT_EQ(check_geo("mindlin_cylinder.geo"), expected);
}

TEST(FeMeasureGeo, SlidingBlockHasTheDocumentedIds) {
  const Ids expected{{"pad", {2, 2}}, {"free_edge", {1, 16}}, {"block_bottom", {1, 17}}, {"block_top", {1, 18}}};
  EXPECT_EQ(check_geo("sliding_block.geo"), expected);
}

// The strip and the pad touch: distinct point tags alone do not keep them apart if the
// built-in kernel merges coincident entities, so the file must switch that off.
TEST(FeMeasureGeo, StripBendingKeepsTheTwoBodiesApart) {
  std::ifstream in(std::string(MESHES_DIR) + "/strip_bending.geo");
  std::stringstream buffer;
  buffer << in.rdbuf();
  EXPECT_TRUE(std::regex_search(strip_comments(buffer.str()), std::regex(R"(Geometry\.AutoCoherence\s*=\s*0\s*;)")));
}
