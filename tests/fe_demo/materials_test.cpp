// Constitutive models of the forming demo: J2 finite-strain plasticity (Al 2024 strip) and the
// compressible neo-Hookean pad. Closed forms, finite-difference tangents, objectivity.
#include "fe_demo/materials/j2_plasticity.hpp"
#include "fe_demo/materials/neo_hookean.hpp"
#include "fe_demo/materials/spectral.hpp"
#include "fe_demo/materials/voce_hardening.hpp"
#include "friction_law/errors/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <utility>

namespace fm = fe_demo::materials;
using fm::Matrix3;
using fm::Tangent;

namespace {

// Central differences of P(F), h relative to |F|.
Tangent numerical_tangent(const std::function<Matrix3(const Matrix3&)>& P, const Matrix3& F, double h = 1e-6) {
  Tangent t;
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) {
      Matrix3 Fp = F, Fm = F;
      Fp(k, l) += h;
      Fm(k, l) -= h;
      const Matrix3 dP = (P(Fp) - P(Fm)) / (2.0 * h);
      fm::set_tangent_column(t, k, l, dP);
    }
  return t;
}

double relative_difference(const Tangent& a, const Tangent& b) { return (a - b).norm() / b.norm(); }

Matrix3 rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// Hencky law computed independently with Eigen's matrix logarithm.
Matrix3 hencky_kirchhoff(const fm::J2Parameters& p, const Matrix3& F) {
  const Matrix3 b = F * F.transpose();
  const Matrix3 eps = 0.5 * b.log();
  const Matrix3 dev = eps - eps.trace() / 3.0 * Matrix3::Identity();
  return p.bulk_modulus() * eps.trace() * Matrix3::Identity() + 2.0 * p.shear_modulus() * dev;
}

// A general plane-strain deformation gradient (F33 = 1) of moderate size.
Matrix3 plane_strain_F(double scale) {
  Eigen::Matrix2d f;
  f << 1.0 + 0.8 * scale, 0.5 * scale, -0.3 * scale, 1.0 - 0.6 * scale;
  return fm::embed_plane_strain(f);
}

// Pure shear in the plane (isochoric, F33 = 1): F = diag(e^s, e^-s, 1).
Matrix3 pure_shear(double s) { return Eigen::Vector3d(std::exp(s), std::exp(-s), 1.0).asDiagonal(); }

// Closed form of the J2 model in pure shear with log strain s: tau = diag(t, -t, 0) with
// t = sigma_y(eps_p)/sqrt(3) and eps_p = (2/sqrt(3)) (s - t / (2G)) once yielded. Solved by
// bisection on eps_p, independent of the return mapping code.
double pure_shear_stress(const fm::J2Parameters& p, double s) {
  const double G = p.shear_modulus();
  if (2.0 * G * s * std::sqrt(3.0) <= p.hardening.sigma_0) return 2.0 * G * s;
  double lo = 0.0, hi = 2.0 * s / std::sqrt(3.0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double t = p.hardening.flow_stress(mid) / std::sqrt(3.0);
    const double residual = 2.0 / std::sqrt(3.0) * (s - t / (2.0 * G)) - mid;
    (residual > 0.0 ? lo : hi) = mid;
  }
  return p.hardening.flow_stress(0.5 * (lo + hi)) / std::sqrt(3.0);
}

} // namespace

// ----- hardening fit -----------------------------------------------------------------------

TEST(FeMaterialHardening, FitReachesEngineeringUtsAtConsiderePoint) {
  const fm::J2Parameters p = fm::aluminium_2024();
  const double E = p.youngs_modulus;
  // Maximum of the engineering stress over the uniaxial curve, by golden-section search.
  auto eng = [&](double eps) { return fm::engineering_stress(p.hardening, E, eps); };
  double a = 0.01, b = 0.5;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 200; ++i) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    (eng(x1) < eng(x2) ? a : b) = (eng(x1) < eng(x2) ? x1 : x2);
  }
  const double eps_max = 0.5 * (a + b);
  EXPECT_NEAR(eng(eps_max), 405e6, 405e6 * 1e-9);
  EXPECT_NEAR(eps_max, std::log(1.16), 1e-5);
  EXPECT_DOUBLE_EQ(p.hardening.flow_stress(0.0), 270e6);
}

TEST(FeMaterialHardening, CurveIsTheVoceLaw) {
  const fm::VoceHardening h{270e6, 200e6, 10.0};
  for (double e : {0.0, 0.01, 0.1, 1.0}) {
    EXPECT_NEAR(h.flow_stress(e), 270e6 + 200e6 * (1.0 - std::exp(-10.0 * e)), 1e-3);
    EXPECT_NEAR(h.slope(e), (h.flow_stress(e + 1e-7) - h.flow_stress(e - 1e-7)) / 2e-7, 1e-6 * h.slope(0.0) + 1e2);
  }
}

TEST(FeMaterialHardening, FitRejectsUnreachableData) {
  fm::TensileData d{72e9, 270e6, 405e6, 0.16};
  d.uniform_elongation = 1.5;
  EXPECT_THROW(fm::fit_voce_to_tensile_test(d), friction_law::InputError);
  d.uniform_elongation = 0.16;
  d.ultimate_strength = 200e6; // below the yield stress
  EXPECT_THROW(fm::fit_voce_to_tensile_test(d), friction_law::InputError);
}

// ----- J2 plasticity ----------------------------------------------------------------------

TEST(FeMaterialJ2, ElasticRangeIsHencky) {
  const fm::J2Parameters p = fm::aluminium_2024();
  const Matrix3 F = plane_strain_F(1e-3);
  const fm::J2Response r = fm::update(p, fm::J2State{}, F);
  ASSERT_FALSE(r.plastic);
  EXPECT_LT((r.kirchhoff - hencky_kirchhoff(p, F)).norm(), 1e-9 * r.kirchhoff.norm());
  EXPECT_LT((r.first_piola - r.kirchhoff * F.inverse().transpose()).norm(), 1e-12 * r.kirchhoff.norm());
  EXPECT_EQ(r.trial.accumulated_plastic_strain, 0.0);
}

TEST(FeMaterialJ2, PureShearMatchesClosedFormAlongTheHardeningCurve) {
  const fm::J2Parameters p = fm::aluminium_2024();
  fm::J2State state;
  const double s_end = 0.3;
  const int steps = 60;
  for (int n = 1; n <= steps; ++n) {
    const double s = s_end * n / steps;
    const fm::J2Response r = fm::update(p, state, pure_shear(s));
    state = r.trial;
    const double t = pure_shear_stress(p, s);
    EXPECT_NEAR(r.kirchhoff(0, 0), t, 1e-9 * std::abs(t)) << "s = " << s;
    EXPECT_NEAR(r.kirchhoff(1, 1), -t, 1e-9 * std::abs(t));
    EXPECT_NEAR(r.kirchhoff(2, 2), 0.0, 1e-6 * std::abs(t));
    if (r.plastic) {
      // Plane-strain yield: tau11 - tau22 = 2 sigma_y(eps_p) / sqrt(3).
      const double eps_p = state.accumulated_plastic_strain;
      EXPECT_NEAR(r.kirchhoff(0, 0) - r.kirchhoff(1, 1), 2.0 * p.hardening.flow_stress(eps_p) / std::sqrt(3.0),
                  1e-9 * t);
    }
  }
  EXPECT_GT(state.accumulated_plastic_strain, 0.3);
}

TEST(FeMaterialJ2, LargeStepConvergesToTheSameProportionalResult) {
  // Proportional loading: the exponential map makes one big step exact.
  const fm::J2Parameters p = fm::aluminium_2024();
  const fm::J2Response r = fm::update(p, fm::J2State{}, pure_shear(0.5));
  ASSERT_TRUE(r.plastic);
  EXPECT_LT(r.return_iterations, 20);
  const double t = pure_shear_stress(p, 0.5);
  EXPECT_NEAR(r.kirchhoff(0, 0), t, 1e-9 * t);
  // A huge general step converges too.
  const fm::J2Response big = fm::update(p, fm::J2State{}, plane_strain_F(0.6));
  EXPECT_TRUE(big.plastic);
  EXPECT_TRUE(big.first_piola.allFinite());
  EXPECT_NEAR(big.trial.plastic_metric_inverse.determinant(), 1.0, 1e-10);
}

TEST(FeMaterialJ2, UniaxialStressFollowsTheHardeningCurve) {
  // 3D uniaxial stress: lateral stretches iterated (Newton with the model's own tangent) until
  // tau22 = tau33 = 0; then tau11 = sigma_y(eps_p) and log strain eps11 = eps_p + tau11 / E.
  const fm::J2Parameters p = fm::aluminium_2024();
  fm::J2State state;
  double lateral = 1.0;
  for (int n = 1; n <= 40; ++n) {
    const double eps = 0.2 * n / 40;
    fm::J2Response r;
    for (int it = 0; it < 30; ++it) {
      const Matrix3 F = Eigen::Vector3d(std::exp(eps), lateral, lateral).asDiagonal();
      r = fm::update(p, state, F);
      const double residual = r.first_piola(1, 1);
      if (std::abs(residual) < 1e-9 * p.hardening.sigma_0) break;
      const double slope = r.tangent(4, 4) + r.tangent(4, 8);
      lateral -= residual / slope;
    }
    ASSERT_LT(std::abs(r.first_piola(1, 1)), 1e-9 * p.hardening.sigma_0);
    ASSERT_LT(std::abs(r.first_piola(2, 2)), 1e-9 * p.hardening.sigma_0);
    state = r.trial;
    if (r.plastic) {
      EXPECT_NEAR(r.kirchhoff(0, 0), p.hardening.flow_stress(state.accumulated_plastic_strain),
                  1e-8 * r.kirchhoff(0, 0));
      EXPECT_NEAR(eps, state.accumulated_plastic_strain + r.kirchhoff(0, 0) / p.youngs_modulus, 1e-9);
    }
  }
}

TEST(FeMaterialJ2, TangentMatchesFiniteDifferencesElastic) {
  const fm::J2Parameters p = fm::aluminium_2024();
  const Matrix3 F = plane_strain_F(1e-3);
  const fm::J2State committed;
  ASSERT_FALSE(fm::update(p, committed, F).plastic);
  auto P = [&](const Matrix3& G) { return fm::update(p, committed, G).first_piola; };
  EXPECT_LT(relative_difference(fm::update(p, committed, F).tangent, numerical_tangent(P, F)), 1e-5);
}

TEST(FeMaterialJ2, TangentMatchesFiniteDifferencesPlastic) {
  const fm::J2Parameters p = fm::aluminium_2024();
  // A committed plastic state, then a further non-proportional plastic step.
  const fm::J2State committed = fm::update(p, fm::J2State{}, plane_strain_F(0.02)).trial;
  ASSERT_GT(committed.accumulated_plastic_strain, 0.0);
  Matrix3 F = plane_strain_F(0.05);
  F(0, 1) += 0.03;
  ASSERT_TRUE(fm::update(p, committed, F).plastic);
  auto P = [&](const Matrix3& G) { return fm::update(p, committed, G).first_piola; };
  EXPECT_LT(relative_difference(fm::update(p, committed, F).tangent, numerical_tangent(P, F)), 1e-5);
}

TEST(FeMaterialJ2, TangentMatchesFiniteDifferencesFully3D) {
  const fm::J2Parameters p = fm::aluminium_2024();
  Matrix3 F;
  F << 1.03, 0.02, -0.01, 0.01, 0.98, 0.015, -0.02, 0.005, 1.01;
  const fm::J2State committed = fm::update(p, fm::J2State{}, F).trial;
  F(2, 0) += 0.01;
  F(1, 1) -= 0.02;
  ASSERT_TRUE(fm::update(p, committed, F).plastic);
  auto P = [&](const Matrix3& G) { return fm::update(p, committed, G).first_piola; };
  EXPECT_LT(relative_difference(fm::update(p, committed, F).tangent, numerical_tangent(P, F)), 1e-5);
}

TEST(FeMaterialJ2, TangentMatchesFiniteDifferencesAtRepeatedEigenvalues) {
  // Axis-aligned plastic states have b_e with equal eigenvalues (pure shear: the out-of-plane
  // pair is distinct but equibiaxial stretch gives a double eigenvalue), where the derivative
  // of the tensor logarithm needs its limit form.
  const fm::J2Parameters p = fm::aluminium_2024();
  const fm::J2State sheared = fm::update(p, fm::J2State{}, pure_shear(0.05)).trial;
  const Matrix3 F_shear = pure_shear(0.06);
  const Matrix3 F_biaxial = Eigen::Vector3d(1.01, 1.01, 1.0).asDiagonal();
  for (const auto& [committed, F] : {std::pair{sheared, F_shear}, std::pair{fm::J2State{}, F_biaxial}}) {
    ASSERT_TRUE(fm::update(p, committed, F).plastic);
    auto P = [&](const Matrix3& G) { return fm::update(p, committed, G).first_piola; };
    EXPECT_LT(relative_difference(fm::update(p, committed, F).tangent, numerical_tangent(P, F)), 1e-5);
  }
}

TEST(FeMaterialJ2, TangentHasMajorSymmetry) {
  // Hencky elasticity with the exponential map and associative J2 flow gives a symmetric
  // consistent tangent dP/dF (Simo 1992); a symmetric solver can be used for the strip alone.
  const fm::J2Parameters p = fm::aluminium_2024();
  const fm::J2State committed = fm::update(p, fm::J2State{}, plane_strain_F(0.02)).trial;
  const Tangent t = fm::update(p, committed, plane_strain_F(0.05)).tangent;
  EXPECT_LT((t - t.transpose()).norm(), 1e-12 * t.norm());
}

TEST(FeMaterialJ2, TangentAtTheUndeformedStateIsLinearElasticity) {
  const fm::J2Parameters p = fm::aluminium_2024();
  const Tangent t = fm::update(p, fm::J2State{}, Matrix3::Identity()).tangent;
  const double G = p.shear_modulus(), lambda = p.bulk_modulus() - 2.0 * G / 3.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          const double expected = lambda * (i == j) * (k == l) + G * ((i == k) * (j == l) + (i == l) * (j == k));
          EXPECT_NEAR(t(3 * i + j, 3 * k + l), expected, 1e-6 * G);
        }
}

TEST(FeMaterialJ2, Objectivity) {
  const fm::J2Parameters p = fm::aluminium_2024();
  const fm::J2State committed = fm::update(p, fm::J2State{}, plane_strain_F(0.03)).trial;
  const Matrix3 F = plane_strain_F(0.06);
  const Matrix3 R = rotation(0.7, {1.0, -2.0, 0.5});
  const fm::J2Response a = fm::update(p, committed, F);
  const fm::J2Response b = fm::update(p, committed, R * F);
  ASSERT_TRUE(a.plastic);
  EXPECT_LT((b.kirchhoff - R * a.kirchhoff * R.transpose()).norm(), 1e-9 * a.kirchhoff.norm());
  EXPECT_LT((b.first_piola - R * a.first_piola).norm(), 1e-9 * a.first_piola.norm());
  EXPECT_NEAR(b.trial.accumulated_plastic_strain, a.trial.accumulated_plastic_strain, 1e-14);
  EXPECT_LT((b.trial.plastic_metric_inverse - a.trial.plastic_metric_inverse).norm(), 1e-10);
}

TEST(FeMaterialJ2, CommittedStateIsNotModifiedAndStepsCanBeRedone) {
  const fm::J2Parameters p = fm::aluminium_2024();
  const fm::J2State committed = fm::update(p, fm::J2State{}, plane_strain_F(0.03)).trial;
  const fm::J2State copy = committed;
  const fm::J2Response first = fm::update(p, committed, plane_strain_F(0.08));
  (void)fm::update(p, committed, plane_strain_F(0.04)); // a cut step
  const fm::J2Response again = fm::update(p, committed, plane_strain_F(0.08));
  EXPECT_EQ(committed.accumulated_plastic_strain, copy.accumulated_plastic_strain);
  EXPECT_EQ(committed.plastic_metric_inverse, copy.plastic_metric_inverse);
  EXPECT_EQ(first.first_piola, again.first_piola);
}

TEST(FeMaterialJ2, PerfectPlasticitySaturatesAtTheShearYieldStress) {
  // Q = 0: the elastic-perfectly plastic strip of the bending estimate in the references.
  fm::J2Parameters p = fm::aluminium_2024();
  p.hardening.Q = 0.0;
  const fm::J2Response r = fm::update(p, fm::J2State{}, pure_shear(0.2));
  ASSERT_TRUE(r.plastic);
  EXPECT_NEAR(r.kirchhoff(0, 0) - r.kirchhoff(1, 1), 2.0 * 270e6 / std::sqrt(3.0), 1e-3);
  auto P = [&](const Matrix3& G) { return fm::update(p, fm::J2State{}, G).first_piola; };
  const Matrix3 F = plane_strain_F(0.05);
  EXPECT_LT(relative_difference(fm::update(p, fm::J2State{}, F).tangent, numerical_tangent(P, F)), 1e-5);
}

TEST(FeMaterialJ2, RejectsACorruptedCommittedState) {
  const fm::J2Parameters p = fm::aluminium_2024();
  fm::J2State s;
  s.accumulated_plastic_strain = -0.1;
  EXPECT_THROW(fm::update(p, s, Matrix3::Identity()), friction_law::InputError);
  s = fm::J2State{};
  s.plastic_metric_inverse(0, 0) = 1.5; // det != 1
  EXPECT_THROW(fm::update(p, s, Matrix3::Identity()), friction_law::InputError);
  s.plastic_metric_inverse(0, 0) = std::nan("");
  EXPECT_THROW(fm::update(p, s, Matrix3::Identity()), friction_law::InputError);
}

TEST(FeMaterialJ2, UnloadingIsElastic) {
  const fm::J2Parameters p = fm::aluminium_2024();
  const fm::J2State loaded = fm::update(p, fm::J2State{}, pure_shear(0.05)).trial;
  const fm::J2Response back = fm::update(p, loaded, pure_shear(0.049));
  EXPECT_FALSE(back.plastic);
  EXPECT_EQ(back.trial.accumulated_plastic_strain, loaded.accumulated_plastic_strain);
}

TEST(FeMaterialJ2, RejectsBadInput) {
  fm::J2Parameters p = fm::aluminium_2024();
  EXPECT_THROW(fm::update(p, fm::J2State{}, -Matrix3::Identity()), friction_law::InputError);
  p.poisson_ratio = 0.5;
  try {
    fm::update(p, fm::J2State{}, Matrix3::Identity());
    FAIL() << "nu = 0.5 accepted";
  } catch (const friction_law::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nu"), std::string::npos) << e.what();
  }
  p = fm::aluminium_2024();
  p.hardening.sigma_0 = 0.0;
  EXPECT_THROW(fm::update(p, fm::J2State{}, Matrix3::Identity()), friction_law::InputError);
}

// ----- neo-Hookean pad --------------------------------------------------------------------

TEST(FeMaterialNeoHookean, ZeroStressInTheReferenceState) {
  const fm::NeoHookeanResponse r = fm::evaluate(fm::polyurethane_pad(), Matrix3::Identity());
  EXPECT_LT(r.first_piola.norm(), 1e-9);
  EXPECT_EQ(fm::strain_energy(fm::polyurethane_pad(), Matrix3::Identity()), 0.0);
}

TEST(FeMaterialNeoHookean, PlaneStrainEnergyHasThePlusOneTerm) {
  // REFERENCES §4: Psi = G/2 (tr C_2D + 1 - 3) - G ln J + lambda/2 (ln J)^2 with F33 = 1.
  const fm::NeoHookeanParameters p = fm::polyurethane_pad();
  Eigen::Matrix2d f;
  f << 1.2, 0.3, -0.1, 0.9;
  const double lnJ = std::log(f.determinant());
  const double expected = 0.5 * p.shear_modulus * ((f.transpose() * f).trace() + 1.0 - 3.0) - p.shear_modulus * lnJ +
                          0.5 * p.lame_lambda * lnJ * lnJ;
  EXPECT_NEAR(fm::strain_energy(p, fm::embed_plane_strain(f)), expected, 1e-9 * expected);
}

TEST(FeMaterialNeoHookean, StressIsTheEnergyDerivative) {
  const fm::NeoHookeanParameters p = fm::polyurethane_pad();
  const Matrix3 F = plane_strain_F(0.2);
  const Matrix3 P = fm::evaluate(p, F).first_piola;
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Matrix3 Fp = F, Fm = F;
      Fp(i, j) += h;
      Fm(i, j) -= h;
      const double dpsi = (fm::strain_energy(p, Fp) - fm::strain_energy(p, Fm)) / (2 * h);
      EXPECT_NEAR(P(i, j), dpsi, 1e-6 * P.norm());
    }
}

TEST(FeMaterialNeoHookean, TangentMatchesFiniteDifferences) {
  const fm::NeoHookeanParameters p = fm::polyurethane_pad();
  for (double scale : {0.0, 0.05, 0.3}) {
    Matrix3 F = plane_strain_F(scale);
    F(2, 0) = 0.1 * scale; // a fully 3D state too
    auto P = [&](const Matrix3& G) { return fm::evaluate(p, G).first_piola; };
    EXPECT_LT(relative_difference(fm::evaluate(p, F).tangent, numerical_tangent(P, F)), 1e-5) << "scale = " << scale;
  }
}

TEST(FeMaterialNeoHookean, TangentHasMajorSymmetry) {
  const Tangent t = fm::evaluate(fm::polyurethane_pad(), plane_strain_F(0.3)).tangent;
  EXPECT_LT((t - t.transpose()).norm(), 1e-12 * t.norm());
}

TEST(FeMaterialNeoHookean, SmallStrainLimitIsLinearElasticity) {
  const fm::NeoHookeanParameters p = fm::polyurethane_pad();
  Matrix3 H;
  H << 0.3, -0.7, 0.2, 0.4, -0.1, 0.5, -0.6, 0.8, 0.2;
  const double h = 1e-7;
  const Matrix3 P = fm::evaluate(p, Matrix3::Identity() + h * H).first_piola;
  const Matrix3 eps = 0.5 * h * (H + H.transpose());
  const Matrix3 sigma = p.lame_lambda * eps.trace() * Matrix3::Identity() + 2.0 * p.shear_modulus * eps;
  EXPECT_LT((P - sigma).norm(), 1e-5 * sigma.norm());
  EXPECT_NEAR(p.lame_lambda, 2.0 * 4.52e6 * 0.49 / (1.0 - 0.98), 1e-3);
}

TEST(FeMaterialNeoHookean, Objectivity) {
  const fm::NeoHookeanParameters p = fm::polyurethane_pad();
  const Matrix3 F = plane_strain_F(0.25);
  const Matrix3 R = rotation(1.1, {0.3, 1.0, -0.4});
  const Matrix3 Pa = fm::evaluate(p, F).first_piola;
  const Matrix3 Pb = fm::evaluate(p, R * F).first_piola;
  EXPECT_LT((Pb - R * Pa).norm(), 1e-9 * Pa.norm());
  EXPECT_NEAR(fm::strain_energy(p, R * F), fm::strain_energy(p, F), 1e-9 * 1e6);
}

TEST(FeMaterialNeoHookean, CollapsedOrInvertedElementGivesAClearError) {
  const fm::NeoHookeanParameters p = fm::polyurethane_pad();
  for (double J : {0.0, -0.1}) {
    const Matrix3 F = Eigen::Vector3d(J, 1.0, 1.0).asDiagonal();
    try {
      fm::evaluate(p, F);
      FAIL() << "J = " << J << " accepted";
    } catch (const friction_law::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("det F"), std::string::npos) << e.what();
    }
  }
  // J tiny but positive: the stress overflows; an error, never NaN or inf.
  const Matrix3 F = Eigen::Vector3d(1e-320, 1.0, 1.0).asDiagonal();
  EXPECT_THROW(fm::evaluate(p, F), friction_law::NumericalError);
  // Moderately small J stays finite.
  const fm::NeoHookeanResponse r = fm::evaluate(p, Eigen::Vector3d(1e-3, 1.0, 1.0).asDiagonal());
  EXPECT_TRUE(r.first_piola.allFinite());
}

TEST(FeMaterialNeoHookean, RejectsBadParameters) {
  EXPECT_THROW(fm::NeoHookeanParameters::from_poisson(4.52e6, 0.5), friction_law::InputError);
  EXPECT_THROW(fm::NeoHookeanParameters::from_poisson(-1.0, 0.3), friction_law::InputError);
  EXPECT_THROW(fm::evaluate({4.52e6, -1e7}, Matrix3::Identity()), friction_law::InputError);
}

// ----- helpers ---------------------------------------------------------------------------

TEST(FeMaterialSpectral, LogDerivativeMatchesFiniteDifferencesWithRepeatedEigenvalues) {
  for (const Eigen::Vector3d& lambda :
       {Eigen::Vector3d(1.0, 1.0, 1.0), Eigen::Vector3d(1.3, 1.3, 0.7), Eigen::Vector3d(2.0, 0.5, 1.1)}) {
    const Matrix3 Q = rotation(0.4, {1.0, 2.0, 3.0});
    const Matrix3 A = Q * lambda.asDiagonal() * Q.transpose();
    Matrix3 dA;
    dA << 0.3, 0.1, -0.2, 0.1, -0.4, 0.25, -0.2, 0.25, 0.15;
    const double h = 1e-6;
    const Matrix3 fd = ((A + h * dA).log() - (A - h * dA).log()) / (2 * h);
    const Matrix3 d = fm::log_derivative(fm::decompose_symmetric(A), dA);
    EXPECT_LT((d - fd).norm(), 1e-7 * fd.norm());
  }
}

TEST(FeMaterialPlaneStrain, EmbeddingAndBlocks) {
  Eigen::Matrix2d f;
  f << 1.1, 0.2, 0.3, 0.9;
  const Matrix3 F = fm::embed_plane_strain(f);
  EXPECT_EQ(F(2, 2), 1.0);
  EXPECT_EQ(F(0, 2), 0.0);
  EXPECT_EQ(fm::in_plane(F), f);
  const Tangent t = fm::evaluate(fm::polyurethane_pad(), F).tangent;
  EXPECT_EQ(fm::in_plane(t)(1, 2), t(1, 3));
}
