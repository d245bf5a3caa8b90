#include "friction_law/model/prony_fit.hpp"

#include "friction_law/model/input_error.hpp"
#include "friction_law/model/nonnegative_least_squares.hpp"
#include "friction_law/model/relaxation_series.hpp"
#include "weighted_samples.hpp"

#include <cmath>
#include <string>

namespace friction_law::model {
namespace {

using Window = detail::WeightedSamples;

Window select(const RelaxationCurve& curve, const PronyFitOptions& o) {
  return detail::select_samples(curve, o.t_max, o.weighting, o.weights, o.branches + 2,
                                "E_inf, the branches and one degree of freedom");
}

std::vector<double> relaxation_time_grid(const Window& s, const PronyFitOptions& o) {
  require_non_negative("Prony tau_min [s] (0: automatic)", o.tau_min);
  require_non_negative("Prony tau_max [s] (0: automatic)", o.tau_max);
  const double lo = o.tau_min > 0.0 ? o.tau_min : s.t[1] - s.t[0];
  const double hi = o.tau_max > 0.0 ? o.tau_max : s.t.back() - s.t.front();
  if (!(hi > lo)) throw InputError("Prony tau_max [s]", hi, "> tau_min = " + std::to_string(lo) + " s");
  std::vector<double> tau(o.branches);
  for (std::size_t k = 0; k < o.branches; ++k)
    tau[k] = o.branches == 1 ? std::sqrt(lo * hi) : lo * std::pow(hi / lo, double(k) / double(o.branches - 1));
  return tau;
}

void fill_statistics(const Window& s, PronyFit& fit) {
  const detail::FitQuality q = detail::fit_quality(s, [&fit](double t) { return fit.relaxation_modulus(t); });
  fit.rms_residual = q.rms_residual;
  fit.relative_rms = q.relative_rms;
  fit.r_squared = q.r_squared;
  fit.points_used = s.size();
}

} // namespace

double PronyFit::relaxation_modulus(double t) const {
  double psi = relaxed_modulus;
  for (const auto& b : branches) psi += b.modulus * std::exp(-t / b.relaxation_time);
  return psi;
}

ViscoelasticMaterial PronyFit::material() const {
  if (!(relaxed_modulus > 0.0))
    throw NumericalError("Prony fit has no relaxed modulus (E_inf = 0): widen the window or shorten tau_max");
  return material_from_relaxation_series(relaxed_modulus, branches);
}

PronyFit fit_prony_series(const RelaxationCurve& curve, const PronyFitOptions& options) {
  require_in_range("Prony branches", static_cast<double>(options.branches), 1.0,
                   static_cast<double>(max_kelvin_branches));
  const Window s = select(curve, options);
  const std::vector<double> tau = relaxation_time_grid(s, options);
  const auto m = static_cast<Eigen::Index>(s.t.size()), n = static_cast<Eigen::Index>(tau.size()) + 1;
  // Column 0 is the constant E∞, column k the decay exp(−t/ρ_k); rows weighted by sqrt(w) and every
  // column scaled to unit norm so NNLS sees a well-scaled problem.
  Eigen::MatrixXd a(m, n);
  Eigen::VectorXd b(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double sw = std::sqrt(s.w[static_cast<std::size_t>(i)]);
    a(i, 0) = sw;
    for (Eigen::Index k = 1; k < n; ++k)
      a(i, k) = sw * std::exp(-s.t[static_cast<std::size_t>(i)] / tau[static_cast<std::size_t>(k - 1)]);
    b(i) = sw * s.y[static_cast<std::size_t>(i)];
  }
  Eigen::VectorXd norms = a.colwise().norm().transpose();
  for (auto& v : norms) v = v > 0.0 ? v : 1.0; // a decay that underflowed everywhere: an all-zero column
  const NnlsResult r = nonnegative_least_squares(a * norms.cwiseInverse().asDiagonal(), b);
  if (!r.converged) throw NumericalError("Prony fit: NNLS iteration limit reached");
  const Eigen::VectorXd x = r.x.cwiseQuotient(norms);
  PronyFit fit;
  fit.relaxed_modulus = x(0);
  for (Eigen::Index k = 1; k < n; ++k)
    if (x(k) > 0.0) fit.branches.push_back({x(k), tau[static_cast<std::size_t>(k - 1)]});
  fill_statistics(s, fit);
  return fit;
}

} // namespace friction_law::model
