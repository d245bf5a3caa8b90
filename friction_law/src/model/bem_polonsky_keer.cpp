#include "bem_polonsky_keer.hpp"

#include "friction_law/model/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

namespace friction_law::model::detail {
namespace {

// State of one solve. Step numbers refer to Polonsky & Keer (1999), §3. The passes over the
// arrays are fused (a 1024² solve is limited by memory traffic as much as by its FFTs), so each
// function below is one sweep over the cells.
struct PkState {
  std::vector<double> p, u, g, t, r; // pressure, displacement, gap, direction, K t / E*
  std::vector<unsigned char> active; // p > 0 at the start of the iteration (the set I_c)
  double g_norm_old = 0.0;           // Σ_{I_c} g² of the previous iteration
  bool restart = true;               // δ = 0: steepest descent instead of a conjugate step
  bool u_exact = true;               // u computed by a convolution (not updated incrementally)
  double contact_sum = 0.0;          // Σ_{p>0} (h − u), for the load multiplier
  std::size_t contact_count = 0;
};

// Step 2: under load control the flat height is the multiplier making the mean gap over I_c zero.
double flat_height(const PkProblem& pr, const PkState& s) {
  return pr.load_controlled ? s.contact_sum / static_cast<double>(s.contact_count) : pr.flat_height;
}

// p ← scale·p, then u = K p / E* by convolution, accumulating the sums of flat_height on the way.
void exact_displacement(Compliance& k, const PkProblem& pr, PkState& s, double scale = 1.0) {
  s.contact_sum = 0.0, s.contact_count = 0;
  k.apply([&](std::size_t i) { return s.p[i] *= scale; },
          [&](std::size_t i, double v) {
            s.u[i] = pr.inverse_modulus * v;
            if (s.p[i] > 0.0) s.contact_sum += pr.heights[i] - s.u[i], ++s.contact_count;
          });
  s.u_exact = true;
}

// Sums over I_c of the new gap: Σ g² and Σ g·t with the previous direction t.
struct GapSums {
  double g_norm = 0.0, g_dot_t = 0.0;
};

// Gap, contact set, the sums and the KKT violation (returned, in metres) in one sweep.
double gap_and_residual(const PkProblem& pr, PkState& s, double z, GapSums& sums) {
  double worst = 0.0;
  sums = {};
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    const double g = z - pr.heights[i] + s.u[i];
    s.g[i] = g;
    s.active[i] = s.p[i] > 0.0;
    const double v = s.active[i] ? std::abs(g) : std::max(0.0, -g);
    if (s.active[i]) sums.g_norm += g * g, sums.g_dot_t += g * s.t[i];
    worst = v > worst ? v : worst;
    if (std::isnan(v)) return std::numeric_limits<double>::quiet_NaN();
  }
  return worst;
}

// δ of PK's step 4, with a restart (δ = 0) when the previous direction has lost its conjugacy.
// For a fixed contact set the exact line search leaves Σ g·t_old = 0 on I_c; cells entering or
// leaving I_c break that, and the new direction's descent Σ g·t = Σ g² + δ Σ g·t_old is then
// spoilt by the old one. Restarting when |δ Σ g·t_old| > 0.1 Σ g² (Powell's test, Math. Prog. 12,
// 1977, with t for the old gradient) keeps Σ g·t >= 0.9 Σ g² > 0. PK restart whenever cells
// enter (their step 9); that restarts far more often and, on large maps, loses the conjugacy
// the iteration needs (docs/performance-bem.md).
double conjugate_factor(const PkState& s, const GapSums& g) {
  if (s.restart || s.g_norm_old <= 0.0) return 0.0;
  const double delta = g.g_norm / s.g_norm_old;
  return std::abs(delta * g.g_dot_t) > 0.1 * g.g_norm ? 0.0 : delta;
}

// Steps 3–6: conjugate direction t on I_c (0 elsewhere), r = K t/E*, and the step length. Under
// load control r is taken zero-mean on I_c so the step keeps the load: Σ (r − r̄) t = Σ r t − r̄ Σ t.
// Returns 0 when there is no usable descent on I_c (see the caller).
double direction_and_step(Compliance& k, const PkProblem& pr, PkState& s, const GapSums& g) {
  const double beta = conjugate_factor(s, g);
  s.g_norm_old = g.g_norm;
  s.restart = false;
  double sum_r = 0.0, sum_t = 0.0, sum_gt = 0.0, sum_rt = 0.0;
  std::size_t count = 0;
  k.apply([&](std::size_t i) { return s.t[i] = s.active[i] ? s.g[i] + beta * s.t[i] : 0.0; },
          [&](std::size_t i, double v) {
            const double r = s.r[i] = pr.inverse_modulus * v;
            if (s.active[i]) sum_r += r, sum_t += s.t[i], sum_gt += s.g[i] * s.t[i], sum_rt += r * s.t[i], ++count;
          });
  const double r_mean = pr.load_controlled && count > 0 ? sum_r / static_cast<double>(count) : 0.0;
  const double den = sum_rt - r_mean * sum_t;
  if (!std::isfinite(sum_gt) || !std::isfinite(den)) throw NumericalError("BEM: step length became NaN or infinite");
  // No descent on I_c: the contact cells already touch the flat (t = 0), or under load control I_c
  // is a single cell (nothing moves without changing the load).
  if (sum_gt == 0.0 || !(den > 0.0)) return 0.0;
  return sum_gt / den;
}

// Steps 7–9: move on I_c, project onto p ≥ 0, let penetrating free cells in with p = −τ' g.
// Returns the number of cells whose status changed and adds the new Σ p to `sum`. (The restart
// of step 9 is conjugate_factor's test.)
std::size_t move_pressure(PkState& s, double tau, double overlap_tau, double& sum) {
  std::size_t changed = 0;
  sum = 0.0;
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    if (s.active[i]) {
      s.p[i] -= tau * s.t[i];
      if (s.p[i] < 0.0) s.p[i] = 0.0, ++changed;
    } else if (s.g[i] < 0.0) {
      s.p[i] = -overlap_tau * s.g[i], ++changed;
    }
    sum += s.p[i];
  }
  return changed;
}

// Step 10 (rescale to the load) fused with the update of u: when no cell changed status,
// p_new = scale·(p − τ t) exactly, so u_new = scale·(u − τ r) and the iteration's only
// convolution was K t; otherwise u is recomputed.
void rescale_and_update_displacement(Compliance& k, const PkProblem& pr, PkState& s, double scale, double tau,
                                     bool changed) {
  if (changed) {
    exact_displacement(k, pr, s, scale);
    return;
  }
  s.contact_sum = 0.0, s.contact_count = 0;
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    s.p[i] *= scale;
    s.u[i] = scale * (s.u[i] - tau * s.r[i]);
    if (s.p[i] > 0.0) s.contact_sum += pr.heights[i] - s.u[i], ++s.contact_count;
  }
  s.u_exact = false;
}

// Every contact cell was released and none added (load control): restart from the most
// penetrating cell.
void restart_from_deepest_cell(Compliance& k, const PkProblem& pr, PkState& s) {
  const auto deepest = static_cast<std::size_t>(std::min_element(s.g.begin(), s.g.end()) - s.g.begin());
  std::fill(s.p.begin(), s.p.end(), 0.0);
  s.p[deepest] = pr.pressure_sum;
  s.restart = true;
  exact_displacement(k, pr, s);
}

} // namespace

PkResult solve_polonsky_keer(Compliance& k, const PkProblem& pr, std::vector<double> initial_pressure) {
  const std::size_t n = pr.heights.size();
  const auto [lo, hi] = std::minmax_element(pr.heights.begin(), pr.heights.end());
  const double height_range = *hi - *lo;
  PkState s{std::move(initial_pressure), std::vector<double>(n),      std::vector<double>(n),
            std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<unsigned char>(n, 0)};
  if (pr.load_controlled) {
    double sum = 0.0;
    for (double v : s.p) sum += v;
    for (double& v : s.p) v *= pr.pressure_sum / sum;
  }
  // Overlap step when I_c offers no descent: the pressure that closes a lone cell's gap, E*/K_ii.
  const double self_step = 1.0 / (pr.inverse_modulus * k.self_compliance());
  exact_displacement(k, pr, s);
  int iterations = 0;
  for (;;) {
    const double z = flat_height(pr, s);
    GapSums sums;
    const double residual = gap_and_residual(pr, s, z, sums) / height_range;
    if (std::isnan(residual)) throw NumericalError("BEM: residual became NaN");
    const bool done = residual <= pr.tolerance;
    if (done || iterations >= pr.max_iterations) {
      // Judge convergence on an exact displacement, never on the incremental update.
      if (!s.u_exact) {
        exact_displacement(k, pr, s);
        continue;
      }
      return {std::move(s.p), std::move(s.u), z, iterations, residual, done};
    }
    ++iterations;
    const double tau = direction_and_step(k, pr, s, sums);
    if (tau == 0.0) { // only the overlap step can make progress
      std::fill(s.t.begin(), s.t.end(), 0.0);
      std::fill(s.r.begin(), s.r.end(), 0.0);
    }
    double sum = 0.0;
    const std::size_t changed = move_pressure(s, tau, tau == 0.0 ? self_step : tau, sum);
    s.restart = s.restart || tau == 0.0;
    if (pr.load_controlled && !(sum > 0.0)) {
      restart_from_deepest_cell(k, pr, s);
      continue;
    }
    const double scale = pr.load_controlled ? pr.pressure_sum / sum : 1.0;
    rescale_and_update_displacement(k, pr, s, scale, tau, changed > 0);
  }
}

} // namespace friction_law::model::detail
