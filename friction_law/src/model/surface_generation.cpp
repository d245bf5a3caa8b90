#include "friction_law/model/surface_generation.hpp"

#include "friction_law/model/input_error.hpp"
#include "friction_law/model/normal_deviates.hpp"
#include "real_fft_2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

namespace friction_law::model {
namespace {

constexpr std::size_t max_points = std::size_t{1} << 26; // 512 MiB of doubles at most

void check_grid(std::size_t nx, std::size_t ny, double dx, double dy) {
  require_in_range("nx", static_cast<double>(nx), 2, 16384);
  require_in_range("ny", static_cast<double>(ny), 2, 16384);
  if (nx * ny > max_points) throw InputError("nx*ny", static_cast<double>(nx * ny), "<= 2^26 = 67108864");
  require_positive("dx", dx);
  require_positive("dy", dy);
}

// Signed lag index on the periodic grid: k for k <= n/2, k − n above (the DFT's frequency order).
double periodic_index(std::size_t k, std::size_t n) {
  return k <= n / 2 ? static_cast<double>(k) : static_cast<double>(k) - static_cast<double>(n);
}

// White noise → its half spectrum, in fft.spectrum().
void white_noise_spectrum(detail::RealFft2d& fft, std::uint64_t seed) {
  NormalDeviates normal(seed);
  for (double& v : fft.real()) v = normal();
  fft.forward();
}

// Multiply the half spectrum by a real filter, transform back, then remove the mean and scale
// to exactly R_q: the filter's absolute scale never matters.
std::vector<double> filtered_heights(detail::RealFft2d& fft, const std::vector<double>& filter, double rq) {
  auto spectrum = fft.spectrum();
  for (std::size_t k = 0; k < spectrum.size(); ++k) spectrum[k] *= filter[k];
  fft.backward();
  std::vector<double> z(fft.real().begin(), fft.real().end());
  const double mean = std::accumulate(z.begin(), z.end(), 0.0) / static_cast<double>(z.size());
  double sum2 = 0.0;
  for (double& v : z) {
    v -= mean;
    sum2 += v * v;
  }
  const double rms = std::sqrt(sum2 / static_cast<double>(z.size()));
  if (!(rms > 0.0) || !std::isfinite(rms))
    throw NumericalError("surface generation: filtered noise has zero or non-finite RMS");
  for (double& v : z) v *= rq / rms;
  return z;
}

// H = sqrt(S), S = DFT of the periodic exponential ACF sampled on the grid (Hu & Tonder 1992).
std::vector<double> exponential_filter(const ExponentialSurfaceSpec& s) {
  detail::RealFft2d acf(s.nx, s.ny);
  auto r = acf.real();
  for (std::size_t j = 0; j < s.ny; ++j)
    for (std::size_t i = 0; i < s.nx; ++i) {
      const double tx = periodic_index(i, s.nx) * s.dx / s.beta_x, ty = periodic_index(j, s.ny) * s.dy / s.beta_y;
      r[j * s.nx + i] = std::exp(-std::hypot(tx, ty));
    }
  acf.forward();
  std::vector<double> filter(acf.spectrum().size());
  // The ACF is real and even, so S is real; its tiny imaginary part and any negative round-off
  // (the periodised, sampled exponential is not exactly positive definite) are dropped.
  for (std::size_t k = 0; k < filter.size(); ++k) filter[k] = std::sqrt(std::max(acf.spectrum()[k].real(), 0.0));
  filter[0] = 0.0; // zero mean
  return filter;
}

} // namespace

double rq_from_ra_gaussian(double ra) {
  require_positive("Ra", ra);
  return std::sqrt(std::numbers::pi / 2.0) * ra;
}

HeightMap generate_exponential_surface(const ExponentialSurfaceSpec& s) {
  check_grid(s.nx, s.ny, s.dx, s.dy);
  require_positive("Rq", s.rq);
  require_open_range("beta_x", s.beta_x, 0.0, std::nextafter(0.5 * static_cast<double>(s.nx) * s.dx, INFINITY));
  require_open_range("beta_y", s.beta_y, 0.0, std::nextafter(0.5 * static_cast<double>(s.ny) * s.dy, INFINITY));
  const std::vector<double> filter = exponential_filter(s);
  detail::RealFft2d fft(s.nx, s.ny);
  white_noise_spectrum(fft, s.seed);
  HeightMap map(s.nx, s.ny, s.dx, s.dy, filtered_heights(fft, filter, s.rq));
  map.set_metadata("generator", "exponential");
  map.set_metadata("seed", std::to_string(s.seed));
  map.set_metadata("Rq", s.rq);
  map.set_metadata("beta_x", s.beta_x);
  map.set_metadata("beta_y", s.beta_y);
  map.set_metadata("beta_x_over_dx", s.beta_x / s.dx);
  map.set_metadata("beta_y_over_dy", s.beta_y / s.dy);
  return map;
}

HeightMap generate_self_affine_surface(const SelfAffineSurfaceSpec& s) {
  check_grid(s.nx, s.ny, s.dx, s.dy);
  require_positive("Rq", s.rq);
  require_in_range("hurst", s.hurst, std::numeric_limits<double>::min(), 1.0);
  const double min_length = std::min(static_cast<double>(s.nx) * s.dx, static_cast<double>(s.ny) * s.dy);
  require_in_range("lambda_short", s.lambda_short, 2.0 * std::max(s.dx, s.dy), min_length);
  if (!(s.lambda_long > s.lambda_short && s.lambda_long <= min_length))
    throw InputError("lambda_long", s.lambda_long,
                     "(lambda_short, min(nx*dx, ny*dy)] = (" + std::to_string(s.lambda_short) + ", " +
                         std::to_string(min_length) + "]");
  detail::RealFft2d fft(s.nx, s.ny);
  white_noise_spectrum(fft, s.seed);
  // filter = sqrt(C(q)) / |noise(q)|: the noise then only contributes its phase, uniform and
  // independent per mode, with the Hermitian symmetry of a real field built in.
  const double q_lo = 2.0 * std::numbers::pi / s.lambda_long, q_hi = 2.0 * std::numbers::pi / s.lambda_short;
  const double two_pi_lx = 2.0 * std::numbers::pi / (static_cast<double>(s.nx) * s.dx);
  const double two_pi_ly = 2.0 * std::numbers::pi / (static_cast<double>(s.ny) * s.dy);
  const std::size_t nh = fft.nx_half();
  std::vector<double> filter(fft.spectrum().size(), 0.0);
  for (std::size_t j = 0; j < s.ny; ++j)
    for (std::size_t k = 0; k < nh; ++k) {
      const double q = std::hypot(static_cast<double>(k) * two_pi_lx, periodic_index(j, s.ny) * two_pi_ly);
      const double magnitude = std::abs(fft.spectrum()[j * nh + k]);
      // Small tolerance so that a cut-off exactly on a grid wavenumber keeps that mode.
      if (q >= q_lo * (1 - 1e-12) && q <= q_hi * (1 + 1e-12) && magnitude > 0.0)
        filter[j * nh + k] = std::pow(q / q_lo, -(1.0 + s.hurst)) / magnitude;
    }
  HeightMap map(s.nx, s.ny, s.dx, s.dy, filtered_heights(fft, filter, s.rq));
  map.set_metadata("generator", "self-affine");
  map.set_metadata("seed", std::to_string(s.seed));
  map.set_metadata("Rq", s.rq);
  map.set_metadata("hurst", s.hurst);
  map.set_metadata("lambda_short", s.lambda_short);
  map.set_metadata("lambda_long", s.lambda_long);
  map.set_metadata("lambda_short_over_dx", s.lambda_short / s.dx);
  map.set_metadata("lambda_long_over_dx", s.lambda_long / s.dx);
  return map;
}

} // namespace friction_law::model
