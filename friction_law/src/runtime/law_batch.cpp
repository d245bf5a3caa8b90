// The batch path of Law (law.hpp): points in blocks of structure-of-arrays, the per-pair work
// (box and policy of R_a and E, ln R_a, ln E, the table slice along p_n) done once per block, and
// every per-point step a branch-free loop that GCC vectorises with exp_log.hpp's exp and log.
//
// Each kernel is compiled three times (target_clones: AVX-512, AVX2, the x86-64 baseline with SSE2)
// and the loader picks the widest one the CPU has, so the shipped library runs on any x86-64.
// This file is compiled with -fno-trapping-math (the loops may compute both sides of a select)
// and -ffp-contract=off (no fused multiply-add: every clone rounds the same operations, so the
// results do not depend on the CPU). The arithmetic follows Law::evaluate_with and the forms'
// at_surface operation by operation; only exp and log differ from the scalar path's libm.
#include "friction_law/runtime/exp_log.hpp"
#include "friction_law/runtime/law.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#define FRICTION_LAW_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))

namespace friction_law::runtime {
namespace {

constexpr std::size_t block = batch_block_size;
constexpr double big = std::numeric_limits<double>::max();
template <class T> using Lanes = BatchBlock::Lanes<T>;

// Where and how each point is evaluated (Law::target, per point). Status and in_range are held as
// doubles (the Status value, 0 or 1) so that every loop works on one element width.
struct Targets {
  Lanes<double> p; // pressure the form is evaluated at
  Lanes<double> status;
  Lanes<double> in_range;
};

constexpr double code(Status s) noexcept { return static_cast<double>(static_cast<int>(s)); }

// The box and the policy as numbers: a valid point outside the box is moved into [lo, hi] on each
// axis (the box for clamp; p_n >= p_r only for extrapolate; nowhere for error) and gets `outside`.
struct Rule {
  ValidityBox box;
  Interval p, r, e;
  double outside;
};

Rule rule_of(const ValidityBox& box, OutOfRangePolicy policy, double p_reg) noexcept {
  const Interval all{-big, big};
  switch (policy) {
  case OutOfRangePolicy::clamp: return {box, box.p_n, box.R_a, box.E, code(Status::clamped)};
  case OutOfRangePolicy::extrapolate: return {box, {p_reg, big}, all, all, code(Status::extrapolated)};
  case OutOfRangePolicy::error: break;
  }
  return {box, all, all, all, code(Status::out_of_range)};
}

// min(max(x, lo), hi) equals std::clamp(x, lo, hi) for every non-NaN x (and gives the same bits).
inline double clamp_into(double x, const Interval& i) noexcept { return std::min(std::max(x, i.min), i.max); }

inline bool in(double x, const Interval& i) noexcept { return (x >= i.min) & (x <= i.max); }

// Law::target for the pressures, given whether the block's R_a and E lie in the box and are valid.
FRICTION_LAW_CLONES void target_pressures(const double* __restrict p_n, std::size_t n, const Rule& rule, bool re_in_box,
                                          bool re_valid, Targets& __restrict t) noexcept {
  const double lo = rule.box.p_n.min, hi = rule.box.p_n.max;
  const double valid_status = re_valid ? rule.outside : code(Status::invalid_input);
  const double inside_status = re_in_box ? code(Status::ok) : valid_status; // p_n in the box is valid
  const double re_inside = re_in_box ? 1.0 : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double p = p_n[i];
    const bool p_inside = (p >= lo) & (p <= hi);
    const bool p_valid = (p >= 0.0) & (p <= big);
    const double outside = p_valid ? valid_status : code(Status::invalid_input);
    t.status[i] = p_inside ? inside_status : outside;
    t.in_range[i] = p_inside ? re_inside : 0.0;
    t.p[i] = clamp_into(p, rule.p);
  }
}

// Law::evaluate_with after the form: the p_n-moved case, the failures and the finiteness check.
// v holds the form's values (tau_s, mu_s, dmu_dp, delta_l, ddelta_dp) at t.p in the output arrays.
FRICTION_LAW_CLONES void finish(const double* __restrict p_n, std::size_t n, const Targets& __restrict t,
                                BatchBlock& __restrict v, Lanes<double>& __restrict status) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const double p = p_n[i], mu = v.mu_s[i];
    const bool moved = t.p[i] != p;
    const double tau = moved ? mu * p : v.tau_s[i];
    const double dtau = moved ? mu : mu + p * v.dmu_dp[i];
    const double dmu = moved ? 0.0 : v.dmu_dp[i];
    const double ddelta = moved ? 0.0 : v.ddelta_dp[i];
    const double delta = v.delta_l[i];
    const double s = t.status[i];
    const bool failed = (s == code(Status::out_of_range)) | (s == code(Status::invalid_input));
    const double sum = ((mu + tau) + (delta + dmu)) + (dtau + ddelta);
    const bool overflow = !failed & !(std::abs(sum) <= big);
    const bool zero = failed | overflow;
    v.mu_s[i] = zero ? 0.0 : mu;
    v.tau_s[i] = zero ? 0.0 : tau;
    v.delta_l[i] = zero ? 0.0 : delta;
    v.dmu_dp[i] = zero ? 0.0 : dmu;
    v.dtau_dp[i] = zero ? 0.0 : dtau;
    v.ddelta_dp[i] = zero ? 0.0 : ddelta;
    status[i] = overflow ? code(Status::numerical_error) : s;
  }
}

// The statuses and in_range flags into the block's small types (a separate loop: it packs).
void store_flags(std::size_t n, const Lanes<double>& status, const Targets& t, BatchBlock& v) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    v.status[i] = static_cast<Status>(static_cast<int>(status[i]));
    v.in_range[i] = t.in_range[i] != 0.0;
  }
}

// CoulombLaw::at_surface.
FRICTION_LAW_CLONES void coulomb_values(const CoulombLaw& f, std::size_t n, const Targets& __restrict t,
                                        BatchBlock& __restrict v) noexcept {
  const double mu = f.mu_s(), delta = f.delta_l();
  for (std::size_t i = 0; i < n; ++i) {
    v.tau_s[i] = mu * t.p[i];
    v.mu_s[i] = mu;
    v.dmu_dp[i] = 0.0;
    v.delta_l[i] = delta;
    v.ddelta_dp[i] = 0.0;
  }
}

// PowerLaw::at_surface with the surface terms in f: one log and one or two exp per point.
FRICTION_LAW_CLONES void power_law_values(const PowerLaw::PressureForm& f, std::size_t n, const Targets& __restrict t,
                                          BatchBlock& __restrict v) noexcept {
  const PowerLaw::Exponential ta = f.tau, de = f.delta;
  const bool has_delta = de.y_ref > 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double p = t.p[i];
    const double lp = exp_log::log(p * f.inv_p_ref);
    const double inv_p = 1.0 / p;
    const double tau = ta.y_ref * exp_log::exp(ta.a * lp + ta.surface);
    const double mu = tau * inv_p;
    const double delta = has_delta ? de.y_ref * exp_log::exp(de.a * lp + de.surface) : 0.0;
    v.tau_s[i] = tau;
    v.mu_s[i] = mu;
    v.dmu_dp[i] = (ta.a - 1.0) * mu * inv_p;
    v.delta_l[i] = delta;
    v.ddelta_dp[i] = has_delta ? de.a * delta * inv_p : 0.0;
  }
}

// TableLaw::at_surface on a slice: one log, one lerp and one or two exp per point.
FRICTION_LAW_CLONES void table_values(const TableLaw::PressureSlice& s, std::size_t n, const Targets& __restrict t,
                                      BatchBlock& __restrict v) noexcept {
  // The slice's loads are gathers, which GCC vectorises only when it knows that no store can hit
  // them: restrict-qualified pointers, and the two flags folded into numbers. On a degenerate axis
  // inv_step = 0 puts every point in cell 0 at u = 0; without delta_l its logarithms are 0.
  const double* __restrict ln_tau = s.ln_tau.data();
  const double* __restrict ln_delta = s.ln_delta.data();
  const double* __restrict p_at = t.p.data();
  double* __restrict tau_out = v.tau_s.data();
  double* __restrict mu_out = v.mu_s.data();
  double* __restrict dmu_out = v.dmu_dp.data();
  double* __restrict delta_out = v.delta_l.data();
  double* __restrict ddelta_out = v.ddelta_dp.data();
  const double ln_first = s.ln_first, inv_step = s.degenerate ? 0.0 : s.inv_step, last_cell = s.last_cell;
  const double with_delta = s.has_delta ? 1.0 : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double p = p_at[i];
    // TableLaw::LogAxis::locate, with the clamp written so that a NaN (a failed point) gives cell 0.
    const double x = (exp_log::log(p) - ln_first) * inv_step;
    const int cell = static_cast<int>(std::min(last_cell, std::max(0.0, x)));
    const double u = x - static_cast<double>(cell);
    const double t0 = ln_tau[cell], t1 = ln_tau[cell + 1];
    const double d0 = ln_delta[cell], d1 = ln_delta[cell + 1];
    const double g_tau = (t1 - t0) * inv_step, g_delta = (d1 - d0) * inv_step;
    const double inv_p = 1.0 / p;
    const double tau = exp_log::exp(t0 + u * (t1 - t0)), mu = tau * inv_p;
    const double delta = with_delta * exp_log::exp(d0 + u * (d1 - d0));
    tau_out[i] = tau;
    mu_out[i] = mu;
    dmu_out[i] = (g_tau - 1.0) * mu * inv_p;
    delta_out[i] = delta;
    ddelta_out[i] = g_delta * delta * inv_p;
  }
}

} // namespace

void BatchBlock::record(std::size_t n, EvaluationCounters& counters) const noexcept {
  // Summed as counts over the block (a loop GCC vectorises), not point by point.
  std::uint64_t clamped = 0, extrapolated = 0, errors = 0;
  for (std::size_t i = 0; i < n; ++i) {
    clamped += status[i] == Status::clamped;
    extrapolated += status[i] == Status::extrapolated;
    errors += !has_values(status[i]);
  }
  counters.evaluations += n;
  counters.clamped += clamped;
  counters.extrapolated += extrapolated;
  counters.errors += errors;
}

// Point by point through the scalar path (bit for bit).
void Law::scalar_block(const double* p_n, const double* R_a, std::size_t R_a_step, const double* E, std::size_t E_step,
                       std::size_t n, OutOfRangePolicy policy, BatchBlock& out) const noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    Evaluation e;
    evaluate_into(p_n[i], R_a[i * R_a_step], E[i * E_step], policy, e);
    out.mu_s[i] = e.mu_s;
    out.tau_s[i] = e.tau_s;
    out.delta_l[i] = e.delta_l;
    out.dmu_dp[i] = e.dmu_dp;
    out.dtau_dp[i] = e.dtau_dp;
    out.ddelta_dp[i] = e.ddelta_dp;
    out.status[i] = e.status;
    out.in_range[i] = e.in_range;
  }
}

void Law::evaluate_block(const double* p_n, const double* R_a, std::size_t R_a_step, const double* E,
                         std::size_t E_step, std::size_t n, OutOfRangePolicy policy, BatchBlock& out) const noexcept {
  n = std::min(n, block);
  // Per-point R_a and E: the scalar path (a contact pair shares them; see law.hpp).
  if (R_a_step != 0 || E_step != 0) return scalar_block(p_n, R_a, R_a_step, E, E_step, n, policy, out);
  const double r = R_a[0], e = E[0];
  const Rule rule = rule_of(header_.box, policy, p_reg_);
  const bool re_valid = r > 0.0 && r <= big && e > 0.0 && e <= big;
  const bool re_in_box = in(r, header_.box.R_a) && in(e, header_.box.E);
  // The R_a and E where the form is evaluated (clamped or not, as Law::target). An invalid pair
  // makes every point invalid; the values then computed at the box's corner are discarded.
  const double r_at = re_valid ? clamp_into(r, rule.r) : header_.box.R_a.min;
  const double e_at = re_valid ? clamp_into(e, rule.e) : header_.box.E.min;
  TableLaw::PressureSlice slice;
  const auto* table = std::get_if<TableLaw>(&form_);
  // A table without log-spaced p_n nodes: the scalar path.
  if (table != nullptr && !table->pressure_slice(table->surface(r_at, e_at), slice))
    return scalar_block(p_n, R_a, 0, E, 0, n, policy, out);
  Targets t;
  target_pressures(p_n, n, rule, re_in_box, re_valid, t);
  if (const auto* c = std::get_if<CoulombLaw>(&form_))
    coulomb_values(*c, n, t, out);
  else if (const auto* pl = std::get_if<PowerLaw>(&form_))
    power_law_values(pl->pressure_form(pl->surface(r_at, e_at)), n, t, out);
  else
    table_values(slice, n, t, out);
  Lanes<double> status;
  finish(p_n, n, t, out, status);
  store_flags(n, status, t, out);
}

std::size_t Law::evaluate_batch(std::span<const double> p_n, std::span<const double> R_a, std::span<const double> E,
                                std::span<Evaluation> out, OutOfRangePolicy policy,
                                EvaluationCounters* counters) const {
  const std::size_t n = p_n.size();
  const auto fits = [n](std::size_t m) { return m == 1 || m == n; };
  if (out.size() != n || !fits(R_a.size()) || !fits(E.size()))
    throw std::invalid_argument("evaluate_batch: out must have p_n.size() entries and R_a, E 1 or p_n.size()");
  const std::size_t sr = R_a.size() == 1 ? 0 : 1, se = E.size() == 1 ? 0 : 1;
  EvaluationCounters counted;
  if (sr != 0 || se != 0) {
    // Per-point R_a or E: the scalar path straight into out (no block to stage through).
    for (std::size_t i = 0; i < n; ++i) {
      evaluate_into(p_n[i], R_a[i * sr], E[i * se], policy, out[i]);
      counted.record(out[i].status);
    }
    if (counters) *counters += counted;
    return counted.errors;
  }
  BatchBlock b;
  for (std::size_t i0 = 0; i0 < n; i0 += block) {
    const std::size_t m = std::min(block, n - i0);
    evaluate_block(p_n.data() + i0, R_a.data() + i0 * sr, sr, E.data() + i0 * se, se, m, policy, b);
    for (std::size_t i = 0; i < m; ++i) b.copy_to(i, out[i0 + i]);
    b.record(m, counted);
  }
  if (counters) *counters += counted;
  return counted.errors;
}

} // namespace friction_law::runtime
