#pragma once
// A small Levenberg–Marquardt loop for the circle fits (2 or 3 parameters, private header).
// `residuals(p, r, J)` fills the residual vector and its Jacobian at p. Marquardt's scaling
// (λ times the diagonal of JᵀJ) keeps the step invariant to the units of each parameter.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace fe_demo::measure::detail {

struct LmResult {
  int iterations;
};

template <int K, class Residuals>
LmResult levenberg_marquardt(Eigen::Matrix<double, K, 1>& p, Residuals&& residuals, int max_iterations,
                             double step_tolerance, double length_scale) {
  using Vec = Eigen::Matrix<double, K, 1>;
  using Mat = Eigen::Matrix<double, K, K>;
  Eigen::VectorXd r, r_trial;
  Eigen::Matrix<double, Eigen::Dynamic, K> jac, jac_trial;
  residuals(p, r, jac);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  int it = 0;
  for (; it < max_iterations; ++it) {
    const Mat jtj = jac.transpose() * jac;
    const Vec jtr = jac.transpose() * r;
    Mat damped = jtj;
    damped.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-300);
    const Vec step = damped.ldlt().solve(-jtr);
    const Vec trial = p + step;
    residuals(trial, r_trial, jac_trial);
    const double trial_cost = r_trial.squaredNorm();
    if (trial_cost <= cost) {
      // Accept: a downhill step. Stop once it no longer moves the circle measurably.
      p = trial;
      r.swap(r_trial);
      jac.swap(jac_trial);
      const bool done = step.norm() <= step_tolerance * length_scale || cost - trial_cost <= 1e-30 * cost;
      cost = trial_cost;
      lambda = std::max(lambda / 10.0, 1e-12);
      if (done) return {it + 1};
    } else {
      lambda *= 10.0;
      if (lambda > 1e12) return {it + 1}; // no downhill step left: p is a minimum to rounding
    }
  }
  return {it};
}

} // namespace fe_demo::measure::detail
