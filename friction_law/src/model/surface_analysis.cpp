#include "friction_law/model/surface_analysis.hpp"

#include "friction_law/model/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace friction_law::model {
namespace {

void require_summit_grid(const HeightMap& map) {
  if (map.nx() < 3) throw InputError("nx", static_cast<double>(map.nx()), ">= 3 for summits and curvatures");
  if (map.ny() < 3) throw InputError("ny", static_cast<double>(map.ny()), ">= 3 for summits and curvatures");
}

// Central moments of a sample about its mean: {mean, ⟨|d|⟩, ⟨d²⟩, ⟨d³⟩, ⟨d⁴⟩}.
struct Moments {
  double mean = 0.0, abs1 = 0.0, c2 = 0.0, c3 = 0.0, c4 = 0.0;
};

template <class Range, class Value> Moments central_moments(const Range& values, Value value) {
  Moments m;
  double n = 0.0;
  for (const auto& v : values) {
    m.mean += value(v);
    n += 1.0;
  }
  m.mean /= n;
  for (const auto& v : values) {
    const double d = value(v) - m.mean, d2 = d * d;
    m.abs1 += std::abs(d);
    m.c2 += d2;
    m.c3 += d2 * d;
    m.c4 += d2 * d2;
  }
  m.abs1 /= n;
  m.c2 /= n;
  m.c3 /= n;
  m.c4 /= n;
  return m;
}

bool is_summit(const HeightMap& m, std::size_t i, std::size_t j) {
  const double z = m(i, j);
  return z > m(i - 1, j - 1) && z > m(i, j - 1) && z > m(i + 1, j - 1) && z > m(i - 1, j) && z > m(i + 1, j) &&
         z > m(i - 1, j + 1) && z > m(i, j + 1) && z > m(i + 1, j + 1);
}

// Normalised ACF at lag k along a direction: ⟨d(p) d(p + k)⟩ over all pairs inside the map,
// divided by ⟨d²⟩ over the whole map.
double normalised_acf(const HeightMap& m, Direction dir, std::size_t k, double mean, double variance) {
  const std::size_t nx = m.nx(), ny = m.ny();
  double sum = 0.0;
  std::size_t pairs = 0;
  if (dir == Direction::x) {
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i + k < nx; ++i) sum += (m(i, j) - mean) * (m(i + k, j) - mean);
    pairs = (nx - k) * ny;
  } else {
    for (std::size_t j = 0; j + k < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) sum += (m(i, j) - mean) * (m(i, j + k) - mean);
    pairs = nx * (ny - k);
  }
  return sum / static_cast<double>(pairs) / variance;
}

} // namespace

HeightStatistics height_statistics(const HeightMap& map) {
  const Moments m = central_moments(map.heights(), [](double z) { return z; });
  const double rq = std::sqrt(m.c2);
  if (!(rq > 0.0)) throw NumericalError("height statistics: the map is flat (R_q = 0)");
  return {m.mean, m.abs1, rq, m.c3 / (m.c2 * rq), m.c4 / (m.c2 * m.c2)};
}

std::vector<double> HeightHistogram::density() const {
  std::size_t total = 0;
  for (auto c : counts) total += c;
  std::vector<double> d(counts.size(), 0.0);
  if (total == 0 || !(bin_width > 0.0)) return d;
  for (std::size_t k = 0; k < counts.size(); ++k)
    d[k] = static_cast<double>(counts[k]) / (static_cast<double>(total) * bin_width);
  return d;
}

HeightHistogram height_histogram(const HeightMap& map, std::size_t bins) {
  require_in_range("bins", static_cast<double>(bins), 1, 1e6);
  const double mean = mean_height(map);
  const auto [lo, hi] = std::minmax_element(map.heights().begin(), map.heights().end());
  const double lower = *lo - mean, range = *hi - *lo;
  // A flat map gets one nominal bin width so the density stays finite.
  const double width = range > 0.0 ? range / static_cast<double>(bins) : 1.0;
  HeightHistogram h{lower, width, std::vector<std::size_t>(bins, 0)};
  for (double z : map.heights()) {
    const auto k = static_cast<std::size_t>((z - mean - lower) / width);
    ++h.counts[std::min(k, bins - 1)]; // the maximum falls on the upper edge of the last bin
  }
  return h;
}

std::vector<Summit> find_summits(const HeightMap& map) {
  require_summit_grid(map);
  const double mean = mean_height(map);
  const double dx2 = map.dx() * map.dx(), dy2 = map.dy() * map.dy();
  std::vector<Summit> summits;
  for (std::size_t j = 1; j + 1 < map.ny(); ++j)
    for (std::size_t i = 1; i + 1 < map.nx(); ++i) {
      if (!is_summit(map, i, j)) continue;
      const double z = map(i, j);
      // Three-point curvature [21]; positive at a summit.
      const double kx = -(map(i - 1, j) - 2.0 * z + map(i + 1, j)) / dx2;
      const double ky = -(map(i, j - 1) - 2.0 * z + map(i, j + 1)) / dy2;
      summits.push_back({i, j, z - mean, kx, ky});
    }
  return summits;
}

SummitStatistics summit_statistics(const HeightMap& map) { return summit_statistics(map, find_summits(map)); }

SummitStatistics summit_statistics(const HeightMap& map, const std::vector<Summit>& summits) {
  require_summit_grid(map);
  if (summits.empty()) throw NumericalError("summit statistics: the map has no summit (nine-point rule)");
  const double area = static_cast<double>(map.nx() - 2) * static_cast<double>(map.ny() - 2) * map.dx() * map.dy();
  const Moments h = central_moments(summits, [](const Summit& s) { return s.height; });
  const Moments k = central_moments(summits, [](const Summit& s) { return s.curvature(); });
  SummitStatistics st{};
  st.count = summits.size();
  st.area = area;
  st.density = static_cast<double>(summits.size()) / area; // eq. 3.23
  st.mean_curvature = k.mean;
  st.radius = require_finite_result("summit radius", 1.0 / k.mean);
  st.mean_height = h.mean;
  st.sigma = std::sqrt(h.c2);                                // eq. 3.22
  st.skewness = h.c2 > 0.0 ? h.c3 / (h.c2 * st.sigma) : 0.0; // eq. 3.24
  st.kurtosis = h.c2 > 0.0 ? h.c4 / (h.c2 * h.c2) : 0.0;     // eq. 3.25
  return st;
}

SpectralMoments spectral_moments(const HeightMap& map) {
  require_summit_grid(map);
  const std::size_t nx = map.nx(), ny = map.ny();
  const double dx = map.dx(), dy = map.dy();
  double s2x = 0.0, s2y = 0.0, s4x = 0.0, s4y = 0.0;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const double z = map(i, j);
      if (i + 1 < nx) s2x += (map(i + 1, j) - z) * (map(i + 1, j) - z);
      if (j + 1 < ny) s2y += (map(i, j + 1) - z) * (map(i, j + 1) - z);
      if (i >= 1 && i + 1 < nx) {
        const double d = map(i - 1, j) - 2.0 * z + map(i + 1, j);
        s4x += d * d;
      }
      if (j >= 1 && j + 1 < ny) {
        const double d = map(i, j - 1) - 2.0 * z + map(i, j + 1);
        s4y += d * d;
      }
    }
  const double fx = static_cast<double>(nx), fy = static_cast<double>(ny);
  SpectralMoments m{};
  m.m0 = std::pow(height_statistics(map).rq, 2);
  m.m2x = s2x / ((fx - 1) * fy) / (dx * dx);
  m.m2y = s2y / (fx * (fy - 1)) / (dy * dy);
  m.m4x = s4x / ((fx - 2) * fy) / (dx * dx * dx * dx);
  m.m4y = s4y / (fx * (fy - 2)) / (dy * dy * dy * dy);
  m.m2 = 0.5 * (m.m2x + m.m2y);
  m.m4 = 0.5 * (m.m4x + m.m4y);
  if (!(m.m2 > 0.0)) throw NumericalError("spectral moments: m2 = 0 (the map has no slope)");
  m.alpha = require_finite_result("bandwidth alpha", m.m0 * m.m4 / (m.m2 * m.m2));
  return m;
}

std::optional<double> correlation_length(const HeightMap& map, Direction direction, double threshold) {
  require_open_range("threshold", threshold, 0.0, 1.0);
  const HeightStatistics hs = height_statistics(map);
  const double variance = hs.rq * hs.rq;
  const std::size_t n = direction == Direction::x ? map.nx() : map.ny();
  const double spacing = direction == Direction::x ? map.dx() : map.dy();
  double previous = 1.0;
  // Lags are evaluated one at a time and the search stops at the first crossing, so the cost is
  // (β/Δ)·N rather than n·N.
  for (std::size_t k = 1; k < n; ++k) {
    const double c = normalised_acf(map, direction, k, hs.mean, variance);
    if (c <= threshold) return spacing * (static_cast<double>(k - 1) + (previous - threshold) / (previous - c));
    previous = c;
  }
  return std::nullopt;
}

SurfaceAnalysis analyze_surface(const HeightMap& map) {
  return {height_statistics(map), summit_statistics(map), spectral_moments(map), correlation_length(map, Direction::x),
          correlation_length(map, Direction::y)};
}

} // namespace friction_law::model
