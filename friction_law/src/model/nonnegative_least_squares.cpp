#include "friction_law/model/nonnegative_least_squares.hpp"

#include "friction_law/model/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace friction_law::model {
namespace {

// Unconstrained least squares on the passive columns only; the active ones stay at zero.
Eigen::VectorXd solve_passive(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const std::vector<bool>& passive) {
  std::vector<Eigen::Index> cols;
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    if (passive[static_cast<std::size_t>(j)]) cols.push_back(j);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(a.cols());
  if (cols.empty()) return z;
  Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k) sub.col(static_cast<Eigen::Index>(k)) = a.col(cols[k]);
  const Eigen::VectorXd z_sub = sub.colPivHouseholderQr().solve(b);
  for (std::size_t k = 0; k < cols.size(); ++k) z(cols[k]) = z_sub(static_cast<Eigen::Index>(k));
  return z;
}

// Step from x towards z as far as feasibility allows; `blocking` is the passive variable that
// reaches zero first (set to zero exactly, so rounding cannot keep it passive forever).
double step_to_boundary(const Eigen::VectorXd& x, const Eigen::VectorXd& z, const std::vector<bool>& passive,
                        Eigen::Index& blocking) {
  double alpha = 1.0;
  blocking = -1;
  for (Eigen::Index j = 0; j < x.size(); ++j)
    if (passive[static_cast<std::size_t>(j)] && z(j) <= 0.0) {
      const double a = x(j) / (x(j) - z(j));
      if (blocking < 0 || a < alpha) alpha = a, blocking = j;
    }
  return alpha;
}

} // namespace

NnlsResult nonnegative_least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  if (a.rows() != b.size())
    throw InputError("NNLS right-hand side length", static_cast<double>(b.size()),
                     "equal to the matrix rows (" + std::to_string(a.rows()) + ")");
  if (!a.allFinite() || !b.allFinite()) throw InputError("NNLS matrix/vector entry", std::nan(""), "finite");
  const Eigen::Index n = a.cols();
  NnlsResult r{Eigen::VectorXd::Zero(n), 0, true};
  std::vector<bool> passive(static_cast<std::size_t>(n), false);
  const double tol = 10.0 * std::numeric_limits<double>::epsilon() * a.norm() * b.norm() *
                     static_cast<double>(std::max<Eigen::Index>(n, 1));
  const std::size_t max_iter = 3 * static_cast<std::size_t>(n) + 3;
  for (;;) {
    const Eigen::VectorXd w = a.transpose() * (b - a * r.x); // negative gradient of ½||Ax − b||²
    Eigen::Index best = -1;
    for (Eigen::Index j = 0; j < n; ++j)
      if (!passive[static_cast<std::size_t>(j)] && w(j) > tol && (best < 0 || w(j) > w(best))) best = j;
    if (best < 0) return r; // Kuhn–Tucker conditions hold
    if (++r.iterations > max_iter) {
      r.converged = false;
      return r;
    }
    passive[static_cast<std::size_t>(best)] = true;
    for (;;) {
      const Eigen::VectorXd z = solve_passive(a, b, passive);
      bool feasible = true;
      for (Eigen::Index j = 0; j < n; ++j) feasible = feasible && (!passive[static_cast<std::size_t>(j)] || z(j) > 0.0);
      if (feasible) {
        r.x = z;
        break;
      }
      Eigen::Index blocking = -1;
      r.x += step_to_boundary(r.x, z, passive, blocking) * (z - r.x);
      if (blocking >= 0) r.x(blocking) = 0.0;
      for (Eigen::Index j = 0; j < n; ++j)
        if (passive[static_cast<std::size_t>(j)] && r.x(j) <= 0.0) {
          passive[static_cast<std::size_t>(j)] = false;
          r.x(j) = 0.0;
        }
    }
  }
}

} // namespace friction_law::model
