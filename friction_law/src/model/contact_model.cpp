#include "friction_law/model/contact_model.hpp"

#include "bem_contact_model.hpp"
#include "friction_law/model/deterministic_contact.hpp"
#include "friction_law/model/input_error.hpp"
#include "friction_law/model/statistical_contact.hpp"
#include "friction_law/model/surface_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace friction_law::model {

std::string_view contact_model_name(ContactModelKind kind) {
  switch (kind) {
  case ContactModelKind::statistical: return "statistical";
  case ContactModelKind::deterministic: return "deterministic";
  case ContactModelKind::bem: return "bem";
  }
  return "unknown";
}

std::optional<ContactModelKind> contact_model_from_name(std::string_view name) {
  for (auto k : {ContactModelKind::statistical, ContactModelKind::deterministic, ContactModelKind::bem})
    if (contact_model_name(k) == name) return k;
  return std::nullopt;
}

void validate(const ContactInputs& in) {
  require_positive("F_nt", in.total_load);
  if (in.nominal_area) require_positive("nominal area", *in.nominal_area);
  require_non_negative("t", in.time);
  validate(in.friction);
  require_open_range("relative tolerance", in.relative_tolerance, 0.0, 1.0);
  require_open_range("BEM relative tolerance", in.bem_relative_tolerance, 0.0, 1.0);
  require_in_range("BEM max iterations", in.bem_max_iterations, 1.0, 1e9);
}

namespace {

ContactResult empty_result(ContactModelKind kind, const HeightMap& m, const ContactInputs& in) {
  ContactResult r{};
  r.model = kind;
  r.total_load = in.total_load;
  r.nominal_area = in.nominal_area.value_or(m.length_x() * m.length_y());
  r.nominal_pressure = in.total_load / r.nominal_area;
  r.compliance = in.friction.material.creep_compliance(in.time);
  return r;
}

// The spots' areas when they slide, Σ multiplicity · π a(t_s)² (contact_validity.hpp).
double sliding_area(const MultiAsperityFriction& f) {
  double area = 0.0;
  for (const auto& s : f.spots) area += s.multiplicity * std::numbers::pi * s.contact_radius * s.contact_radius;
  return area;
}

// Full contact (docs/theory/full-contact.md): each spot creeps from a(t) to a(t_s) on its own, but
// the spots together cannot cover more than A_n. When A_r(t) fits in A_n and their creep would
// overfill it, they share A_n in proportion, which scales every spot's F_s ≈ τ∞ π a(t_s)² by
// A_n / Σ π a(t_s)² (continuous at the onset, factor 1). Returns the factor.
double cap_creep_growth(ContactResult& r) {
  const double grown = sliding_area(r.friction);
  if (!(grown > r.nominal_area) || r.real_area > r.nominal_area) return 1.0;
  const double k = r.nominal_area / grown;
  auto& f = r.friction;
  f.static_friction_force *= k, f.static_friction_coefficient *= k, f.peak_tangential_load *= k;
  for (auto& p : f.curve) p.stick_force *= k, p.slip_force *= k;
  for (auto& s : f.spots) s.static_friction_force *= k, s.friction_coefficient *= k;
  for (auto& s : r.spots) s.friction.static_friction_force *= k, s.friction.friction_coefficient *= k;
  return k;
}

void finish(ContactResult& r, double largest_spot_area, bool past_load_maximum = false) {
  const double cap = cap_creep_growth(r);
  const double at_sliding = cap < 1.0 ? r.nominal_area : sliding_area(r.friction);
  r.validity = assess_validity({r.nominal_area, at_sliding, largest_spot_area, past_load_maximum});
  r.validity.creep_area_cap = cap;
  r.area_fraction = r.real_area / r.nominal_area;
  r.mean_pressure = r.real_area > 0.0 ? r.total_load / r.real_area : 0.0;
  for (double v : {r.real_area, r.area_fraction, r.mean_pressure, r.peak_pressure, r.friction.static_friction_force,
                   r.friction.static_friction_coefficient, r.friction.limiting_displacement})
    require_finite_result("contact result", v);
}

// Cells labelled with spot index + 1 (0 outside), as a map for the .gsf writer.
HeightMap spot_map(const HeightMap& m, const std::vector<int>& labels) {
  std::vector<double> v(labels.size());
  std::transform(labels.begin(), labels.end(), v.begin(), [](int l) { return static_cast<double>(l + 1); });
  return HeightMap(m.nx(), m.ny(), m.dx(), m.dy(), std::move(v));
}

// The Hertz pressure p0 sqrt(1 − r²/a²) of each equivalent asperity about its centroid: the
// deterministic model's pressure field (it has no other), for pictures.
HeightMap hertz_pressure_map(const HeightMap& m, const DeterministicContact& c, bool periodic) {
  HeightMap p(m.nx(), m.ny(), m.dx(), m.dy());
  const double lx = m.length_x(), ly = m.length_y();
  for (std::size_t j = 0; j < m.ny(); ++j)
    for (std::size_t i = 0; i < m.nx(); ++i) {
      const int l = c.labels[j * m.nx() + i];
      if (l < 0) continue;
      const auto& e = c.asperities[static_cast<std::size_t>(l)];
      double rx = static_cast<double>(i) * m.dx() - e.centroid_x, ry = static_cast<double>(j) * m.dy() - e.centroid_y;
      if (periodic) rx -= lx * std::round(rx / lx), ry -= ly * std::round(ry / ly);
      const double s = 1.0 - (rx * rx + ry * ry) / (e.contact_radius * e.contact_radius);
      p(i, j) = s > 0.0 ? e.peak_pressure * std::sqrt(s) : 0.0;
    }
  return p;
}

ContactResult solve_statistical(const HeightMap& m, const ContactInputs& in) {
  ContactResult r = empty_result(ContactModelKind::statistical, m, in);
  const auto summits = find_summits(m);
  const SummitStatistics st = summit_statistics(m, summits);
  if (!(st.sigma > 0.0)) throw NumericalError("statistical model: the summit heights have no spread");
  std::vector<double> heights;
  for (const auto& s : summits) heights.push_back(s.height);
  const StatisticalSurface surface =
      in.summit_heights == SummitHeightModel::gaussian
          ? gaussian_surface(st.radius, st.density, st.sigma, r.nominal_area)
          : StatisticalSurface{st.radius, st.density, SummitHeights::empirical(std::move(heights)), r.nominal_area};
  const auto c =
      statistical_contact_under_load(surface, in.friction.material, in.time, in.total_load, in.relative_tolerance);
  // Summit classes as spots: each node is A_n η w summits of radius β at one indentation (eq. 5.4).
  std::vector<FrictionSpot> spots;
  const double count = r.nominal_area * st.density;
  for (const auto& node : surface.heights.nodes_above(c.separation)) {
    const double f = summit_load(st.radius, node.indentation, r.compliance);
    if (f > 0.0 && node.weight > 0.0) spots.push_back({st.radius, f, count * node.weight});
    const double a2 = st.radius * node.indentation;
    r.peak_pressure = std::max(r.peak_pressure, 1.5 * f / (std::numbers::pi * a2)); // eq. B.4 at r = 0
  }
  r.friction = solve_multi_asperity_friction(spots, in.friction);
  // The map's own summits above the flat, for the per-summit table (Fig. 5.8): the expected-value
  // results above come from the height distribution, these from the summits as they lie.
  for (const auto& s : summits) {
    const double d = s.height - st.mean_height - c.separation;
    if (!(d > 0.0)) continue;
    const double f = summit_load(st.radius, d, r.compliance), area = std::numbers::pi * st.radius * d;
    r.spots.push_back({area, static_cast<double>(s.i) * m.dx(), static_cast<double>(s.j) * m.dy(), 1.5 * f / area,
                       spot_friction({st.radius, f}, in.friction)});
  }
  r.n_spots = c.n_contacts;
  r.real_area = c.real_area;
  r.separation = c.separation + st.mean_height; // from the mean summit height to the mean plane
  r.summit_radius = st.radius, r.summit_density = st.density, r.summit_sigma = st.sigma;
  double largest = 0.0;
  for (const auto& s : r.spots) largest = std::max(largest, s.contact_area);
  finish(r, largest);
  return r;
}

ContactResult solve_deterministic(const HeightMap& m, const ContactInputs& in) {
  ContactResult r = empty_result(ContactModelKind::deterministic, m, in);
  const auto c = deterministic_contact_under_load(m, in.total_load, r.compliance, in.spots, in.relative_tolerance);
  std::vector<FrictionSpot> spots;
  for (const auto& e : c.asperities) spots.push_back({e.equivalent_radius, e.load, 1.0});
  r.friction = solve_multi_asperity_friction(spots, in.friction);
  for (std::size_t k = 0; k < c.asperities.size(); ++k) {
    const auto& e = c.asperities[k];
    r.spots.push_back({e.contact_area, e.centroid_x, e.centroid_y, e.peak_pressure, r.friction.spots[k]});
  }
  r.n_spots = static_cast<double>(c.asperities.size());
  r.real_area = c.real_area;
  r.peak_pressure = c.peak_pressure;
  r.separation = c.separation;
  r.iterations = c.iterations;
  if (c.passed_load_maximum)
    r.warnings.push_back("the equivalent asperities percolate before carrying the load (largest load on the way " +
                         std::to_string(c.scan_peak_load) +
                         " N): one spot spanning most of the map carries it (the dominant asperity of Fig. 6.18), "
                         "far beyond the paraboloid equivalence of app. A");
  if (in.keep_fields) {
    r.pressure_field = hertz_pressure_map(m, c, in.spots.periodic);
    r.spot_map = spot_map(m, c.labels);
  }
  double largest = 0.0;
  for (const auto& e : c.asperities) largest = std::max(largest, e.overlap_area);
  finish(r, largest, c.passed_load_maximum);
  return r;
}

ContactResult solve_bem(const HeightMap& m, const ContactInputs& in) {
  ContactResult r = empty_result(ContactModelKind::bem, m, in);
  auto b = detail::solve_bem_contact(m, r.compliance, in.total_load, in.spots, in.bem_relative_tolerance,
                                     in.bem_max_iterations);
  std::vector<FrictionSpot> spots;
  for (const auto& s : b.spots.spots) spots.push_back({s.equivalent_radius, s.load, 1.0});
  r.friction = solve_multi_asperity_friction(spots, in.friction);
  for (std::size_t k = 0; k < spots.size(); ++k) {
    const auto& s = b.spots.spots[k];
    r.spots.push_back(
        {s.contact_area, s.moments.centroid_x, s.moments.centroid_y, s.peak_pressure, r.friction.spots[k]});
  }
  r.n_spots = static_cast<double>(spots.size());
  r.real_area = b.contact_area;
  r.peak_pressure = b.max_pressure;
  r.separation = b.mean_gap;
  r.iterations = b.iterations;
  r.residual = b.residual;
  if (in.keep_fields) {
    r.spot_map = spot_map(m, b.spots.labels);
    r.pressure_field = std::move(b.pressure);
  }
  double largest = 0.0;
  for (const auto& s : r.spots) largest = std::max(largest, s.contact_area);
  finish(r, largest);
  return r;
}

} // namespace

ContactResult solve_contact(ContactModelKind kind, const HeightMap& surface, const ContactInputs& inputs) {
  validate(inputs);
  switch (kind) {
  case ContactModelKind::statistical: return solve_statistical(surface, inputs);
  case ContactModelKind::deterministic: return solve_deterministic(surface, inputs);
  case ContactModelKind::bem: return solve_bem(surface, inputs);
  }
  throw InputError("contact model", static_cast<double>(kind), "statistical, deterministic or bem");
}

} // namespace friction_law::model
