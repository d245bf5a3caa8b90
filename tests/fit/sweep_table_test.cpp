#include "friction_law/fit/sweep_table.hpp"

#include "friction_law/model/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace friction_law::fit;

namespace {

// Two surfaces per point on a 3 × 2 × 1 grid: τ_s = 1e-3 p (μ_s = 1e-3) times 1 ± 10 % for the two
// surfaces, δ_l = 1e-9 (p/1e3)^0.5; the surfaces' δ_l is invalid from `delta_invalid_from` Pa on.
std::vector<SweepRow> rows_of(double delta_invalid_from) {
  std::vector<SweepRow> rows;
  for (double p : {1e3, 1e5, 1e7})
    for (double ra : {0.5e-6, 1e-6})
      for (int sample : {0, 1}) {
        SweepRow r{};
        r.pressure = p, r.roughness = ra, r.modulus = 1e7, r.sample = sample;
        r.shear_strength = 1e-3 * p * (sample == 0 ? 0.9 : 1.1);
        r.limiting_displacement = 1e-9 * std::sqrt(p / 1e3);
        r.limiting_displacement_valid = p < delta_invalid_from;
        rows.push_back(r);
      }
  return rows;
}

} // namespace

TEST(SweepTable, NodesHoldTheMeanOverTheSurfacesAndTheirScatter) {
  const SweepTable t = table_from_rows(rows_of(1e99), true);
  ASSERT_EQ(t.grid.size(), 6u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(t.tau_s[t.grid.index(i, 1, 0)] / (1e-3 * t.grid.p_n[i]), 1.0, 1e-15);
    EXPECT_NEAR(t.delta_l[t.grid.index(i, 0, 0)], 1e-9 * std::sqrt(t.grid.p_n[i] / 1e3), 1e-24);
  }
  EXPECT_NEAR(t.tau_s_rms_scatter, 0.1, 1e-12);
  EXPECT_NEAR(t.tau_s_max_scatter, 0.1, 1e-12);
  EXPECT_EQ(t.delta_l_held_nodes, 0u);
}

// Above the pressure where the model's δ_l stops being valid, the nodes keep the last valid δ_l.
TEST(SweepTable, DeltaWithoutValidRowsHoldsTheLastValidPressure) {
  const SweepTable t = table_from_rows(rows_of(1e6), true);
  EXPECT_EQ(t.delta_l_held_nodes, 2u);
  for (std::size_t j = 0; j < 2; ++j) EXPECT_EQ(t.delta_l[t.grid.index(2, j, 0)], t.delta_l[t.grid.index(1, j, 0)]);
  // Fitting every row instead takes the invalid δ_l as it is.
  const SweepTable all = table_from_rows(rows_of(1e6), false);
  EXPECT_EQ(all.delta_l_held_nodes, 0u);
  EXPECT_NEAR(all.delta_l[all.grid.index(2, 0, 0)], 1e-9 * 100.0, 1e-22);
  // No valid δ_l even at the lowest pressure: nothing to hold, refused.
  EXPECT_THROW(table_from_rows(rows_of(1e3), true), friction_law::InputError);
}

// A point where every surface slid at once (F_s = 0) cannot be a log-space node: it is floored far
// below every other node and counted; a point with one zero surface keeps the plain mean.
TEST(SweepTable, NodesWhereEverySurfaceSlidAreFlooredAndCounted) {
  auto rows = rows_of(1e99);
  for (auto& r : rows)
    if (r.pressure == 1e3 && r.roughness == 1e-6) r.shear_strength = 0.0, r.limiting_displacement = 0.0;
  rows[0].shear_strength = 0.0; // p = 1e3, R_a = 0.5e-6, sample 0
  const SweepTable t = table_from_rows(rows, true);
  EXPECT_EQ(t.tau_s_floored_nodes, 1u);
  EXPECT_EQ(t.delta_l_floored_nodes, 1u);
  EXPECT_NEAR(t.tau_s[t.grid.index(0, 1, 0)] / (1e-12 * 1e-3 * 1e7), 1.0, 1e-12); // 1e-12 of the largest node
  EXPECT_NEAR(t.tau_s[t.grid.index(0, 0, 0)], 0.5 * 1.1, 1e-15);
}

TEST(SweepTable, AnIncompleteGridIsRefused) {
  auto rows = rows_of(1e99);
  rows.erase(rows.begin() + 2, rows.begin() + 4); // p = 1e3, R_a = 1e-6: both surfaces
  EXPECT_THROW(table_from_rows(rows, true), friction_law::InputError);
}
