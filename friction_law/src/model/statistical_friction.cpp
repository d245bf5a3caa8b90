#include "friction_law/model/statistical_friction.hpp"

#include "friction_law/model/input_error.hpp"

#include <algorithm>
#include <cmath>

namespace friction_law::model {
namespace {

// One class of summits at the same indentation: its load, local friction and own limiting displacement.
struct SummitClass {
  double weight;        // expected number of summits (A_n η × probability)
  double height;        // z [m] from the mean summit height
  double sliding_force; // μ_l F_n [N] per summit
  double limit;         // D = (2 − ν) d μ_l [m]
};

std::vector<SummitClass> summit_classes(const StatisticalFrictionInputs& in, double separation) {
  const double phi = in.material.creep_compliance(in.time);
  const double count = in.surface.nominal_area * in.surface.summit_density;
  std::vector<SummitClass> classes;
  for (const auto& node : in.surface.heights.nodes_above(separation)) {
    const double fn = summit_load(in.surface.summit_radius, node.indentation, phi);
    const double mu = in.local_friction.coefficient(fn);
    classes.push_back({count * node.weight, separation + node.indentation, mu * fn,
                       (2.0 - in.poisson_ratio) * node.indentation * mu}); // eq. 5.7–5.9
  }
  return classes;
}

TangentialLoadPoint tangential_load(const std::vector<SummitClass>& classes, double delta) {
  TangentialLoadPoint p{delta, 0.0, 0.0, INFINITY};
  for (const auto& c : classes) {
    if (c.limit <= delta) {
      p.slip_force += c.weight * c.sliding_force; // eq. 5.12
    } else {
      p.stick_force += c.weight * c.sliding_force * -std::expm1(1.5 * std::log1p(-delta / c.limit)); // eq. 5.11
      p.critical_height = std::min(p.critical_height, c.height);
    }
  }
  return p;
}

} // namespace

SummitLoadRange friction_carrying_summit_loads(const StatisticalFrictionInputs& in) {
  if (!in.local_friction.is_direct()) throw InputError("local friction", 0.0, "the direct single-asperity model");
  const auto contact = statistical_contact_under_load(in.surface, in.material, in.time, in.total_load);
  auto classes = summit_classes(in, contact.separation);
  if (classes.empty()) throw NumericalError("no summit in contact");
  // Classes come in ascending indentation, hence ascending load: accumulate from the low end.
  const double phi = in.material.creep_compliance(in.time);
  auto load_of = [&](const SummitClass& c) {
    return summit_load(in.surface.summit_radius, c.height - contact.separation, phi);
  };
  double total = 0.0;
  for (const auto& c : classes) total += c.weight * c.sliding_force;
  double running = 0.0, lowest = load_of(classes.front());
  for (const auto& c : classes) {
    running += c.weight * c.sliding_force;
    if (running > 0.01 * total) {
      lowest = load_of(c);
      break;
    }
  }
  return {lowest, load_of(classes.back())};
}

PowerLawFit fit_local_power_law(const StatisticalFrictionInputs& in, int n) {
  const SummitLoadRange range = friction_carrying_summit_loads(in);
  return fit_local_power_law(*in.local_friction.summit(), range.lowest, std::max(range.highest, 1.0001 * range.lowest),
                             n);
}

StatisticalFriction solve_statistical_friction(const StatisticalFrictionInputs& in, int curve_points) {
  validate(in.surface);
  require_non_negative("t", in.time);
  require_in_range("nu", in.poisson_ratio, 0.0, 0.5);
  StatisticalFriction r{};
  r.contact = statistical_contact_under_load(in.surface, in.material, in.time, in.total_load);
  const auto classes = summit_classes(in, r.contact.separation);
  r.summit_nodes = static_cast<int>(classes.size());
  for (const auto& c : classes) {
    r.static_friction_force += c.weight * c.sliding_force; // eq. 5.13: every summit slides
    r.limiting_displacement = std::max(r.limiting_displacement, c.limit);
  }
  r.static_friction_coefficient = r.static_friction_force / in.total_load;
  for (int i = 0; i < curve_points; ++i) {
    const double delta = r.limiting_displacement * i / std::max(1, curve_points - 1);
    r.curve.push_back(tangential_load(classes, delta));
  }
  for (double v : {r.static_friction_force, r.static_friction_coefficient, r.limiting_displacement})
    require_finite_result("statistical static friction", v);
  return r;
}

} // namespace friction_law::model
