// Geometric (orthogonal-distance) fits: free centre, and centre on a symmetry axis.
#include "fe_demo/measure/circle_fit.hpp"
#include "levenberg_marquardt.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace fe_demo::measure {

namespace {

// d = ‖p − c‖; a point exactly at the centre has no direction: its gradient row is left zero.
void distance_row(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double& d, Eigen::Vector2d& dir) {
  const Eigen::Vector2d delta = p - c;
  d = delta.norm();
  dir = d > 0.0 ? Eigen::Vector2d(delta / d) : Eigen::Vector2d::Zero();
}

} // namespace

CircleFit refine_geometric(const Points& points, const Circle& start, const GeometricFitOptions& options) {
  require_fittable(points);
  Eigen::Vector3d p(start.centre(0), start.centre(1), start.radius);
  auto residuals = [&points](const Eigen::Vector3d& q, Eigen::VectorXd& r,
                             Eigen::Matrix<double, Eigen::Dynamic, 3>& jac) {
    r.resize(points.cols());
    jac.resize(points.cols(), 3);
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      double d;
      Eigen::Vector2d dir;
      distance_row(points.col(i), q.head<2>(), d, dir);
      r(i) = d - q(2);
      jac.row(i) << -dir(0), -dir(1), -1.0;
    }
  };
  const auto lm = detail::levenberg_marquardt<3>(p, residuals, options.max_iterations, options.step_tolerance,
                                                 std::abs(start.radius));
  return evaluate_fit(points, Circle{p.head<2>(), std::abs(p(2))}, lm.iterations);
}

CircleFit fit_circle(const Points& points, const GeometricFitOptions& options) {
  return refine_geometric(points, taubin_fit(points), options);
}

// With the centre at (axis_x, b): X² + y² = 2 b y + k, k = R² − b², X = x − axis_x, which is
// linear least squares in (b, k). The fit is then refined on the orthogonal distances in (b, R).
CircleFit fit_circle_centre_on_axis(const Points& points, double axis_x, bool refine,
                                    const GeometricFitOptions& options) {
  require_fittable(points);
  const Eigen::RowVectorXd x = points.row(0).array() - axis_x;
  const Eigen::RowVectorXd y = points.row(1);
  // Shift y to its mean and scale for conditioning; b is recovered in the caller's frame.
  const double y0 = y.mean();
  const double scale = std::sqrt((x.array().square() + (y.array() - y0).square()).mean());
  const Eigen::VectorXd ys = ((y.array() - y0) / scale).transpose();
  const Eigen::VectorXd xs = (x.array() / scale).transpose();
  Eigen::MatrixX2d design(points.cols(), 2);
  design.col(0) = 2.0 * ys;
  design.col(1).setOnes();
  const Eigen::VectorXd rhs = xs.array().square() + ys.array().square();
  const Eigen::ColPivHouseholderQR<Eigen::MatrixX2d> qr(design);
  if (qr.rank() < 2) throw FitError("circle fit on the axis: all points at one height, the centre is undetermined");
  const Eigen::Vector2d bk = qr.solve(rhs);
  const double r2 = bk(1) + bk(0) * bk(0);
  if (!(r2 > 0.0)) throw FitError("circle fit on the axis: the linear fit gave no real circle");
  const Circle linear{Eigen::Vector2d(axis_x, y0 + scale * bk(0)), scale * std::sqrt(r2)};
  if (!refine) return evaluate_fit(points, linear, 0);

  Eigen::Vector2d p(linear.centre(1), linear.radius);
  auto residuals = [&points, axis_x](const Eigen::Vector2d& q, Eigen::VectorXd& r,
                                     Eigen::Matrix<double, Eigen::Dynamic, 2>& jac) {
    r.resize(points.cols());
    jac.resize(points.cols(), 2);
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      double d;
      Eigen::Vector2d dir;
      distance_row(points.col(i), Eigen::Vector2d(axis_x, q(0)), d, dir);
      r(i) = d - q(1);
      jac.row(i) << -dir(1), -1.0;
    }
  };
  const auto lm =
      detail::levenberg_marquardt<2>(p, residuals, options.max_iterations, options.step_tolerance, linear.radius);
  return evaluate_fit(points, Circle{Eigen::Vector2d(axis_x, p(0)), std::abs(p(1))}, lm.iterations);
}

} // namespace fe_demo::measure
