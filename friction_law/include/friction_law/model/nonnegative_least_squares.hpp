#pragma once
// Non-negative linear least squares: min ||A x − b||₂ subject to x >= 0 (Lawson & Hanson 1974,
// "Solving Least Squares Problems", ch. 23: the active-set NNLS algorithm). Used for Prony series,
// whose moduli must be non-negative for the material to be physically admissible.
#include <Eigen/Dense>

#include <cstddef>

namespace friction_law::model {

struct NnlsResult {
  Eigen::VectorXd x;
  std::size_t iterations = 0;
  bool converged = false; // false only if the iteration limit (3 × columns) was hit
};

// Throws InputError for mismatched sizes or non-finite entries.
NnlsResult nonnegative_least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

} // namespace friction_law::model
