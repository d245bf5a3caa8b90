#include "law_test_support.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace law_test;

namespace {

double curved(double p, double r, double e) {
  const double u = std::log(p / 1e4), v = std::log(r / 5e-7), w = std::log(e / 1e7);
  return 500.0 * std::exp(1.2 * u - 0.04 * u * u - 1.3 * v + 0.1 * v * v - 1.5 * w + 0.05 * w * w + 0.03 * u * w);
}

TableLaw sampled(const std::function<double(double, double, double)>& tau, std::size_t np, std::size_t nr,
                 std::size_t ne) {
  const ValidityBox b = header().box;
  TableGrid g{log_spaced(b.p_n.min, b.p_n.max, np), log_spaced(b.R_a.min, b.R_a.max, nr),
              log_spaced(b.E.min, b.E.max, ne)};
  std::vector<double> t(g.size()), d(g.size());
  for (std::size_t k = 0; k < ne; ++k)
    for (std::size_t j = 0; j < nr; ++j)
      for (std::size_t i = 0; i < np; ++i) {
        t[g.index(i, j, k)] = tau(g.p_n[i], g.R_a[j], g.E[k]);
        d[g.index(i, j, k)] = 1e-6 * std::sqrt(tau(g.p_n[i], g.R_a[j], g.E[k]) / 500.0);
      }
  return TableLaw(std::move(g), std::move(t), std::move(d));
}

} // namespace

TEST(TableLaw, ReproducesGridValuesAtTheNodes) {
  const TableLaw t = sampled(curved, 5, 4, 3);
  const Law law(header(), t);
  const TableGrid& g = t.grid();
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t j = 0; j < 4; ++j)
      for (std::size_t i = 0; i < 5; ++i) {
        const Evaluation v = law.evaluate(g.p_n[i], g.R_a[j], g.E[k]);
        ASSERT_EQ(v.status, Status::ok);
        EXPECT_LT(relative(v.tau_s, t.tau_s()[g.index(i, j, k)]), 1e-14);
        EXPECT_LT(relative(v.delta_l, t.delta_l()[g.index(i, j, k)]), 1e-14);
      }
}

TEST(TableLaw, ReproducesAPowerLawExactlyBetweenNodes) {
  // ln tau is affine in the log coordinates: multilinear interpolation in log space is exact.
  const auto power = [](double p, double r, double e) {
    return 6e-2 * std::pow(p, 1.28) * std::pow(r, -1.4) * std::pow(e, -0.5);
  };
  const Law law(header(), sampled(power, 4, 4, 4));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 1000; ++n) {
    const double p = 1e3 * std::pow(1e3, u(rng)), r = 1e-7 * std::pow(20.0, u(rng)), e = 1e6 * std::pow(100.0, u(rng));
    const Evaluation v = law.evaluate(p, r, e);
    EXPECT_LT(relative(v.tau_s, power(p, r, e)), 1e-13);
    EXPECT_LT(relative(v.dtau_dp, 1.28 * power(p, r, e) / p), 1e-12);
  }
}

TEST(TableLaw, DerivativesMatchCentralDifferencesInsideCells) {
  const TableLaw t = sampled(curved, 8, 6, 5);
  const Law law(header(), t);
  const double r = 3.3e-7, e = 2.2e7;
  for (double p : {1.5e3, 2.5e4, 4.4e5}) { // away from nodes: the slope jumps there
    const Evaluation v = law.evaluate(p, r, e);
    auto at = [&](auto field) { return [&, field](double q) { return law.evaluate(q, r, e).*field; }; };
    EXPECT_LT(relative(v.dmu_dp, central_difference(at(&Evaluation::mu_s), p, 1e-6)), 1e-6) << p;
    EXPECT_LT(relative(v.dtau_dp, central_difference(at(&Evaluation::tau_s), p, 1e-6)), 1e-6) << p;
    EXPECT_LT(relative(v.ddelta_dp, central_difference(at(&Evaluation::delta_l), p, 1e-6)), 1e-6) << p;
  }
}

TEST(TableLaw, DegenerateAxesMakeTheLawConstantAlongThem) {
  const auto f = [](double p, double, double) { return 0.01 * std::pow(p, 1.2); };
  const TableLaw t = sampled(f, 6, 1, 1);
  LawHeader h = header();
  const Law law(h, t);
  const Evaluation a = law.evaluate(3e4, 1e-7, 1e6), b = law.evaluate(3e4, 2e-6, 1e8);
  EXPECT_EQ(a.tau_s, b.tau_s);
  EXPECT_LT(relative(a.tau_s, f(3e4, 0, 0)), 1e-13);
  // A 1x1x1 table: a constant tau_s.
  const Law single(header(), TableLaw(TableGrid{{1e4}, {1e-6}, {1e7}}, {42.0}));
  EXPECT_LT(relative(single.evaluate(5e5, 1e-6, 1e7).tau_s, 42.0), 1e-15);
  EXPECT_EQ(single.evaluate(5e5, 1e-6, 1e7).dtau_dp, 0.0);
}

TEST(TableLaw, UnevenNodesAreSearched) {
  const auto f = [](double p, double, double) { return 0.01 * std::pow(p, 1.2); };
  TableGrid g{{1e3, 2e3, 3e4, 1e6}, {1e-7, 2e-6}, {1e6, 1e8}};
  std::vector<double> t(g.size());
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t j = 0; j < 2; ++j)
      for (std::size_t i = 0; i < 4; ++i) t[g.index(i, j, k)] = f(g.p_n[i], 0, 0);
  const Law law(header(), TableLaw(g, t));
  for (double p : {1e3, 1.5e3, 2e3, 5e3, 3e4, 7e5, 1e6})
    EXPECT_LT(relative(law.evaluate(p, 1e-6, 1e7).tau_s, f(p, 0, 0)), 1e-13);
}

TEST(TableLaw, RejectsBadGridsNamingTheField) {
  auto field_of = [](TableGrid g, std::vector<double> v) {
    try {
      TableLaw t(std::move(g), std::move(v));
    } catch (const LawError& e) {
      return e.field();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(field_of({{1e3, 1e4, 5e3}, {1e-6}, {1e7}}, {1, 2, 3}), "grid.p_n[2]");
  EXPECT_EQ(field_of({{1e3, 1e4}, {-1e-6}, {1e7}}, {1, 2}), "grid.R_a[0]");
  EXPECT_EQ(field_of({{1e3, 1e4}, {1e-6}, {}}, {}), "grid.E");
  EXPECT_EQ(field_of({{1e3, 1e4}, {1e-6}, {1e7}}, {1, 2, 3}), "tau_s");
  EXPECT_EQ(field_of({{1e3, 1e4}, {1e-6}, {1e7}}, {1, 0}), "tau_s[1]");
}

TEST(TableLaw, BoxMustLieInsideTheGrid) {
  LawHeader h = header();
  h.box.p_n = {1e2, 1e6};
  try {
    Law law(h, sampled(curved, 4, 4, 4));
    FAIL();
  } catch (const LawError& e) {
    EXPECT_EQ(e.field(), "box.p_n.min");
  }
}

TEST(TableLaw, LogSpacedEndsAreExact) {
  const auto v = log_spaced(1e3, 1e6, 16);
  EXPECT_EQ(v.front(), 1e3);
  EXPECT_EQ(v.back(), 1e6);
  EXPECT_EQ(log_spaced(1e3, 1e6, 4)[1], 1e4);
  EXPECT_NEAR(v[5], 1e4, 1e-9);
}
