// Multi-branch Prony fit (NNLS on a fixed grid of relaxation times) and the Maxwell → Kelvin
// interconversion behind it.
#include "friction_law/model/input_error.hpp"
#include "friction_law/model/nonnegative_least_squares.hpp"
#include "friction_law/model/prony_fit.hpp"
#include "friction_law/model/relaxation_series.hpp"
#include "relaxation_synthetic.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace friction_law::model;
using friction_law::InputError;

using synthetic::sample_material;

TEST(Nnls, MatchesUnconstrainedSolutionWhenItIsPositiveAndClampsOtherwise) {
  Eigen::MatrixXd a(4, 2);
  a << 1, 0, 0, 1, 1, 1, 2, 1;
  const Eigen::VectorXd x_true = (Eigen::VectorXd(2) << 2.0, 3.0).finished();
  EXPECT_LT((nonnegative_least_squares(a, a * x_true).x - x_true).norm(), 1e-12);
  // b favours a negative second coefficient: NNLS must clamp it to zero and refit the first.
  const Eigen::VectorXd b = a * (Eigen::VectorXd(2) << 2.0, -3.0).finished();
  const NnlsResult r = nonnegative_least_squares(a, b);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.x(1), 0.0);
  EXPECT_NEAR(r.x(0), a.col(0).dot(b) / a.col(0).squaredNorm(), 1e-12);
  EXPECT_THROW(nonnegative_least_squares(a, Eigen::VectorXd(3)), InputError);
}

TEST(RelaxationSeries, InvertsTheInterconversionOfViscoelasticMaterial) {
  const std::array<KelvinBranch, 3> kelvin{{{2e-9, 0.5}, {4e-9, 7.0}, {1e-9, 80.0}}};
  const auto original = ViscoelasticMaterial::prony(1.0 / 6.4e7, kelvin);
  const auto rebuilt = material_from_relaxation_series(original.relaxed_modulus(), original.maxwell_branches());
  EXPECT_NEAR(rebuilt.instantaneous_compliance(), original.instantaneous_compliance(),
              1e-12 * original.instantaneous_compliance());
  ASSERT_EQ(rebuilt.kelvin_branches().size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& a = rebuilt.kelvin_branches()[i];
    const auto& b = original.kelvin_branches()[i];
    EXPECT_NEAR(a.compliance, b.compliance, 1e-9 * b.compliance);
    EXPECT_NEAR(a.retardation_time, b.retardation_time, 1e-9 * b.retardation_time);
  }
}

TEST(RelaxationSeries, SlsRelaxationGivesTheSlsBack) {
  const double g1 = 6.43e7, g2 = 2.34e8, eta = 1.49e9;
  const MaxwellBranch b{g1 * g1 / (g1 + g2), eta / (g1 + g2)}; // eq. 4.15
  const auto m = material_from_relaxation_series(g1 * g2 / (g1 + g2), std::span<const MaxwellBranch>(&b, 1));
  EXPECT_NEAR(m.creep_compliance(0.0), 1.0 / g1, 1e-12 / g1);
  EXPECT_NEAR(m.kelvin_branches()[0].compliance, 1.0 / g2, 1e-9 / g2);
  EXPECT_NEAR(m.kelvin_branches()[0].retardation_time, eta / g2, 1e-9 * eta / g2); // T2 = η/g2, eq. 4.14
  EXPECT_THROW(material_from_relaxation_series(0.0, std::span<const MaxwellBranch>(&b, 1)), InputError);
}

// Data made from a Maxwell series whose times lie on the fit grid are reproduced exactly.
TEST(PronyFit, RecoversASeriesOnTheGrid) {
  PronyFitOptions o;
  o.branches = 3;
  o.tau_min = 1.0;
  o.tau_max = 100.0; // grid 1, 10, 100 s
  const std::array<MaxwellBranch, 2> truth{{{8e6, 1.0}, {4e6, 100.0}}};
  const auto m = material_from_relaxation_series(5e7, truth);
  const PronyFit f = fit_prony_series(sample_material(m, 0.25, 300.0), o);
  EXPECT_NEAR(f.relaxed_modulus, 5e7, 1e-6 * 5e7);
  ASSERT_EQ(f.branches.size(), 2u); // the 10 s branch is not in the data: NNLS leaves it at zero
  EXPECT_NEAR(f.branches[0].modulus, 8e6, 1e-6 * 8e6);
  EXPECT_NEAR(f.branches[1].modulus, 4e6, 1e-6 * 4e6);
  EXPECT_LT(f.relative_rms, 1e-9);
  const auto fitted = f.material();
  for (double t : {0.0, 1.0, 30.0}) EXPECT_NEAR(fitted.relaxation_modulus(t), m.relaxation_modulus(t), 1e-6 * 6e7);
}

// The two-branch material of RelaxationFit.WindowChoiceReproducesTheTable42Trend: one SLS misses it
// (RMS 0.22 MPa), eight branches on the default 0.25–180 s grid follow it to 0.014 MPa.
TEST(PronyFit, MoreBranchesFitAMultiBranchMaterialBetterThanOneSls) {
  const std::array<KelvinBranch, 2> branches{{{1.0 / 2.4e8, 5.0}, {1.0 / 2.0e9, 100.0}}};
  const auto curve = sample_material(ViscoelasticMaterial::prony(1.0 / 6.4e7, branches), 0.25, 180.0);
  const SlsFit sls = fit_standard_linear_solid(curve);
  const PronyFit prony = fit_prony_series(curve);
  EXPECT_LT(prony.rms_residual, 0.1 * sls.rms_residual);
  EXPECT_GT(prony.r_squared, sls.r_squared);
  EXPECT_NO_THROW(prony.material());
}

// On the noisy single-SLS data the fixed grid (no point at the true 5 s) adds a small systematic
// misfit to the noise: measured RMS 0.099 MPa against σ = 0.087 MPa, so the bound is 1.25 σ; ψ(0) is
// extrapolated from a grid whose shortest time is one sample step, to within 1 %.
TEST(PronyFit, NoisySlsDataLeavesLittleMoreThanTheNoise) {
  const PronyFit f = fit_prony_series(synthetic::make_curve());
  EXPECT_LT(f.rms_residual, 1.25 * synthetic::noise_sigma);
  EXPECT_NEAR(f.relaxation_modulus(0.0), synthetic::g1, 0.01 * synthetic::g1);
}

TEST(PronyFit, RejectsBadOptions) {
  const auto curve = synthetic::make_curve(0.0);
  PronyFitOptions o;
  o.branches = 0;
  EXPECT_THROW(fit_prony_series(curve, o), InputError);
  o.branches = max_kelvin_branches + 1;
  EXPECT_THROW(fit_prony_series(curve, o), InputError);
  o.branches = 4;
  o.tau_min = 10.0;
  o.tau_max = 1.0;
  EXPECT_THROW(fit_prony_series(curve, o), InputError);
  o.tau_min = -1.0;
  EXPECT_THROW(fit_prony_series(curve, o), InputError);
  o = {};
  o.t_max = 1.0; // 5 samples for 9 unknowns (E_inf and 8 branches)
  EXPECT_THROW(fit_prony_series(curve, o), InputError);
}
