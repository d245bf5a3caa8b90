// The FRIC entry point called from C++: the optional PROPS(4) (dynamic ratio) and PROPS(5)
// (delta_min), their validation, and the replay of an increment from the same STATEV; VFRICTION
// over a block longer than its evaluation chunks. Every test
// uses the same law (the shim loads it once per process), so the suite also runs as one process.
#include "friction_law/abaqus_fric.h"
#include "friction_law/friction_law.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace {

// Doubles first, then the two ints: no padding, so whole calls compare with memcmp.
struct FricCall {
  double tau[1] = {-1}, ddtddg[1] = {-1}, ddtddp[1] = {-1}, dslip[1] = {-1}, sed = -1, sfd = -1, ddtddt[2] = {-1, -1};
  double pnewdt = 1.0, statev[4] = {0, 0, 0, 0};
  double dgam[1] = {0}, taulm = 0, press = 1e6, dpress = 0, ddpddh = 0, slip[1] = {0}, time[2] = {0, 0}, dtime = 1;
  double coords[3] = {0, 0, 0}, rcoord[3] = {0, 0, 0}, drot[4] = {1, 0, 0, 1}, temp[2] = {0, 0}, predef[2] = {0, 0};
  double chrlngth = 1e-3, props[5] = {6e-7, 13.6e6, 0, 1, 1e-9};
  int lm = 0;
  int nprops = 5;
  void run() {
    const int kstep = 1, kinc = 1, noel = 1, npt = 1, node = 1, npatch = 1, nfdir = 1, mcrd = 3, npred = 1, nstatv = 4;
    const char name[80] = {};
    fric_(&lm, tau, ddtddg, ddtddp, dslip, &sed, &sfd, ddtddt, &pnewdt, statev, dgam, &taulm, &press, &dpress, &ddpddh,
          slip, &kstep, &kinc, time, &dtime, &noel, name, name, name, &npt, &node, &npatch, coords, rcoord, drot, temp,
          predef, &nfdir, &mcrd, &npred, &nstatv, &chrlngth, props, &nprops, 80, 80, 80);
  }
};

static_assert(sizeof(FricCall) % alignof(double) == 0 && std::is_trivially_copyable_v<FricCall>);

void use_test_law() { setenv("FRICTION_LAW_FILE", TEST_DATA_DIR "/plugin_coulomb.json", 1); }

// Coulomb mu = 0.3, delta_l = 1 um, p = 1 MPa: tau_s = 3e5 Pa.
TEST(FricShim, DynamicRatioFromProps4AppliesWhileSliding) {
  use_test_law();
  FricCall c;
  c.props[3] = 0.5;
  c.statev[1] = 1.0; // sliding at the start of the increment
  c.dgam[0] = 2e-6;
  c.run();
  EXPECT_EQ(c.lm, 0);
  EXPECT_DOUBLE_EQ(c.tau[0], 1.5e5);
  EXPECT_DOUBLE_EQ(c.statev[0], 0.5e-6);
  EXPECT_DOUBLE_EQ(c.dslip[0], 1.5e-6);
  EXPECT_EQ(c.pnewdt, 1.0);
  EXPECT_EQ(c.ddtddt[0], -1.0); // never written
}

TEST(FricShim, ReplayFromTheSameStatevIsBitIdentical) {
  use_test_law();
  FricCall a, b;
  a.statev[0] = b.statev[0] = 0.4e-6;
  a.dgam[0] = b.dgam[0] = 0.9e-6;
  a.run();
  FricCall quarter = b;
  quarter.dgam[0] = 0.225e-6;
  quarter.run(); // a cut-back attempt in between, from the same start state
  b.run();
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
  EXPECT_DOUBLE_EQ(a.tau[0], 3e5);
}

TEST(FricShim, BadOptionalPropsRequestACutBackAndWriteNothingElse) {
  use_test_law();
  for (int k : {3, 4}) {
    FricCall c;
    c.dgam[0] = 1e-7;
    c.props[k] = k == 3 ? 1.5 : -1.0;
    const FricCall before = c;
    c.run();
    EXPECT_EQ(c.pnewdt, 0.5);
    c.pnewdt = 1.0;
    EXPECT_EQ(std::memcmp(&c, &before, sizeof c), 0) << k;
  }
}

// delta_min = 10 um above the law's delta_l = 1 um: the floor sets k_t = tau_s/delta_min.
TEST(FricShim, DeltaMinFromProps5FloorsTheLimitingDisplacement) {
  use_test_law();
  FricCall c;
  c.props[4] = 1e-5;
  c.dgam[0] = 1e-6;
  c.run();
  EXPECT_DOUBLE_EQ(c.ddtddg[0], 3e5 / 1e-5);
  EXPECT_DOUBLE_EQ(c.tau[0], 3e4);
}

// VFRICTION evaluates its block in chunks through the array call: 300 points (two chunk
// boundaries), some without contact, some sticking; Coulomb's batch is exact, so each force is
// min(F_stick, 0.3 F_n) to the bit.
TEST(VFrictionShim, LongBlockGivesEveryPointItsForce) {
  use_test_law();
  const int nblock = 300, nfricdir = 2, ndir = 3, nprops = 3, zero = 0, one = 1;
  std::vector<double> fnormal(nblock), area(nblock, 2e-6), stick(nblock), ftangential(2 * nblock, -1.0);
  for (int k = 0; k < nblock; ++k) {
    fnormal[k] = k % 7 == 0 ? 0.0 : 0.01 * (1.0 + k);
    stick[k] = (k % 2 == 0 ? 0.5 : 2.0) * 0.3 * fnormal[k];
  }
  area[11] = 0.0;
  const double props[3] = {6e-7, 13.6e6, 0}, none[1] = {0.0};
  vfriction_(ftangential.data(), nullptr, &nblock, &nblock, &zero, &one, &one, &one, &nfricdir, &ndir, &zero, &nprops,
             &zero, &zero, &zero, none, "", "", "", &zero, &zero, props, none, stick.data(), none, fnormal.data(),
             area.data(), none, none, none, none, none, none, none, none, none, none, none, none, 0, 0, 0);
  for (int k = 0; k < nblock; ++k) {
    const bool contact = fnormal[k] > 0.0 && area[k] > 0.0;
    const double limit = 0.3 * (fnormal[k] / area[k]) * area[k];
    const double expected = contact ? std::min(stick[k], limit) : 0.0;
    EXPECT_EQ(ftangential[2 * k], -expected) << k;
    EXPECT_EQ(ftangential[2 * k + 1], 0.0) << k;
  }
}

// SED = tau * gamma_e / 2 overflows although tau and gamma_e are finite (delta_min = 1e300 m, a
// stretch of 1e299 m, p = 1e12 Pa): FRIC asks for a cut-back and writes nothing, no SED = inf.
TEST(FricShim, OverflowingElasticEnergyRequestsACutBackAndWritesNothing) {
  use_test_law();
  FricCall c;
  c.props[4] = 1e300;
  c.press = 1e12;
  c.statev[0] = 1e299;
  const FricCall before = c;
  c.run();
  EXPECT_EQ(c.pnewdt, 0.5);
  c.pnewdt = 1.0;
  EXPECT_EQ(std::memcmp(&c, &before, sizeof c), 0);
}

} // namespace
