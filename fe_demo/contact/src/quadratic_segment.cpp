#include "quadratic_segment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fe_demo::contact {
namespace {

// Newton converges quadratically from a chord guess on a mildly curved face: a handful of
// steps. The limit only stops a diverging run.
constexpr int max_newton_steps = 50;
// A step that small in xi is at the rounding of the curve point (relative 1e-14 of the face).
constexpr double xi_tolerance = 1e-14;
// Far from the origin the rounding of x - x_m(xi) can keep the steps above xi_tolerance: once
// the steps stop shrinking below this size, Newton is in the rounding noise and has converged.
constexpr double xi_noise = 1e-10;
// Newton in a region where the squared distance is not convex jumps far; half a face per step
// keeps it on the curve it started on.
constexpr double max_xi_step = 0.5;

double newton_step(const SegmentNodes<double>& nodes, const Vec2<double>& x, double xi) {
  const double r = projection_residual(nodes, x, xi);
  const double curvature = -projection_slope(nodes, x, xi);
  // Where -r' <= 0 the Newton step would go uphill; the Gauss-Newton step (|x_m'|^2 in place
  // of -r') always goes downhill.
  const Vec2<double> d = segment_derivative(nodes, xi);
  const double denominator = curvature > 0.0 ? curvature : dot(d, d);
  return std::clamp(r / denominator, -max_xi_step, max_xi_step);
}

} // namespace

std::optional<double> project_onto_segment(const SegmentNodes<double>& nodes, const Vec2<double>& x, double xi_guess) {
  if (!std::isfinite(xi_guess)) return std::nullopt;
  double xi = xi_guess;
  double previous_step = std::numeric_limits<double>::infinity();
  for (int step = 0; step < max_newton_steps; ++step) {
    const double dxi = newton_step(nodes, x, xi);
    if (!std::isfinite(dxi)) return std::nullopt;
    xi += dxi;
    const double size = std::abs(dxi);
    const bool stalled = size <= xi_noise && size >= 0.5 * previous_step;
    previous_step = size;
    if (size <= xi_tolerance || stalled) {
      if (!(-projection_slope(nodes, x, xi) > 0.0)) return std::nullopt;
      return xi;
    }
  }
  return std::nullopt;
}

double chord_guess(const SegmentNodes<double>& nodes, const Vec2<double>& x) {
  const Vec2<double> chord = nodes[1] - nodes[0];
  const double length2 = dot(chord, chord);
  if (!(length2 > 0.0)) return 0.5;
  return std::clamp(dot(x - nodes[0], chord) / length2, 0.0, 1.0);
}

} // namespace fe_demo::contact
