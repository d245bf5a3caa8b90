#include "law_test_support.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>
#include <thread>
#include <vector>

using namespace law_test;

namespace {
bool same_bits(const Evaluation& a, const Evaluation& b) {
  const double x[] = {a.mu_s, a.tau_s, a.delta_l, a.dmu_dp, a.dtau_dp, a.ddelta_dp};
  const double y[] = {b.mu_s, b.tau_s, b.delta_l, b.dmu_dp, b.dtau_dp, b.ddelta_dp};
  return std::memcmp(x, y, sizeof x) == 0 && a.status == b.status && a.in_range == b.in_range;
}

// The SIMD batch against the scalar path: the same statuses, every value within batch_tolerance
// (law.hpp), d tau/dp = mu_s + p_n d mu/dp relative to mu_s, the size of its terms.
::testing::AssertionResult close(const Evaluation& a, const Evaluation& b) {
  if (a.status != b.status || a.in_range != b.in_range) return ::testing::AssertionFailure() << "status differs";
  const double x[] = {a.mu_s, a.tau_s, a.delta_l, a.dmu_dp, a.dtau_dp, a.ddelta_dp};
  const double y[] = {b.mu_s, b.tau_s, b.delta_l, b.dmu_dp, b.dtau_dp, b.ddelta_dp};
  const double scale[] = {y[0], y[1], y[2], y[3], std::max(std::abs(y[4]), y[0]), y[5]};
  for (int k = 0; k < 6; ++k)
    if (!(std::abs(x[k] - y[k]) <= batch_tolerance * std::abs(scale[k])))
      return ::testing::AssertionFailure() << "output " << k << ": " << x[k] << " vs " << y[k];
  return ::testing::AssertionSuccess();
}

// A 16^3 table on log-spaced nodes with curvature on every axis.
Law table_law_16() {
  TableGrid g{log_spaced(1e3, 1e6, 16), log_spaced(1e-7, 2e-6, 16), log_spaced(1e6, 1e8, 16)};
  std::vector<double> t(g.size()), d(g.size());
  for (std::size_t k = 0; k < 16; ++k)
    for (std::size_t j = 0; j < 16; ++j)
      for (std::size_t i = 0; i < 16; ++i) {
        const double u = std::log(g.p_n[i] / 1e4), v = std::log(g.R_a[j] / 5e-7), w = std::log(g.E[k] / 1e7);
        t[g.index(i, j, k)] = 500.0 * std::exp(1.2 * u - 0.04 * u * u - 1.3 * v - 1.5 * w + 0.05 * w * w);
        d[g.index(i, j, k)] = 3e-7 * std::exp(0.5 * u - 0.03 * u * u - 0.45 * v - 1.8 * w);
      }
  return Law(header(), TableLaw(g, t, d));
}

// A table whose p_n nodes are not log-spaced: its batch takes the scalar path.
Law uneven_table() {
  TableGrid g{{1e3, 3e3, 2e4, 1e5, 1e6}, log_spaced(1e-7, 2e-6, 3), log_spaced(1e6, 1e8, 3)};
  std::vector<double> t(g.size()), d(g.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = 2.0 + std::sin(static_cast<double>(i));
    d[i] = 1e-7 * (2.0 + std::cos(static_cast<double>(i)));
  }
  return Law(header(), TableLaw(g, t, d));
}
} // namespace

TEST(Batch, PerPointRoughnessAndModulusEqualTheScalarPathBitForBit) {
  TableGrid g{log_spaced(1e3, 1e6, 9), log_spaced(1e-7, 2e-6, 5), log_spaced(1e6, 1e8, 3)};
  std::vector<double> t(g.size());
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = 1.0 + std::sin(static_cast<double>(i)) * 0.5;
  const Law laws[] = {general_power_law(), Law(header(), CoulombLaw(0.3)), Law(header(), TableLaw(g, t))};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> p, r, e;
  for (int i = 0; i < 4096; ++i) {
    p.push_back(i % 97 == 0 ? -1.0 : 1e1 * std::pow(1e6, u(rng))); // some invalid, some outside
    r.push_back(5e-8 * std::pow(100.0, u(rng)));
    e.push_back(5e5 * std::pow(1e3, u(rng)));
  }
  for (const Law& law : laws)
    for (auto policy : {OutOfRangePolicy::clamp, OutOfRangePolicy::extrapolate, OutOfRangePolicy::error}) {
      std::vector<Evaluation> out(p.size());
      EvaluationCounters batch_counts, scalar_counts;
      const std::size_t failed = law.evaluate_batch(p, r, e, out, policy, &batch_counts);
      std::size_t scalar_failed = 0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Evaluation s = law.evaluate(p[i], r[i], e[i], policy, &scalar_counts);
        scalar_failed += !has_values(s.status);
        ASSERT_TRUE(same_bits(out[i], s)) << i;
      }
      EXPECT_EQ(failed, scalar_failed);
      EXPECT_EQ(batch_counts.evaluations, scalar_counts.evaluations);
      EXPECT_EQ(batch_counts.clamped, scalar_counts.clamped);
      EXPECT_EQ(batch_counts.errors, scalar_counts.errors);
    }
}

TEST(Batch, SharedRoughnessAndModulusMatchTheScalarPath) {
  // One R_a and E (a contact pair): the SIMD path, inside and outside the box, every kind and
  // policy. Coulomb needs no exp or log and a table without log-spaced p_n nodes takes the scalar
  // path: those agree bit for bit.
  TableGrid g{log_spaced(1e3, 1e6, 9), log_spaced(1e-7, 2e-6, 5), log_spaced(1e6, 1e8, 3)};
  std::vector<double> t(g.size()), d(g.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = 1.0 + std::sin(static_cast<double>(i)) * 0.5;
    d[i] = 1e-7 * (2.0 + std::cos(static_cast<double>(i)));
  }
  TableGrid one_p{{1e4}, log_spaced(1e-7, 2e-6, 5), log_spaced(1e6, 1e8, 3)}; // the law ignores p_n
  const Law laws[] = {general_power_law(),
                      Law(header(), CoulombLaw(0.3, 1e-6)),
                      Law(header(), TableLaw(g, t, d)),
                      Law(header(), TableLaw(g, t)),
                      uneven_table(),
                      Law(header(), TableLaw(one_p, std::vector<double>(15, 3.0))),
                      table_law_16()};
  const bool bitwise[] = {false, true, false, false, true, false, false};
  std::vector<double> p;
  for (int i = 0; i < 2000; ++i) p.push_back(i % 101 == 0 ? -5.0 : 1e-1 * std::pow(10.0, 8.0 * i / 2000.0));
  p.push_back(0.0);
  p.push_back(std::numeric_limits<double>::quiet_NaN());
  p.push_back(std::numeric_limits<double>::infinity());
  p.push_back(1e300); // extrapolated: overflows to a numerical error
  for (std::size_t k = 0; k < std::size(laws); ++k)
    for (auto policy : {OutOfRangePolicy::clamp, OutOfRangePolicy::extrapolate, OutOfRangePolicy::error})
      for (auto [r, e] : {std::pair{6e-7, 1e7}, {5e-6, 1e7}, {6e-7, 3e5}, {-1.0, 1e7}, {6e-7, std::nan("")}}) {
        std::vector<Evaluation> out(p.size());
        EvaluationCounters batch_counts, scalar_counts;
        const std::vector<double> rs{r}, es{e};
        const std::size_t failed = laws[k].evaluate_batch(p, rs, es, out, policy, &batch_counts);
        std::size_t scalar_failed = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
          const Evaluation s = laws[k].evaluate(p[i], r, e, policy, &scalar_counts);
          scalar_failed += !has_values(s.status);
          if (bitwise[k])
            ASSERT_TRUE(same_bits(out[i], s)) << k << " " << i << " " << r << " " << e;
          else
            ASSERT_TRUE(close(out[i], s)) << k << " " << i << " p = " << p[i] << " " << r << " " << e;
        }
        EXPECT_EQ(failed, scalar_failed);
        EXPECT_EQ(batch_counts.evaluations, scalar_counts.evaluations);
        EXPECT_EQ(batch_counts.clamped, scalar_counts.clamped);
        EXPECT_EQ(batch_counts.extrapolated, scalar_counts.extrapolated);
        EXPECT_EQ(batch_counts.errors, scalar_counts.errors);
      }
}

TEST(Batch, SimdLanesAndTheLoopsRemainderGiveTheSameBits) {
  // A point's result does not depend on its place in the block (vector lane or scalar remainder)
  // nor on the block's size: batch_block_size + 3 points against each point on its own.
  const Law laws[] = {general_power_law(), table_law_16()};
  std::vector<double> p;
  for (std::size_t i = 0; i < batch_block_size + 3; ++i)
    p.push_back(1e3 * std::pow(1e3, static_cast<double>(i) / 130.0));
  const std::vector<double> r{6e-7}, e{1.36e7};
  for (const Law& law : laws) {
    std::vector<Evaluation> all(p.size());
    law.evaluate_batch(p, r, e, all);
    for (std::size_t i = 0; i < p.size(); ++i) {
      std::vector<Evaluation> one(1);
      law.evaluate_batch(std::span(&p[i], 1), r, e, one);
      ASSERT_TRUE(same_bits(one[0], all[i])) << i;
    }
  }
}

TEST(Batch, OneRoughnessAndModulusForAllPoints) {
  const Law law = general_power_law();
  const std::vector<double> p{1e3, 1e4, 1e5}, r{6e-7}, e{1e7};
  std::vector<Evaluation> out(3);
  EXPECT_EQ(law.evaluate_batch(p, r, e, out), 0u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(close(out[i], law.evaluate(p[i], 6e-7, 1e7)));
}

TEST(Batch, MismatchedSizesThrowBeforeEvaluating) {
  const Law law = general_power_law();
  const std::vector<double> p{1e3, 1e4, 1e5}, r{6e-7, 6e-7}, e{1e7};
  std::vector<Evaluation> out(3);
  EXPECT_THROW(law.evaluate_batch(p, r, e, out), std::invalid_argument);
  std::vector<Evaluation> short_out(2);
  EXPECT_THROW(law.evaluate_batch(p, e, e, short_out), std::invalid_argument);
}

TEST(Law, ManyThreadsShareOneLawWithTheirOwnCounters) {
  const Law law = general_power_law();
  std::vector<double> p(20000);
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = 1e2 + 100.0 * static_cast<double>(i);
  std::vector<Evaluation> serial(p.size()), a(p.size()), b(p.size());
  law.evaluate_batch(p, std::vector<double>{6e-7}, std::vector<double>{1e7}, serial);
  EvaluationCounters ca, cb;
  const std::vector<double> r{6e-7}, e{1e7};
  std::thread ta([&] { law.evaluate_batch(p, r, e, a, &ca); });
  std::thread tb([&] { law.evaluate_batch(p, r, e, b, &cb); });
  ta.join();
  tb.join();
  for (std::size_t i = 0; i < p.size(); ++i) ASSERT_TRUE(same_bits(a[i], serial[i]) && same_bits(b[i], serial[i]));
  ca += cb;
  EXPECT_EQ(ca.evaluations, 2 * p.size());
}
