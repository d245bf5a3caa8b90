// VFRICTION where tau_s * areaCont overflows although tau_s is finite: a law with mu_s = 2
// (FRICTION_LAW_FILE = tests/fuzz/data/abaqus_law.json, set by CTest), a normal force of 1e308 N
// on 1e10 m^2. The force written is finite: the stick force when it is finite, else zero.
#include "friction_law/abaqus_fric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>

namespace {

double vfriction_force(double fnormal, double area, double stick) {
  const int nblock = 1, nfricdir = 1, nprops = 3, zero_i[8] = {};
  const double props[3] = {5e-7, 1e7, 0.0}, zero[8] = {};
  const char name[80] = {};
  double ft = std::numeric_limits<double>::quiet_NaN();
  vfriction_(&ft, nullptr, &nblock, &nblock, zero_i, zero_i, zero_i, zero_i, &nfricdir, &nfricdir, zero_i, &nprops,
             zero_i, zero_i, zero_i, zero, name, name, name, zero_i, zero_i, props, zero, &stick, zero, &fnormal, &area,
             zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, 80, 80, 80);
  return ft;
}

} // namespace

TEST(VfrictionOverflow, InfiniteLimitWithFiniteStickForceGivesTheStickForce) {
  EXPECT_EQ(vfriction_force(1e308, 1e10, 1.0), -1.0);
}

TEST(VfrictionOverflow, InfiniteLimitAndStickForceGiveZeroNotMinusInfinity) {
  const double f = vfriction_force(1e308, 1e10, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isfinite(f)) << f;
  EXPECT_EQ(f, 0.0);
  EXPECT_EQ(vfriction_force(1e4, 1e-6, 1.0), -1.0); // p = 1e10 Pa: limit 2e4 N > 1 N, ordinary stick
}
