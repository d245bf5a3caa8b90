// The chapter 7 reproduction under test: a reduced version of the sweep of
// friction_law/sweeps/table_7_1.json (the configuration the thesis supports) runs through the
// project's sweep and fit code, and its fitted eq. 7.1-7.4 must stay within a tolerance of the full
// sweep's. docs/validation.md ("The reproduction under test") gives, for every quantity, how the
// reduced fit differs from the full one and how much it varies with the seed; each tolerance is that
// mean offset plus three standard deviations over 12 seeds.
#include "friction_law/fit/power_law_fit.hpp"
#include "friction_law/fit/sweep.hpp"

#include <gtest/gtest.h>

#include "scratch_directory.hpp"

#include <cmath>

using namespace friction_law::fit;

namespace {

constexpr double reference_pressure = 1e5, reference_roughness = 0.6e-6, reference_modulus = 13.5e6;

// The full sweep minus three of its seven pressures, two of its five roughnesses and two of its
// four surfaces per point: 96 tasks on the same maps, E range, material and loading.
SweepConfig reduced_table_7_1() {
  SweepConfig c = read_sweep_config(SOURCE_DIR "/friction_law/sweeps/table_7_1.json");
  c.pressure.count = 4;  // 1e3, 1e4, 1e5, 1e6 Pa
  c.roughness.count = 3; // 0.3, 0.6, 1.2 µm
  c.surfaces_per_point = 2;
  return c;
}

// A fitted two-variable law: its value at the reference point and its two exponents.
struct FittedLaw {
  double at_reference;
  double pressure_exponent;
  double other_exponent; // R_a (eq. 7.1, 7.2) or E (eq. 7.3, 7.4)
};

FittedLaw fit_at_modulus(const std::vector<SweepRow>& rows, FittedQuantity q) {
  const auto f = fit_power_law(rows_at(rows, 2, reference_modulus), q, {true, true, false});
  return {f.coefficient * std::pow(reference_pressure, f.exponents[0]) * std::pow(reference_roughness, f.exponents[1]),
          f.exponents[0], f.exponents[1]};
}

FittedLaw fit_at_roughness(const std::vector<SweepRow>& rows, FittedQuantity q) {
  const auto f = fit_power_law(rows_at(rows, 1, reference_roughness), q, {true, false, true});
  return {f.coefficient * std::pow(reference_pressure, f.exponents[0]) * std::pow(reference_modulus, f.exponents[2]),
          f.exponents[0], f.exponents[2]};
}

// The full sweep's fit (scripts/chapter7_study.sh, deterministic model, docs/validation.md) and the
// tolerances of the reduced one: relative for the value at the reference point, absolute for the
// exponents.
struct Expectation {
  FittedLaw full;
  double relative_tolerance, pressure_tolerance, other_tolerance;
};

void expect_within(const FittedLaw& got, const Expectation& e, const char* law) {
  EXPECT_NEAR(got.at_reference / e.full.at_reference, 1.0, e.relative_tolerance) << law << " at the reference point";
  EXPECT_NEAR(got.pressure_exponent, e.full.pressure_exponent, e.pressure_tolerance) << law << " p_n exponent";
  EXPECT_NEAR(got.other_exponent, e.full.other_exponent, e.other_tolerance) << law << " second exponent";
}

class Table71Reproduction : public ScratchDirectoryTest {};

} // namespace

TEST_F(Table71Reproduction, ReducedSweepKeepsTheFullSweepsLaws) {
  const SweepConfig config = reduced_table_7_1();
  SweepOptions options;
  options.results_path = file("reduced.csv");
  options.threads = 1;
  const SweepSummary summary = run_sweep(config, options);
  ASSERT_EQ(summary.ran, 96u);
  const auto rows = read_sweep_results(options.results_path);

  expect_within(fit_at_modulus(rows, FittedQuantity::friction_force), {{5.155e-4, 1.135, -1.107}, 0.06, 0.06, 0.12},
                "F_s(p_n, R_a), eq. 7.1");
  expect_within(fit_at_roughness(rows, FittedQuantity::friction_force), {{2.925e-4, 1.184, -3.208}, 0.25, 0.09, 1.02},
                "F_s(p_n, E), eq. 7.3");
  expect_within(fit_at_modulus(rows, FittedQuantity::limiting_displacement),
                {{3.904e-7, 0.624, -0.759}, 0.22, 0.07, 0.33}, "delta_l(p_n, R_a), eq. 7.2");
  expect_within(fit_at_roughness(rows, FittedQuantity::limiting_displacement),
                {{3.265e-7, 0.603, -2.609}, 0.23, 0.20, 0.65}, "delta_l(p_n, E), eq. 7.4");
}
