// exp_log.hpp's exp and log, against the long-double libm functions as the reference: error in ulps
// of the double result over the ranges the runtime uses and the whole double range, subnormal
// inputs and results, and the special values.
#include "friction_law/runtime/exp_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

namespace el = friction_law::runtime::exp_log;
using limits = std::numeric_limits<double>;

// |y - exact| in units of the spacing of doubles at the exact value (the subnormal spacing below DBL_MIN).
double ulp_error(double y, long double exact) {
  const double a = std::abs(static_cast<double>(exact));
  const double spacing = a < limits::min()    ? limits::denorm_min()
                         : a == limits::max() ? a - std::nextafter(a, 0.0)
                                              : std::nextafter(a, limits::infinity()) - a;
  return static_cast<double>(std::abs(static_cast<long double>(y) - exact) / spacing);
}

// Largest ulp error of f against the long-double exact over n points drawn by draw.
template <class F, class Exact, class Draw> double max_error(F f, Exact exact, Draw draw, int n) {
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = draw(rng);
    worst = std::max(worst, ulp_error(f(x), exact(static_cast<long double>(x))));
  }
  return worst;
}

template <class Draw> double max_exp_error(Draw draw, int n) {
  return max_error(
      el::exp, [](long double x) { return std::exp(x); }, draw, n);
}

template <class Draw> double max_log_error(Draw draw, int n) {
  return max_error(
      el::log, [](long double x) { return std::log(x); }, draw, n);
}

// The stated bound (exp_log.hpp): 1 ulp for results >= DBL_MIN, 1 subnormal spacing below
// (measured over 2e6 points per range: exp 0.97 ulp, log 0.81 ulp).
constexpr double bound = 1.0;

TEST(ExpLog, ExpWithinOneUlpOverTheRuntimesArguments) {
  // Power laws and tables: exponents a ln(p/p_ref) + ..., |argument| up to about 60.
  std::uniform_real_distribution<double> u(-60.0, 60.0), small(-1.0, 1.0);
  EXPECT_LE(max_exp_error([&](auto& g) { return u(g); }, 400000), bound);
  EXPECT_LE(max_exp_error([&](auto& g) { return small(g); }, 200000), bound);
}

TEST(ExpLog, ExpWithinOneUlpOverTheWholeRangeAndIntoSubnormals) {
  std::uniform_real_distribution<double> all(-708.39, 709.78), subnormal(-745.13, -708.4);
  EXPECT_LE(max_exp_error([&](auto& g) { return all(g); }, 400000), bound);
  EXPECT_LE(max_exp_error([&](auto& g) { return subnormal(g); }, 100000), bound);
  // Tiny arguments: e^x = 1 + x to the last bit.
  std::uniform_real_distribution<double> tiny(-1e-10, 1e-10);
  EXPECT_LE(max_exp_error([&](auto& g) { return tiny(g); }, 10000), 0.5);
}

TEST(ExpLog, ExpSpecialValues) {
  EXPECT_EQ(el::exp(0.0), 1.0);
  EXPECT_EQ(el::exp(-0.0), 1.0);
  EXPECT_EQ(el::exp(limits::infinity()), limits::infinity());
  EXPECT_EQ(el::exp(-limits::infinity()), 0.0);
  EXPECT_TRUE(std::isnan(el::exp(limits::quiet_NaN())));
  EXPECT_EQ(el::exp(709.79), limits::infinity()); // above ln DBL_MAX
  EXPECT_EQ(el::exp(1e300), limits::infinity());
  EXPECT_EQ(el::exp(-745.2), 0.0); // below half the smallest subnormal
  EXPECT_EQ(el::exp(-1e300), 0.0);
  EXPECT_EQ(el::exp(-745.1), limits::denorm_min());
  const double near_max = 709.782712893384; // e^x just below DBL_MAX
  EXPECT_LE(ulp_error(el::exp(near_max), std::exp(static_cast<long double>(near_max))), bound);
}

TEST(ExpLog, LogWithinOneUlpOverTheRuntimesArguments) {
  // p_n/p_ref, R_a, E and p_n in SI: 1e-20 ... 1e20.
  std::uniform_real_distribution<double> decades(-20.0, 20.0), near_one(-0.3, 0.3);
  EXPECT_LE(max_log_error([&](auto& g) { return std::pow(10.0, decades(g)); }, 400000), bound);
  EXPECT_LE(max_log_error([&](auto& g) { return 1.0 + near_one(g); }, 200000), bound);
}

TEST(ExpLog, LogWithinOneUlpOverTheWholeRangeIncludingSubnormalInputs) {
  std::uniform_real_distribution<double> exponent(-1074.0, 1024.0);
  EXPECT_LE(max_log_error([&](auto& g) { return std::exp2(exponent(g)); }, 400000), bound);
  std::uniform_real_distribution<double> subnormal(0.0, 1022.0 * limits::min());
  EXPECT_LE(max_log_error([&](auto& g) { return subnormal(g) / 1024.0 + limits::denorm_min(); }, 100000), bound);
  // Next to 1, where ln x is small and cancellation would show.
  std::uniform_real_distribution<double> tiny(-1e-12, 1e-12);
  EXPECT_LE(max_log_error([&](auto& g) { return 1.0 + tiny(g); }, 10000), bound);
}

TEST(ExpLog, LogSpecialValues) {
  EXPECT_EQ(el::log(1.0), 0.0);
  EXPECT_EQ(el::log(0.0), -limits::infinity());
  EXPECT_EQ(el::log(-0.0), -limits::infinity());
  EXPECT_TRUE(std::isnan(el::log(-1.0)));
  EXPECT_TRUE(std::isnan(el::log(-limits::infinity())));
  EXPECT_TRUE(std::isnan(el::log(limits::quiet_NaN())));
  EXPECT_EQ(el::log(limits::infinity()), limits::infinity());
  EXPECT_LE(ulp_error(el::log(limits::max()), std::log(static_cast<long double>(limits::max()))), bound);
  EXPECT_LE(ulp_error(el::log(limits::denorm_min()), std::log(static_cast<long double>(limits::denorm_min()))), bound);
  EXPECT_LE(ulp_error(el::log(limits::min()), std::log(static_cast<long double>(limits::min()))), bound);
}

} // namespace
