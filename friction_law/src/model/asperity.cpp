#include "friction_law/model/asperity.hpp"

#include "friction_law/model/input_error.hpp"
#include "friction_law/model/partial_slip.hpp"
#include "friction_law/model/root_finding.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace friction_law::model {

using std::numbers::pi;

double TangentialLoading::force(double t) const { return t > 0.0 ? c1 * std::pow(t, c2) : 0.0; }

AsperityInputs table_4_6_inputs(double normal_load) {
  return AsperityInputs{
      .radius = 2e-3,
      .normal = {.normal_load = normal_load, .ramp_time = 0.0},
      .poisson_ratio = 0.5,
      .material = ViscoelasticMaterial::standard_linear_solid(6.4e7, 2.3e8, 1.5e9),
      .layer = {.thickness = 2e-7, .shear_modulus = 1e7, .viscosity = 1e6},
      .loading = {.c1 = std::pow(10.0, -3.5), .c2 = 1.5},
      .adhesion = std::nullopt,
  };
}

void validate(const AsperityInputs& in) {
  require_positive("R", in.radius);
  require_positive("F_n", in.normal.normal_load);
  require_non_negative("ramp time", in.normal.ramp_time);
  require_in_range("nu", in.poisson_ratio, 0.0, 0.5);
  validate(in.layer);
  require_positive("c1", in.loading.c1);
  require_positive("c2", in.loading.c2);
  if (in.adhesion) loading_work_of_adhesion(*in.adhesion, in.material);
}

namespace {

// Contact state with the compliance of the normal contact given explicitly, so that the bound at
// t → ∞ can reuse it.
AsperityContactState contact_state(const AsperityInputs& in, double normal_compliance, double tangential_compliance) {
  const double fn = in.normal.normal_load;
  if (!in.adhesion) {
    const double a = std::cbrt(3.0 * in.radius * fn * normal_compliance / 8.0);            // eq. B.3
    return {a, 4.0 * a / (pi * in.radius * normal_compliance), fn, tangential_compliance}; // eq. B.4
  }
  const double wv = loading_work_of_adhesion(*in.adhesion, in.material);
  const auto c = viscoelastic_jkr_contact(in.radius, fn, normal_compliance, in.adhesion->work_of_adhesion, wv);
  return {c.compressive_radius, c.peak_pressure, c.apparent_load, tangential_compliance}; // §4.6.4
}

// Right-hand side of eq. 4.61: 3 π a φ (2 − ν) / 16, the Mindlin edge slip per unit mean shear stress.
double edge_slip_per_shear_stress(const AsperityContactState& s, double nu) {
  return 3.0 * pi * s.contact_radius * s.tangential_compliance * (2.0 - nu) / 16.0;
}

StaticFriction assemble(const AsperityInputs& in, double t_max, const AsperityContactState& s, double residual,
                        int iterations, bool at_start) {
  const double nu = in.poisson_ratio;
  const double fs = at_start ? 0.0 : in.loading.force(t_max);
  const double a = s.contact_radius;
  StaticFriction r{};
  r.sliding_at_start = at_start;
  r.t_max = t_max;
  r.static_friction_force = fs;
  r.static_friction_coefficient = fs / s.total_normal_load; // eq. 4.58, 4.49
  r.limiting_displacement = a > 0.0 ? 3.0 * fs * s.tangential_compliance * (2.0 - nu) / (8.0 * a) : 0.0; // eq. 4.59
  r.contact_radius = a;
  r.peak_pressure = s.peak_pressure;
  r.mean_shear_strength = a > 0.0 ? fs / (pi * a * a) : 0.0;
  r.total_normal_load = s.total_normal_load;
  r.adhesion_force = s.total_normal_load - in.normal.normal_load;
  r.relative_residual = residual;
  r.iterations = iterations;
  return r;
}

} // namespace

AsperityContactState asperity_contact_state(const AsperityInputs& in, double t) {
  const double phi_t = in.material.creep_compliance(t);
  const double phi_n = in.normal.ramp_time > 0.0 ? effective_compliance(in.material, in.normal.ramp_time, t) : phi_t;
  return contact_state(in, phi_n, phi_t);
}

StaticFriction solve_static_friction(const AsperityInputs& in, const SolverOptions& options) {
  validate(in);
  require_open_range("relative tolerance", options.relative_tolerance, 0.0, 1.0);
  const double nu = in.poisson_ratio;
  // g(t) = layer compliance − edge slip per unit stress: negative while the layer holds (eq. 4.61).
  auto g = [&](double t) {
    return layer_compliance(in.layer, t) - edge_slip_per_shear_stress(asperity_contact_state(in, t), nu);
  };
  const double g0 = g(0.0);
  if (g0 >= 0.0) // the layer cannot hold even at t = 0: immediate gross sliding, F_s = 0
    return assemble(in, 0.0, asperity_contact_state(in, 0.0), 0.0, 0, true);

  // a(t) φ(t) is non-decreasing (creep), between its values at t = 0 and t → ∞, so the first
  // crossing lies in [t_lo, t_hi] with t = η2 (rhs/h − 1/g3) for the two bounding values of rhs.
  const double rhs_0 = edge_slip_per_shear_stress(asperity_contact_state(in, 0.0), nu);
  const double phi_inf = in.material.relaxed_compliance();
  const double rhs_inf = edge_slip_per_shear_stress(contact_state(in, phi_inf, phi_inf), nu);
  auto crossing_time = [&](double rhs) {
    return in.layer.viscosity * (rhs / in.layer.thickness - 1.0 / in.layer.shear_modulus);
  };
  const double t_lo = std::max(0.0, crossing_time(rhs_0) * (1.0 - 1e-12));
  double t_hi = std::max(crossing_time(rhs_inf), 1e-300) * (1.0 + 1e-9);
  double g_hi = g(t_hi);
  for (int k = 0; k < 64 && g_hi < 0.0; ++k) g_hi = g(t_hi *= 2.0); // rounding guard only

  // The first crossing matters (the layer gives way the first time it cannot hold): scan upward
  // from t_lo and bracket the first sign change; geometric steps when the interval spans decades.
  double lo = 0.0, g_lo = g0, hi = t_hi, g_at_hi = g_hi;
  if (t_lo > 0.0) {
    const double g_t_lo = g(t_lo);
    if (g_t_lo < 0.0) lo = t_lo, g_lo = g_t_lo;
  }
  constexpr int points = 8;
  const bool geometric = lo > 0.0 && t_hi > 4.0 * lo;
  const double step = geometric ? std::pow(t_hi / lo, 1.0 / points) : (t_hi - lo) / points;
  double t = lo;
  for (int k = 1; k < points; ++k) {
    t = geometric ? t * step : lo + k * step;
    const double gt = g(t);
    if (gt >= 0.0) {
      hi = t, g_at_hi = gt;
      break;
    }
    lo = t, g_lo = gt;
  }
  const double scale = layer_compliance(in.layer, hi);
  const RootResult root = find_bracketed_root(g, lo, hi, g_lo, g_at_hi, options.relative_tolerance,
                                              options.relative_tolerance * scale, options.max_iterations);
  const double t_max = root.x;
  const double residual = std::abs(root.fx) / layer_compliance(in.layer, t_max);
  StaticFriction r = assemble(in, t_max, asperity_contact_state(in, t_max), residual, root.iterations, false);
  for (double v : {r.t_max, r.static_friction_force, r.static_friction_coefficient, r.limiting_displacement,
                   r.contact_radius, r.peak_pressure})
    require_finite_result("static friction output", v);
  return r;
}

std::vector<PreSlidingPoint> pre_sliding_curve(const AsperityInputs& in, const StaticFriction& result, int n_points) {
  std::vector<PreSlidingPoint> curve;
  if (result.sliding_at_start || n_points < 2) return curve;
  curve.reserve(static_cast<std::size_t>(n_points));
  const double fs = result.static_friction_force;
  for (int i = 0; i < n_points; ++i) {
    const double t = result.t_max * i / (n_points - 1);
    const auto s = asperity_contact_state(in, t);
    const double ft = std::min(in.loading.force(t), fs);
    const double delta = tangential_displacement(s.contact_radius, ft, fs, 2.0 * s.tangential_compliance,
                                                 in.poisson_ratio); // eq. 4.44
    curve.push_back({t, ft, delta, stick_radius(s.contact_radius, ft, fs)});
  }
  return curve;
}

} // namespace friction_law::model
