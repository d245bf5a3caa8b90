#include "friction_law/model/deterministic_contact.hpp"

#include "friction_law/model/input_error.hpp"
#include "friction_law/model/root_finding.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace friction_law::model {

using std::numbers::pi;

EquivalentAsperity equivalent_asperity(const SpotMoments& s, double separation, double compliance) {
  require_positive("compliance", compliance);
  EquivalentAsperity e{};
  e.cells = s.cells;
  e.overlap_area = s.area;
  e.volume = s.excess;
  e.ellipticity = std::sqrt(s.variance_y / s.variance_x);
  const double a2 = s.area * s.area;
  e.radius_x = a2 / (4.0 * pi * s.excess * e.ellipticity); // eq. A.1
  e.radius_y = e.radius_x * e.ellipticity * e.ellipticity; // eq. A.2
  e.equivalent_radius = std::sqrt(e.radius_x * e.radius_y);
  const double half_lx = std::sqrt(s.area / (pi * e.ellipticity)); // L_x / 2 of the ellipse of area A
  e.indentation = half_lx * half_lx / (2.0 * e.radius_x);          // eq. A.3: z − d (= 2V/A)
  e.height = separation + e.indentation;
  const double r = e.equivalent_radius, d = e.indentation;
  e.load = 8.0 / 3.0 * std::sqrt(r) * d * std::sqrt(d) / compliance; // eq. B.3 with a² = R δ
  e.contact_radius = std::sqrt(r * d);
  e.contact_area = pi * r * d;
  e.peak_pressure = 1.5 * e.load / e.contact_area; // eq. B.4 at r = 0
  e.centroid_x = s.centroid_x;
  e.centroid_y = s.centroid_y;
  e.wraps = s.wraps;
  for (double v : {e.radius_x, e.radius_y, e.load, e.peak_pressure}) require_finite_result("equivalent asperity", v);
  return e;
}

namespace {

// Heights relative to the mean plane, so that d has the same reference in every model.
std::vector<double> centred_heights(const HeightMap& m) {
  const double mean = mean_height(m);
  std::vector<double> z(m.heights().begin(), m.heights().end());
  for (double& v : z) v -= mean;
  return z;
}

DeterministicContact contact_from(const HeightMap& m, std::span<const double> z, double separation, double compliance,
                                  const SpotOptions& options) {
  const SpotLabelling spots = find_spots({m.nx(), m.ny(), m.dx(), m.dy(), z}, separation, options);
  DeterministicContact c{};
  c.separation = separation;
  c.nominal_area = m.length_x() * m.length_y();
  for (const auto& s : spots.spots) {
    c.asperities.push_back(equivalent_asperity(s, separation, compliance));
    const auto& e = c.asperities.back();
    c.load += e.load;
    c.real_area += e.contact_area;
    c.overlap_area += e.overlap_area;
    c.peak_pressure = std::max(c.peak_pressure, e.peak_pressure);
  }
  c.area_fraction = c.real_area / c.nominal_area;
  c.labels = std::move(spots.labels);
  return c;
}

double total_load(const HeightMap& m, std::span<const double> z, double d, double compliance, const SpotOptions& o) {
  double f = 0.0;
  for (const auto& s : find_spots({m.nx(), m.ny(), m.dx(), m.dy(), z}, d, o).spots)
    f += equivalent_asperity(s, d, compliance).load;
  return f;
}

} // namespace

DeterministicContact deterministic_contact_at_separation(const HeightMap& surface, double separation, double compliance,
                                                         const SpotOptions& options) {
  require_positive("compliance", compliance);
  if (!std::isfinite(separation)) throw InputError("separation", separation, "finite");
  const auto z = centred_heights(surface);
  return contact_from(surface, z, separation, compliance, options);
}

DeterministicContact deterministic_contact_under_load(const HeightMap& surface, double load, double compliance,
                                                      const SpotOptions& options, double relative_tolerance) {
  require_positive("F_nt", load);
  require_positive("compliance", compliance);
  require_open_range("relative tolerance", relative_tolerance, 0.0, 1.0);
  const auto z = centred_heights(surface);
  const auto [lo_it, hi_it] = std::minmax_element(z.begin(), z.end());
  const double top = *hi_it, range = std::max(top - *lo_it, 1e-300);
  // Depth below the highest point, in units of the height range: x = (top − d) / range > 0.
  auto separation_at = [&](double x) { return top - x * range; };
  int evaluations = 0;
  double peak = 0.0;
  bool dropped = false;
  auto residual = [&](double x) {
    ++evaluations;
    return total_load(surface, z, separation_at(x), compliance, options) / load - 1.0;
  };
  auto scan = [&](double x) {
    const double f = residual(x);
    if (f < 0.0) { // only loads met before the flat carries the requested one
      peak = std::max(peak, (f + 1.0) * load);
      dropped = dropped || (f + 1.0) * load < 0.95 * peak;
    }
    return f;
  };
  // Downward scan, 16 steps per decade from 1e-7 of the range, doubling once below the lowest
  // point: the first depth that carries the load brackets the first crossing.
  double x_prev = 0.0, f_prev = -1.0, x = 1e-7, f = scan(x);
  while (f < 0.0) {
    x_prev = x, f_prev = f;
    x = x < 1.0 ? std::min(1.0, x * std::pow(10.0, 0.0625)) : 2.0 * x;
    if (x > 1e12) throw NumericalError("deterministic contact: no separation carries the load");
    f = scan(x);
  }
  double x_root = x;
  if (f > 0.0) {
    const RootResult root =
        find_bracketed_root(residual, x_prev, x, f_prev, f, relative_tolerance, relative_tolerance, 400);
    if (!root.converged) throw NumericalError("deterministic contact: separation root did not converge");
    x_root = root.x;
  }
  DeterministicContact c = contact_from(surface, z, separation_at(x_root), compliance, options);
  c.iterations = evaluations;
  c.scan_peak_load = peak;
  // The peak can also fall between two scan points: a spot covering a fifth of the map says so.
  double largest = 0.0;
  for (const auto& e : c.asperities) largest = std::max(largest, e.overlap_area);
  c.passed_load_maximum = dropped || largest > 0.2 * c.nominal_area;
  return c;
}

} // namespace friction_law::model
