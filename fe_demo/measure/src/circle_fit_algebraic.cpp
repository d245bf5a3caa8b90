// Kasa and Taubin algebraic fits. Both work on coordinates centred on the centroid and scaled
// to unit RMS distance, which keeps the moment matrices well conditioned for any radius.
#include "fe_demo/measure/circle_fit.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <cmath>

namespace fe_demo::measure {

namespace {

struct Normalised {
  Eigen::Vector2d centroid;
  double scale;         // RMS distance of the points from the centroid
  Points u;             // (p − centroid)/scale
  Eigen::RowVectorXd z; // |u|², whose mean is 1 by construction
};

Normalised normalise(const Points& points) {
  Normalised n;
  n.centroid = points.rowwise().mean();
  const Points centred = points.colwise() - n.centroid;
  n.scale = std::sqrt(centred.colwise().squaredNorm().mean());
  n.u = centred / n.scale;
  n.z = n.u.colwise().squaredNorm();
  return n;
}

// Circle of A z + B x + C y + D = 0 (normalised coordinates) back in the caller's coordinates.
Circle circle_from_algebraic(const Normalised& n, double a, double b, double c, double d) {
  // |A| ≪ |(B, C)| is a line; require_fittable has already rejected collinear input, so this
  // only fires for data that are collinear to within the noise of the fit itself.
  if (!(std::abs(a) > 1e-12 * std::hypot(b, c))) {
    throw FitError("circle fit: the points are collinear, no finite circle passes through them");
  }
  const Eigen::Vector2d centre_u(-b / (2.0 * a), -c / (2.0 * a));
  const double r2 = centre_u.squaredNorm() - d / a;
  if (!(r2 > 0.0)) throw FitError("circle fit: the algebraic fit gave no real circle");
  return Circle{n.centroid + n.scale * centre_u, n.scale * std::sqrt(r2)};
}

} // namespace

Circle kasa_fit(const Points& points) {
  require_fittable(points);
  const Normalised n = normalise(points);
  Eigen::MatrixX3d design(points.cols(), 3);
  design.col(0) = n.u.row(0).transpose();
  design.col(1) = n.u.row(1).transpose();
  design.col(2).setOnes();
  const Eigen::Vector3d bcd = design.colPivHouseholderQr().solve(-n.z.transpose());
  return circle_from_algebraic(n, 1.0, bcd(0), bcd(1), bcd(2));
}

// Taubin: minimise Σ(A z + B x + C y + D)² over the mean squared gradient of the algebraic
// function, 4A² z̄ + B² + C² for centred data. The optimal D is −A z̄, which leaves
// M v = η N v in v = (A, B, C): M the moment matrix of (z − z̄, x, y), N = diag(4 z̄, 1, 1).
// N is positive definite, so the smallest generalised eigenvalue is the fit.
Circle taubin_fit(const Points& points) {
  require_fittable(points);
  const Normalised n = normalise(points);
  const double z_mean = n.z.mean();
  Eigen::Matrix3Xd rows(3, points.cols());
  rows.row(0) = n.z.array() - z_mean;
  rows.row(1) = n.u.row(0);
  rows.row(2) = n.u.row(1);
  const Eigen::Matrix3d moments = rows * rows.transpose() / static_cast<double>(points.cols());
  const Eigen::Matrix3d constraint = Eigen::Vector3d(4.0 * z_mean, 1.0, 1.0).asDiagonal();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> eig(moments, constraint);
  if (eig.info() != Eigen::Success) throw FitError("circle fit: Taubin eigenproblem failed");
  const Eigen::Vector3d v = eig.eigenvectors().col(0); // eigenvalues come sorted ascending
  return circle_from_algebraic(n, v(0), v(1), v(2), -v(0) * z_mean);
}

} // namespace fe_demo::measure
