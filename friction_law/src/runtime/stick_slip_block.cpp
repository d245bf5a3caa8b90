// The stick/slip update over a block of points (stick_slip_block.hpp): stick_slip.cpp's arithmetic
// operation by operation, with both branches computed and selected, so that GCC vectorises the
// loops and every point they keep equals the scalar update bit for bit.
//
// Compiled like law_batch.cpp: three target clones (AVX-512, AVX2, the x86-64 baseline) picked at
// load time, -fno-trapping-math (both sides of a select are computed, the discarded side may divide
// by zero), -ffp-contract=off (no fused multiply-add, which the scalar path never uses on x86-64
// either) and -fno-math-errno (sqrt becomes one instruction; its argument is a sum of squares).
#include "friction_law/runtime/stick_slip_block.hpp"

#include <cmath>
#include <limits>

#define FRICTION_LAW_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))

namespace friction_law::runtime {
namespace {

constexpr double big = std::numeric_limits<double>::max();

// std::isfinite as a comparison (NaN fails it), which vectorises.
inline bool finite(double x) noexcept { return std::abs(x) <= big; }

// Whether stick_slip.cpp's length() of (a, b) takes the plain formula, which it does inside
// (1e-145, 1e145), and at a = b = 0 (hypot gives the same 0); elsewhere the point goes to the
// scalar path. |a| + |b| lies in [len, sqrt(2) len]: inside [1e-144, 1e144] it puts len inside the
// plain range. The tiny sums are those with x = 1e144 (|a| + |b|) in (0, 1), where x (1 - x) > 0:
// tested so, without a '|' beside the zero test, which GCC 12 does not vectorise here.
inline bool plain_length(double a, double b) noexcept {
  const double s = std::abs(a) + std::abs(b), x = s * 1e144;
  return (s <= 1e144) & (x * (1.0 - x) <= 0.0);
}

// spring_at of stick_slip.cpp for every point, and whether its inputs are valid (valid_state,
// valid_input; components beyond NFDIR are 0 in the lanes): a loop of its own, as GCC 12
// if-converts neither loop when they are one.
struct Springs {
  template <class T> using Lanes = std::array<T, stick_slip_block_size>;
  Lanes<double> k, dk_dp, slip_limit, tau_lim, dtau_lim_dp, valid;
};

inline __attribute__((always_inline)) void springs_of(std::size_t n, const StickSlipSettings& settings,
                                                      const StickSlipBlockInput& __restrict in,
                                                      Springs& __restrict sp) noexcept {
  const double ratio = settings.dynamic_ratio, delta_min = settings.delta_min;
  for (std::size_t i = 0; i < n; ++i) {
    const double tau_s = in.tau_s[i], dtau_dp = in.dtau_dp[i], delta_l = in.delta_l[i], ddelta_dp = in.ddelta_dp[i];
    const double p = in.pressure[i];
    const bool open = (in.open[i] != 0.0) | (p <= 0.0);
    const bool law_valid =
        (tau_s >= 0.0) & finite(tau_s) & finite(dtau_dp) & (delta_l >= 0.0) & finite(delta_l) & finite(ddelta_dp);
    const bool valid = finite(in.elastic0[i]) & finite(in.elastic1[i]) & (in.accumulated[i] >= 0.0) &
                       finite(in.accumulated[i]) & (in.dissipation[i] >= 0.0) & finite(in.dissipation[i]) & finite(p) &
                       finite(in.increment0[i]) & finite(in.increment1[i]) & (open | law_valid);
    const bool floored = !(delta_l > delta_min);
    const double delta = floored ? delta_min : delta_l;
    const double ddelta = floored ? 0.0 : ddelta_dp;
    const double k = tau_s / delta;
    const double r = in.sliding[i] != 0.0 ? ratio : 1.0;
    sp.k[i] = k;
    sp.dk_dp[i] = (dtau_dp - k * ddelta) / delta;
    sp.slip_limit[i] = r * delta;
    sp.tau_lim[i] = r * tau_s;
    sp.dtau_lim_dp[i] = r * dtau_dp;
    sp.valid[i] = valid ? 1.0 : 0.0;
  }
}

// Which points the scalar path must take (StickSlipBlockOutput::scalar): invalid inputs, a
// non-finite result (all_finite of stick_slip.cpp, summed in its order) and a length that needs
// hypot. A loop of its own: GCC 12 if-converts the update's loop only without these tests.
template <int N>
inline __attribute__((always_inline)) void mark_scalar(std::size_t n, const StickSlipBlockInput& __restrict in,
                                                       const Springs& __restrict sp,
                                                       StickSlipBlockOutput& __restrict out) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const double u0 = in.elastic0[i] + in.increment0[i], u1 = N == 2 ? in.elastic1[i] + in.increment1[i] : 0.0;
    const double t0 = sp.k[i] * u0, t1 = sp.k[i] * u1;
    const bool plain_u = N == 1 || plain_length(u0, u1);
    const bool plain_t = N == 1 || plain_length(t0, t1);
    const double branch = out.branch[i];
    const bool stick = branch == static_cast<double>(static_cast<int>(Branch::stick));
    const bool open = branch == static_cast<double>(static_cast<int>(Branch::open));
    double sum = out.dissipation_increment[i] + out.accumulated[i] + out.dissipation[i];
    sum += out.traction0[i] + out.dtau_dp0[i] + out.plastic0[i] + out.elastic0[i];
    sum += out.traction1[i] + out.dtau_dp1[i] + out.plastic1[i] + out.elastic1[i];
    sum += out.dtau_dgamma0[i];
    sum += out.dtau_dgamma1[i];
    sum += out.dtau_dgamma2[i];
    sum += out.dtau_dgamma3[i];
    double scalar = stick & !plain_t ? 1.0 : 0.0;
    scalar = plain_u ? scalar : 1.0;
    scalar = open ? 0.0 : scalar;
    out.scalar[i] = (sp.valid[i] != 0.0) & finite(sum) ? scalar : 1.0;
  }
}

template <int N>
inline __attribute__((always_inline)) void update_lanes(std::size_t n, const StickSlipBlockInput& __restrict in,
                                                        const Springs& __restrict sp,
                                                        StickSlipBlockOutput& __restrict out) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const double p = in.pressure[i], dg0 = in.increment0[i], dg1 = N == 2 ? in.increment1[i] : 0.0;
    const double e0 = in.elastic0[i], e1 = N == 2 ? in.elastic1[i] : 0.0;
    const double acc = in.accumulated[i], diss = in.dissipation[i];
    const bool open = (in.open[i] != 0.0) | (p <= 0.0);
    const double k = sp.k[i], dk = sp.dk_dp[i], slip_limit = sp.slip_limit[i], tau_lim = sp.tau_lim[i];
    const double dtau_lim = sp.dtau_lim_dp[i];
    // The stretch and the branch.
    const double u0 = e0 + dg0, u1 = N == 2 ? e1 + dg1 : 0.0;
    const double u_len = N == 1 ? std::abs(u0) : std::sqrt(u0 * u0 + u1 * u1);
    const bool stick = u_len <= slip_limit;
    // stick_result with limit_stick_traction.
    double st0 = k * u0, st1 = N == 2 ? k * u1 : 0.0;
    const double magnitude = N == 1 ? std::abs(st0) : std::sqrt(st0 * st0 + st1 * st1);
    const bool over = magnitude > tau_lim;
    if constexpr (N == 1) {
      st0 = over ? std::copysign(tau_lim, st0) : st0;
    } else {
      const double back = tau_lim / magnitude;
      st0 = over ? st0 * back : st0;
      st1 = over ? st1 * back : st1;
    }
    // slip_result (radial return).
    const double slip = u_len - slip_limit;
    const double scale = tau_lim / u_len;
    const double d0 = u0 / u_len, d1 = N == 2 ? u1 / u_len : 0.0;
    const double g00 = scale * (1.0 - d0 * d0);
    const double g01 = N == 2 ? scale * (0.0 - d0 * d1) : 0.0;
    const double g10 = N == 2 ? scale * (0.0 - d1 * d0) : 0.0;
    const double g11 = N == 2 ? scale * (1.0 - d1 * d1) : 0.0;
    const double dissipated = tau_lim * slip;
    // The selected result: open, stick or slip.
    const double t0 = open ? 0.0 : stick ? st0 : tau_lim * d0;
    const double t1 = open ? 0.0 : stick ? st1 : N == 2 ? tau_lim * d1 : 0.0;
    const double k11 = N == 2 ? k : 0.0;
    const double a00 = open ? 0.0 : stick ? k : g00, a01 = open | stick ? 0.0 : g01;
    const double a10 = open | stick ? 0.0 : g10, a11 = open ? 0.0 : stick ? k11 : g11;
    const double p0 = open ? 0.0 : stick ? dk * u0 : dtau_lim * d0;
    const double p1 = open ? 0.0 : stick ? (N == 2 ? dk * u1 : 0.0) : (N == 2 ? dtau_lim * d1 : 0.0);
    const double pl0 = open | stick ? 0.0 : slip * d0, pl1 = open | stick ? 0.0 : (N == 2 ? slip * d1 : 0.0);
    const double el0 = open ? 0.0 : stick ? u0 : slip_limit * d0;
    const double el1 = open ? 0.0 : stick ? u1 : (N == 2 ? slip_limit * d1 : 0.0);
    const bool slipping = !open & !stick;
    const double dD = slipping ? dissipated : 0.0;
    const double acc_end = slipping ? acc + slip : acc;
    const double diss_end = slipping ? diss + dissipated : diss;
    out.traction0[i] = t0;
    out.traction1[i] = t1;
    out.dtau_dgamma0[i] = a00;
    out.dtau_dgamma1[i] = a01;
    out.dtau_dgamma2[i] = a10;
    out.dtau_dgamma3[i] = a11;
    out.dtau_dp0[i] = p0;
    out.dtau_dp1[i] = p1;
    out.plastic0[i] = pl0;
    out.plastic1[i] = pl1;
    out.dissipation_increment[i] = dD;
    out.traction_limit[i] = open ? 0.0 : tau_lim;
    out.elastic0[i] = el0;
    out.elastic1[i] = el1;
    out.accumulated[i] = acc_end;
    out.dissipation[i] = diss_end;
    out.sliding[i] = slipping ? 1.0 : 0.0;
    out.branch[i] = static_cast<double>(static_cast<int>(open ? Branch::open : stick ? Branch::stick : Branch::slip));
  }
}

// The three loops, compiled once per target clone; NFDIR selects the loops' instantiation.
FRICTION_LAW_CLONES void update_block(int slip_directions, std::size_t n, const StickSlipSettings& settings,
                                      const StickSlipBlockInput& in, StickSlipBlockOutput& out) noexcept {
  Springs sp;
  springs_of(n, settings, in, sp);
  if (slip_directions == 1) {
    update_lanes<1>(n, in, sp, out);
    mark_scalar<1>(n, in, sp, out);
  } else {
    update_lanes<2>(n, in, sp, out);
    mark_scalar<2>(n, in, sp, out);
  }
}

} // namespace

void update_stick_slip_block(int slip_directions, std::size_t n, const StickSlipSettings& settings,
                             const StickSlipBlockInput& in, StickSlipBlockOutput& out) noexcept {
  update_block(slip_directions, n < stick_slip_block_size ? n : stick_slip_block_size, settings, in, out);
}

} // namespace friction_law::runtime
