#include "friction_law/model/surface_energy.hpp"

#include "friction_law/model/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace fm = friction_law::model;
using friction_law::InputError;

namespace {
constexpr double mj = 1e-3; // 1 mJ/m² in J/m²
double deg(double d) { return d * std::numbers::pi / 180.0; }
const fm::Liquid& liquid(std::string_view name) {
  const fm::Liquid* l = fm::find_liquid(name);
  if (!l) throw std::runtime_error("no liquid " + std::string(name));
  return *l;
}
const fm::Liquid& water() { return liquid("water"); }

// The six good triads of Table 3.2.
const std::array<std::array<const char*, 3>, 6> good_triads{{
    {"diiodomethane", "water", "formamide"},
    {"diiodomethane", "water", "glycerol"},
    {"diiodomethane", "water", "ethylene-glycol"},
    {"1-bromonaphthalene", "water", "formamide"},
    {"1-bromonaphthalene", "water", "glycerol"},
    {"1-bromonaphthalene", "water", "ethylene-glycol"},
}};

// Angles the three liquids of a triad make with a solid of these components (eq. 3.17 forwards).
std::array<fm::ContactAngleMeasurement, 3> measure(const fm::SurfaceEnergyComponents& solid,
                                                   const std::array<const char*, 3>& triad) {
  std::array<fm::ContactAngleMeasurement, 3> m{};
  for (std::size_t i = 0; i < 3; ++i) m[i] = {liquid(triad[i]), fm::components_contact_angle(solid, liquid(triad[i]))};
  return m;
}
} // namespace

// ---- Work of adhesion ----------------------------------------------------------------------

TEST(WorkOfAdhesion, GeometricMeanReproducesTable34) {
  // γ_S of Table 3.3 (FF = Fibroflex, Al = Al 2024 clean, steel clean) and W12 of Table 3.4.
  struct Row {
    double g1, g2, w12;
  };
  const std::array<Row, 5> rows{{{27, 47, 71}, {16, 47, 55}, {28, 47, 73}, {28, 55, 78}, {55, 47, 102}}};
  for (const auto& r : rows)
    EXPECT_NEAR(fm::work_of_adhesion_geometric_mean(r.g1 * mj, r.g2 * mj), r.w12 * mj, 0.5 * mj)
        << r.g1 << " & " << r.g2;
  EXPECT_NEAR(fm::work_of_adhesion_geometric_mean(0.027, 0.047), 0.0712460525, 1e-10);
}

TEST(WorkOfAdhesion, DupreAgreesWithGeometricMeanForTheMatchingInterfacialEnergy) {
  // Eq. 3.9 is eq. 3.8 with γ12 = (√γ1 − √γ2)².
  const double g1 = 0.027, g2 = 0.047;
  const double g12 = std::pow(std::sqrt(g1) - std::sqrt(g2), 2);
  EXPECT_NEAR(fm::work_of_adhesion_dupre(g1, g2, g12), fm::work_of_adhesion_geometric_mean(g1, g2), 1e-15);
  EXPECT_DOUBLE_EQ(fm::work_of_adhesion_dupre(0.05, 0.03, 0.01), 0.07);
}

TEST(WorkOfAdhesion, YoungDupreLimits) {
  EXPECT_DOUBLE_EQ(fm::work_of_adhesion_young_dupre(0.0728, 0.0), 2 * 0.0728);
  EXPECT_NEAR(fm::work_of_adhesion_young_dupre(0.0728, deg(90)), 0.0728, 1e-15);
  EXPECT_NEAR(fm::work_of_adhesion_young_dupre(0.0728, deg(180)), 0.0, 1e-15);
}

TEST(WorkOfAdhesion, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fm::work_of_adhesion_geometric_mean(-0.01, 0.03), InputError);
  EXPECT_THROW(fm::work_of_adhesion_geometric_mean(0.0, 0.03), InputError);
  EXPECT_THROW(fm::work_of_adhesion_geometric_mean(nan, 0.03), InputError);
  EXPECT_THROW(fm::work_of_adhesion_dupre(0.02, 0.03, 0.06), InputError); // W12 < 0
  EXPECT_THROW(fm::work_of_adhesion_dupre(0.02, 0.03, -0.001), InputError);
  EXPECT_THROW(fm::work_of_adhesion_young_dupre(0.0728, deg(181)), InputError);
}

// ---- Reference liquids ------------------------------------------------------------------------

TEST(ReferenceLiquids, SixLiquidsInSiUnitsAndSelfConsistent) {
  const auto liquids = fm::reference_liquids();
  ASSERT_EQ(liquids.size(), 6u);
  for (const auto& l : liquids) {
    EXPECT_NO_THROW(fm::validate_liquid(l)) << l.name;
    EXPECT_NEAR(l.gamma_lw + 2 * std::sqrt(l.gamma_plus * l.gamma_minus), l.gamma, 0.01 * mj) << l.name;
  }
  EXPECT_DOUBLE_EQ(water().gamma, 0.0728);
  EXPECT_DOUBLE_EQ(liquid("glycerol").gamma_minus, 0.0574);
  EXPECT_DOUBLE_EQ(liquid("1-bromonaphthalene").gamma_plus, 0.0);
  EXPECT_EQ(fm::find_liquid("mercury"), nullptr);
}

TEST(ReferenceLiquids, InconsistentLiquidIsRejected) {
  fm::Liquid bad{"bad", 0.060, 0.030, 0.002, 0.040}; // components add up to 48.9 mJ/m², not 60
  EXPECT_THROW(fm::validate_liquid(bad), InputError);
  bad.gamma_plus = -0.001;
  EXPECT_THROW(fm::validate_liquid(bad), InputError);
}

// ---- Chibowski (eq. 3.18) ---------------------------------------------------------------------------

TEST(Chibowski, ReproducesTable33) {
  struct Row {
    const char* material;
    double theta_a, theta_r, gamma_s;
  };
  // The last row prints θ_r as "2/" in the thesis text; θ_r = 27° reproduces its 37 mJ/m².
  const std::array<Row, 7> rows{{{"Fibroflex 80", 92, 56, 27},
                                 {"Fibroflex 90", 106, 52, 16},
                                 {"Fibroflex 95", 87, 34, 28},
                                 {"Al 2024 clean", 63, 38, 47},
                                 {"steel clean", 52, 32, 55},
                                 {"Al 2024 as received", 79, 29, 34},
                                 {"steel as received", 75, 27, 37}}};
  for (const auto& r : rows)
    EXPECT_NEAR(fm::chibowski_solid_energy(deg(r.theta_a), deg(r.theta_r), water().gamma), r.gamma_s * mj, 0.5 * mj)
        << r.material;
  EXPECT_NEAR(fm::chibowski_solid_energy(deg(63), deg(38), water().gamma), 0.0474724, 1e-7);
}

TEST(Chibowski, SimplifiedFormEqualsEquation318AsPrinted) {
  for (const auto& [a, r] : {std::pair{92.0, 56.0}, {63.0, 38.0}, {150.0, 10.0}, {30.0, 29.0}}) {
    const double ca = std::cos(deg(a)), cr = std::cos(deg(r)), gl = 0.0728;
    const double printed = gl * (cr - ca) * std::pow(1 + ca, 2) / (std::pow(1 + cr, 2) - std::pow(1 + ca, 2));
    EXPECT_NEAR(fm::chibowski_solid_energy(deg(a), deg(r), gl), printed, 1e-14) << a << "/" << r;
  }
}

TEST(Chibowski, WithoutHysteresisGivesHalfTheWorkOfAdhesion) {
  const double theta = deg(70);
  EXPECT_NEAR(fm::chibowski_solid_energy(theta, theta, 0.0728), 0.5 * fm::work_of_adhesion_young_dupre(0.0728, theta),
              1e-15);
}

TEST(Chibowski, RoundTripThetaGammaTheta) {
  for (const auto& l : fm::reference_liquids())
    for (const auto& [a, r] : {std::pair{92.0, 56.0}, {63.0, 38.0}, {120.0, 5.0}, {45.0, 44.0}, {10.0, 0.0}}) {
      const double gs = fm::chibowski_solid_energy(deg(a), deg(r), l.gamma);
      EXPECT_NEAR(fm::chibowski_receding_angle(gs, l.gamma, deg(a)), deg(r), 1e-6) << l.name << " " << a << "/" << r;
    }
}

TEST(Chibowski, RejectsBadInput) {
  EXPECT_THROW(fm::chibowski_solid_energy(deg(40), deg(50), 0.0728), InputError); // θ_r > θ_a
  EXPECT_THROW(fm::chibowski_solid_energy(deg(200), deg(50), 0.0728), InputError);
  EXPECT_THROW(fm::chibowski_solid_energy(deg(60), std::numeric_limits<double>::quiet_NaN(), 0.0728), InputError);
  EXPECT_THROW(fm::chibowski_solid_energy(deg(60), deg(30), 0.0), InputError);
  // For θ_a = 63° on water γ_S must lie between the θ_r = 0 and θ_r = θ_a values.
  EXPECT_THROW(fm::chibowski_receding_angle(0.060, 0.0728, deg(63)), InputError);
  EXPECT_THROW(fm::chibowski_receding_angle(0.010, 0.0728, deg(63)), InputError);
}

// ---- Equation of state (eq. 3.13) ---------------------------------------------------------------------

TEST(EquationOfState, ConstantIsAppliedInMilliJoulePerSquareMetre) {
  // cos θ = −1 + 2 √(40/72.8) exp(−0.0001247 (72.8 − 40)²) = 0.296375 (in mJ/m²); the same
  // constant applied to J/m² would give cos θ = 0.4825.
  const double theta = fm::equation_of_state_contact_angle(0.040, 0.0728);
  EXPECT_NEAR(std::cos(theta), 0.2963747071, 1e-9);
  EXPECT_NEAR(fm::equation_of_state_solid_energy(theta, 0.0728), 0.040, 1e-12);
}

TEST(EquationOfState, SolutionSatisfiesYoungsEquation) {
  for (const auto& l : fm::reference_liquids())
    for (double theta_deg : {5.0, 30.0, 63.0, 90.0, 120.0, 170.0}) {
      const double gs = fm::equation_of_state_solid_energy(deg(theta_deg), l.gamma);
      const double gsl = fm::equation_of_state_interfacial_energy(gs, l.gamma);
      EXPECT_NEAR(l.gamma * std::cos(deg(theta_deg)), gs - gsl, 1e-14) << l.name << " " << theta_deg; // eq. 3.10
      EXPECT_GT(gs, 0.0);
      EXPECT_LT(gs, l.gamma);
    }
}

TEST(EquationOfState, RoundTripThetaGammaTheta) {
  for (const auto& l : fm::reference_liquids())
    for (double theta_deg : {1.0, 20.0, 63.0, 92.0, 150.0, 179.0}) {
      const double gs = fm::equation_of_state_solid_energy(deg(theta_deg), l.gamma);
      EXPECT_NEAR(fm::equation_of_state_contact_angle(gs, l.gamma), deg(theta_deg), 1e-9) << l.name << " " << theta_deg;
    }
}

TEST(EquationOfState, EnergyFallsAsTheAngleGrows) {
  double previous = water().gamma;
  for (double theta_deg = 10; theta_deg < 180; theta_deg += 10) {
    const double gs = fm::equation_of_state_solid_energy(deg(theta_deg), water().gamma);
    EXPECT_LT(gs, previous) << theta_deg;
    previous = gs;
  }
}

TEST(EquationOfState, RejectsBadInput) {
  EXPECT_THROW(fm::equation_of_state_solid_energy(0.0, 0.0728), InputError); // complete wetting: γ_S undefined
  EXPECT_THROW(fm::equation_of_state_solid_energy(std::numbers::pi, 0.0728), InputError);
  EXPECT_THROW(fm::equation_of_state_solid_energy(deg(60), -0.0728), InputError);
  EXPECT_THROW(fm::equation_of_state_contact_angle(0.080, 0.0728), InputError); // γ_S > γ_L
  EXPECT_THROW(fm::equation_of_state_contact_angle(0.0, 0.0728), InputError);
}

// ---- Surface tension components (eq. 3.14–3.17) ---------------------------------------------------------

TEST(Components, RecoverSyntheticSolidWithEveryGoodTriad) {
  const fm::SurfaceEnergyComponents solid{0.035, 0.0008, 0.022}; // a polar polymer-like solid
  for (const auto& triad : good_triads) {
    const auto s = fm::solve_surface_energy_components(measure(solid, triad));
    EXPECT_NEAR(s.components.gamma_lw, solid.gamma_lw, 1e-12) << triad[0] << "-" << triad[2];
    EXPECT_NEAR(s.components.gamma_plus, solid.gamma_plus, 1e-12);
    EXPECT_NEAR(s.components.gamma_minus, solid.gamma_minus, 1e-12);
    EXPECT_NEAR(s.gamma_ab, 2 * std::sqrt(0.0008 * 0.022), 1e-12);
    EXPECT_NEAR(s.gamma_s, 0.035 + 2 * std::sqrt(0.0008 * 0.022), 1e-12);
    EXPECT_TRUE(s.warnings.empty()) << (s.warnings.empty() ? "" : s.warnings.front());
    EXPECT_LT(s.condition_number, fm::ill_conditioned_threshold);
  }
}

TEST(Components, RecoverLiquidsTreatedAsSolids) {
  // A liquid measured by liquids it does not dissolve in: its own components come back.
  const std::array<std::pair<const char*, std::array<const char*, 3>>, 4> cases{{
      {"diiodomethane", {"diiodomethane", "water", "formamide"}}, // θ = 0 on itself
      {"ethylene-glycol", {"diiodomethane", "water", "glycerol"}},
      {"formamide", {"diiodomethane", "water", "glycerol"}},
      {"1-bromonaphthalene", {"1-bromonaphthalene", "water", "ethylene-glycol"}},
  }};
  for (const auto& [name, triad] : cases) {
    const fm::Liquid& l = liquid(name);
    const fm::SurfaceEnergyComponents as_solid{l.gamma_lw, l.gamma_plus, l.gamma_minus};
    const auto s = fm::solve_surface_energy_components(measure(as_solid, triad));
    EXPECT_NEAR(s.components.gamma_lw, l.gamma_lw, 1e-10) << name;
    EXPECT_NEAR(s.components.gamma_plus, l.gamma_plus, 1e-10) << name;
    EXPECT_NEAR(s.components.gamma_minus, l.gamma_minus, 1e-10) << name;
    EXPECT_NEAR(s.gamma_s, l.gamma, 0.01 * mj) << name; // table rounding of γ
  }
}

TEST(Components, RoundTripThetaGammaTheta) {
  const std::array<fm::ContactAngleMeasurement, 3> m{
      {{liquid("1-bromonaphthalene"), deg(35)}, {water(), deg(75)}, {liquid("formamide"), deg(55)}}};
  const auto s = fm::solve_surface_energy_components(m);
  for (const auto& mi : m) EXPECT_NEAR(fm::components_contact_angle(s.components, mi.liquid), mi.theta, 1e-10);
}

TEST(Components, WarnsForATriadNotInTable32) {
  const fm::SurfaceEnergyComponents solid{0.035, 0.0008, 0.022};
  const auto s = fm::solve_surface_energy_components(measure(solid, {"water", "glycerol", "ethylene-glycol"}));
  EXPECT_GT(s.condition_number, fm::ill_conditioned_threshold);
  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_NE(s.warnings[0].find("not one of Table 3.2"), std::string::npos);
  EXPECT_NE(s.warnings[1].find("ill-conditioned"), std::string::npos);
  EXPECT_NEAR(s.components.gamma_lw, solid.gamma_lw, 1e-10); // exact data still solve
}

TEST(Components, WarnsWhenARootComesOutNegative) {
  // An apolar solid: γ+ = γ− = 0. A water angle 3° too large pushes √γ− below zero.
  const fm::SurfaceEnergyComponents solid{0.040, 0.0, 0.0};
  auto m = measure(solid, good_triads[0]);
  m[1].theta += deg(3);
  const auto s = fm::solve_surface_energy_components(m);
  bool negative = false;
  for (const auto& w : s.warnings) negative = negative || w.find("negative") != std::string::npos;
  EXPECT_TRUE(negative);
}

TEST(Components, SingularTriadIsRejected) {
  const std::array<fm::ContactAngleMeasurement, 3> m{
      {{liquid("diiodomethane"), deg(40)}, {liquid("1-bromonaphthalene"), deg(30)}, {water(), deg(80)}}};
  EXPECT_THROW(fm::solve_surface_energy_components(m), InputError);
}

TEST(Components, TriadRecognitionIgnoresOrder) {
  for (const auto& t : good_triads) {
    EXPECT_TRUE(fm::is_recommended_triad(t[0], t[1], t[2]));
    EXPECT_TRUE(fm::is_recommended_triad(t[2], t[0], t[1]));
  }
  EXPECT_FALSE(fm::is_recommended_triad("water", "glycerol", "formamide"));
  EXPECT_FALSE(fm::is_recommended_triad("diiodomethane", "1-bromonaphthalene", "water"));
  EXPECT_FALSE(fm::is_recommended_triad("diiodomethane", "water", "water"));
}

TEST(Components, CompleteWettingHasNoContactAngle) {
  // Water spreads on glycerol: W = 151 mJ/m² > 2 γ_water.
  const fm::Liquid& g = liquid("glycerol");
  EXPECT_THROW(fm::components_contact_angle({g.gamma_lw, g.gamma_plus, g.gamma_minus}, water()), InputError);
  EXPECT_THROW(fm::components_contact_angle({-0.01, 0.0, 0.0}, water()), InputError);
}

TEST(Components, RejectsAnglesOutOfRange) {
  auto m = measure({0.035, 0.0008, 0.022}, good_triads[0]);
  m[2].theta = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fm::solve_surface_energy_components(m), InputError);
  m[2].theta = -0.1;
  EXPECT_THROW(fm::solve_surface_energy_components(m), InputError);
}
