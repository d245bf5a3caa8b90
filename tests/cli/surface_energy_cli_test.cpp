// The surface-energy, work-of-adhesion and adhesion-map subcommands, run as a user would.
#include "run_tool.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

namespace {
nlohmann::json run_json(const std::string& args) {
  const ToolResult r = run_tool(args + " --json");
  EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
  return nlohmann::json::parse(r.out);
}
double cos_deg(double d) { return std::cos(d * std::numbers::pi / 180.0); }
// Bad input: exit 2 and one line on stderr containing every fragment.
void expect_bad_input(const std::string& args, std::initializer_list<const char*> fragments) {
  const ToolResult r = run_tool(args);
  EXPECT_EQ(r.status, 2) << args;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const char* f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << args << "\n" << r.err << "lacks " << f;
  EXPECT_TRUE(r.out.empty()) << r.out;
}
} // namespace

TEST(SurfaceEnergyCli, ChibowskiReproducesTable33InJoulePerSquareMetre) {
  const auto al = run_json("surface-energy --method chibowski --liquid water --theta-advancing 63 --theta-receding 38");
  EXPECT_NEAR(al.at("gamma_s").get<double>(), 0.047, 0.0005);
  EXPECT_DOUBLE_EQ(al.at("gamma_l").get<double>(), 0.0728);
  const auto ff80 = run_json("surface-energy --theta-advancing 92 --theta-receding 56"); // chibowski, water by default
  EXPECT_NEAR(ff80.at("gamma_s").get<double>(), 0.027, 0.0005);
}

TEST(SurfaceEnergyCli, EquationOfStateUsesTheAdvancingAngle) {
  const auto j = run_json("surface-energy --method equation-of-state --liquid glycerol --theta-advancing 70");
  const double gs = j.at("gamma_s").get<double>(), gsl = j.at("gamma_sl").get<double>();
  EXPECT_GT(gs, 0.0);
  EXPECT_LT(gs, 0.064);
  EXPECT_NEAR(0.064 * cos_deg(70), gs - gsl, 1e-12); // Young, eq. 3.10
  EXPECT_NEAR(j.at("W_SL").get<double>(), 0.064 * (1 + cos_deg(70)), 1e-12);
  EXPECT_FALSE(j.contains("warnings"));
}

TEST(SurfaceEnergyCli, ComponentsReturnEveryComponent) {
  const auto j = run_json("surface-energy --method components --liquid diiodomethane --theta-advancing 40 "
                          "--liquid2 water --theta2 70 --liquid3 formamide --theta3 50");
  for (const char* key : {"gamma_s", "gamma_lw", "gamma_plus", "gamma_minus", "gamma_ab"})
    ASSERT_TRUE(j.contains(key)) << key;
  const double lw = j["gamma_lw"], plus = j["gamma_plus"], minus = j["gamma_minus"];
  EXPECT_NEAR(j["gamma_ab"].get<double>(), 2 * std::sqrt(plus * minus), 1e-15);
  EXPECT_NEAR(j["gamma_s"].get<double>(), lw + j["gamma_ab"].get<double>(), 1e-15);
  // Diiodomethane is apolar, so eq. 3.17 for it gives γ^LW directly: 2√(γ^LW 50.8e-3) = γ_D (1 + cos 40°).
  EXPECT_NEAR(lw, std::pow(0.0508 * (1 + cos_deg(40)), 2) / (4 * 0.0508), 1e-12);
  EXPECT_TRUE(j["recommended_triad"].get<bool>());
  EXPECT_FALSE(j.contains("warnings"));
}

TEST(SurfaceEnergyCli, ComponentsWarnAboutABadTriad) {
  const auto j = run_json("surface-energy --method components --liquid water --theta-advancing 60 "
                          "--liquid2 glycerol --theta2 55 --liquid3 ethylene-glycol --theta3 40");
  EXPECT_FALSE(j["recommended_triad"].get<bool>());
  ASSERT_TRUE(j.contains("warnings"));
  EXPECT_GE(j["warnings"].size(), 2u);
}

TEST(SurfaceEnergyCli, HelpSaysAnglesAreInDegrees) {
  const ToolResult r = run_tool("surface-energy --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("DEGREES"), std::string::npos);
  EXPECT_NE(r.out.find("1-bromonaphthalene"), std::string::npos);
}

TEST(WorkOfAdhesionCli, GeometricMeanAndDupre) {
  const auto gm = run_json("work-of-adhesion --gamma1 0.027 --gamma2 0.047");
  EXPECT_NEAR(gm.at("W12").get<double>(), 0.071, 0.0005); // Table 3.4, Fibroflex 80 - aluminium
  EXPECT_EQ(gm.at("method"), "geometric-mean");
  const auto d = run_json("work-of-adhesion --gamma1 0.05 --gamma2 0.03 --gamma12 0.01");
  EXPECT_NEAR(d.at("W12").get<double>(), 0.07, 1e-15);
  EXPECT_EQ(d.at("method"), "dupre");
}

TEST(AdhesionMapCli, ReproducesTable41) {
  const auto j = run_json("adhesion-map --R 5e-5 --Fn 1e-5 --E 38e6 --W12 0.0712461 --z0 3e-10");
  EXPECT_NEAR(j.at("lambda").get<double>(), 178.8, 0.1);
  EXPECT_NEAR(j.at("mu_T").get<double>(), 178.8 / 1.16, 0.1);
  EXPECT_NEAR(j.at("F_bar").get<double>(), 0.89, 0.005);
  EXPECT_EQ(j.at("regime"), "JKR");
  EXPECT_NEAR(j.at("F_pull_off_JKR").get<double>(), 1.5 * std::numbers::pi * 0.0712461 * 5e-5, 1e-15);
  EXPECT_NEAR(j.at("F_pull_off_DMT").get<double>(), 2.0 * std::numbers::pi * 0.0712461 * 5e-5, 1e-15);
  EXPECT_DOUBLE_EQ(j.at("E_star").get<double>(), 38e6 / 0.75); // ν = 0.5 by default
}

TEST(AdhesionMapCli, StiffContactIsNotJkr) {
  const auto j = run_json("adhesion-map --R 1e-8 --Fn 0 --E 2e11 --nu 0.3 --W12 0.1 --z0 3e-10");
  EXPECT_LT(j.at("lambda").get<double>(), 0.1);
  EXPECT_EQ(j.at("regime"), "DMT");
}

TEST(AdhesionEnergyCli, BadInputExitsWithTwoAndNamesTheParameter) {
  expect_bad_input("adhesion-map --R -5e-5 --Fn 1e-5 --E 38e6 --W12 0.071 --z0 3e-10", {"--R", "-5e-5", "> 0"});
  expect_bad_input("adhesion-map --R 5e-5 --Fn 1e-5 --E nan --W12 0.071 --z0 3e-10", {"--E", "nan", "> 0"});
  expect_bad_input("adhesion-map --R 5e-5 --Fn 1e-5 --E 38e6 --W12 0.071 --z0 3e-10 --nu 0.7",
                   {"--nu", "0.7", "[0, 0.5]"});
  expect_bad_input("adhesion-map --R 5e-5 --Fn 1e-5 --E 38e6 --W12 0.071", {"--z0", "required"});
  expect_bad_input("adhesion-map --R 5e-5 --Fn -1 --E 38e6 --W12 0.071 --z0 3e-10", {"--Fn", "-1", ">= 0"});
  expect_bad_input("work-of-adhesion --gamma1 0 --gamma2 0.047", {"--gamma1", "0", "> 0"});
  expect_bad_input("work-of-adhesion --gamma1 0.02 --gamma2 0.03 --gamma12 0.06", {"gamma12", "0.06", "[0, 0.05]"});
  expect_bad_input("work-of-adhesion --gamma1 0.027 --gamma2 0.047 --gamma3 1", {"unknown option --gamma3"});
  expect_bad_input("surface-energy --liquid mercury --theta-advancing 60 --theta-receding 30",
                   {"--liquid", "mercury", "water|glycerol"});
  expect_bad_input("surface-energy --theta-advancing 40 --theta-receding 50", {"--theta-receding", "50", "[0, 40]"});
  expect_bad_input("surface-energy --theta-advancing 200 --theta-receding 50",
                   {"--theta-advancing", "200", "[0, 180]"});
  expect_bad_input("surface-energy --method equation-of-state --theta-advancing 0",
                   {"--theta-advancing", "0", "(0, 180)"});
  expect_bad_input("surface-energy --method components --liquid water --theta-advancing 60", {"--liquid2", "required"});
  expect_bad_input("surface-energy --method components --liquid water --theta-advancing 60 --liquid2 oil --theta2 40 "
                   "--liquid3 formamide --theta3 30",
                   {"--liquid2", "oil", "valid values"});
  expect_bad_input("surface-energy --method components --liquid diiodomethane --theta-advancing 40 "
                   "--liquid2 1-bromonaphthalene --theta2 30 --liquid3 water --theta3 80",
                   {"liquid triad", "at most one of them apolar"});
  expect_bad_input("surface-energy --method magic --theta-advancing 60", {"--method", "magic", "chibowski"});
}
