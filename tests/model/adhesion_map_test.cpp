#include "friction_law/model/adhesion_map.hpp"
#include "friction_law/model/elastic_contact.hpp"

#include "friction_law/model/input_error.hpp"
#include "friction_law/model/surface_energy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace fm = friction_law::model;
using fm::AdhesionRegime;
using friction_law::InputError;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double z0 = 3e-10; // the equilibrium spacing that reproduces Table 4.1
} // namespace

TEST(AdhesionMap, EffectiveModulusAgainstARigidFlat) {
  EXPECT_DOUBLE_EQ(fm::effective_modulus_rigid_flat(38e6, 0.5), 38e6 / 0.75);
  EXPECT_DOUBLE_EQ(fm::effective_modulus_rigid_flat(72e9, 0.0), 72e9);
}

TEST(AdhesionMap, TaborParameterEq410) {
  const double r = 5e-5, w = 0.071, e = 5e7;
  EXPECT_NEAR(fm::tabor_parameter(r, w, e, z0), std::cbrt(r * w * w / (e * e * z0 * z0 * z0)), 1e-9);
  EXPECT_NEAR(fm::maugis_parameter(r, w, e, z0), 1.16 * fm::tabor_parameter(r, w, e, z0), 1e-9);
}

TEST(AdhesionMap, DugdaleFormOfEq411AgreesWithTheTaborForm) {
  const double r = 5e-6, w = 0.07, e = 1.8e8;
  const double sigma0 = fm::dugdale_stress(w, z0);
  EXPECT_DOUBLE_EQ(fm::dugdale_range(z0), 0.97 * z0);
  EXPECT_DOUBLE_EQ(sigma0 * fm::dugdale_range(z0), w); // same separation energy
  const double lambda = fm::maugis_parameter_from_dugdale_stress(sigma0, r, w, e);
  // σ0 = W/(0.97 z0) makes λ = (9/2π)^(1/3)/0.97 μ_T = 1.1622 μ_T, within 0.2 % of eq. 4.11's 1.16.
  EXPECT_NEAR(lambda / fm::tabor_parameter(r, w, e, z0), std::cbrt(9.0 / (2.0 * pi)) / 0.97, 1e-12);
  EXPECT_NEAR(lambda / fm::maugis_parameter(r, w, e, z0), 1.0, 2e-3);
}

TEST(AdhesionMap, ReproducesTable41) {
  // E from Table A.1 (38 MPa, 133 MPa), ν = 0.5 against a rigid flat, z0 = 0.3 nm, and W12 the
  // unrounded geometric means of Table 3.3's energies (71.2 and 72.6 mJ/m²). The printed F̄
  // column matches F_n = 1e-5 N; the 1e-3 N in the table heading gives 100 times larger values.
  struct Row {
    double e, gamma_rubber, r, lambda, f_bar;
  };
  const std::array<Row, 6> rows{{{38e6, 0.027, 5e-5, 178.8, 0.89},
                                 {38e6, 0.027, 5e-6, 82.9, 8.9},
                                 {38e6, 0.027, 5e-7, 38.5, 89.4},
                                 {133e6, 0.028, 5e-5, 78.5, 0.88},
                                 {133e6, 0.028, 5e-6, 36.4, 8.8},
                                 {133e6, 0.028, 5e-7, 16.9, 87.7}}};
  for (const auto& row : rows) {
    const double w = fm::work_of_adhesion_geometric_mean(row.gamma_rubber, 0.047);
    const auto p = fm::locate_on_adhesion_map(row.r, 1e-5, row.e, 0.5, w, z0);
    EXPECT_NEAR(p.lambda, row.lambda, 0.1) << row.e << " " << row.r; // 82.99 is printed as 82.9
    EXPECT_NEAR(p.F_bar, row.f_bar, 0.006 * row.f_bar) << row.e << " " << row.r;
    EXPECT_EQ(p.regime, AdhesionRegime::jkr) << row.e << " " << row.r; // "all cases ... JKR"
  }
  // Read literally (F_n = 1e-3 N) the smaller asperities would be Hertzian on our map.
  const double w80 = fm::work_of_adhesion_geometric_mean(0.027, 0.047);
  EXPECT_EQ(fm::locate_on_adhesion_map(5e-5, 1e-3, 38e6, 0.5, w80, z0).regime, AdhesionRegime::jkr);
  EXPECT_EQ(fm::locate_on_adhesion_map(5e-7, 1e-3, 38e6, 0.5, w80, z0).regime, AdhesionRegime::hertz);
}

TEST(AdhesionMap, PullOffForces) {
  const double w = 0.071, r = 5e-5;
  EXPECT_DOUBLE_EQ(fm::jkr_pull_off_force(r, w), 1.5 * pi * w * r);
  EXPECT_DOUBLE_EQ(fm::dmt_pull_off_force(r, w), 2.0 * pi * w * r);
  EXPECT_NEAR(fm::normalised_load(fm::jkr_pull_off_force(r, w), w, r), 1.5, 1e-14);
  EXPECT_NEAR(fm::normalised_load(fm::dmt_pull_off_force(r, w), w, r), 2.0, 1e-14);
  // JKR pull-off from eq. 4.6: the root of the square root vanishes at F_n = −1.5 π W12 R.
  const double f = -fm::jkr_pull_off_force(r, w);
  EXPECT_NEAR(6 * w * pi * r * f + std::pow(3 * w * pi * r, 2), 0.0, 1e-20);
}

TEST(AdhesionMap, HertzBoundaryMeansFivePercentOnTheContactRadius) {
  // JKR side: a_JKR/a_Hertz = (F̄_1/F̄)^(1/3) with F̄_1 from eq. 4.6.
  const double fj = fm::hertz_boundary_load(10.0);
  EXPECT_NEAR(std::cbrt((fj + 3 + std::sqrt(6 * fj + 9)) / fj), 1.05, 1e-12);
  EXPECT_NEAR(fj, 279.556, 1e-3);
  // DMT side: a³ ∝ F_n + 2πW12R.
  const double fd = fm::hertz_boundary_load(0.05);
  EXPECT_NEAR(std::cbrt((fd + 2) / fd), 1.05, 1e-12);
  EXPECT_NEAR(fd, 12.688, 1e-3);
  // Continuous at both ends of the Maugis–Dugdale band and rising through it.
  EXPECT_NEAR(fm::hertz_boundary_load(0.1 * (1 + 1e-12)), fd, 1e-8);
  EXPECT_NEAR(fm::hertz_boundary_load(5.0 * (1 - 1e-12)), fj, 1e-6);
  EXPECT_LT(fm::hertz_boundary_load(0.5), fm::hertz_boundary_load(2.0));
  EXPECT_GT(fm::hertz_boundary_load(0.5), fd);
}

TEST(AdhesionMap, RegimeBoundaries) {
  EXPECT_EQ(fm::classify_adhesion_regime(5.01, 1.0), AdhesionRegime::jkr);
  EXPECT_EQ(fm::classify_adhesion_regime(4.99, 1.0), AdhesionRegime::maugis_dugdale);
  EXPECT_EQ(fm::classify_adhesion_regime(0.1, 1.0), AdhesionRegime::maugis_dugdale);
  EXPECT_EQ(fm::classify_adhesion_regime(0.099, 1.0), AdhesionRegime::dmt);
  EXPECT_EQ(fm::classify_adhesion_regime(100.0, 279.0), AdhesionRegime::jkr);
  EXPECT_EQ(fm::classify_adhesion_regime(100.0, 280.0), AdhesionRegime::hertz);
  EXPECT_EQ(fm::classify_adhesion_regime(0.05, 12.6), AdhesionRegime::dmt);
  EXPECT_EQ(fm::classify_adhesion_regime(0.05, 12.7), AdhesionRegime::hertz);
  // Rigid: δ/h0 = (π/2) λ (F̄ + 2)^(2/3) < 0.05.
  EXPECT_EQ(fm::classify_adhesion_regime(0.01, 0.0), AdhesionRegime::rigid_bradley);
  EXPECT_EQ(fm::classify_adhesion_regime(0.03, 0.0), AdhesionRegime::dmt);
  EXPECT_EQ(fm::classify_adhesion_regime(0.01, 10.0), AdhesionRegime::dmt);
  const double lambda_edge = 0.05 / (0.5 * pi * std::pow(2.0, 2.0 / 3.0));
  EXPECT_EQ(fm::classify_adhesion_regime(0.999 * lambda_edge, 0.0), AdhesionRegime::rigid_bradley);
  EXPECT_EQ(fm::classify_adhesion_regime(1.001 * lambda_edge, 0.0), AdhesionRegime::dmt);
  EXPECT_EQ(fm::regime_name(AdhesionRegime::rigid_bradley), "rigid (Bradley)");
  EXPECT_EQ(fm::regime_name(AdhesionRegime::maugis_dugdale), "Maugis-Dugdale");
}

TEST(AdhesionMap, IndentationRatioMatchesDimensionalHertz) {
  // A stiff sphere: δ = a²/R with a³ = 3R(F_n + 2πW12R)/(4E*), h0 = 0.97 z0, λ in the σ0 form.
  const double r = 1e-6, w = 0.1, e = 2e11, fn = 3e-7;
  const double a = std::cbrt(3 * r * (fn + 2 * pi * w * r) / (4 * e));
  const double lambda = fm::maugis_parameter_from_dugdale_stress(fm::dugdale_stress(w, z0), r, w, e);
  const double ratio = fm::elastic_indentation_ratio(lambda, fm::normalised_load(fn, w, r));
  EXPECT_NEAR(ratio, (a * a / r) / fm::dugdale_range(z0), 1e-12 * ratio);
}

TEST(AdhesionMap, StiffMetalContactIsOnTheDmtSideAndRubberOnTheJkrSide) {
  // Thesis: metals μ_T < 1 (Bradley/DMT side), elastomers μ_T > 100 (JKR).
  const auto metal = fm::locate_on_adhesion_map(1e-6, 1e-9, 2e11, 0.3, 0.1, z0);
  EXPECT_LT(metal.mu_T, 1.0);
  EXPECT_NE(metal.regime, AdhesionRegime::jkr);
  const auto rubber = fm::locate_on_adhesion_map(5e-4, 1e-4, 38e6, 0.5, 0.071, z0);
  EXPECT_GT(rubber.mu_T, 100.0);
  EXPECT_EQ(rubber.regime, AdhesionRegime::jkr);
}

TEST(AdhesionMap, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fm::locate_on_adhesion_map(-5e-5, 1e-5, 38e6, 0.5, 0.071, z0), InputError);
  EXPECT_THROW(fm::locate_on_adhesion_map(5e-5, -1e-5, 38e6, 0.5, 0.071, z0), InputError);
  EXPECT_THROW(fm::locate_on_adhesion_map(5e-5, 1e-5, nan, 0.5, 0.071, z0), InputError);
  EXPECT_THROW(fm::locate_on_adhesion_map(5e-5, 1e-5, 38e6, 0.6, 0.071, z0), InputError);
  EXPECT_THROW(fm::locate_on_adhesion_map(5e-5, 1e-5, 38e6, 0.5, 0.0, z0), InputError);
  EXPECT_THROW(fm::locate_on_adhesion_map(5e-5, 1e-5, 38e6, 0.5, 0.071, 0.0), InputError);
  EXPECT_THROW(fm::classify_adhesion_regime(1.0, -0.5), InputError);
  EXPECT_THROW(fm::hertz_boundary_load(0.0), InputError);
}
