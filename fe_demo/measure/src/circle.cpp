#include "fe_demo/measure/circle.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace fe_demo::measure {

namespace {
// Below this ratio of the smallest to the largest principal extent, the points are a line to
// double precision: a circle through them would have a radius beyond ~1e9 times their extent.
constexpr double collinear_extent_ratio = 1e-9;
} // namespace

void require_fittable(const Points& points, std::size_t minimum) {
  const auto n = static_cast<std::size_t>(points.cols());
  if (n < minimum) {
    throw FitError("circle fit needs at least " + std::to_string(minimum) + " points, got " + std::to_string(n));
  }
  if (!points.allFinite()) throw FitError("circle fit: a point has a non-finite coordinate");
  const Eigen::Vector2d mean = points.rowwise().mean();
  const Points centred = points.colwise() - mean;
  const Eigen::Matrix2d scatter = centred * centred.transpose() / static_cast<double>(n);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  const double largest = eig.eigenvalues()(1);
  if (!(largest > 0.0)) throw FitError("circle fit: all points coincide");
  if (std::sqrt(std::max(eig.eigenvalues()(0), 0.0) / largest) < collinear_extent_ratio) {
    throw FitError("circle fit: the points are collinear, no finite circle passes through them");
  }
}

double rms_orthogonal_residual(const Points& points, const Circle& circle) {
  const Eigen::ArrayXd d = (points.colwise() - circle.centre).colwise().norm().array() - circle.radius;
  return std::sqrt(d.square().mean());
}

double arc_angle(const Points& points, const Eigen::Vector2d& centre) {
  std::vector<double> phi;
  phi.reserve(static_cast<std::size_t>(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    phi.push_back(std::atan2(points(1, i) - centre(1), points(0, i) - centre(0)));
  }
  if (phi.size() < 2) return 0.0;
  std::sort(phi.begin(), phi.end());
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double largest_gap = phi.front() + two_pi - phi.back(); // the gap across ±π
  for (std::size_t i = 1; i < phi.size(); ++i) largest_gap = std::max(largest_gap, phi[i] - phi[i - 1]);
  return two_pi - largest_gap;
}

CircleFit evaluate_fit(const Points& points, const Circle& circle, int iterations) {
  return CircleFit{circle, rms_orthogonal_residual(points, circle), static_cast<std::size_t>(points.cols()),
                   arc_angle(points, circle.centre), iterations};
}

} // namespace fe_demo::measure
