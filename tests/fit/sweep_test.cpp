#include "friction_law/fit/sweep.hpp"

#include "friction_law/model/input_error.hpp"

#include <gtest/gtest.h>

#include "scratch_directory.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

using namespace friction_law::fit;
namespace fs = std::filesystem;

namespace {

SweepConfig small_config() {
  return parse_sweep_config(R"({"pressure": {"min": 1e3, "max": 1e5, "count": 3},
                                "roughness": {"min": 0.3e-6, "max": 0.6e-6, "count": 2},
                                "modulus": {"min": 1.35e7, "max": 1.35e7, "count": 1},
                                "surfaces_per_point": 2, "surface": {"grid_points": 64}})",
                            "test");
}

class SweepFiles : public ScratchDirectoryTest {};

std::vector<SweepRow> sorted(std::vector<SweepRow> rows) {
  std::sort(rows.begin(), rows.end(), [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
  return rows;
}

void expect_same_physics(const std::vector<SweepRow>& a, const std::vector<SweepRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, b[i].index);
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(a[i].friction_force, b[i].friction_force) << "task " << a[i].index; // bit for bit
    EXPECT_EQ(a[i].limiting_displacement, b[i].limiting_displacement);
    EXPECT_EQ(a[i].real_area, b[i].real_area);
  }
}

} // namespace

TEST(SweepConfig, GridAndTasks) {
  const auto c = small_config();
  EXPECT_EQ(c.point_count(), 6u);
  const auto tasks = sweep_tasks(c);
  ASSERT_EQ(tasks.size(), 12u);
  EXPECT_DOUBLE_EQ(tasks.back().pressure, 1e5);
  EXPECT_DOUBLE_EQ(tasks.back().roughness, 0.6e-6);
  EXPECT_NEAR(tasks[2].pressure, 1e4, 1e-9); // log-spaced
  // Common random numbers: sample 1 has one surface seed at every grid point.
  EXPECT_EQ(tasks[1].seed, tasks[11].seed);
  EXPECT_NE(tasks[0].seed, tasks[1].seed);
}

TEST(SweepConfig, ErrorsNameTheKey) {
  auto expect_key = [](const std::string& json, const std::string& key) {
    try {
      parse_sweep_config(json, "test");
      FAIL() << "accepted " << json;
    } catch (const friction_law::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  expect_key(R"({"pressure": {"min": -1}})", "pressure.min");
  expect_key(R"({"pressure": {"min": 1e3, "max": 1e2, "count": 3}})", "pressure.max");
  expect_key(R"({"roughness": {"count": "three"}})", "roughness.count");
  expect_key(R"({"surfaces_per_point": 0})", "surfaces_per_point");
  expect_key(R"({"layer": {"h": 0}})", "h");
  expect_key(R"({"surface": {"grid_points": 8}})", "surface.grid_points");
  expect_key(R"([1, 2])", "JSON object");
  expect_key(R"({"pressure": )", "malformed JSON");
}

TEST(SweepConfig, ModulusMapKeepsTheRetardationTime) {
  const MaterialMap m{9e6, 1e8, 1e9};
  const auto soft = m.at_modulus(13.5e6), stiff = m.at_modulus(27e6);
  EXPECT_NEAR(soft.instantaneous_youngs_modulus(), 13.5e6, 1.0);
  EXPECT_NEAR(stiff.instantaneous_youngs_modulus(), 27e6, 1.0);
  EXPECT_NEAR(soft.kelvin_branches()[0].retardation_time, stiff.kelvin_branches()[0].retardation_time, 1e-12);
}

TEST_F(SweepFiles, ResumedSweepEqualsUninterruptedOne) {
  const auto c = small_config();
  SweepOptions whole;
  whole.results_path = file("whole.csv");
  whole.threads = 2;
  const auto s = run_sweep(c, whole);
  EXPECT_EQ(s.ran, 12u);
  SweepOptions parts;
  parts.results_path = file("parts.csv");
  parts.threads = 2;
  parts.stop_after = 5;
  EXPECT_EQ(run_sweep(c, parts).remaining, 7u);
  parts.stop_after = 0;
  const auto resumed = run_sweep(c, parts);
  EXPECT_EQ(resumed.already_done, 5u);
  EXPECT_EQ(resumed.ran, 7u);
  expect_same_physics(sorted(read_sweep_results(whole.results_path)), sorted(read_sweep_results(parts.results_path)));
  EXPECT_EQ(run_sweep(c, parts).ran, 0u); // nothing left
}

// Resuming with another configuration must not mix the old rows into the new sweep.
TEST_F(SweepFiles, ResumingWithAnotherConfigurationIsRefused) {
  auto c = small_config();
  SweepOptions o;
  o.results_path = file("r.csv");
  o.stop_after = 3;
  run_sweep(c, o);
  o.stop_after = 0;
  c.pressure.min *= 2.0; // moves the first point, which the finished rows include
  try {
    run_sweep(c, o);
    FAIL() << "resumed a results file made by another configuration";
  } catch (const friction_law::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another sweep configuration"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_sweep_results(o.results_path).size(), 3u); // the file is left as it was
}

TEST_F(SweepFiles, TornLastLineIsDroppedAndRecomputed) {
  const auto c = small_config();
  SweepOptions o;
  o.results_path = file("r.csv");
  o.stop_after = 3;
  run_sweep(c, o);
  {
    std::ofstream out(o.results_path, std::ios::app);
    out << "3,1,1,1000004,10000,3e-07"; // a row cut off when the process was killed
  }
  EXPECT_EQ(read_sweep_results(o.results_path).size(), 3u);
  o.stop_after = 0;
  const auto s = run_sweep(c, o);
  EXPECT_EQ(s.already_done, 3u);
  EXPECT_EQ(read_sweep_results(o.results_path).size(), 12u);
}

TEST_F(SweepFiles, MalformedMiddleLineIsAnErrorNamingTheLine) {
  {
    std::ofstream out(file("bad.csv"));
    out << sweep_csv_header << "\nnot,a,row\n1,0,1,1,1,1,1,1,1,1,1,1,1,1,1,1\n";
  }
  try {
    read_sweep_results(file("bad.csv"));
    FAIL();
  } catch (const friction_law::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

TEST_F(SweepFiles, RanksSplitTheTasks) {
  const auto c = small_config();
  std::size_t total = 0;
  for (int rank = 0; rank < 3; ++rank) {
    SweepOptions o;
    o.results_path = file("r.csv");
    o.rank = rank;
    o.ranks = 3;
    total += run_sweep(c, o).ran;
    for (const auto& row : read_sweep_results(rank_results_path(o.results_path, rank, 3)))
      EXPECT_EQ(row.index % 3, static_cast<std::size_t>(rank));
  }
  EXPECT_EQ(total, 12u);
}

TEST(SweepPhysics, RougherSurfacesAndStifferRubberGiveLessFriction) {
  auto c = small_config();
  const auto tasks = sweep_tasks(c);
  // Same sample (surface shape), same p_n = 1e5 Pa: R_a 0.3 µm against 0.6 µm.
  const SweepRow smooth = run_sweep_task(c, tasks[4]), rough = run_sweep_task(c, tasks[10]);
  EXPECT_DOUBLE_EQ(smooth.pressure, rough.pressure);
  EXPECT_GT(smooth.friction_force, rough.friction_force);
  SweepTask stiff = tasks[4];
  stiff.modulus *= 2.0;
  EXPECT_GT(smooth.friction_force, run_sweep_task(c, stiff).friction_force);
  EXPECT_NEAR(smooth.coefficient, smooth.friction_force / (smooth.pressure * c.nominal_area), 1e-15);
}
