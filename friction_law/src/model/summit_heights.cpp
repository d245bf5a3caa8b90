#include "friction_law/model/summit_heights.hpp"

#include "friction_law/model/input_error.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace friction_law::model {
namespace {

constexpr int gauss_points = 8;

// Gauss–Legendre nodes on [−1, 1], computed once (read-only afterwards, so thread-safe).
const gsl_integration_glfixed_table& gauss_legendre() {
  static const gsl_integration_glfixed_table* table = gsl_integration_glfixed_table_alloc(gauss_points);
  return *table;
}

} // namespace

double expected_highest_summit(double n_summits) {
  require_positive("number of summits", n_summits);
  return n_summits <= 2.0 ? 1.0 : gsl_cdf_ugaussian_Qinv(1.0 / n_summits);
}

SummitHeights SummitHeights::gaussian(double sigma_s, double highest_normalised) {
  require_positive("sigma_s", sigma_s);
  require_in_range("highest normalised summit", highest_normalised, 0.5, 40.0);
  SummitHeights d;
  d.sigma_ = sigma_s;
  d.highest_ = highest_normalised * sigma_s;
  d.lowest_ = -d.highest_;
  return d;
}

SummitHeights SummitHeights::empirical(std::vector<double> heights) {
  if (heights.size() < 2) throw InputError("number of summits", static_cast<double>(heights.size()), ">= 2");
  for (double z : heights)
    if (!std::isfinite(z)) throw InputError("summit height", z, "finite");
  const double mean = std::accumulate(heights.begin(), heights.end(), 0.0) / static_cast<double>(heights.size());
  double sq = 0.0;
  for (double& z : heights) {
    z -= mean;
    sq += z * z;
  }
  std::sort(heights.begin(), heights.end());
  SummitHeights d;
  d.sigma_ = std::sqrt(sq / static_cast<double>(heights.size()));
  d.highest_ = heights.back();
  d.lowest_ = heights.front();
  d.empirical_ = std::move(heights);
  return d;
}

std::vector<SummitNode> SummitHeights::nodes_above(double separation, int panels) const {
  std::vector<SummitNode> nodes;
  if (separation >= highest_) return nodes;
  if (!empirical_.empty()) {
    const double w = 1.0 / static_cast<double>(empirical_.size());
    for (auto it = std::upper_bound(empirical_.begin(), empirical_.end(), separation); it != empirical_.end(); ++it)
      nodes.push_back({*it - separation, w});
    return nodes;
  }
  // ∫_{max(h, lowest)}^{highest} g(z − h) p(z) dz with z = h + u², dz = 2u du.
  const double u_lo = std::sqrt(std::max(0.0, lowest_ - separation));
  const double u_hi = std::sqrt(highest_ - separation);
  const auto& gl = gauss_legendre();
  const double panel = (u_hi - u_lo) / panels;
  nodes.reserve(static_cast<std::size_t>(panels * gauss_points));
  for (int p = 0; p < panels; ++p) {
    const double centre = u_lo + (p + 0.5) * panel;
    for (int k = 0; k < gauss_points; ++k) {
      double x = 0.0, wk = 0.0;
      gsl_integration_glfixed_point(-1.0, 1.0, static_cast<std::size_t>(k), &x, &wk, &gl);
      const double u = centre + 0.5 * panel * x;
      const double z = separation + u * u;
      const double density =
          std::exp(-0.5 * (z / sigma_) * (z / sigma_)) / (sigma_ * std::sqrt(2.0 * std::numbers::pi));
      nodes.push_back({u * u, 0.5 * panel * wk * 2.0 * u * density});
    }
  }
  return nodes;
}

} // namespace friction_law::model
