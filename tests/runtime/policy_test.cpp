#include "law_test_support.hpp"

#include <gtest/gtest.h>

#include <limits>

using namespace law_test;

namespace {
const double not_a_number = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();
struct Point {
  double p, r, e;
};

// mu = k p^(a-1) with a < 1: mu -> inf and d mu/dp -> -inf as p -> 0 without regularisation.
Law softening_law(OutOfRangePolicy policy) {
  return Law(header(policy), PowerLaw({2.0, 0.7, 0.0, 0.0}, PowerLawTerm{1e-9, 0.4, 0.0, 0.0}));
}
} // namespace

TEST(Policy, ClampEvaluatesMuAndDeltaAtTheBoxEdgeAndKeepsTauProportionalToPressure) {
  const Law law = general_power_law(OutOfRangePolicy::clamp);
  const Evaluation edge = law.evaluate(1e6, 6e-7, 1e7), above = law.evaluate(4e6, 6e-7, 1e7);
  EXPECT_EQ(above.status, Status::clamped);
  EXPECT_FALSE(above.in_range);
  EXPECT_EQ(above.mu_s, edge.mu_s);
  EXPECT_EQ(above.tau_s, edge.mu_s * 4e6);
  EXPECT_EQ(above.dmu_dp, 0.0);
  EXPECT_EQ(above.dtau_dp, edge.mu_s);
  EXPECT_EQ(above.delta_l, edge.delta_l);
  EXPECT_EQ(above.ddelta_dp, 0.0);
  const Evaluation zero = law.evaluate(0.0, 6e-7, 1e7);
  EXPECT_EQ(zero.status, Status::clamped);
  EXPECT_EQ(zero.tau_s, 0.0);
  EXPECT_EQ(zero.mu_s, law.evaluate(1e3, 6e-7, 1e7).mu_s);
}

TEST(Policy, ClampOfRoughnessKeepsThePressureDerivative) {
  const Law law = general_power_law(OutOfRangePolicy::clamp);
  const Evaluation v = law.evaluate(5e4, 1e-5, 1e7), edge = law.evaluate(5e4, 2e-6, 1e7);
  EXPECT_EQ(v.status, Status::clamped);
  EXPECT_EQ(v.tau_s, edge.tau_s);
  EXPECT_EQ(v.dmu_dp, edge.dmu_dp);
  EXPECT_NE(v.dmu_dp, 0.0);
}

TEST(Policy, ExtrapolateContinuesTheFormula) {
  const Law law = general_power_law(OutOfRangePolicy::extrapolate);
  const Evaluation v = law.evaluate(5e7, 6e-7, 1e7);
  EXPECT_EQ(v.status, Status::extrapolated);
  EXPECT_FALSE(v.in_range);
  const double tau = 6e-2 * std::pow(5e7, 1.28) * std::pow(6e-7, -1.4) * std::pow(1e7, -0.5);
  EXPECT_LT(relative(v.tau_s, tau), 1e-14);
  EXPECT_LT(relative(v.dtau_dp, 1.28 * tau / 5e7), 1e-14);
}

TEST(Policy, ErrorReturnsAStatusAndZeros) {
  const Law law = general_power_law(OutOfRangePolicy::error);
  const Evaluation v = law.evaluate(5e7, 6e-7, 1e7);
  EXPECT_EQ(v.status, Status::out_of_range);
  EXPECT_FALSE(has_values(v.status));
  EXPECT_EQ(v.mu_s, 0.0);
  EXPECT_EQ(v.tau_s, 0.0);
  EXPECT_EQ(v.delta_l, 0.0);
  EXPECT_EQ(law.evaluate(5e4, 6e-7, 1e7).status, Status::ok);
}

TEST(Policy, PerCallPolicyOverridesTheLawDefault) {
  const Law law = general_power_law(OutOfRangePolicy::error);
  EXPECT_EQ(law.evaluate(5e7, 6e-7, 1e7, OutOfRangePolicy::clamp).status, Status::clamped);
  EXPECT_EQ(law.evaluate(5e7, 6e-7, 1e7, OutOfRangePolicy::extrapolate).status, Status::extrapolated);
  EXPECT_EQ(law.evaluate(5e7, 6e-7, 1e7).status, Status::out_of_range);
}

TEST(Policy, CountersCountWhatHappened) {
  const Law law = general_power_law(OutOfRangePolicy::clamp);
  EvaluationCounters c;
  law.evaluate(5e4, 6e-7, 1e7, &c);                                // ok
  law.evaluate(5e7, 6e-7, 1e7, &c);                                // clamped
  law.evaluate(5e7, 6e-7, 1e7, OutOfRangePolicy::extrapolate, &c); // extrapolated
  law.evaluate(5e7, 6e-7, 1e7, OutOfRangePolicy::error, &c);       // error
  law.evaluate(not_a_number, 6e-7, 1e7, &c);                       // error
  EXPECT_EQ(c.evaluations, 5u);
  EXPECT_EQ(c.clamped, 1u);
  EXPECT_EQ(c.extrapolated, 1u);
  EXPECT_EQ(c.errors, 2u);
  EvaluationCounters total;
  total += c;
  total += c;
  EXPECT_EQ(total.evaluations, 10u);
}

TEST(Policy, InvalidInputsNeverGiveNaN) {
  for (const auto policy : {OutOfRangePolicy::clamp, OutOfRangePolicy::extrapolate, OutOfRangePolicy::error}) {
    const Law law = general_power_law(policy);
    const Point points[] = {{not_a_number, 6e-7, 1e7}, {5e4, not_a_number, 1e7}, {5e4, 6e-7, not_a_number},
                            {inf, 6e-7, 1e7},          {-1.0, 6e-7, 1e7},        {5e4, 0.0, 1e7},
                            {5e4, 6e-7, -inf},         {5e4, 6e-7, 0.0}};
    for (const Point& x : points) {
      const Evaluation v = law.evaluate(x.p, x.r, x.e);
      EXPECT_EQ(v.status, Status::invalid_input);
      for (double x : {v.mu_s, v.tau_s, v.delta_l, v.dmu_dp, v.dtau_dp, v.ddelta_dp}) EXPECT_EQ(x, 0.0);
    }
  }
}

TEST(Policy, OverflowFarOutsideTheBoxIsANumericalErrorNotInf) {
  const Law law(header(OutOfRangePolicy::extrapolate), PowerLaw({1.0, 1.0, -30.0, 0.0}));
  const Evaluation v = law.evaluate(5e4, 1e-300, 1e7);
  EXPECT_EQ(v.status, Status::numerical_error);
  EXPECT_EQ(v.tau_s, 0.0);
}

TEST(Regularisation, ExtrapolationBelowThePressureFloorKeepsDerivativesFinite) {
  const Law law = softening_law(OutOfRangePolicy::extrapolate);
  const double p_r = law.regularisation_pressure();
  EXPECT_EQ(p_r, 1e3 * default_regularisation_fraction);
  const Evaluation at_floor = law.evaluate(p_r, 1e-6, 1e7);
  for (double p : {0.0, 1e-12, 1e-3, 0.5 * p_r}) {
    const Evaluation v = law.evaluate(p, 1e-6, 1e7);
    EXPECT_EQ(v.status, Status::extrapolated);
    EXPECT_EQ(v.mu_s, at_floor.mu_s); // mu frozen at p_r
    EXPECT_EQ(v.dmu_dp, 0.0);
    EXPECT_EQ(v.dtau_dp, at_floor.mu_s); // tau linear in p, finite slope
    EXPECT_EQ(v.tau_s, at_floor.mu_s * p);
    EXPECT_EQ(v.delta_l, at_floor.delta_l);
    EXPECT_TRUE(std::isfinite(v.dmu_dp) && std::isfinite(v.ddelta_dp));
  }
  // tau is continuous at p_r.
  EXPECT_LT(relative(law.evaluate(p_r * (1 - 1e-12), 1e-6, 1e7).tau_s, at_floor.tau_s), 1e-10);
}

TEST(Regularisation, DerivativesMatchFiniteDifferencesNearZeroPressure) {
  const double r = 1e-6, e = 1e7;
  for (const auto policy : {OutOfRangePolicy::clamp, OutOfRangePolicy::extrapolate}) {
    const Law law = softening_law(policy);
    const double p_floor = policy == OutOfRangePolicy::clamp ? 1e3 : law.regularisation_pressure();
    // Below the floor (linear tau), and just above it (the law itself, steep mu).
    for (double p : {1e-6 * p_floor, 0.3 * p_floor, 1.5 * p_floor}) {
      const Evaluation v = law.evaluate(p, r, e, policy);
      auto at = [&](auto field) { return [&, field](double q) { return law.evaluate(q, r, e, policy).*field; }; };
      const double h = 1e-6;
      EXPECT_LT(relative(v.dtau_dp, central_difference(at(&Evaluation::tau_s), p, h)), 1e-6) << p;
      EXPECT_NEAR(v.dmu_dp, central_difference(at(&Evaluation::mu_s), p, h), 1e-6 * std::abs(v.mu_s / p)) << p;
      EXPECT_NEAR(v.ddelta_dp, central_difference(at(&Evaluation::delta_l), p, h), 1e-6 * std::abs(v.delta_l / p)) << p;
    }
  }
}

TEST(Regularisation, MustLieBetweenZeroAndTheBoxMinimum) {
  LawHeader h = header();
  h.p_n_regularisation = 2e3;
  EXPECT_THROW(Law(h, CoulombLaw(0.3)), LawError);
  h.p_n_regularisation = 10.0;
  EXPECT_EQ(Law(h, CoulombLaw(0.3)).regularisation_pressure(), 10.0);
}

TEST(Regularisation, TableAndCoulombDerivativesMatchFiniteDifferencesNearZeroPressure) {
  TableGrid g{log_spaced(1e3, 1e6, 7), {1e-7, 2e-6}, {1e6, 1e8}};
  std::vector<double> t(g.size()), d(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double p = g.p_n[i % 7];
    t[i] = 0.5 * std::pow(p, 0.8) * (1.0 + 0.01 * static_cast<double>(i / 7)); // mu ~ p^-0.2: steep at 0
    d[i] = 1e-9 * std::pow(p, 0.5);
  }
  const Law table(header(), TableLaw(g, t, d)), coulomb(header(), CoulombLaw(0.3, 1e-6));
  const double r = 3e-7, e = 2e7;
  for (const Law* law : {&table, &coulomb})
    for (const auto policy : {OutOfRangePolicy::clamp, OutOfRangePolicy::extrapolate})
      for (double p : {1e-3, 0.2, 0.5 * law->regularisation_pressure(), 3.0, 400.0, 1.3e3}) {
        const Evaluation v = law->evaluate(p, r, e, policy);
        ASSERT_TRUE(has_values(v.status));
        auto at = [&](auto field) { return [&, field](double q) { return law->evaluate(q, r, e, policy).*field; }; };
        EXPECT_LT(relative(v.dtau_dp, central_difference(at(&Evaluation::tau_s), p, 1e-7)), 1e-6) << p;
        EXPECT_NEAR(v.dmu_dp, central_difference(at(&Evaluation::mu_s), p, 1e-7), 1e-6 * v.mu_s / p) << p;
        EXPECT_NEAR(v.ddelta_dp, central_difference(at(&Evaluation::delta_l), p, 1e-7), 1e-6 * v.delta_l / p) << p;
        EXPECT_TRUE(std::isfinite(v.dmu_dp) && std::isfinite(v.dtau_dp) && std::isfinite(v.ddelta_dp));
      }
}
