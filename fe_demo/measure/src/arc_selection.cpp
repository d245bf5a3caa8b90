#include "fe_demo/measure/arc_selection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace fe_demo::measure {

namespace {

// κ of the circle through a, b, c: 2 (b − a)×(c − b) / (|b − a| |c − b| |c − a|).
double three_point_curvature(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d ab = b - a, bc = c - b, ac = c - a;
  const double cross = ab(0) * bc(1) - ab(1) * bc(0);
  const double denom = ab.norm() * bc.norm() * ac.norm();
  return denom > 0.0 ? 2.0 * cross / denom : std::numeric_limits<double>::quiet_NaN();
}

// Arc length from the first point to each point, so a run's length costs one subtraction.
std::vector<double> cumulative_length(const Points& p) {
  std::vector<double> s(static_cast<std::size_t>(p.cols()), 0.0);
  for (Eigen::Index i = 1; i < p.cols(); ++i) {
    s[static_cast<std::size_t>(i)] = s[static_cast<std::size_t>(i - 1)] + (p.col(i) - p.col(i - 1)).norm();
  }
  return s;
}

// Run of curvature-carrying points [i, j] is admissible if its spread fits the tolerance band
// around its midrange, it does not change sign and it is not straight.
bool admissible(double lo, double hi, const ArcSelectionOptions& o) {
  const double mid = 0.5 * (lo + hi);
  return std::isfinite(lo) && std::isfinite(hi) && lo * hi > 0.0 && std::abs(mid) >= o.min_curvature &&
         hi - lo <= 2.0 * o.curvature_tolerance * std::abs(mid);
}

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

} // namespace

Eigen::VectorXd local_curvatures(const Points& polyline, int stencil) {
  const Eigen::Index n = polyline.cols();
  Eigen::VectorXd kappa = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  for (Eigen::Index i = stencil; i + stencil < n; ++i) {
    kappa(i) = three_point_curvature(polyline.col(i - stencil), polyline.col(i), polyline.col(i + stencil));
  }
  return kappa;
}

// O(n²) scan: from every start, extend while the run stays admissible. Strip mid-lines have a
// few hundred nodes, so the quadratic cost is negligible and the rule stays simple to state.
ArcSelection select_constant_curvature_arc(const Points& polyline, const ArcSelectionOptions& options) {
  if (options.stencil < 1) throw FitError("arc selection: the stencil must be at least 1");
  const auto s = static_cast<std::size_t>(options.stencil);
  const auto n = static_cast<std::size_t>(polyline.cols());
  if (n < std::max<std::size_t>(options.min_points, 2 * s + 1)) {
    throw FitError("arc selection: the polyline has " + std::to_string(n) + " points, too few for stencil " +
                   std::to_string(s) + " and " + std::to_string(options.min_points) + " arc points");
  }
  const Eigen::VectorXd kappa = local_curvatures(polyline, options.stencil);
  const std::vector<double> arc_length = cumulative_length(polyline);
  std::size_t best_i = 0, best_j = 0;
  double best_length = -1.0;
  for (std::size_t i = s; i + s < n; ++i) {
    double lo = kappa(static_cast<Eigen::Index>(i)), hi = lo;
    for (std::size_t j = i; j + s < n; ++j) {
      const double k = kappa(static_cast<Eigen::Index>(j));
      const double new_lo = std::min(lo, k), new_hi = std::max(hi, k);
      if (!admissible(new_lo, new_hi, options)) break;
      lo = new_lo;
      hi = new_hi;
      // The stencil points i − s and j + s lie on the circles that passed the test, so they
      // belong to the arc too: a polyline that is one exact arc is selected whole.
      const double length = arc_length[j + s] - arc_length[i - s];
      if (length > best_length) {
        best_length = length;
        best_i = i;
        best_j = j;
      }
    }
  }
  if (best_length < 0.0 || best_j + 2 * s - best_i + 1 < options.min_points) {
    throw FitError("arc selection: no run of " + std::to_string(options.min_points) +
                   " points with constant curvature (within the tolerance) and |kappa| >= min_curvature");
  }
  const std::vector<double> run(kappa.data() + best_i, kappa.data() + best_j + 1);
  return ArcSelection{best_i - s, best_j + s, median(run), *std::min_element(run.begin(), run.end()),
                      *std::max_element(run.begin(), run.end())};
}

} // namespace fe_demo::measure
