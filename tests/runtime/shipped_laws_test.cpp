// The law files shipped in friction_law/laws/: thesis chapter 7 (eqs. 7.1-7.4, §7.2) in SI units.
#include "friction_law/runtime/law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace friction_law::runtime;

namespace {
Law shipped(const std::string& name) { return Law::from_file(std::string(LAWS_DIR) + "/" + name + ".json"); }
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
constexpr double A_n = 6.6e-8; // m², Table 7.1
} // namespace

TEST(ShippedLaws, MuLawOfTheFeRun) {
  const Law law = shipped("deladi2006_mu");
  const Evaluation v = law.evaluate(1e5, 0.3e-6, 13.56e6);
  ASSERT_EQ(v.status, Status::ok);
  EXPECT_LT(rel(v.mu_s, 0.0082 * std::pow(1e5, 0.28)), 1e-14);
  EXPECT_LT(rel(v.dmu_dp, 0.28 * 0.0082 * std::pow(1e5, -0.72)), 1e-13);
  EXPECT_LT(rel(v.delta_l, 5e-10 * std::pow(1e5, 0.55) * std::pow(0.3, -0.45)), 1e-14); // eq. 7.2 at 0.3 µm
}

TEST(ShippedLaws, Eq71And72InSiEqualTheMicrometreForm) {
  const Law law = shipped("deladi2006_Fs_pn_Ra");
  for (double p : {1e3, 1e4, 1e5, 1e6})
    for (double ra_um : {0.3, 0.45, 0.6}) {
      const Evaluation v = law.evaluate(p, ra_um * 1e-6, 13.6e6);
      ASSERT_EQ(v.status, Status::ok);
      const double F_s = 1e-10 * std::pow(p, 1.28) * std::pow(ra_um, -1.4); // eq. 7.1, N
      EXPECT_LT(rel(v.tau_s * A_n, F_s), 1e-14) << p << " " << ra_um;
      EXPECT_LT(rel(v.delta_l, 5e-10 * std::pow(p, 0.55) * std::pow(ra_um, -0.45)), 1e-14); // eq. 7.2
    }
}

TEST(ShippedLaws, Eq73And74InSiEqualTheMegapascalForm) {
  const Law law = shipped("deladi2006_Fs_pn_E");
  for (double p : {1e3, 1e5, 1e6})
    for (double e_mpa : {13.56, 13.6}) {
      const Evaluation v = law.evaluate(p, 0.6e-6, e_mpa * 1e6);
      ASSERT_EQ(v.status, Status::ok);
      EXPECT_LT(rel(v.tau_s * A_n, 4e-7 * std::pow(p, 1.07) * std::pow(e_mpa, -2.0)), 1e-14); // eq. 7.3
      EXPECT_LT(rel(v.delta_l, 4e-6 * std::pow(p, 0.22) * std::pow(e_mpa, -2.0)), 1e-14);     // eq. 7.4
    }
}

TEST(ShippedLaws, LimitingDisplacementsAreFractionsOfAMicrometre) {
  // The thesis does not state the unit of delta_l in eqs. 7.2 and 7.4; read as metres they give
  // 0.35 µm and 0.27 µm at p_n = 1e5 Pa for the Table 7.1 surface, and agree with each other.
  const double d72 = shipped("deladi2006_Fs_pn_Ra").evaluate(1e5, 0.6e-6, 13.6e6).delta_l;
  const double d74 = shipped("deladi2006_Fs_pn_E").evaluate(1e5, 0.6e-6, 13.6e6).delta_l;
  EXPECT_NEAR(d72, 3.54e-7, 0.01e-7);
  EXPECT_NEAR(d74, 2.72e-7, 0.01e-7);
}

TEST(ShippedLaws, Eq71AtPointThreeMicrometreGivesTheMuLaw) {
  // §7.2: mu = F_s/(p_n A_n) = 0.0082 p_n^0.28 at R_a = 0.3 µm (0.00817 before rounding).
  const Evaluation v = shipped("deladi2006_Fs_pn_Ra").evaluate(1e5, 0.3e-6, 13.6e6);
  EXPECT_NEAR(v.mu_s / std::pow(1e5, 0.28), 0.0082, 0.00005);
}

TEST(ShippedLaws, CoulombAndDefaults) {
  const Law c = shipped("coulomb_0.3");
  EXPECT_EQ(c.kind(), LawKind::coulomb);
  EXPECT_EQ(c.evaluate(5e7, 0.3e-6, 13.56e6).mu_s, 0.3);
  EXPECT_EQ(c.evaluate(5e7, 0.3e-6, 13.56e6).status, Status::extrapolated);
  EXPECT_FALSE(c.has_limiting_displacement());
  const Law mu = shipped("deladi2006_mu");
  EXPECT_EQ(mu.default_policy(), OutOfRangePolicy::clamp);
  EXPECT_EQ(mu.box().p_n.min, 1e3);
  EXPECT_EQ(mu.box().p_n.max, 1e6);
  // Forming pressures (50-100 MPa, §3.1) lie outside the fitted box: clamped and flagged.
  EXPECT_EQ(mu.evaluate(5e7, 0.3e-6, 13.56e6).status, Status::clamped);
}
