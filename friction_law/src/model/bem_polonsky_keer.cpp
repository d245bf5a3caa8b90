#include "bem_polonsky_keer.hpp"

#include "friction_law/model/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

namespace friction_law::model::detail {
namespace {

// State of one solve. Step numbers refer to Polonsky & Keer (1999), §3. The passes over the
// arrays are fused (a 1024² solve is limited by memory traffic as much as by its FFTs), so each
// function below is one sweep over the cells. The contact set I_c of an iteration is p > 0 at its
// start, read from p (no flags are stored): p does not change between the gap pass and the move,
// and the move reads a cell's status before it writes the cell.
struct PkState {
  std::vector<double> p;         // pressure
  std::vector<double>&u, &g, &t; // displacement, gap, direction (PkWorkspace); K t stays in the FFT buffer
  double g_norm_old = 0.0;       // Σ_{I_c} g² of the previous iteration
  bool restart = true;           // δ = 0: steepest descent instead of a conjugate step
  bool u_exact = true;           // u computed by a convolution (not updated incrementally)
  double contact_sum = 0.0;      // Σ_{p>0} (h − u), for the load multiplier
  std::size_t contact_count = 0;
};

// The passes run over pairs of cells as GCC/Clang vector extensions (SSE2 on any x86-64): the
// compiler does not vectorise them itself, since their sums may not be reordered and the contact
// set selects terms. Summed in order with a branch per cell, they took nearly as long as the FFTs
// (docs/performance-bem.md). A block's odd last cell runs as a scalar. Each body is written once
// for T = Pair and T = double.
using Pair = double __attribute__((vector_size(2 * sizeof(double))));

template <class T> [[gnu::always_inline]] inline T load(const double* x) {
  if constexpr (std::is_same_v<T, double>) {
    return *x;
  } else {
    T v;
    std::memcpy(&v, x, sizeof v);
    return v;
  }
}
template <class T> [[gnu::always_inline]] inline void store(double* x, const T& v) { std::memcpy(x, &v, sizeof v); }
template <class T> T splat(double a) {
  if constexpr (std::is_same_v<T, double>)
    return a;
  else
    return T{a, a};
}

// A sum over the cells of a pass: the even and the odd cells of the pairs in two lanes, the odd
// last cells of the blocks apart. A fixed order of additions, so the same result in every build
// and run. Terms of cells outside I_c are selected to +0.0, which leaves a sum unchanged (no sum
// here is −0.0).
struct Sum {
  Pair pair{};
  double last = 0.0;
  template <class T> void add(const T& v) {
    if constexpr (std::is_same_v<T, double>)
      last += v;
    else
      pair += v;
  }
  double total() const { return (pair[0] + pair[1]) + last; }
};

// body(i, T{}) for the pair of cells i, i + 1 (T = Pair) or the single cell i (T = double), over
// cells first … first + count − 1. Inlined (with the body), so that the sums stay in registers.
template <class Body> [[gnu::always_inline]] inline void for_cells(std::size_t first, std::size_t count, Body&& body) {
  std::size_t i = first;
  const std::size_t end = first + count;
  for (; i + 2 <= end; i += 2) body(i, Pair{});
  if (i < end) body(i, 0.0);
}

// Σ_{p>0} (h − u) and the count of those cells, for flat_height.
struct ContactSums {
  Sum gap, count;
  template <class T> void add(const T& p, const T& h, const T& u) {
    const auto in = p > splat<T>(0.0);
    gap.add(in ? h - u : splat<T>(0.0));
    count.add(in ? splat<T>(1.0) : splat<T>(0.0));
  }
  void store(PkState& s) const {
    s.contact_sum = gap.total();
    s.contact_count = static_cast<std::size_t>(count.total());
  }
};

// Step 2: under load control the flat height is the multiplier making the mean gap over I_c zero.
double flat_height(const PkProblem& pr, const PkState& s) {
  return pr.load_controlled ? s.contact_sum / static_cast<double>(s.contact_count) : pr.flat_height;
}

// p ← scale·p, then u = K p / E* by convolution, accumulating the sums of flat_height on the way.
void exact_displacement(Compliance& k, const PkProblem& pr, PkState& s, double scale = 1.0) {
  double* const p = s.p.data();
  double* const u = s.u.data();
  const double* const h = pr.heights.data();
  const double inv = pr.inverse_modulus;
  ContactSums sums;
  k.apply_blocks(
      [&](std::size_t first, std::size_t count, double* buf) {
        for_cells(first, count, [&](std::size_t i, auto tag) {
          using T = decltype(tag);
          const T v = load<T>(p + i) * scale;
          store(p + i, v);
          store(buf + (i - first), v);
        });
      },
      [&](std::size_t first, std::size_t count, const double* buf) {
        for_cells(first, count, [&](std::size_t i, auto tag) {
          using T = decltype(tag);
          const T v = load<T>(buf + (i - first)) * inv;
          store(u + i, v);
          sums.add(load<T>(p + i), load<T>(h + i), v);
        });
      });
  sums.store(s);
  s.u_exact = true;
}

// Sums over I_c of the new gap: Σ g² and Σ g·t with the previous direction t.
struct GapSums {
  double g_norm = 0.0, g_dot_t = 0.0;
};

// Gap and the sums in one sweep; returns the KKT violation (in metres), NaN if a gap on I_c is NaN
// (then Σ g² is NaN).
double gap_and_residual(const PkProblem& pr, PkState& s, double z, GapSums& sums) {
  const double* const p = s.p.data();
  const double* const u = s.u.data();
  const double* const t = s.t.data();
  double* const gap = s.g.data();
  const double* const h = pr.heights.data();
  Sum g_norm, g_dot_t;
  Pair worst_pair{};
  double worst_last = 0.0;
  for_cells(0, s.p.size(), [&](std::size_t i, auto tag) {
    using T = decltype(tag);
    const T zero = splat<T>(0.0);
    const T g = splat<T>(z) - load<T>(h + i) + load<T>(u + i);
    store(gap + i, g);
    const auto in = load<T>(p + i) > zero;
    // |g| = max(−g, g) on I_c (the gap must close), the penetration max(−g, 0) elsewhere. Written
    // as a > b ? a : b, which is one max instruction.
    const T neg = -g, own = in ? g : zero;
    const T v = neg > own ? neg : own;
    g_norm.add(in ? g * g : zero);
    g_dot_t.add(in ? g * load<T>(t + i) : zero);
    if constexpr (std::is_same_v<T, double>)
      worst_last = v > worst_last ? v : worst_last;
    else
      worst_pair = v > worst_pair ? v : worst_pair;
  });
  sums = {g_norm.total(), g_dot_t.total()};
  if (std::isnan(sums.g_norm)) return std::numeric_limits<double>::quiet_NaN();
  return std::max(std::max(worst_pair[0], worst_pair[1]), worst_last);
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

// Steps 3–6: conjugate direction t on I_c (0 elsewhere), r = K t/E* (left in the FFT buffer, for
// rescale_and_update_displacement), and the step length. Under load control r is taken zero-mean
// on I_c so the step keeps the load: Σ (r − r̄) t = Σ r t − r̄ Σ t. Returns 0 when there is no
// usable descent on I_c (see the caller).
double direction_and_step(Compliance& k, const PkProblem& pr, PkState& s, const GapSums& g) {
  const double beta = conjugate_factor(s, g);
  s.g_norm_old = g.g_norm;
  s.restart = false;
  const double* const p = s.p.data();
  const double* const gap = s.g.data();
  double* const t = s.t.data();
  const double inv = pr.inverse_modulus;
  Sum sum_r, sum_t, sum_gt, sum_rt, count;
  k.apply_blocks(
      [&](std::size_t first, std::size_t n, double* buf) {
        for_cells(first, n, [&](std::size_t i, auto tag) {
          using T = decltype(tag);
          const T zero = splat<T>(0.0);
          const T ti = load<T>(p + i) > zero ? load<T>(gap + i) + beta * load<T>(t + i) : zero;
          store(t + i, ti);
          store(buf + (i - first), ti);
        });
      },
      [&](std::size_t first, std::size_t n, const double* buf) {
        for_cells(first, n, [&](std::size_t i, auto tag) {
          using T = decltype(tag);
          const T zero = splat<T>(0.0);
          const T ri = load<T>(buf + (i - first)) * inv, ti = load<T>(t + i);
          const auto in = load<T>(p + i) > zero;
          sum_r.add(in ? ri : zero);
          sum_t.add(in ? ti : zero);
          sum_gt.add(in ? load<T>(gap + i) * ti : zero);
          sum_rt.add(in ? ri * ti : zero);
          count.add(in ? splat<T>(1.0) : zero);
        });
      });
  const double cells = count.total();
  const double r_mean = pr.load_controlled && cells > 0.0 ? sum_r.total() / cells : 0.0;
  const double gt = sum_gt.total(), den = sum_rt.total() - r_mean * sum_t.total();
  if (!std::isfinite(gt) || !std::isfinite(den)) throw NumericalError("BEM: step length became NaN or infinite");
  // No descent on I_c: the contact cells already touch the flat (t = 0), or under load control I_c
  // is a single cell (nothing moves without changing the load).
  if (gt == 0.0 || !(den > 0.0)) return 0.0;
  return gt / den;
}

// Steps 7–9: move on I_c, project onto p ≥ 0, let penetrating free cells in with p = −τ' g.
// Returns whether a cell's status changed and sets `sum` to the new Σ p. (The restart
// of step 9 is conjugate_factor's test.)
bool move_pressure(PkState& s, double tau, double overlap_tau, double& sum) {
  double* const p = s.p.data();
  const double* const t = s.t.data();
  const double* const gap = s.g.data();
  Sum total;
  using Mask = decltype(Pair{} > Pair{});
  Mask changed_pair{};
  bool changed_last = false;
  for_cells(0, s.p.size(), [&](std::size_t i, auto tag) {
    using T = decltype(tag);
    const T zero = splat<T>(0.0);
    const T pi = load<T>(p + i), gi = load<T>(gap + i);
    const T moved = pi - tau * load<T>(t + i);
    const auto in = pi > zero, leaves = zero > moved, enters = gi < zero;
    const T kept = leaves ? zero : moved; // max(0, moved), NaN kept
    const T next = in ? kept : (enters ? -overlap_tau * gi : pi);
    store(p + i, next);
    if constexpr (std::is_same_v<T, double>)
      changed_last = changed_last || (in ? leaves : enters);
    else
      changed_pair |= in ? leaves : enters;
    total.add(next);
  });
  sum = total.total();
  return changed_last || changed_pair[0] != 0 || changed_pair[1] != 0;
}

// Step 10 (rescale to the load) fused with the update of u: when no cell changed status,
// p_new = scale·(p − τ t) exactly, so u_new = scale·(u − τ r) (r = K t/E* from the FFT buffer)
// and the iteration's only convolution was K t; otherwise u is recomputed.
void rescale_and_update_displacement(Compliance& k, const PkProblem& pr, PkState& s, double scale, double tau,
                                     bool changed) {
  if (changed) {
    exact_displacement(k, pr, s, scale);
    return;
  }
  double* const p = s.p.data();
  double* const u = s.u.data();
  const double* const h = pr.heights.data();
  const double inv = pr.inverse_modulus;
  ContactSums sums;
  k.buffer_blocks([&](std::size_t first, std::size_t count, const double* buf) {
    for_cells(first, count, [&](std::size_t i, auto tag) {
      using T = decltype(tag);
      const T pi = load<T>(p + i) * scale;
      const T ui = scale * (load<T>(u + i) - tau * (load<T>(buf + (i - first)) * inv));
      store(p + i, pi);
      store(u + i, ui);
      sums.add(pi, load<T>(h + i), ui);
    });
  });
  sums.store(s);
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

PkResult solve_polonsky_keer(Compliance& k, const PkProblem& pr, std::vector<double> initial_pressure,
                             PkWorkspace& work) {
  const std::size_t n = pr.heights.size();
  const auto [lo, hi] = std::minmax_element(pr.heights.begin(), pr.heights.end());
  const double height_range = *hi - *lo;
  // u and g are written before they are read; t enters the first direction as 0·t.
  work.u.resize(n);
  work.g.resize(n);
  work.t.assign(n, 0.0);
  PkState s{std::move(initial_pressure), work.u, work.g, work.t};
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
      return {std::move(s.p), s.u, z, iterations, residual, done};
    }
    ++iterations;
    const double tau = direction_and_step(k, pr, s, sums);
    if (tau == 0.0) { // only the overlap step can make progress
      std::fill(s.t.begin(), s.t.end(), 0.0);
      k.buffer_blocks([](std::size_t, std::size_t count, double* buf) { std::fill(buf, buf + count, 0.0); });
    }
    double sum = 0.0;
    const bool changed = move_pressure(s, tau, tau == 0.0 ? self_step : tau, sum);
    s.restart = s.restart || tau == 0.0;
    if (pr.load_controlled && !(sum > 0.0)) {
      restart_from_deepest_cell(k, pr, s);
      continue;
    }
    const double scale = pr.load_controlled ? pr.pressure_sum / sum : 1.0;
    rescale_and_update_displacement(k, pr, s, scale, tau, changed);
  }
}

} // namespace friction_law::model::detail
