// SLS fit of eq. 4.15 to relaxation curves (thesis §4.2.1, Table 4.2).
#include "friction_law/model/input_error.hpp"
#include "friction_law/model/relaxation_fit.hpp"
#include "relaxation_synthetic.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using friction_law::InputError;
using friction_law::model::fit_standard_linear_solid;
using friction_law::model::FitWeighting;
using friction_law::model::KelvinBranch;
using friction_law::model::RelaxationCurve;
using friction_law::model::RelaxationFitOptions;
using friction_law::model::SlsFit;
using friction_law::model::ViscoelasticMaterial;

using synthetic::sample_material;

namespace {

RelaxationFitOptions window(double t_max) {
  RelaxationFitOptions o;
  o.t_max = t_max;
  return o;
}

double rel_err(double fitted, double exact) { return std::abs(fitted / exact - 1.0); }

void expect_parameters(const SlsFit& f, double g1, double g2, double eta1, double tol) {
  EXPECT_LT(rel_err(f.g1, g1), tol) << "g1 = " << f.g1;
  EXPECT_LT(rel_err(f.g2, g2), tol) << "g2 = " << f.g2;
  EXPECT_LT(rel_err(f.eta1, eta1), tol) << "eta1 = " << f.eta1;
}

} // namespace

TEST(RelaxationFit, NoiseFreeDataRecoversTable42To1e6) {
  for (double t_max : {30.0, 180.0}) {
    const SlsFit f = fit_standard_linear_solid(synthetic::make_curve(0.0), window(t_max));
    EXPECT_TRUE(f.converged) << f.status;
    expect_parameters(f, synthetic::g1, synthetic::g2, synthetic::eta1, 1e-6);
    EXPECT_GT(f.r_squared, 1.0 - 1e-12);
    EXPECT_LT(f.relative_rms, 1e-9);
    EXPECT_DOUBLE_EQ(f.t_last, t_max);
    EXPECT_EQ(f.points_used, static_cast<std::size_t>(t_max / synthetic::dt) + 1);
  }
}

// The initial guess must find the basin for relaxation times from well below the sampling step
// to well beyond the window, and for weak and strong relaxation.
TEST(RelaxationFit, NoiseFreeRecoveryOverAWideParameterRange) {
  struct Case {
    double g1, g2, eta1;
  };
  for (const Case c : {Case{6.43e7, 2.34e8, 1.49e9}, Case{6.43e7, 2.34e8, 3.0e8}, Case{1e6, 5e5, 3e8},
                       Case{9e6, 9e8, 9e10}, Case{2e7, 2e6, 4e8}}) {
    const auto m = ViscoelasticMaterial::standard_linear_solid(c.g1, c.g2, c.eta1);
    const SlsFit f = fit_standard_linear_solid(sample_material(m, 0.5, 180.0));
    EXPECT_TRUE(f.converged) << f.status;
    expect_parameters(f, c.g1, c.g2, c.eta1, 1e-6);
  }
}

// With σ ≈ 0.087 MPa noise the fit reports standard errors of about 0.06 % (g1), 0.2 % (g2) and
// 0.6 % (η1) for both windows. The tolerances, 0.3 %, 1 % and 3 %, are about five standard errors;
// the actual errors must also lie within four of the reported standard errors.
TEST(RelaxationFit, NoisySyntheticCsvRecoversTable42WithinTheNoise) {
  const auto curve =
      friction_law::model::read_relaxation_csv(std::filesystem::path(TEST_DATA_DIR) / "relaxation_pu95_synthetic.csv");
  for (double t_max : {30.0, 180.0}) {
    const SlsFit f = fit_standard_linear_solid(curve, window(t_max));
    EXPECT_TRUE(f.converged) << f.status;
    EXPECT_LT(rel_err(f.g1, synthetic::g1), 3e-3) << "t_max " << t_max;
    EXPECT_LT(rel_err(f.g2, synthetic::g2), 1e-2) << "t_max " << t_max;
    EXPECT_LT(rel_err(f.eta1, synthetic::eta1), 3e-2) << "t_max " << t_max;
    EXPECT_LT(rel_err(f.g1, synthetic::g1), 4.0 * f.relative_std_error[0]);
    EXPECT_LT(rel_err(f.g2, synthetic::g2), 4.0 * f.relative_std_error[1]);
    EXPECT_LT(rel_err(f.eta1, synthetic::eta1), 4.0 * f.relative_std_error[2]);
    // A correct model leaves only the noise: RMS residual ≈ σ·sqrt((n − 3)/n).
    EXPECT_NEAR(f.rms_residual, synthetic::noise_sigma, 0.1 * synthetic::noise_sigma);
    EXPECT_GT(f.r_squared, 0.99); // < 1 mostly because the flat tail carries noise but little variance
  }
}

// A window shorter than the decay (5 s ≈ τ) leaves ψ(∞) poorly determined: the reported standard
// error of g2 grows to ~4 % (from 0.2 %) and still covers the actual error; noise-free data are
// recovered exactly, also when the record starts late (no sample near ψ(0)).
TEST(RelaxationFit, ShortWindowsAndLateStartsStayConsistent) {
  const SlsFit clean = fit_standard_linear_solid(synthetic::make_curve(0.0), window(5.0));
  expect_parameters(clean, synthetic::g1, synthetic::g2, synthetic::eta1, 1e-6);
  const SlsFit noisy = fit_standard_linear_solid(synthetic::make_curve(), window(5.0));
  EXPECT_GT(noisy.relative_std_error[1], 0.01);
  EXPECT_LT(rel_err(noisy.g2, synthetic::g2), 4.0 * noisy.relative_std_error[1]);
  EXPECT_LT(rel_err(noisy.eta1, synthetic::eta1), 4.0 * noisy.relative_std_error[2]);
  RelaxationCurve late = synthetic::make_curve(0.0);
  late.time.erase(late.time.begin(), late.time.begin() + 12); // drop t < 3 s
  late.modulus.erase(late.modulus.begin(), late.modulus.begin() + 12);
  expect_parameters(fit_standard_linear_solid(late), synthetic::g1, synthetic::g2, synthetic::eta1, 1e-6);
}

// A real rubber has more than one relaxation time; fitting one SLS to a two-branch material over a
// 30 s and a 180 s window reproduces the trend of Table 4.2: the longer window sees the slow branch,
// which lowers the fitted stiffnesses and raises the viscosity.
TEST(RelaxationFit, WindowChoiceReproducesTheTable42Trend) {
  const std::array<KelvinBranch, 2> branches{{{1.0 / 2.4e8, 5.0}, {1.0 / 2.0e9, 100.0}}};
  const auto m = ViscoelasticMaterial::prony(1.0 / 6.4e7, branches);
  const auto curve = sample_material(m, 0.25, 180.0);
  const SlsFit short_fit = fit_standard_linear_solid(curve, window(30.0));
  const SlsFit long_fit = fit_standard_linear_solid(curve, window(180.0));
  EXPECT_TRUE(short_fit.converged && long_fit.converged);
  EXPECT_GT(short_fit.g1, long_fit.g1);
  EXPECT_GT(short_fit.g2, long_fit.g2);
  EXPECT_LT(short_fit.eta1, long_fit.eta1);
  EXPECT_GT(long_fit.rms_residual, 0.0); // one SLS cannot fit two branches exactly
}

TEST(RelaxationFit, RelativeAndExplicitWeights) {
  const auto curve = synthetic::make_curve(0.0);
  RelaxationFitOptions rel;
  rel.weighting = FitWeighting::relative;
  expect_parameters(fit_standard_linear_solid(curve, rel), synthetic::g1, synthetic::g2, synthetic::eta1, 1e-6);

  RelaxationFitOptions every_other;
  every_other.weights.assign(curve.size(), 1.0);
  for (std::size_t i = 1; i < curve.size(); i += 2) every_other.weights[i] = 0.0; // zero weight drops a sample
  const SlsFit f = fit_standard_linear_solid(curve, every_other);
  EXPECT_EQ(f.points_used, (curve.size() + 1) / 2);
  expect_parameters(f, synthetic::g1, synthetic::g2, synthetic::eta1, 1e-6);
}

TEST(RelaxationFit, FittedMaterialMatchesTheFittedCurve) {
  const SlsFit f = fit_standard_linear_solid(synthetic::make_curve(), window(30.0));
  const auto m = f.material();
  for (double t : {0.0, 2.0, 10.0, 30.0}) EXPECT_NEAR(m.relaxation_modulus(t), f.relaxation_modulus(t), 1e-6 * f.g1);
  EXPECT_DOUBLE_EQ(f.instantaneous_youngs_modulus(), 1.5 * f.g1);
  EXPECT_NEAR(f.relaxation_time(), f.eta1 / (f.g1 + f.g2), 1e-12);
}

TEST(RelaxationFit, RejectsUnusableInput) {
  const auto curve = synthetic::make_curve(0.0);
  EXPECT_THROW(fit_standard_linear_solid(curve, window(0.5)), InputError); // 3 samples in the window
  EXPECT_THROW(fit_standard_linear_solid(curve, window(0.0)), InputError);
  EXPECT_THROW(fit_standard_linear_solid(curve, window(std::nan(""))), InputError);
  RelaxationFitOptions bad_weights;
  bad_weights.weights = {1.0, 2.0};
  EXPECT_THROW(fit_standard_linear_solid(curve, bad_weights), InputError);
  bad_weights.weights.assign(curve.size(), -1.0);
  EXPECT_THROW(fit_standard_linear_solid(curve, bad_weights), InputError);

  RelaxationCurve flat{{0, 1, 2, 3, 4}, {5e7, 5e7, 5e7, 5e7, 5e7}};
  EXPECT_THROW(fit_standard_linear_solid(flat), InputError); // no relaxation: not an SLS
  RelaxationCurve rising{{0, 1, 2, 3, 4}, {4e7, 4.5e7, 4.8e7, 4.9e7, 5e7}};
  EXPECT_THROW(fit_standard_linear_solid(rising), InputError);
  RelaxationCurve with_nan{{0, 1, 2, 3, 4}, {5e7, std::nan(""), 4e7, 3.9e7, 3.8e7}};
  EXPECT_THROW(fit_standard_linear_solid(with_nan), InputError);
}
