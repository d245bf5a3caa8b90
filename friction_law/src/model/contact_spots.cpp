#include "friction_law/model/contact_spots.hpp"

#include "friction_law/model/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace friction_law::model {
namespace {

void validate(const SpotField& f, double threshold) {
  require_positive("dx", f.dx);
  require_positive("dy", f.dy);
  if (f.nx == 0 || f.ny == 0 || f.values.size() != f.nx * f.ny)
    throw InputError("field size", static_cast<double>(f.values.size()), "nx * ny values");
  if (!std::isfinite(threshold)) throw InputError("spot threshold", threshold, "finite");
  for (double v : f.values)
    if (!std::isfinite(v)) throw InputError("field value", v, "finite");
}

// A cell reached during the flood fill, with its coordinates unwrapped across periodic edges.
struct Visit {
  std::int64_t ui, uj;
};

class Labeller {
public:
  Labeller(const SpotField& f, double threshold, const SpotOptions& o)
      : f_(f), threshold_(threshold), o_(o), labels_(f.nx * f.ny, -1) {
    if (o.periodic) image_.resize(f.nx * f.ny);
  }

  SpotLabelling run() {
    std::vector<SpotMoments> spots;
    for (std::size_t j = 0; j < f_.ny; ++j)
      for (std::size_t i = 0; i < f_.nx; ++i)
        if (labels_[j * f_.nx + i] < 0 && inside(i, j)) spots.push_back(fill(i, j, static_cast<int>(spots.size())));
    return {std::move(spots), std::move(labels_)};
  }

private:
  bool inside(std::size_t i, std::size_t j) const { return f_.values[j * f_.nx + i] > threshold_; }

  // Breadth-first flood fill from (i0, j0); accumulates the moments on unwrapped coordinates.
  SpotMoments fill(std::size_t i0, std::size_t j0, int label) {
    const auto nx = static_cast<std::int64_t>(f_.nx), ny = static_cast<std::int64_t>(f_.ny);
    std::vector<Visit> queue{{static_cast<std::int64_t>(i0), static_cast<std::int64_t>(j0)}};
    labels_[j0 * f_.nx + i0] = label;
    if (o_.periodic) image_[j0 * f_.nx + i0] = queue.front();
    double sx = 0, sy = 0, sxx = 0, syy = 0, excess = 0, peak = 0;
    bool wraps = false;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const Visit v = queue[q];
      const std::size_t i = wrap(v.ui, nx), j = wrap(v.uj, ny);
      const double e = f_.values[j * f_.nx + i] - threshold_;
      // Relative to the seed cell, so the second moments do not cancel against a distant origin.
      const double x = static_cast<double>(v.ui - queue.front().ui) * f_.dx;
      const double y = static_cast<double>(v.uj - queue.front().uj) * f_.dy;
      sx += x, sy += y, sxx += x * x, syy += y * y, excess += e, peak = std::max(peak, e);
      for (const auto& [di, dj] : neighbours()) {
        const std::int64_t ni = v.ui + di, nj = v.uj + dj;
        if (!o_.periodic && (ni < 0 || nj < 0 || ni >= nx || nj >= ny)) continue;
        const std::size_t wi = wrap(ni, nx), wj = wrap(nj, ny);
        if (!inside(wi, wj)) continue;
        int& l = labels_[wj * f_.nx + wi];
        if (l == label) {
          // Met again as another periodic image of itself: the spot wraps round the map.
          if (o_.periodic) {
            const Visit& seen = image_[wj * f_.nx + wi];
            if (seen.ui != ni || seen.uj != nj) wraps = true;
          }
          continue;
        }
        l = label;
        queue.push_back({ni, nj});
        if (o_.periodic) image_[wj * f_.nx + wi] = queue.back();
      }
    }
    SpotMoments m = moments(queue.size(), sx, sy, sxx, syy, excess, peak, wraps);
    m.centroid_x =
        periodic_coordinate(m.centroid_x + static_cast<double>(i0) * f_.dx, f_.dx * static_cast<double>(f_.nx));
    m.centroid_y =
        periodic_coordinate(m.centroid_y + static_cast<double>(j0) * f_.dy, f_.dy * static_cast<double>(f_.ny));
    return m;
  }

  SpotMoments moments(std::size_t n, double sx, double sy, double sxx, double syy, double excess, double peak,
                      bool wraps) const {
    const double cell = f_.dx * f_.dy, count = static_cast<double>(n);
    SpotMoments m;
    m.cells = n;
    m.area = count * cell;
    m.excess = excess * cell;
    m.peak = peak;
    const double mx = sx / count, my = sy / count;
    // Each cell is a uniform square, not a point: its own second moment dx²/12 keeps a one-cell
    // spot's ellipticity at dy/dx instead of 0/0.
    m.variance_x = std::max(0.0, sxx / count - mx * mx) + f_.dx * f_.dx / 12.0;
    m.variance_y = std::max(0.0, syy / count - my * my) + f_.dy * f_.dy / 12.0;
    m.centroid_x = mx; // relative to the seed cell until fill() adds it
    m.centroid_y = my;
    m.wraps = wraps;
    return m;
  }

  double periodic_coordinate(double c, double length) const {
    if (!o_.periodic) return c;
    const double r = std::fmod(c, length);
    return r < 0.0 ? r + length : r;
  }

  static std::size_t wrap(std::int64_t k, std::int64_t n) { return static_cast<std::size_t>(((k % n) + n) % n); }

  std::span<const std::pair<int, int>> neighbours() const {
    static constexpr std::pair<int, int> four[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    static constexpr std::pair<int, int> eight[] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                                    {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
    if (o_.connectivity == Connectivity::four) return four;
    return eight;
  }

  const SpotField& f_;
  double threshold_;
  SpotOptions o_;
  std::vector<int> labels_;
  std::vector<Visit> image_; // periodic only: unwrapped coordinates at which each cell was labelled
};

} // namespace

SpotLabelling find_spots(const SpotField& field, double threshold, const SpotOptions& options) {
  validate(field, threshold);
  return Labeller(field, threshold, options).run();
}

} // namespace friction_law::model
