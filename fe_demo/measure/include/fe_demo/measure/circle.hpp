#pragma once
// A circle, the quality of a fit to 2D points, and the input checks every fit shares.
// SI units: coordinates and radii in metres, angles in radians.
#include <Eigen/Core>

#include <cstddef>
#include <stdexcept>

namespace fe_demo::measure {

// One point per column. A 2×N matrix keeps the points contiguous and needs no aligned allocator.
using Points = Eigen::Matrix2Xd;

struct Circle {
  Eigen::Vector2d centre;
  double radius;
};

struct CircleFit {
  Circle circle;
  double rms_residual;     // RMS of the orthogonal distances ‖p − c‖ − R [m]
  std::size_t points_used; // number of points the fit saw
  double arc_angle;        // angle the points span seen from the centre [rad], in [0, 2π]
  int iterations;          // Levenberg–Marquardt iterations (0 for a purely algebraic fit)
};

// Thrown for inputs no circle can be fitted to: fewer than three points, coincident or
// collinear points, non-finite coordinates. The message says which.
class FitError : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

// Throws FitError unless there are at least `minimum` finite points that are neither all
// coincident nor collinear (relative to their own extent).
void require_fittable(const Points& points, std::size_t minimum = 3);

double rms_orthogonal_residual(const Points& points, const Circle& circle);

// Angle spanned by the points around `centre`: 2π minus the largest angular gap, so it does
// not depend on the order of the points.
double arc_angle(const Points& points, const Eigen::Vector2d& centre);

// Fills residual, point count and arc angle for a circle found by any method.
CircleFit evaluate_fit(const Points& points, const Circle& circle, int iterations);

} // namespace fe_demo::measure
