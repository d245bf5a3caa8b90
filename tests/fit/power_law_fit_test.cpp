#include "friction_law/fit/power_law_fit.hpp"

#include "friction_law/model/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace friction_law::fit;

namespace {
// Rows following F_s = C p^a R_a^b E^c exactly, δ_l another law.
std::vector<SweepRow> synthetic_rows() {
  std::vector<SweepRow> rows;
  std::size_t index = 0;
  for (double p : {1e3, 1e4, 1e5, 1e6})
    for (double ra : {0.3e-6, 0.6e-6, 1.2e-6})
      for (double e : {6e6, 13.5e6, 27e6}) {
        SweepRow r{};
        r.index = index++;
        r.pressure = p, r.roughness = ra, r.modulus = e;
        r.friction_force = 2.5e-3 * std::pow(p, 1.28) * std::pow(ra, -1.4) * std::pow(e, -2.0);
        r.limiting_displacement = 4e-3 * std::pow(p, 0.22) * std::pow(e, -0.5);
        r.shear_strength = r.friction_force / 6.6e-8;
        rows.push_back(r);
      }
  return rows;
}
} // namespace

TEST(PowerLawFit, RecoversKnownExponentsExactly) {
  const auto f = fit_power_law(synthetic_rows(), FittedQuantity::friction_force);
  EXPECT_NEAR(f.exponents[0], 1.28, 1e-12);
  EXPECT_NEAR(f.exponents[1], -1.4, 1e-12);
  EXPECT_NEAR(f.exponents[2], -2.0, 1e-12);
  EXPECT_NEAR(f.coefficient, 2.5e-3, 1e-12 * 2.5e-3);
  EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
  EXPECT_LT(f.max_relative_error, 1e-11);
  EXPECT_EQ(f.points, 36u);
}

TEST(PowerLawFit, TwoVariableFormOnASlice) {
  const auto rows = rows_at(synthetic_rows(), 1, 0.6e-6);
  ASSERT_EQ(rows.size(), 12u);
  const auto f = fit_power_law(rows, FittedQuantity::limiting_displacement, {true, false, true});
  EXPECT_NEAR(f.exponents[0], 0.22, 1e-12);
  EXPECT_NEAR(f.exponents[2], -0.5, 1e-12);
  EXPECT_EQ(f.exponents[1], 0.0);
}

TEST(PowerLawFit, NoisyDataGiveImperfectButCloseFit) {
  auto rows = synthetic_rows();
  for (std::size_t i = 0; i < rows.size(); ++i)
    rows[i].friction_force *= 1.0 + 0.05 * std::sin(7.0 * static_cast<double>(i));
  const auto f = fit_power_law(rows, FittedQuantity::friction_force);
  EXPECT_NEAR(f.exponents[0], 1.28, 0.02);
  EXPECT_LT(f.r_squared, 1.0);
  EXPECT_GT(f.max_relative_error, 0.01);
}

TEST(PowerLawFit, ZeroFrictionRowsAreExcludedAndCounted) {
  auto rows = synthetic_rows();
  rows[0].friction_force = 0.0;
  const auto f = fit_power_law(rows, FittedQuantity::friction_force);
  EXPECT_EQ(f.excluded, 1u);
  EXPECT_NEAR(f.exponents[0], 1.28, 1e-12);
}

TEST(PowerLawFit, ConstantVariableCannotBeFitted) {
  const auto rows = rows_at(synthetic_rows(), 2, 6e6); // E fixed
  EXPECT_THROW(fit_power_law(rows, FittedQuantity::friction_force), friction_law::InputError);
  EXPECT_NO_THROW(fit_power_law(rows, FittedQuantity::friction_force, {true, true, false}));
}
