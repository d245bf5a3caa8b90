#include "friction_law/model/deterministic_friction.hpp"

#include "friction_law/model/input_error.hpp"

#include <algorithm>
#include <cmath>

namespace friction_law::model {
namespace {

AsperityInputs single_asperity(const FrictionSpot& s, const MultiAsperityFrictionInputs& in) {
  // The tangential loading only scales F_t(t) in chapter 4; eq. 4.61 and thus t_s do not use it.
  return AsperityInputs{.radius = s.radius,
                        .normal = {.normal_load = s.normal_load, .ramp_time = 0.0},
                        .poisson_ratio = in.poisson_ratio,
                        .material = in.material,
                        .layer = in.layer,
                        .loading = {.c1 = 1.0, .c2 = 1.0},
                        .adhesion = std::nullopt};
}

// δ_n(t) = a(t)²/R of a spot under its constant normal load (creeping contact, eq. B.3).
double indentation_at(const SpotFriction& s, const MultiAsperityFrictionInputs& in, double t) {
  const auto state = asperity_contact_state(single_asperity({s.radius, s.normal_load, s.multiplicity}, in), t);
  return state.contact_radius * state.contact_radius / s.radius;
}

} // namespace

void validate(const MultiAsperityFrictionInputs& in) {
  require_in_range("nu", in.poisson_ratio, 0.0, 0.5);
  validate(in.layer);
  require_positive("tangential displacement rate", in.displacement_rate);
  require_in_range("curve points", in.curve_points, 0.0, 1e6);
}

SpotFriction spot_friction(const FrictionSpot& spot, const MultiAsperityFrictionInputs& in) {
  require_positive("spot radius", spot.radius);
  require_positive("spot normal load", spot.normal_load);
  require_positive("spot multiplicity", spot.multiplicity);
  const StaticFriction sf = solve_static_friction(single_asperity(spot, in)); // eq. 4.61
  SpotFriction r{
      spot.radius, spot.normal_load, spot.multiplicity, sf.sliding_at_start, sf.t_max, sf.contact_radius, 0.0, 0.0, 0.0,
      0.0};
  r.indentation = sf.contact_radius * sf.contact_radius / spot.radius;
  if (!sf.sliding_at_start) {
    r.limiting_displacement = in.displacement_rate * sf.t_max;
    r.static_friction_force =
        r.limiting_displacement * spot.normal_load / ((2.0 - in.poisson_ratio) * r.indentation); // eq. 5.16 at t_s
    r.friction_coefficient = r.static_friction_force / spot.normal_load;
  }
  require_finite_result("spot static friction force", r.static_friction_force);
  return r;
}

double spot_tangential_load(const SpotFriction& s, const MultiAsperityFrictionInputs& in, double t) {
  if (s.sliding_at_start || t <= 0.0) return 0.0;
  const double delta_t = in.displacement_rate * t;
  const double k = 2.0 - in.poisson_ratio;
  if (t >= s.t_max) {
    if (in.sliding == SlidingSpotLoad::held_at_sliding) return s.static_friction_force;
    return delta_t * s.normal_load / (k * indentation_at(s, in, t)); // eq. 5.16 with the current δ_t
  }
  const double u = t / s.t_max;
  const double bracket = -std::expm1(2.0 / 3.0 * std::log1p(-u));                // 1 − (1 − t/t_s)^{2/3}
  return delta_t * s.normal_load * u / (k * indentation_at(s, in, t) * bracket); // eq. 5.17
}

MultiAsperityFriction solve_multi_asperity_friction(std::span<const FrictionSpot> spots,
                                                    const MultiAsperityFrictionInputs& in) {
  validate(in);
  if (spots.empty()) throw InputError("number of contact spots", 0.0, ">= 1");
  MultiAsperityFriction r{};
  for (const auto& s : spots) {
    r.spots.push_back(spot_friction(s, in));
    r.total_normal_load += s.multiplicity * s.normal_load;
    r.sliding_time = std::max(r.sliding_time, r.spots.back().t_max);
  }
  r.limiting_displacement = in.displacement_rate * r.sliding_time;
  for (const auto& s : r.spots) r.static_friction_force += s.multiplicity * spot_tangential_load(s, in, r.sliding_time);
  r.static_friction_coefficient = r.static_friction_force / r.total_normal_load;
  r.peak_tangential_load = r.static_friction_force;
  for (int k = 0; k < in.curve_points; ++k) {
    const double t = in.curve_points > 1 ? r.sliding_time * k / (in.curve_points - 1) : r.sliding_time;
    MultiAsperityCurvePoint p{t, in.displacement_rate * t, 0.0, 0.0, 0.0};
    for (const auto& s : r.spots) {
      const double f = s.multiplicity * spot_tangential_load(s, in, t);
      const bool sliding = s.sliding_at_start || t >= s.t_max;
      (sliding ? p.slip_force : p.stick_force) += f;
      if (sliding) p.sliding_spots += s.multiplicity;
    }
    r.peak_tangential_load = std::max(r.peak_tangential_load, p.stick_force + p.slip_force);
    r.curve.push_back(p);
  }
  for (double v : {r.static_friction_force, r.static_friction_coefficient, r.limiting_displacement})
    require_finite_result("multi-asperity static friction", v);
  return r;
}

} // namespace friction_law::model
