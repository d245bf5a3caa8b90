// Stick/slip return mapping with the limiting displacement (docs/theory/stick-slip.md).
//
// The stick test and the slip direction are computed from the spring stretch u = gamma_e + Delta gamma,
// never from the trial traction k_t u: the two are parallel (k_t >= 0), and working with u keeps
// k_t = 0 (tau_s = 0 as p -> 0) and huge k_t u (overflow) out of every division.
#include "friction_law/runtime/stick_slip.hpp"

#include <cmath>

namespace friction_law::runtime {
namespace {

using Vec = std::array<double, 2>;

// The spring at pressure p: stiffness, slip threshold and traction limit, with their p-derivatives.
struct Spring {
  double k;           // k_t = tau_s/delta [Pa/m]
  double dk_dp;       // d k_t/d p [1/m]
  double slip_limit;  // stretch at which the spring slides: r * delta [m], > 0
  double tau_lim;     // r * tau_s [Pa]
  double dtau_lim_dp; // r * d tau_s/d p [-]
};

bool finite(double x) noexcept { return std::isfinite(x); }

bool valid_settings(const StickSlipSettings& s) noexcept {
  // Written so that NaN fails every comparison.
  return s.dynamic_ratio > 0.0 && s.dynamic_ratio <= 1.0 && s.delta_min > 0.0 && finite(s.delta_min);
}

bool valid_state(int n, const SlipState& s) noexcept {
  for (int i = 0; i < n; ++i)
    if (!finite(s.elastic_slip[i])) return false;
  return s.accumulated_slip >= 0.0 && finite(s.accumulated_slip) && s.dissipation >= 0.0 && finite(s.dissipation);
}

bool valid_law(const LawPoint& l) noexcept {
  return l.tau_s >= 0.0 && finite(l.tau_s) && finite(l.dtau_dp) && l.delta_l >= 0.0 && finite(l.delta_l) &&
         finite(l.ddelta_dp);
}

bool is_open(const StickSlipInput& in) noexcept { return in.open || in.pressure <= 0.0; }

// The law point is checked only for a closed contact: an open one never reads it.
bool valid_input(int n, const StickSlipInput& in) noexcept {
  if (!finite(in.pressure)) return false;
  for (int i = 0; i < n; ++i)
    if (!finite(in.slip_increment[i])) return false;
  return is_open(in) || valid_law(in.law);
}

// delta is floored at delta_min (rigid-plastic limit with a finite stiffness); on the floor it no
// longer depends on p. The quotient rule gives dk/dp = (tau_s' - k delta')/delta.
Spring spring_at(const LawPoint& law, bool sliding, const StickSlipSettings& s) noexcept {
  const bool floored = !(law.delta_l > s.delta_min);
  const double delta = floored ? s.delta_min : law.delta_l;
  const double ddelta_dp = floored ? 0.0 : law.ddelta_dp;
  const double k = law.tau_s / delta;
  const double r = sliding ? s.dynamic_ratio : 1.0;
  return {k, (law.dtau_dp - k * ddelta_dp) / delta, r * delta, r * law.tau_s, r * law.dtau_dp};
}

// |u| without spurious overflow or underflow: the plain formula inside a safe range, hypot outside
// (rare). The range is tested on the root: tested on the square, GCC 12 called libm's sqrt
// instead of inlining the instruction.
double length(int n, const Vec& u) noexcept {
  if (n == 1) return std::fabs(u[0]);
  const double len = std::sqrt(u[0] * u[0] + u[1] * u[1]);
  return len > 1e-145 && len < 1e145 ? len : std::hypot(u[0], u[1]);
}

// The three results below are built member by member in one aggregate initialisation: a result
// first value-initialised and then filled made GCC 12 clear its 144 bytes with `rep stos`, whose
// start-up took a quarter of the update.

// Opening releases the spring: zero traction, zero elastic slip, history sums kept.
StickSlipResult open_result(const SlipState& start) noexcept {
  return {{}, {}, {}, {}, 0.0, 0.0, SlipState{{}, start.accumulated_slip, start.dissipation, false}, Branch::open};
}

// |tau| <= tau_lim on the stick branch: k u_len <= k slip_limit = tau_lim holds in exact arithmetic,
// but a subnormal k (tau_s -> 0) keeps few significant bits and k u can exceed tau_lim by 1e-7
// relative. The traction is then scaled back onto the limit (to within rounding in 2D).
void limit_stick_traction(int n, double tau_lim, Vec& traction) noexcept {
  const double magnitude = length(n, traction);
  if (!(magnitude > tau_lim)) return;
  if (n == 1) {
    traction[0] = std::copysign(tau_lim, traction[0]);
    return;
  }
  const double scale = tau_lim / magnitude;
  for (int i = 0; i < n; ++i) traction[i] *= scale;
}

StickSlipResult stick_result(int n, const Spring& sp, const Vec& u, const SlipState& start) noexcept {
  Vec traction{}, dtau_dp{}, elastic{};
  std::array<double, 4> dtau_dgamma{};
  for (int i = 0; i < n; ++i) {
    traction[i] = sp.k * u[i];
    dtau_dgamma[i * 2 + i] = sp.k;
    dtau_dp[i] = sp.dk_dp * u[i];
    elastic[i] = u[i];
  }
  limit_stick_traction(n, sp.tau_lim, traction);
  return {traction,
          dtau_dgamma,
          dtau_dp,
          {},
          0.0,
          sp.tau_lim,
          SlipState{elastic, start.accumulated_slip, start.dissipation, false},
          Branch::stick};
}

// Radial return: tau = tau_lim n, n = u/|u|; the spring stays stretched to the slip limit along n and
// the rest of u is plastic slip. d tau/d Delta gamma = tau_lim/|u| (I - n n) (zero in 1D).
StickSlipResult slip_result(int n, const Spring& sp, const Vec& u, double u_len, const SlipState& start) noexcept {
  const double slip = u_len - sp.slip_limit; // > 0 on this branch
  const double scale = sp.tau_lim / u_len;
  Vec dir{};
  for (int i = 0; i < n; ++i) dir[i] = u[i] / u_len;
  Vec traction{}, dtau_dp{}, plastic{}, elastic{};
  std::array<double, 4> dtau_dgamma{};
  for (int i = 0; i < n; ++i) {
    traction[i] = sp.tau_lim * dir[i];
    for (int j = 0; j < n; ++j) dtau_dgamma[i * 2 + j] = scale * ((i == j ? 1.0 : 0.0) - dir[i] * dir[j]);
    dtau_dp[i] = sp.dtau_lim_dp * dir[i];
    plastic[i] = slip * dir[i];
    elastic[i] = sp.slip_limit * dir[i];
  }
  const double dissipated = sp.tau_lim * slip;
  return {traction,
          dtau_dgamma,
          dtau_dp,
          plastic,
          dissipated,
          sp.tau_lim,
          SlipState{elastic, start.accumulated_slip + slip, start.dissipation + dissipated, true},
          Branch::slip};
}

// The result of a closed contact: the spring, the stretch and the branch.
StickSlipResult closed_result(int n, const StickSlipInput& in, const SlipState& start,
                              const StickSlipSettings& settings) noexcept {
  const Spring sp = spring_at(in.law, start.sliding, settings);
  Vec u{};
  for (int i = 0; i < n; ++i) u[i] = start.elastic_slip[i] + in.slip_increment[i];
  const double u_len = length(n, u);
  return u_len <= sp.slip_limit ? stick_result(n, sp, u, start) : slip_result(n, sp, u, u_len, start);
}

// out = r field by field. A struct copy loads the flag bytes (sliding, branch) and their neighbour
// as one 16-byte word right after they were stored one by one, and waits for those stores to
// drain (a store-forwarding stall).
void copy_result(const StickSlipResult& r, StickSlipResult& out) noexcept {
  out.traction = r.traction;
  out.dtau_dgamma = r.dtau_dgamma;
  out.dtau_dp = r.dtau_dp;
  out.plastic_slip = r.plastic_slip;
  out.dissipation_increment = r.dissipation_increment;
  out.traction_limit = r.traction_limit;
  out.state.elastic_slip = r.state.elastic_slip;
  out.state.accumulated_slip = r.state.accumulated_slip;
  out.state.dissipation = r.state.dissipation;
  out.state.sliding = r.state.sliding;
  out.branch = r.branch;
}

bool all_finite(const StickSlipResult& r) noexcept {
  double sum = r.dissipation_increment + r.state.accumulated_slip + r.state.dissipation;
  for (int i = 0; i < 2; ++i) sum += r.traction[i] + r.dtau_dp[i] + r.plastic_slip[i] + r.state.elastic_slip[i];
  for (double d : r.dtau_dgamma) sum += d;
  // A sum of finite values can overflow only to inf, which is reported too: that result is unusable.
  return finite(sum);
}

} // namespace

const char* update_status_name(UpdateStatus s) noexcept {
  switch (s) {
  case UpdateStatus::ok: return "ok";
  case UpdateStatus::invalid_input: return "invalid_input";
  case UpdateStatus::numerical_error: return "numerical_error";
  case UpdateStatus::size_mismatch: return "size_mismatch";
  }
  return "unknown";
}

const char* branch_name(Branch b) noexcept {
  switch (b) {
  case Branch::stick: return "stick";
  case Branch::slip: return "slip";
  case Branch::open: return "open";
  }
  return "unknown";
}

UpdateStatus update_stick_slip(int n, const StickSlipInput& in, const SlipState& start, StickSlipResult& out,
                               const StickSlipSettings& settings) noexcept {
  if ((n != 1 && n != 2) || !valid_settings(settings) || !valid_state(n, start) || !valid_input(n, in))
    return UpdateStatus::invalid_input;
  // Built aside so that a failure leaves `out` untouched.
  const StickSlipResult r = is_open(in) ? open_result(start) : closed_result(n, in, start, settings);
  if (!all_finite(r)) return UpdateStatus::numerical_error;
  copy_result(r, out);
  return UpdateStatus::ok;
}

UpdateStatus update_stick_slip(int n, std::span<const StickSlipInput> in, std::span<const SlipState> start,
                               std::span<StickSlipResult> out, std::span<UpdateStatus> status,
                               const StickSlipSettings& settings) noexcept {
  const std::size_t count = in.size();
  if (start.size() != count || out.size() != count || status.size() != count) return UpdateStatus::size_mismatch;
  UpdateStatus first = UpdateStatus::ok;
  for (std::size_t i = 0; i < count; ++i) {
    status[i] = update_stick_slip(n, in[i], start[i], out[i], settings);
    if (first == UpdateStatus::ok) first = status[i];
  }
  return first;
}

} // namespace friction_law::runtime
