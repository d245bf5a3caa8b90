// The stick/slip block (stick_slip_block.hpp) against the scalar update: every point it keeps
// equals update_stick_slip bit for bit, every point the scalar update fails or treats with hypot
// is handed back, and points of everyday size are never handed back.
#include "friction_law/runtime/stick_slip_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace {

using namespace friction_law::runtime;

struct Point {
  StickSlipInput in;
  SlipState start;
};

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Lane i of the block equals the scalar result, field by field and bit for bit.
bool same_result(const StickSlipResult& r, const StickSlipBlockOutput& o, std::size_t i) {
  return same(r.traction[0], o.traction0[i]) && same(r.traction[1], o.traction1[i]) &&
         same(r.dtau_dgamma[0], o.dtau_dgamma0[i]) && same(r.dtau_dgamma[1], o.dtau_dgamma1[i]) &&
         same(r.dtau_dgamma[2], o.dtau_dgamma2[i]) && same(r.dtau_dgamma[3], o.dtau_dgamma3[i]) &&
         same(r.dtau_dp[0], o.dtau_dp0[i]) && same(r.dtau_dp[1], o.dtau_dp1[i]) &&
         same(r.plastic_slip[0], o.plastic0[i]) && same(r.plastic_slip[1], o.plastic1[i]) &&
         same(r.dissipation_increment, o.dissipation_increment[i]) && same(r.traction_limit, o.traction_limit[i]) &&
         same(r.state.elastic_slip[0], o.elastic0[i]) && same(r.state.elastic_slip[1], o.elastic1[i]) &&
         same(r.state.accumulated_slip, o.accumulated[i]) && same(r.state.dissipation, o.dissipation[i]) &&
         (r.state.sliding ? 1.0 : 0.0) == o.sliding[i] && static_cast<int>(r.branch) == static_cast<int>(o.branch[i]);
}

void load(int nfdir, const std::vector<Point>& points, std::size_t i0, std::size_t m, StickSlipBlockInput& l) {
  for (std::size_t i = 0; i < m; ++i) {
    const Point& q = points[i0 + i];
    l.tau_s[i] = q.in.law.tau_s;
    l.dtau_dp[i] = q.in.law.dtau_dp;
    l.delta_l[i] = q.in.law.delta_l;
    l.ddelta_dp[i] = q.in.law.ddelta_dp;
    l.pressure[i] = q.in.pressure;
    l.open[i] = q.in.open ? 1.0 : 0.0;
    l.increment0[i] = q.in.slip_increment[0];
    l.increment1[i] = nfdir == 2 ? q.in.slip_increment[1] : 0.0;
    l.elastic0[i] = q.start.elastic_slip[0];
    l.elastic1[i] = nfdir == 2 ? q.start.elastic_slip[1] : 0.0;
    l.accumulated[i] = q.start.accumulated_slip;
    l.dissipation[i] = q.start.dissipation;
    l.sliding[i] = q.start.sliding ? 1.0 : 0.0;
  }
}

// Power-law-like points of everyday size: p 1e3-1e7 Pa, increments up to 3 delta_l, both branches.
Point ordinary(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Point q;
  const double p = 1e3 * std::pow(1e4, u(rng));
  const double delta = 2e-9 * std::pow(p, 0.4);
  q.in.pressure = p;
  q.in.law = {0.0082 * std::pow(p, 1.28), 0.0082 * 1.28 * std::pow(p, 0.28), delta, 0.4 * delta / p};
  q.in.slip_increment = {3.0 * delta * (2.0 * u(rng) - 1.0), 3.0 * delta * (2.0 * u(rng) - 1.0)};
  q.in.open = u(rng) < 0.05;
  q.start.elastic_slip = {delta * (u(rng) - 0.5), delta * (u(rng) - 0.5)};
  q.start.accumulated_slip = 1e-6 * u(rng);
  q.start.dissipation = 1e-2 * u(rng);
  q.start.sliding = u(rng) < 0.5;
  return q;
}

// Corner cases: every one either stays bit-identical or is handed back.
std::vector<Point> corner_cases(std::mt19937_64& rng) {
  std::vector<Point> points;
  const auto add = [&](auto change) {
    Point q = ordinary(rng);
    q.in.open = false;
    change(q);
    points.push_back(q);
  };
  add([](Point& q) {
    q.in.slip_increment = {0.0, 0.0};
    q.start.elastic_slip = {0.0, 0.0};
  }); // u = 0
  add([](Point& q) {
    q.in.slip_increment = {1e-160, -1e-160};
    q.start.elastic_slip = {0.0, 0.0};
  });
  add([](Point& q) { q.in.slip_increment = {1e150, 1e150}; });
  add([](Point& q) {
    q.in.law.tau_s = 1e-300;
    q.in.law.dtau_dp = 1e-300;
  }); // tiny traction
  add([](Point& q) {
    q.in.law.tau_s = 1e300;
    q.in.law.delta_l = 1e-12;
  }); // k overflows
  add([](Point& q) {
    q.in.law.delta_l = 0.0;
    q.in.law.ddelta_dp = 0.0;
  });                                                      // floored (Coulomb)
  add([](Point& q) { q.in.pressure = nan; });              // invalid
  add([](Point& q) { q.in.pressure = -1.0; });             // open by pressure
  add([](Point& q) { q.in.pressure = 0.0; });              // open by pressure
  add([](Point& q) { q.in.slip_increment[1] = nan; });     // invalid in 2D only
  add([](Point& q) { q.start.elastic_slip[0] = inf; });    // invalid state
  add([](Point& q) { q.start.accumulated_slip = -1e-9; }); // invalid state
  add([](Point& q) { q.in.law.tau_s = -1.0; });            // invalid law
  add([](Point& q) {
    q.in.law.tau_s = -1.0;
    q.in.open = true;
  });                                                                              // not read when open
  add([](Point& q) { q.start.dissipation = std::numeric_limits<double>::max(); }); // sum overflows
  add([](Point& q) {
    q.in.slip_increment = {5e-8, 1e-22};
    q.start.elastic_slip = {0.0, 0.0};
  });
  return points;
}

void check(int nfdir, const std::vector<Point>& points, const StickSlipSettings& settings, std::size_t& handed_back) {
  StickSlipBlockInput in;
  StickSlipBlockOutput out;
  for (std::size_t i0 = 0; i0 < points.size(); i0 += stick_slip_block_size) {
    const std::size_t m = std::min(stick_slip_block_size, points.size() - i0);
    load(nfdir, points, i0, m, in);
    update_stick_slip_block(nfdir, m, settings, in, out);
    for (std::size_t i = 0; i < m; ++i) {
      StickSlipResult r;
      const UpdateStatus s = update_stick_slip(nfdir, points[i0 + i].in, points[i0 + i].start, r, settings);
      if (out.scalar[i] != 0.0) {
        ++handed_back;
        continue;
      }
      ASSERT_EQ(s, UpdateStatus::ok) << "NFDIR " << nfdir << ", point " << i0 + i << " kept by the block";
      ASSERT_TRUE(same_result(r, out, i)) << "NFDIR " << nfdir << ", point " << i0 + i;
    }
  }
}

TEST(StickSlipBlock, OrdinaryPointsEqualTheScalarUpdateBitForBit) {
  std::mt19937_64 rng(20);
  std::vector<Point> points;
  for (int i = 0; i < 1000; ++i) points.push_back(ordinary(rng)); // 7 full blocks and a remainder
  for (int nfdir = 1; nfdir <= 2; ++nfdir)
    for (const double ratio : {1.0, 0.7, 0.3}) {
      std::size_t handed_back = 0;
      check(nfdir, points, {ratio, 1e-9}, handed_back);
      EXPECT_EQ(handed_back, 0u) << "NFDIR " << nfdir << ", dynamic ratio " << ratio;
    }
}

TEST(StickSlipBlock, CornerCasesAreExactOrHandedBack) {
  std::mt19937_64 rng(7);
  const std::vector<Point> points = corner_cases(rng);
  for (int nfdir = 1; nfdir <= 2; ++nfdir) {
    std::size_t handed_back = 0;
    check(nfdir, points, {0.8, 1e-9}, handed_back);
    // At least the four invalid points; in 2D also the NaN second component and the two lengths
    // that need hypot (1e-160 and 1e150 m).
    EXPECT_GE(handed_back, nfdir == 1 ? 4u : 7u) << "NFDIR " << nfdir;
  }
}

} // namespace
