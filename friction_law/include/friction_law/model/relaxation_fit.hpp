#pragma once
// Fitting the Standard Linear Solid to a measured relaxation curve (thesis §4.2.1, Fig. 4.10,
// Table 4.2):   ψ(t) = g1/(g1+g2) · [g2 + g1 exp(−t (g1+g2)/η1)]   (eq. 4.15).
// ψ(0) = g1 is the instantaneous modulus, ψ(∞) = g1 g2/(g1+g2) the relaxed one, and
// η1/(g1+g2) the relaxation time. The thesis fitted 30 s and 180 s windows of the same test and
// got different parameters; `t_max` reproduces that choice.
#include "friction_law/model/relaxation_curve.hpp"
#include "friction_law/model/viscoelastic.hpp"

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace friction_law::model {

enum class FitWeighting {
  uniform,  // least squares in Pa: every sample counts the same
  relative, // residuals divided by the measured ψ: least squares in relative error
};

struct RelaxationFitOptions {
  double t_max = std::numeric_limits<double>::infinity(); // fit window 0 <= t <= t_max [s]
  FitWeighting weighting = FitWeighting::uniform;
  std::vector<double> weights; // optional per-sample weights (>= 0, same length as the curve); multiply `weighting`
  std::size_t max_iterations = 500;
  double xtol = 1e-12; // GSL step tolerance on the log-parameters
  double gtol = 1e-14; // GSL gradient tolerance
};

struct SlsFit {
  double g1 = 0.0;   // [Pa]
  double g2 = 0.0;   // [Pa]
  double eta1 = 0.0; // [Pa s]
  // First-order standard errors of ln g1, ln g2, ln η1 (= relative standard errors), from the
  // covariance s² (JᵀJ)⁻¹ at the optimum with s² the residual variance per degree of freedom.
  std::array<double, 3> relative_std_error{};

  double rms_residual = 0.0; // sqrt(Σ w r² / Σ w) [Pa], r = ψ_fit − ψ_data (plain RMS for uniform weights)
  double relative_rms = 0.0; // rms_residual / (Σ w ψ_data / Σ w)
  double r_squared = 0.0;    // 1 − SS_res/SS_tot, both weighted
  std::size_t points_used = 0;
  double t_first = 0.0, t_last = 0.0; // time span of the samples inside the window [s]
  std::size_t iterations = 0;
  bool converged = false;
  std::string status; // e.g. "converged (small step)", "iteration limit reached"

  double relaxation_time() const noexcept { return eta1 / (g1 + g2); }      // τ of eq. 4.15 [s]
  double retardation_time() const noexcept { return eta1 / g2; }            // T2 of eq. 4.14 [s]
  double instantaneous_youngs_modulus() const noexcept { return 1.5 * g1; } // E = 3/(2φ(0)), ν = 0.5
  double relaxation_modulus(double t) const;                                // eq. 4.15 with the fitted values
  ViscoelasticMaterial material() const;
};

// ψ(t) of eq. 4.15.
double sls_relaxation_modulus(double g1, double g2, double eta1, double t);

// Nonlinear least squares fit of eq. 4.15 to the samples with t <= options.t_max.
// Throws InputError for an invalid curve/options, fewer than 4 samples in the window, or data that
// shows no relaxation (an SLS cannot describe it); NumericalError if the solver itself fails.
// A fit that stops without meeting the tolerances is returned with converged = false.
SlsFit fit_standard_linear_solid(const RelaxationCurve& curve, const RelaxationFitOptions& options = {});

} // namespace friction_law::model
