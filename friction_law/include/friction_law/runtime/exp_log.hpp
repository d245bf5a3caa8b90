#pragma once
// exp and log for the runtime's batch kernels: branch-free and written with plain double and
// 64-bit integer arithmetic only, so that GCC vectorises a loop calling them for whatever SIMD
// width the function is compiled for (SSE2 baseline, AVX2, AVX-512 clones; law_batch.cpp).
//
// Accuracy: below 1 ulp of the exact value over the whole double range, subnormal inputs and
// results included (largest measured error, against the long-double libm: exp 0.97 ulp, log
// 0.81 ulp; tests/runtime/exp_log_test.cpp). glibc's std::exp and std::log are below 1 ulp too,
// so the two can differ by 2 ulp at most (1 ulp at most over 8e6 random arguments measured).
// Special values follow C99 Annex F: exp(NaN) = NaN, exp(+inf) = inf, exp(-inf) = 0; log(0) = -inf,
// log(x < 0) = NaN, log(inf) = inf, log(NaN) = NaN. No floating-point exceptions are relied on.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>

namespace friction_law::runtime::exp_log {

// ln 2 split so that k * ln2_hi is exact for |k| < 2^21 (the low 21 bits of ln2_hi are zero).
inline constexpr double ln2_hi = 6.93147180369123816490e-01;
inline constexpr double ln2_lo = 1.90821492927058770002e-10;
// Adding 1.5 * 2^52 rounds a double of magnitude < 2^51 to the nearest integer, which then sits in
// the low bits of the sum: no double-to-integer conversion (absent from SSE2 and AVX2 for 64 bits).
inline constexpr double round_shift = 6755399441055744.0;

namespace detail {

inline double from_bits(std::uint64_t u) noexcept { return std::bit_cast<double>(u); }
inline std::uint64_t to_bits(double x) noexcept { return std::bit_cast<std::uint64_t>(x); }

// 2^k for an integer k in [-1022, 1023], k given as the bits of round_shift + k.
inline double pow2_from_shifted(double shifted) noexcept {
  return from_bits((to_bits(shifted) - to_bits(round_shift) + 1023u) << 52);
}

} // namespace detail

// e^x. Reduction x = k ln 2 + r, |r| <= ln 2/2 (Cody and Waite's two-part ln 2), then the Taylor
// series of e^r to degree 13 (truncation below 5e-18 relative), e^r = 1 + q summed last so that q's
// rounding errors are scaled down by |q|/(1 + q) < 0.42; 2^k applied as 2^k1 2^k2 (k1 = k/2) so
// that results near DBL_MAX and in the subnormal range need no special path.
inline double exp(double x) noexcept {
  constexpr double log2e = 1.4426950408889634;
  constexpr double x_max = 709.782712893384;             // ln DBL_MAX: above it e^x overflows
  constexpr double x_min = -745.1332191019412;           // below it e^x rounds to 0
  const double xc = std::min(std::max(x, x_min), x_max); // NaN stays NaN
  const double shifted = xc * log2e + round_shift;
  const double k = shifted - round_shift;
  const double r = (xc - k * ln2_hi) - k * ln2_lo;
  const double r2 = r * r, r4 = r2 * r2;
  // q = r + r^2 (1/2! + r/3! + ... + r^11/13!), the bracket by Estrin's scheme (short latency).
  const double c0 = 1.0 / 2 + r * (1.0 / 6), c1 = 1.0 / 24 + r * (1.0 / 120);
  const double c2 = 1.0 / 720 + r * (1.0 / 5040), c3 = 1.0 / 40320 + r * (1.0 / 362880);
  const double c4 = 1.0 / 3628800 + r * (1.0 / 39916800), c5 = 1.0 / 479001600 + r * (1.0 / 6227020800);
  const double d0 = c0 + r2 * c1, d1 = c2 + r2 * c3, d2 = c4 + r2 * c5;
  const double bracket = d0 + r4 * (d1 + r4 * d2);
  const double p = 1.0 + (r + r2 * bracket);
  const double k1 = (k * 0.5 + round_shift); // round(k/2), shifted
  const double k2 = (k - (k1 - round_shift)) + round_shift;
  const double y = p * detail::pow2_from_shifted(k1) * detail::pow2_from_shifted(k2);
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double big = x > x_max ? inf : y;
  const double out = x < x_min ? 0.0 : big;
  return x != x ? x : out;
}

// ln x, after fdlibm's e_log.c: x = 2^k m with m in [sqrt(2)/2, sqrt(2)), f = m - 1, s = f/(2 + f),
// ln m = f - f^2/2 + s (f^2/2 + R(s^2)) with fdlibm's degree-14 minimax R (its coefficients Lg1..Lg7),
// subnormal x scaled by 2^54 first.
inline double log(double x) noexcept {
  constexpr double Lg1 = 6.666666666666735130e-01, Lg2 = 3.999999999940941908e-01, Lg3 = 2.857142874366239149e-01,
                   Lg4 = 2.222219843214978396e-01, Lg5 = 1.818357216161805012e-01, Lg6 = 1.531383769920937332e-01,
                   Lg7 = 1.479819860511658591e-01;
  constexpr double two54 = 18014398509481984.0, dbl_min = std::numeric_limits<double>::min();
  const bool subnormal = x < dbl_min;
  const double xs = subnormal ? x * two54 : x;
  const double k_shift = subnormal ? -54.0 : 0.0;
  // Adding (1 - 0x3fe6a09e / 2^20) to the exponent field moves m's range from [1, 2) to
  // [sqrt(2)/2, sqrt(2)) with the carry landing in the exponent.
  const std::uint64_t u = detail::to_bits(xs) + 0x00095f6200000000u;
  const double m = detail::from_bits((u & 0x000fffffffffffffu) + 0x3fe6a09e00000000u);
  // The biased exponent (<= 0x7ff) as a double without an integer conversion: 2^52 + e, minus 2^52.
  const double k = detail::from_bits((u >> 52) | 0x4330000000000000u) - (4503599627370496.0 + 1023.0) + k_shift;
  const double f = m - 1.0;
  const double hfsq = 0.5 * f * f;
  const double s = f / (2.0 + f);
  const double z = s * s, w = z * z;
  const double t1 = w * (Lg2 + w * (Lg4 + w * Lg6));
  const double t2 = z * (Lg1 + w * (Lg3 + w * (Lg5 + w * Lg7)));
  const double y = s * (hfsq + (t1 + t2)) + k * ln2_lo - hfsq + f + k * ln2_hi;
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double at_inf = x == inf ? inf : y;
  const double at_zero = x == 0.0 ? -inf : at_inf;
  return x < 0.0 || x != x ? std::numeric_limits<double>::quiet_NaN() : at_zero;
}

} // namespace friction_law::runtime::exp_log
