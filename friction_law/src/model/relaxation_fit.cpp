// Solver choice: GSL's gsl_multifit_nlinear (trust-region Levenberg–Marquardt with Moré scaling).
// It ships convergence tests, status codes and the covariance we report, and is already a
// dependency of the model library; Eigen's core has no nonlinear least-squares solver (only the
// unsupported module). GSL's error handler is switched off so a failure returns a code that we turn
// into an exception instead of aborting the process.
//
// The unknowns are x = (ln g1, ln g2, ln η1): any x gives positive parameters, so the solver needs no
// bounds, and steps are relative, which suits parameters that differ by two decades.
#include "friction_law/model/relaxation_fit.hpp"

#include "friction_law/model/input_error.hpp"
#include "weighted_samples.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace friction_law::model {
namespace {

constexpr std::size_t n_params = 3;
constexpr std::size_t min_points = 4; // three parameters and at least one degree of freedom

// The weighted samples and a residual scale sqrt(Σ w y² / n) (the data's RMS for uniform weights,
// 1 for relative ones) that makes the scaled residuals O(1), so GSL's gradient tolerance means the
// same for any data set.
struct Samples : detail::WeightedSamples {
  double scale = 1.0;
};

Samples select_window(const RelaxationCurve& curve, const RelaxationFitOptions& o) {
  Samples s{detail::select_samples(curve, o.t_max, o.weighting, o.weights, min_points,
                                   "three parameters and one degree of freedom; widen the window t_max"),
            1.0};
  double sum_wy2 = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) sum_wy2 += s.w[i] * s.y[i] * s.y[i];
  s.scale = std::sqrt(sum_wy2 / static_cast<double>(s.size()));
  return s;
}

struct SlsParameters {
  double g1, g2, eta1;
};

// Initial guess by variable projection: for a fixed relaxation time τ, ψ = A + B exp(−t/τ) is linear
// in A = ψ(∞) and B = ψ(0) − ψ(∞), so a weighted 2×2 solve gives the best A, B. Scanning τ over a log
// grid spanning the sampled times finds the basin without relying on any single data point (the
// first sample alone would be noisy and the last one need not be relaxed yet).
SlsParameters initial_guess(const Samples& s) {
  const double span = s.t.back() - s.t.front();
  const double dt = std::max((s.t[1] - s.t[0]), span * 1e-6);
  const double tau_lo = 0.5 * dt, tau_hi = 10.0 * std::max(span, dt);
  constexpr int n_tau = 241;
  double best_ss = std::numeric_limits<double>::infinity();
  SlsParameters best{0.0, 0.0, 0.0};
  for (int k = 0; k < n_tau; ++k) {
    const double tau = tau_lo * std::pow(tau_hi / tau_lo, k / double(n_tau - 1));
    double s00 = 0, s01 = 0, s11 = 0, r0 = 0, r1 = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double e = std::exp(-s.t[i] / tau);
      s00 += s.w[i], s01 += s.w[i] * e, s11 += s.w[i] * e * e;
      r0 += s.w[i] * s.y[i], r1 += s.w[i] * s.y[i] * e;
    }
    const double det = s00 * s11 - s01 * s01;
    if (!(det > 1e-12 * s00 * s11)) continue; // exp(−t/τ) indistinguishable from a constant
    const double a = (s11 * r0 - s01 * r1) / det, b = (s00 * r1 - s01 * r0) / det;
    // An SLS needs ψ(∞) > 0 and a decay; one below 1e-8 ψ(0) is rounding, not relaxation.
    if (!(a > 0.0 && b > 1e-8 * (a + b))) continue;
    double ss = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double r = a + b * std::exp(-s.t[i] / tau) - s.y[i];
      ss += s.w[i] * r * r;
    }
    if (ss < best_ss) {
      best_ss = ss;
      const double g1 = a + b, g2 = g1 * a / b; // ψ(0) = g1, ψ(∞) = g1 g2/(g1+g2)
      best = {g1, g2, tau * (g1 + g2)};         // τ = η1/(g1+g2)
    }
  }
  if (!(best.g1 > 0.0))
    throw InputError("relaxation curve decay psi(t_first) - psi(t_last)", s.y.front() - s.y.back(),
                     "> 0 Pa: the curve must relax towards a positive modulus for an SLS fit");
  return best;
}

// ψ and its derivatives with respect to ln g1, ln g2, ln η1 (eq. 4.15 differentiated by hand).
struct ModelValue {
  double psi;
  std::array<double, n_params> dpsi_dlog;
};

ModelValue sls_with_gradient(double g1, double g2, double eta, double t) {
  const double sum = g1 + g2, e = std::exp(-t * sum / eta);
  const double psi = g1 * g2 / sum + g1 * g1 * e / sum;
  const double decay = g1 * g1 * t * e / (sum * eta); // −∂(g1² e/S)/∂S through the exponent only
  const double d_g1 = g2 * g2 / (sum * sum) + g1 * (g1 + 2.0 * g2) * e / (sum * sum) - decay;
  const double d_g2 = g1 * g1 * (1.0 - e) / (sum * sum) - decay;
  const double d_eta = g1 * g1 * t * e / (eta * eta);
  return {psi, {g1 * d_g1, g2 * d_g2, eta * d_eta}};
}

bool decode(const gsl_vector* x, double& g1, double& g2, double& eta) {
  g1 = std::exp(gsl_vector_get(x, 0));
  g2 = std::exp(gsl_vector_get(x, 1));
  eta = std::exp(gsl_vector_get(x, 2));
  const auto ok = [](double v) { return std::isfinite(v) && v > 0.0; };
  return ok(g1) && ok(g2) && ok(eta);
}

int residuals(const gsl_vector* x, void* data, gsl_vector* f) {
  const auto& s = *static_cast<const Samples*>(data);
  double g1, g2, eta;
  if (!decode(x, g1, g2, eta)) return GSL_EDOM;
  for (std::size_t i = 0; i < s.size(); ++i)
    gsl_vector_set(f, i, std::sqrt(s.w[i]) * (sls_relaxation_modulus(g1, g2, eta, s.t[i]) - s.y[i]) / s.scale);
  return GSL_SUCCESS;
}

int jacobian(const gsl_vector* x, void* data, gsl_matrix* jac) {
  const auto& s = *static_cast<const Samples*>(data);
  double g1, g2, eta;
  if (!decode(x, g1, g2, eta)) return GSL_EDOM;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const ModelValue m = sls_with_gradient(g1, g2, eta, s.t[i]);
    for (std::size_t k = 0; k < n_params; ++k) gsl_matrix_set(jac, i, k, std::sqrt(s.w[i]) * m.dpsi_dlog[k] / s.scale);
  }
  return GSL_SUCCESS;
}

struct WorkspaceDeleter {
  void operator()(gsl_multifit_nlinear_workspace* w) const { gsl_multifit_nlinear_free(w); }
};
struct MatrixDeleter {
  void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};

std::string describe_status(int status, int info) {
  if (status == GSL_SUCCESS) return info == 1 ? "converged (small step)" : "converged (small gradient)";
  if (status == GSL_EMAXITER) return "iteration limit reached";
  if (status == GSL_ENOPROG) return "no further reduction of the residual possible";
  return std::string("solver failed: ") + gsl_strerror(status);
}

// Relative standard errors of the log-parameters: sqrt(s² diag((JᵀJ)⁻¹)), s² = χ²/(n − p).
std::array<double, n_params> standard_errors(gsl_multifit_nlinear_workspace* w, std::size_t n) {
  std::unique_ptr<gsl_matrix, MatrixDeleter> covar(gsl_matrix_alloc(n_params, n_params));
  std::array<double, n_params> se{};
  double chisq = 0.0;
  gsl_blas_ddot(gsl_multifit_nlinear_residual(w), gsl_multifit_nlinear_residual(w), &chisq);
  if (gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, covar.get()) != GSL_SUCCESS) {
    se.fill(std::numeric_limits<double>::infinity()); // singular Jacobian: parameters not identifiable
    return se;
  }
  const double s2 = chisq / static_cast<double>(n - n_params);
  for (std::size_t k = 0; k < n_params; ++k) se[k] = std::sqrt(s2 * gsl_matrix_get(covar.get(), k, k));
  return se;
}

void fill_statistics(const Samples& s, SlsFit& fit) {
  const detail::FitQuality q = detail::fit_quality(s, [&fit](double t) { return fit.relaxation_modulus(t); });
  fit.rms_residual = q.rms_residual;
  fit.relative_rms = q.relative_rms;
  fit.r_squared = q.r_squared;
  fit.points_used = s.size();
  fit.t_first = s.t.front();
  fit.t_last = s.t.back();
}

} // namespace

double sls_relaxation_modulus(double g1, double g2, double eta1, double t) {
  const double sum = g1 + g2;
  return g1 / sum * (g2 + g1 * std::exp(-t * sum / eta1));
}

double SlsFit::relaxation_modulus(double t) const { return sls_relaxation_modulus(g1, g2, eta1, t); }

ViscoelasticMaterial SlsFit::material() const { return ViscoelasticMaterial::standard_linear_solid(g1, g2, eta1); }

SlsFit fit_standard_linear_solid(const RelaxationCurve& curve, const RelaxationFitOptions& options) {
  gsl_set_error_handler_off();
  Samples s = select_window(curve, options);
  const SlsParameters guess = initial_guess(s);

  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residuals;
  fdf.df = jacobian;
  fdf.fvv = nullptr;
  fdf.n = s.size();
  fdf.p = n_params;
  fdf.params = &s;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  std::unique_ptr<gsl_multifit_nlinear_workspace, WorkspaceDeleter> w(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, s.size(), n_params));
  if (!w) throw NumericalError("cannot allocate the GSL least-squares workspace");

  double x0_data[n_params] = {std::log(guess.g1), std::log(guess.g2), std::log(guess.eta1)};
  gsl_vector_view x0 = gsl_vector_view_array(x0_data, n_params);
  if (gsl_multifit_nlinear_init(&x0.vector, &fdf, w.get()) != GSL_SUCCESS)
    throw NumericalError("SLS fit: the model cannot be evaluated at the initial guess");
  int info = 0;
  const int status = gsl_multifit_nlinear_driver(options.max_iterations, options.xtol, options.gtol, 0.0, nullptr,
                                                 nullptr, &info, w.get());
  if (status != GSL_SUCCESS && status != GSL_EMAXITER && status != GSL_ENOPROG)
    throw NumericalError("SLS fit: " + describe_status(status, info));

  SlsFit fit;
  if (!decode(gsl_multifit_nlinear_position(w.get()), fit.g1, fit.g2, fit.eta1))
    throw NumericalError("SLS fit: parameters left the representable range");
  fit.iterations = gsl_multifit_nlinear_niter(w.get());
  fit.status = describe_status(status, info);
  // "No progress" usually means the optimum was reached to rounding: accept it if a looser
  // convergence test (1e-8) passes at the final point.
  int loose_info = 0;
  fit.converged = status == GSL_SUCCESS ||
                  (status == GSL_ENOPROG &&
                   gsl_multifit_nlinear_test(1e-8, 1e-8, 0.0, &loose_info, w.get()) == GSL_SUCCESS && loose_info != 0);
  fit.relative_std_error = standard_errors(w.get(), s.size());
  fill_statistics(s, fit);
  return fit;
}

} // namespace friction_law::model
