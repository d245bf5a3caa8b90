#include "friction_law/runtime/stick_slip.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <thread>
#include <type_traits>
#include <vector>

using namespace friction_law::runtime;

namespace {

using Vec = std::array<double, 2>;
constexpr double qnan = std::numeric_limits<double>::quiet_NaN();
constexpr double pinf = std::numeric_limits<double>::infinity();
constexpr double eps = std::numeric_limits<double>::epsilon();

// A power law of the chapter 7 shape: tau_s = mu0 p^a (mu = 0.0082 p^0.28 for a = 1.28), delta_l = c p^b.
// c = 0 gives delta_l = 0, a Coulomb-like law without a limiting displacement.
struct TestLaw {
  double mu0 = 0.0082, a = 1.28, c = 2e-9, b = 0.4;
  LawPoint at(double p) const {
    const double tau = mu0 * std::pow(p, a), delta = c * std::pow(p, b);
    return {tau, a * tau / p, delta, b * delta / p};
  }
};

// k_t and the traction limit exactly as the update computes them (for bitwise checks).
double stiffness(const LawPoint& l, const StickSlipSettings& s = {}) {
  return l.tau_s / (l.delta_l > s.delta_min ? l.delta_l : s.delta_min);
}
double tau_limit(const LawPoint& l, const SlipState& start, const StickSlipSettings& s = {}) {
  return (start.sliding ? s.dynamic_ratio : 1.0) * l.tau_s;
}

StickSlipResult update(int n, const StickSlipInput& in, const SlipState& start, const StickSlipSettings& s = {}) {
  StickSlipResult r;
  EXPECT_EQ(update_stick_slip(n, in, start, r, s), UpdateStatus::ok);
  return r;
}

StickSlipResult update_at(int n, const TestLaw& law, double p, Vec dg, const SlipState& start,
                          const StickSlipSettings& s = {}) {
  return update(n, {law.at(p), p, dg, false}, start, s);
}

double norm(int n, const Vec& v) { return n == 1 ? std::fabs(v[0]) : std::hypot(v[0], v[1]); }

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

void expect_identical(const StickSlipResult& a, const StickSlipResult& b) {
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(bits(a.traction[i]), bits(b.traction[i]));
    EXPECT_EQ(bits(a.dtau_dp[i]), bits(b.dtau_dp[i]));
    EXPECT_EQ(bits(a.plastic_slip[i]), bits(b.plastic_slip[i]));
    EXPECT_EQ(bits(a.state.elastic_slip[i]), bits(b.state.elastic_slip[i]));
  }
  for (int i = 0; i < 4; ++i) EXPECT_EQ(bits(a.dtau_dgamma[i]), bits(b.dtau_dgamma[i]));
  EXPECT_EQ(bits(a.dissipation_increment), bits(b.dissipation_increment));
  EXPECT_EQ(bits(a.state.accumulated_slip), bits(b.state.accumulated_slip));
  EXPECT_EQ(bits(a.state.dissipation), bits(b.state.dissipation));
  EXPECT_EQ(a.state.sliding, b.state.sliding);
  EXPECT_EQ(a.branch, b.branch);
}

void expect_rel(double actual, double expected, double rel = 1e-13) {
  EXPECT_NEAR(actual, expected, rel * std::fabs(expected)) << "expected " << expected;
}

// A result filled with a sentinel, to see that failing calls leave it alone.
StickSlipResult sentinel() {
  StickSlipResult r;
  r.traction = {-7.0, -7.0};
  r.dtau_dgamma = {-7.0, -7.0, -7.0, -7.0};
  r.dtau_dp = {-7.0, -7.0};
  r.plastic_slip = {-7.0, -7.0};
  r.dissipation_increment = -7.0;
  r.state = {{-7.0, -7.0}, -7.0, -7.0, true};
  r.branch = Branch::slip;
  return r;
}

// Central differences of the traction in Delta gamma_j and in p (the law re-evaluated at p +- h),
// against the consistent tangents; tolerance relative to the largest tangent entry.
void check_tangents(int n, const TestLaw& law, double p, Vec dg, const SlipState& start, Branch branch,
                    const StickSlipSettings& s = {}) {
  const StickSlipResult r = update_at(n, law, p, dg, start, s);
  ASSERT_EQ(r.branch, branch);
  double scale = 0.0;
  for (double d : r.dtau_dgamma) scale = std::max(scale, std::fabs(d));
  const double h = 1e-5 * std::max(norm(n, dg), law.at(p).delta_l + s.delta_min);
  for (int j = 0; j < n; ++j) {
    Vec plus = dg, minus = dg;
    plus[j] += h;
    minus[j] -= h;
    const StickSlipResult rp = update_at(n, law, p, plus, start, s), rm = update_at(n, law, p, minus, start, s);
    ASSERT_EQ(rp.branch, branch);
    ASSERT_EQ(rm.branch, branch);
    for (int i = 0; i < n; ++i) {
      const double fd = (rp.traction[i] - rm.traction[i]) / (2.0 * h);
      EXPECT_NEAR(r.dtau_dgamma[i * 2 + j], fd, 1e-6 * scale) << "d tau_" << i << "/d gamma_" << j;
    }
  }
  const double hp = 1e-6 * p;
  const StickSlipResult rp = update_at(n, law, p + hp, dg, start, s), rm = update_at(n, law, p - hp, dg, start, s);
  ASSERT_EQ(rp.branch, branch);
  ASSERT_EQ(rm.branch, branch);
  const double pscale = std::max(std::fabs(r.dtau_dp[0]), std::fabs(r.dtau_dp[1]));
  ASSERT_GT(pscale, 0.0);
  for (int i = 0; i < n; ++i) {
    const double fd = (rp.traction[i] - rm.traction[i]) / (2.0 * hp);
    EXPECT_NEAR(r.dtau_dp[i], fd, 1e-6 * pscale) << "d tau_" << i << "/d p";
  }
}

SlipState stretched(Vec gamma_e, bool sliding = false) { return {gamma_e, 0.0, 0.0, sliding}; }

} // namespace

// ---------------------------------------------------------------------------------------------
// Consistent tangents

TEST(StickSlipTangents, StickBranch1D) {
  const TestLaw law;
  const double p = 1e6, d = law.at(p).delta_l;
  check_tangents(1, law, p, {0.3 * d, 0.0}, stretched({0.2 * d, 0.0}), Branch::stick);
  check_tangents(1, law, p, {-0.5 * d, 0.0}, stretched({-0.1 * d, 0.0}), Branch::stick);
}

TEST(StickSlipTangents, SlipBranch1D) {
  const TestLaw law;
  const double p = 1e6, d = law.at(p).delta_l;
  check_tangents(1, law, p, {1.5 * d, 0.0}, stretched({0.4 * d, 0.0}), Branch::slip);
  check_tangents(1, law, p, {-3.0 * d, 0.0}, stretched({0.9 * d, 0.0}), Branch::slip);
  // 1D radial return: the traction no longer depends on the slip at all.
  EXPECT_EQ(update_at(1, law, p, {2 * d, 0.0}, {}).dtau_dgamma[0], 0.0);
}

TEST(StickSlipTangents, StickBranch2D) {
  const TestLaw law;
  const double p = 3e5, d = law.at(p).delta_l;
  check_tangents(2, law, p, {0.3 * d, -0.2 * d}, stretched({0.1 * d, 0.4 * d}), Branch::stick);
}

TEST(StickSlipTangents, SlipBranch2DIncludingDirectionTerm) {
  const TestLaw law;
  const double p = 3e5, d = law.at(p).delta_l;
  check_tangents(2, law, p, {1.1 * d, -0.7 * d}, stretched({0.3 * d, 0.5 * d}), Branch::slip);
  check_tangents(2, law, p, {-2.0 * d, 0.4 * d}, stretched({0.6 * d, -0.6 * d}), Branch::slip);
  const StickSlipResult r = update_at(2, law, p, {1.1 * d, -0.7 * d}, stretched({0.3 * d, 0.5 * d}));
  EXPECT_NE(r.dtau_dgamma[1], 0.0); // the off-diagonal direction term is really there
}

TEST(StickSlipTangents, DynamicCoefficientWhileSliding) {
  const TestLaw law;
  const StickSlipSettings s{.dynamic_ratio = 0.7};
  const double p = 1e6, d = law.at(p).delta_l;
  check_tangents(2, law, p, {0.9 * d, 0.2 * d}, stretched({0.5 * d, 0.3 * d}, true), Branch::slip, s);
  check_tangents(1, law, p, {-0.5 * d, 0.0}, stretched({0.7 * d, 0.0}, true), Branch::stick, s);
}

TEST(StickSlipTangents, FlooredDeltaRigidPlasticLimit) {
  const TestLaw coulomb{.mu0 = 0.3, .a = 1.0, .c = 0.0, .b = 0.0}; // delta_l = 0: k_t = tau_s/delta_min
  const StickSlipSettings s;
  check_tangents(2, coulomb, 1e6, {0.2e-9, 0.1e-9}, stretched({0.1e-9, 0.0}), Branch::stick, s);
  check_tangents(2, coulomb, 1e6, {2e-9, 1e-9}, stretched({0.1e-9, 0.0}), Branch::slip, s);
}

// ---------------------------------------------------------------------------------------------
// Invariants over random increments

TEST(StickSlipInvariants, RandomIncrementsStayInsideTheLimitAndDissipate) {
  const TestLaw law;
  for (const double ratio : {1.0, 0.8}) {
    const StickSlipSettings s{.dynamic_ratio = ratio};
    for (const int n : {1, 2}) {
      std::mt19937_64 rng(1234 + n);
      std::uniform_real_distribution<double> unit(-1.0, 1.0), logp(2.0, 7.0);
      SlipState state;
      int sticks = 0, slips = 0, opens = 0;
      for (int step = 0; step < 20000; ++step) {
        const double p = step % 97 == 0 ? 0.0 : std::pow(10.0, logp(rng));
        const LawPoint lp = law.at(p > 0 ? p : 1.0);
        const double d = lp.delta_l;
        const Vec dg{2.0 * d * unit(rng), n == 2 ? 2.0 * d * unit(rng) : 0.0};
        const StickSlipResult r = update(n, {lp, p, dg, false}, state, s);
        const double t = norm(n, r.traction), lim = tau_limit(lp, state, s);
        if (r.branch != Branch::open) {
          EXPECT_LE(t, lim * (1.0 + 4.0 * eps));
        }
        EXPECT_GE(r.dissipation_increment, 0.0);
        double work = 0.0;
        for (int i = 0; i < n; ++i) work += r.traction[i] * r.plastic_slip[i];
        EXPECT_NEAR(r.dissipation_increment, work, 1e-14 * lim * d + 1e-12 * work);
        if (r.branch == Branch::stick) {
          ++sticks;
          const double k = stiffness(lp, s);
          for (int i = 0; i < n; ++i) {
            EXPECT_EQ(r.traction[i], k * (state.elastic_slip[i] + dg[i]));
            EXPECT_EQ(r.plastic_slip[i], 0.0);
          }
        } else if (r.branch == Branch::slip) {
          ++slips;
          EXPECT_GT(norm(n, r.plastic_slip), 0.0);
          // The spring keeps the elastic part: gamma_e + Delta gamma = gamma_e,new + Delta gamma_slip.
          for (int i = 0; i < n; ++i)
            EXPECT_NEAR(state.elastic_slip[i] + dg[i], r.state.elastic_slip[i] + r.plastic_slip[i], 1e-14 * d * 10);
        } else {
          ++opens;
          EXPECT_EQ(p, 0.0);
        }
        EXPECT_GE(r.state.dissipation, state.dissipation);
        state = r.state;
      }
      EXPECT_GT(sticks, 1000);
      EXPECT_GT(slips, 1000);
      EXPECT_GT(opens, 100);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Onset of gross sliding at delta_l

TEST(StickSlipOnset, MonotonicLoadingSlidesExactlyAtDeltaL) {
  // delta_l = 2^-21 m and steps of delta_l/64: every partial sum is exact in binary.
  const double delta = std::ldexp(1.0, -21), tau = 2e5;
  const LawPoint lp{tau, 0.3, delta, 1e-12};
  SlipState state;
  for (int step = 1; step <= 64; ++step) {
    const StickSlipResult r = update(1, {lp, 1e6, {delta / 64, 0.0}, false}, state);
    ASSERT_EQ(r.branch, Branch::stick) << "step " << step;
    EXPECT_EQ(r.state.elastic_slip[0], step * (delta / 64));
    state = r.state;
  }
  expect_rel(update(1, {lp, 1e6, {0.0, 0.0}, false}, state).traction[0], tau, 2 * eps);
  const StickSlipResult r = update(1, {lp, 1e6, {delta / 64, 0.0}, false}, state);
  EXPECT_EQ(r.branch, Branch::slip);
  EXPECT_EQ(r.traction[0], tau);
  EXPECT_EQ(r.state.elastic_slip[0], delta);
  EXPECT_EQ(r.plastic_slip[0], delta / 64);
}

TEST(StickSlipOnset, OneStepEitherSideOfDeltaLIn2D) {
  const TestLaw law;
  const double p = 2e5;
  const LawPoint lp = law.at(p);
  const double c = 0.6, s = 0.8; // a direction off the axes
  for (const double f : {1.0 - 1e-12, 1.0 + 1e-12}) {
    const double u = f * lp.delta_l;
    const StickSlipResult r = update(2, {lp, p, {c * u, s * u}, false}, {});
    EXPECT_EQ(r.branch, f < 1.0 ? Branch::stick : Branch::slip);
    expect_rel(norm(2, r.traction), lp.tau_s, 1e-11);
  }
}

// ---------------------------------------------------------------------------------------------
// A replayed load history against tractions written out by hand

TEST(StickSlipHistory, StickSlipReversalOpenRecloseCutBack1D) {
  // Closed: tau_s = 4e5 Pa, delta_l = 1e-6 m, so k_t = 4e11 Pa/m.
  const LawPoint a{4e5, 0.4, 1e-6, 1e-13};
  // Re-closed at half the pressure: tau_s = 1.5e5 Pa, delta_l = 0.75e-6 m, k_t = 2e11 Pa/m.
  const LawPoint b{1.5e5, 0.3, 0.75e-6, 1e-12};
  SlipState st;

  // 1. stick: u = 0.5e-6, tau = 4e11 * 0.5e-6 = 2e5.
  StickSlipResult r = update(1, {a, 1e6, {0.5e-6, 0}, false}, st);
  EXPECT_EQ(r.branch, Branch::stick);
  expect_rel(r.traction[0], 2e5);
  expect_rel(r.dtau_dgamma[0], 4e11);
  expect_rel(r.dtau_dp[0], (0.4 - 4e11 * 1e-13) / 1e-6 * 0.5e-6); // dk/dp u = (tau' - k delta')/delta u
  st = r.state;

  // 2. slip: u = 1.5e-6 > 1e-6, tau = 4e5, gamma_e = 1e-6, slip 0.5e-6, work 4e5 * 0.5e-6 = 0.2 J/m^2.
  r = update(1, {a, 1e6, {1.0e-6, 0}, false}, st);
  EXPECT_EQ(r.branch, Branch::slip);
  expect_rel(r.traction[0], 4e5);
  expect_rel(r.state.elastic_slip[0], 1e-6);
  expect_rel(r.plastic_slip[0], 0.5e-6);
  expect_rel(r.dissipation_increment, 0.2);
  expect_rel(r.dtau_dp[0], 0.4);
  EXPECT_EQ(r.dtau_dgamma[0], 0.0);
  EXPECT_TRUE(r.state.sliding);
  st = r.state;

  // 3. reversal: u = 1e-6 - 0.5e-6 = 0.5e-6, stick again, tau = 2e5.
  r = update(1, {a, 1e6, {-0.5e-6, 0}, false}, st);
  EXPECT_EQ(r.branch, Branch::stick);
  expect_rel(r.traction[0], 2e5);
  EXPECT_FALSE(r.state.sliding);
  st = r.state;

  // 4. slip backwards: u = 0.5e-6 - 2e-6 = -1.5e-6, tau = -4e5, slip -0.5e-6, total work 0.4.
  r = update(1, {a, 1e6, {-2.0e-6, 0}, false}, st);
  EXPECT_EQ(r.branch, Branch::slip);
  expect_rel(r.traction[0], -4e5);
  expect_rel(r.state.elastic_slip[0], -1e-6);
  expect_rel(r.dissipation_increment, 0.2);
  expect_rel(r.state.dissipation, 0.4);
  expect_rel(r.state.accumulated_slip, 1e-6);
  st = r.state;

  // 5. open (solver flag, and p = 0): zero traction, spring released, history kept.
  for (const StickSlipInput& in : {StickSlipInput{a, 1e6, {3e-6, 0}, true}, StickSlipInput{a, 0.0, {3e-6, 0}, false}}) {
    r = update(1, in, st);
    EXPECT_EQ(r.branch, Branch::open);
    EXPECT_EQ(r.traction[0], 0.0);
    EXPECT_EQ(r.dtau_dgamma[0], 0.0);
    EXPECT_EQ(r.state.elastic_slip[0], 0.0);
    expect_rel(r.state.dissipation, 0.4);
    expect_rel(r.state.accumulated_slip, 1e-6);
  }
  st = r.state;

  // 6. re-close at p = 5e5 from zero elastic slip: u = 0.25e-6, tau = 2e11 * 0.25e-6 = 5e4.
  r = update(1, {b, 5e5, {0.25e-6, 0}, false}, st);
  EXPECT_EQ(r.branch, Branch::stick);
  expect_rel(r.traction[0], 5e4);
  const SlipState before_7 = r.state;

  // 7. slip: u = 1.25e-6 > 0.75e-6, tau = 1.5e5, slip 0.5e-6, work 0.075, total 0.475.
  const StickSlipResult full = update(1, {b, 5e5, {1.0e-6, 0}, false}, before_7);
  EXPECT_EQ(full.branch, Branch::slip);
  expect_rel(full.traction[0], 1.5e5);
  expect_rel(full.dissipation_increment, 0.075);
  expect_rel(full.state.dissipation, 0.475);
  expect_rel(full.state.accumulated_slip, 1.5e-6);

  // 8. cut-back: the solver rejects step 7 and retries a quarter of it from the same start state:
  // u = 0.25e-6 + 0.25e-6 = 0.5e-6, stick, tau = 1e5, nothing of the rejected attempt left behind.
  r = update(1, {b, 5e5, {0.25e-6, 0}, false}, before_7);
  EXPECT_EQ(r.branch, Branch::stick);
  expect_rel(r.traction[0], 1e5);
  expect_rel(r.state.dissipation, 0.4);
  // ... and replaying the full increment again gives the first answer bit for bit.
  expect_identical(update(1, {b, 5e5, {1.0e-6, 0}, false}, before_7), full);
}

TEST(StickSlipHistory, PressureChangeAtFixedStretch) {
  const LawPoint high{4e5, 0.4, 1e-6, 1e-13};     // k_t = 4e11
  const LawPoint low{1.5e5, 0.3, 0.75e-6, 1e-12}; // k_t = 2e11
  // Stuck at gamma_e = 0.8e-6 under the high pressure: tau = 3.2e5.
  StickSlipResult r = update(1, {high, 1e6, {0.8e-6, 0}, false}, {});
  ASSERT_EQ(r.branch, Branch::stick);
  expect_rel(r.traction[0], 3.2e5);
  // The pressure drops with no slip increment: 0.8e-6 > delta_l = 0.75e-6, the contact slips by
  // 0.05e-6 at tau = 1.5e5 and dissipates 1.5e5 * 0.05e-6 = 7.5e-3 J/m^2.
  r = update(1, {low, 5e5, {0.0, 0}, false}, r.state);
  ASSERT_EQ(r.branch, Branch::slip);
  expect_rel(r.traction[0], 1.5e5);
  expect_rel(r.plastic_slip[0], 0.05e-6, 1e-9);
  expect_rel(r.dissipation_increment, 7.5e-3, 1e-9);
  // Back up to the high pressure at the same stretch 0.75e-6: stick, tau = 4e11 * 0.75e-6 = 3e5.
  r = update(1, {high, 1e6, {0.0, 0}, false}, r.state);
  ASSERT_EQ(r.branch, Branch::stick);
  expect_rel(r.traction[0], 3e5);
}

TEST(StickSlipHistory, SlipChangingDirection2D) {
  const LawPoint a{4e5, 0.4, 1e-6, 1e-13}; // k_t = 4e11
  // Stick at gamma_e = (0.6e-6, 0): tau = (2.4e5, 0).
  StickSlipResult r = update(2, {a, 1e6, {0.6e-6, 0.0}, false}, {});
  ASSERT_EQ(r.branch, Branch::stick);
  expect_rel(r.traction[0], 2.4e5);
  EXPECT_EQ(r.traction[1], 0.0);
  // Push sideways: u = (1.2e-6, 1.6e-6), |u| = 2e-6, n = (0.6, 0.8): tau = 4e5 n = (2.4e5, 3.2e5),
  // gamma_e = 1e-6 n, slip = 1e-6 n, work = 4e5 * 1e-6 = 0.4,
  // d tau/d gamma = 4e5/2e-6 (I - n n) = 2e11 [[0.64, -0.48], [-0.48, 0.36]].
  r = update(2, {a, 1e6, {0.6e-6, 1.6e-6}, false}, r.state);
  ASSERT_EQ(r.branch, Branch::slip);
  expect_rel(r.traction[0], 2.4e5);
  expect_rel(r.traction[1], 3.2e5);
  expect_rel(r.state.elastic_slip[0], 0.6e-6);
  expect_rel(r.state.elastic_slip[1], 0.8e-6);
  expect_rel(r.plastic_slip[0], 0.6e-6);
  expect_rel(r.plastic_slip[1], 0.8e-6);
  expect_rel(r.dissipation_increment, 0.4);
  expect_rel(r.dtau_dgamma[0], 1.28e11);
  expect_rel(r.dtau_dgamma[1], -0.96e11);
  expect_rel(r.dtau_dgamma[2], -0.96e11);
  expect_rel(r.dtau_dgamma[3], 0.72e11);
  expect_rel(r.dtau_dp[0], 0.4 * 0.6);
  expect_rel(r.dtau_dp[1], 0.4 * 0.8);
}

TEST(StickSlipHistory, DynamicCoefficientDropsAndRecovers) {
  const LawPoint a{4e5, 0.4, 1e-6, 0.0}; // k_t = 4e11
  const StickSlipSettings s{.dynamic_ratio = 0.75};
  // Break away at the static limit: tau = 4e5, gamma_e = 1e-6.
  StickSlipResult r = update(1, {a, 1e6, {2e-6, 0}, false}, {}, s);
  ASSERT_EQ(r.branch, Branch::slip);
  expect_rel(r.traction[0], 4e5);
  // Keep sliding: limit 0.75 * 4e5 = 3e5, threshold 0.75e-6; u = 1.5e-6 gives slip 0.75e-6, work 0.225.
  r = update(1, {a, 1e6, {0.5e-6, 0}, false}, r.state, s);
  ASSERT_EQ(r.branch, Branch::slip);
  expect_rel(r.traction[0], 3e5);
  expect_rel(r.state.elastic_slip[0], 0.75e-6);
  expect_rel(r.dissipation_increment, 0.225);
  // Reverse a little: u = 0.5e-6 <= 0.75e-6, stick with tau = 2e5; the static limit is back.
  r = update(1, {a, 1e6, {-0.25e-6, 0}, false}, r.state, s);
  ASSERT_EQ(r.branch, Branch::stick);
  expect_rel(r.traction[0], 2e5);
  EXPECT_FALSE(r.state.sliding);
  // Forward to u = 0.95e-6: above the dynamic threshold but below delta_l, so it sticks.
  r = update(1, {a, 1e6, {0.45e-6, 0}, false}, r.state, s);
  EXPECT_EQ(r.branch, Branch::stick);
  expect_rel(r.traction[0], 3.8e5);
}

// ---------------------------------------------------------------------------------------------
// The array call

TEST(StickSlipBatch, BitIdenticalToScalarCalls) {
  const TestLaw law;
  for (const int n : {1, 2}) {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), logp(1.0, 8.0);
    const std::size_t count = 4096;
    std::vector<StickSlipInput> in(count);
    std::vector<SlipState> start(count);
    for (std::size_t i = 0; i < count; ++i) {
      const double p = i % 50 == 0 ? -1.0 : std::pow(10.0, logp(rng));
      const LawPoint lp = law.at(std::fabs(p));
      in[i] = {lp, p, {2 * lp.delta_l * unit(rng), 2 * lp.delta_l * unit(rng)}, i % 77 == 0};
      start[i] = {{lp.delta_l * unit(rng), lp.delta_l * unit(rng)}, 1e-6, 0.1, i % 3 == 0};
    }
    in[100].slip_increment[0] = qnan; // one bad point in the middle
    const StickSlipSettings s{.dynamic_ratio = 0.9};
    std::vector<StickSlipResult> out(count, sentinel());
    std::vector<UpdateStatus> status(count);
    EXPECT_EQ(update_stick_slip(n, in, start, out, status, s), UpdateStatus::invalid_input);
    int branches[3] = {0, 0, 0};
    for (std::size_t i = 0; i < count; ++i) {
      StickSlipResult scalar = sentinel();
      EXPECT_EQ(update_stick_slip(n, in[i], start[i], scalar, s), status[i]);
      expect_identical(out[i], scalar);
      ++branches[static_cast<int>(scalar.branch)];
    }
    EXPECT_EQ(status[100], UpdateStatus::invalid_input);
    expect_identical(out[100], sentinel());
    EXPECT_GT(branches[0], 500);
    EXPECT_GT(branches[1], 500);
    EXPECT_GT(branches[2], 50);
  }
}

TEST(StickSlipBatch, SizeMismatchWritesNothing) {
  std::vector<StickSlipInput> in(3);
  std::vector<SlipState> start(3);
  std::vector<StickSlipResult> out(2, sentinel());
  std::vector<UpdateStatus> status(3, UpdateStatus::numerical_error);
  EXPECT_EQ(update_stick_slip(1, in, start, out, status), UpdateStatus::size_mismatch);
  expect_identical(out[0], sentinel());
  EXPECT_EQ(status[0], UpdateStatus::numerical_error);
}

// ---------------------------------------------------------------------------------------------
// Extremes and bad input

TEST(StickSlipExtremes, TinyAndHugePressure) {
  const TestLaw law;
  for (const double p : {1e-6, 1e9}) {
    const LawPoint lp = law.at(p);
    for (const double f : {1e-4, 0.5, 2.0, 1e6}) {
      for (const int n : {1, 2}) {
        const double u = f * std::max(lp.delta_l, StickSlipSettings{}.delta_min);
        const StickSlipResult r = update(n, {lp, p, {u, n == 2 ? -u : 0.0}, false}, {});
        EXPECT_EQ(r.branch, f < 1.0 ? Branch::stick : Branch::slip) << "p " << p << " f " << f;
        EXPECT_LE(norm(n, r.traction), lp.tau_s * (1 + 4 * eps));
        EXPECT_GE(r.dissipation_increment, 0.0);
      }
    }
  }
  // At p = 1e-6 this law has delta_l ~ 8e-12 m, below the floor: the spring slides at delta_min.
  const LawPoint lp = law.at(1e-6);
  ASSERT_LT(lp.delta_l, 1e-9);
  const StickSlipResult r = update(1, {lp, 1e-6, {0.5e-9, 0}, false}, {});
  expect_rel(r.traction[0], 0.5 * lp.tau_s, 1e-12);
}

TEST(StickSlipExtremes, ZeroStrengthAtPositivePressure) {
  const LawPoint zero{0.0, 0.0, 0.0, 0.0}; // tau_s = 0 and delta_l = 0: k_t = 0, no division by zero
  for (const double dg : {0.0, 1e-10, 1e-3}) {
    const StickSlipResult r = update(2, {zero, 1e-300, {dg, dg}, false}, {});
    EXPECT_EQ(r.traction[0], 0.0);
    EXPECT_EQ(r.traction[1], 0.0);
    EXPECT_EQ(r.dissipation_increment, 0.0);
    EXPECT_EQ(r.branch, dg < 1e-9 ? Branch::stick : Branch::slip);
  }
}

TEST(StickSlipExtremes, TinyAndHugeDeltaL) {
  // delta_l = 1e-12 m < delta_min = 1e-9 m: rigid-plastic with k_t = tau_s/delta_min.
  const LawPoint tiny{1e5, 0.2, 1e-12, 1e-18};
  StickSlipResult r = update(1, {tiny, 5e5, {0.5e-9, 0}, false}, {});
  EXPECT_EQ(r.branch, Branch::stick);
  expect_rel(r.dtau_dgamma[0], 1e5 / 1e-9);
  expect_rel(r.traction[0], 5e4);
  expect_rel(r.dtau_dp[0], 0.2 / 1e-9 * 0.5e-9); // floor: delta no longer depends on p
  r = update(1, {tiny, 5e5, {2e-9, 0}, false}, {});
  EXPECT_EQ(r.branch, Branch::slip);
  expect_rel(r.traction[0], 1e5);
  // delta_l = 1e-3 m: a soft spring, 0.1 mm of slip is still stick.
  const LawPoint huge{1e5, 0.2, 1e-3, 1e-9};
  r = update(2, {huge, 5e5, {1e-4, 0}, false}, {});
  EXPECT_EQ(r.branch, Branch::stick);
  expect_rel(r.traction[0], 1e4);
  r = update(2, {huge, 5e5, {0, 2e-3}, false}, {});
  EXPECT_EQ(r.branch, Branch::slip);
  expect_rel(r.traction[1], 1e5);
}

TEST(StickSlipExtremes, ZeroAndHugeSlipIncrement) {
  const LawPoint a{4e5, 0.4, 1e-6, 0.0};
  // Zero increment: the stored spring force comes back unchanged.
  StickSlipResult r = update(2, {a, 1e6, {0, 0}, false}, stretched({0.3e-6, -0.4e-6}));
  EXPECT_EQ(r.branch, Branch::stick);
  expect_rel(r.traction[0], 1.2e5);
  expect_rel(r.traction[1], -1.6e5);
  r = update(1, {a, 1e6, {0, 0}, false}, {});
  EXPECT_EQ(r.traction[0], 0.0);
  expect_rel(r.dtau_dgamma[0], 4e11);
  // Huge increments: still tau = tau_s along the slip, a finite dissipation.
  for (const double dg : {1e3, -1e100}) {
    r = update(2, {a, 1e6, {dg, dg}, false}, {});
    EXPECT_EQ(r.branch, Branch::slip);
    expect_rel(std::fabs(r.traction[0]), 4e5 / std::sqrt(2.0), 1e-12);
    expect_rel(r.state.elastic_slip[1], std::copysign(1e-6 / std::sqrt(2.0), dg), 1e-12);
    EXPECT_TRUE(std::isfinite(r.dissipation_increment));
  }
  // So large that tau . slip overflows: reported, outputs untouched.
  StickSlipResult out = sentinel();
  EXPECT_EQ(update_stick_slip(1, {a, 1e6, {1e306, 0}, false}, {}, out), UpdateStatus::numerical_error);
  expect_identical(out, sentinel());
}

TEST(StickSlipExtremes, BadInputGivesErrorAndLeavesOutputsUntouched) {
  const LawPoint a{4e5, 0.4, 1e-6, 1e-13};
  const StickSlipInput good{a, 1e6, {1e-7, 2e-7}, false};
  std::vector<StickSlipInput> bad_in(12, good);
  bad_in[0].pressure = qnan;
  bad_in[1].pressure = pinf;
  bad_in[2].law.tau_s = qnan;
  bad_in[3].law.dtau_dp = qnan;
  bad_in[4].law.delta_l = qnan;
  bad_in[5].law.ddelta_dp = pinf;
  bad_in[6].law.tau_s = -1.0;
  bad_in[7].law.delta_l = -1e-6;
  bad_in[8].slip_increment[0] = qnan;
  bad_in[9].slip_increment[1] = -pinf;
  bad_in[10].pressure = -qnan;
  bad_in[11].slip_increment[0] = qnan;
  bad_in[11].open = true; // open, but the slip increment is still checked
  for (const StickSlipInput& in : bad_in) {
    StickSlipResult out = sentinel();
    EXPECT_EQ(update_stick_slip(2, in, {}, out), UpdateStatus::invalid_input);
    expect_identical(out, sentinel());
  }
  std::vector<SlipState> bad_state(4);
  bad_state[0].elastic_slip[0] = qnan;
  bad_state[1].elastic_slip[1] = pinf;
  bad_state[2].accumulated_slip = -1.0;
  bad_state[3].dissipation = qnan;
  for (const SlipState& st : bad_state) {
    StickSlipResult out = sentinel();
    EXPECT_EQ(update_stick_slip(2, good, st, out), UpdateStatus::invalid_input);
    expect_identical(out, sentinel());
  }
  for (const StickSlipSettings& s : {StickSlipSettings{.dynamic_ratio = qnan}, StickSlipSettings{.dynamic_ratio = 0.0},
                                     StickSlipSettings{.dynamic_ratio = 1.5}, StickSlipSettings{.delta_min = 0.0},
                                     StickSlipSettings{.delta_min = qnan}}) {
    StickSlipResult out = sentinel();
    EXPECT_EQ(update_stick_slip(2, good, {}, out, s), UpdateStatus::invalid_input);
    expect_identical(out, sentinel());
  }
  for (const int n : {0, 3, -1}) {
    StickSlipResult out = sentinel();
    EXPECT_EQ(update_stick_slip(n, good, {}, out), UpdateStatus::invalid_input);
    expect_identical(out, sentinel());
  }
}

TEST(StickSlipExtremes, UnusedComponentsAndUnreadLawAreIgnored) {
  const LawPoint a{4e5, 0.4, 1e-6, 0.0};
  // NFDIR = 1 never reads the second slip component nor the second elastic slip component.
  StickSlipResult r = update(1, {a, 1e6, {1e-7, qnan}, false}, stretched({1e-7, qnan}));
  EXPECT_EQ(r.branch, Branch::stick);
  expect_rel(r.traction[0], 8e4);
  EXPECT_EQ(r.traction[1], 0.0);
  EXPECT_EQ(r.state.elastic_slip[1], 0.0);
  // An open contact never reads the law point (the solver may not have evaluated it).
  const LawPoint garbage{qnan, qnan, -1.0, qnan};
  r = update(2, {garbage, 0.0, {1e-7, 0}, false}, stretched({1e-7, 0}));
  EXPECT_EQ(r.branch, Branch::open);
  EXPECT_EQ(r.traction[0], 0.0);
}

TEST(StickSlipNames, EveryStatusAndBranchHasAName) {
  EXPECT_STREQ(update_status_name(UpdateStatus::ok), "ok");
  EXPECT_STREQ(update_status_name(UpdateStatus::invalid_input), "invalid_input");
  EXPECT_STREQ(update_status_name(UpdateStatus::numerical_error), "numerical_error");
  EXPECT_STREQ(update_status_name(UpdateStatus::size_mismatch), "size_mismatch");
  EXPECT_STREQ(branch_name(Branch::stick), "stick");
  EXPECT_STREQ(branch_name(Branch::slip), "slip");
  EXPECT_STREQ(branch_name(Branch::open), "open");
}

// ---------------------------------------------------------------------------------------------
// Runtime properties

// No owning members anywhere in the interface, and every entry point is noexcept. (That the code
// calls no allocation function is checked on the object file: `nm -u` lists only sqrt and hypot.)
TEST(StickSlipRuntime, PlainValueTypesAndNoexceptEntryPoints) {
  static_assert(std::is_trivially_copyable_v<LawPoint> && std::is_trivially_copyable_v<SlipState> &&
                std::is_trivially_copyable_v<StickSlipInput> && std::is_trivially_copyable_v<StickSlipResult> &&
                std::is_trivially_copyable_v<StickSlipSettings>);
  StickSlipResult r;
  std::span<const StickSlipInput> in;
  std::span<const SlipState> start;
  std::span<StickSlipResult> out;
  std::span<UpdateStatus> status;
  static_assert(noexcept(update_stick_slip(1, StickSlipInput{}, SlipState{}, r)));
  static_assert(noexcept(update_stick_slip(1, in, start, out, status)));
  EXPECT_EQ(update_stick_slip(1, in, start, out, status), UpdateStatus::ok); // an empty batch is fine
}

TEST(StickSlipRuntime, ConcurrentCallsGiveTheSingleThreadedResults) {
  const TestLaw law;
  const std::size_t count = 2048;
  std::vector<StickSlipInput> in(count);
  std::vector<SlipState> start(count);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t i = 0; i < count; ++i) {
    const double p = 1e3 + 1e3 * static_cast<double>(i), d = law.at(p).delta_l;
    in[i] = {law.at(p), p, {2 * d * unit(rng), 2 * d * unit(rng)}, false};
    start[i] = {{d * unit(rng), d * unit(rng)}, 0.0, 0.0, i % 2 == 0};
  }
  const StickSlipSettings s{.dynamic_ratio = 0.8};
  std::vector<StickSlipResult> reference(count);
  std::vector<UpdateStatus> status(count);
  ASSERT_EQ(update_stick_slip(2, in, start, reference, status, s), UpdateStatus::ok);
  std::vector<std::vector<StickSlipResult>> results(4, std::vector<StickSlipResult>(count));
  std::vector<std::thread> threads;
  for (auto& r : results)
    threads.emplace_back([&] {
      for (int repeat = 0; repeat < 20; ++repeat)
        for (std::size_t i = 0; i < count; ++i) (void)update_stick_slip(2, in[i], start[i], r[i], s);
    });
  for (auto& t : threads) t.join();
  for (const auto& r : results)
    for (std::size_t i = 0; i < count; ++i) expect_identical(r[i], reference[i]);
}
