#include "bem_compliance.hpp"

#include "bem_fft_wisdom.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace friction_law::model::detail {
namespace {

// Primitive of 1/sqrt(ξ² + η²) in ξ and η: ∂²Φ/∂ξ∂η = 1/ρ. The textbook form ξ ln(η + ρ) +
// η ln(ξ + ρ) cancels catastrophically for η < 0, |ξ| ≪ |η|; it differs from this asinh form
// only by terms depending on one variable, which drop out of the four-corner difference.
double primitive(double xi, double eta) {
  const double a = xi != 0.0 ? xi * std::asinh(eta / std::abs(xi)) : 0.0;
  const double b = eta != 0.0 ? eta * std::asinh(xi / std::abs(eta)) : 0.0;
  return a + b;
}

} // namespace

double love_rectangle_displacement(double x, double y, double a, double b) {
  // u = (1/(π E*)) ∫∫_rectangle dx' dy' / |r − r'| (Johnson eq. 3.25 with ν folded into E*).
  const double f =
      primitive(x + a, y + b) - primitive(x + a, y - b) - primitive(x - a, y + b) + primitive(x - a, y - b);
  return f / std::numbers::pi;
}

Compliance::Compliance(std::size_t nx, std::size_t ny, double dx, double dy, bool periodic)
    : nx_(nx), ny_(ny), periodic_(periodic), fft_(periodic ? nx : 2 * nx, periodic ? ny : 2 * ny, bem_fft_wisdom()) {
  if (periodic)
    build_periodic_kernel(dx, dy);
  else
    build_love_kernel(dx, dy);
  // The self-compliance (a scale for initial guesses): the response at a cell to a unit load on it.
  std::vector<double> impulse(size(), 0.0);
  impulse[0] = 1.0;
  apply(impulse, impulse, 1.0);
  self_compliance_ = impulse[0];
}

void Compliance::build_periodic_kernel(double dx, double dy) {
  const std::size_t kx = fft_.nx_half();
  kernel_.assign(kx * ny_, 0.0);
  const double two_pi = 2.0 * std::numbers::pi;
  const double lx = static_cast<double>(nx_) * dx, ly = static_cast<double>(ny_) * dy;
  const double norm = 1.0 / static_cast<double>(nx_ * ny_);
  for (std::size_t j = 0; j < ny_; ++j) {
    // Signed wavenumber index: FFTW stores negative frequencies in the upper half.
    const double l = j <= ny_ / 2 ? static_cast<double>(j) : static_cast<double>(j) - static_cast<double>(ny_);
    const double qy = two_pi * l / ly;
    for (std::size_t k = 0; k < kx; ++k) {
      const double qx = two_pi * static_cast<double>(k) / lx;
      const double q = std::hypot(qx, qy);
      // q = 0: the mean displacement of a periodic half-space is undefined; zero makes u zero-mean
      // and leaves the mean pressure to the load constraint.
      kernel_[j * kx + k] = q > 0.0 ? norm * 2.0 / q : 0.0;
    }
  }
}

void Compliance::build_love_kernel(double dx, double dy) {
  // Influence coefficients in wrap-around order on the 2nx × 2ny grid: index i < nx is offset
  // i·dx, index i > nx is offset (i − 2nx)·dx. Index nx (offset ±nx·dx) never pairs two cells of
  // the nx-wide domain; zero keeps the kernel even, so its transform is real.
  const std::size_t mx = 2 * nx_, my = 2 * ny_;
  auto offset = [](std::size_t i, std::size_t n, double d) {
    return i < n ? static_cast<double>(i) * d : (static_cast<double>(i) - 2.0 * static_cast<double>(n)) * d;
  };
  auto real = fft_.real();
  for (std::size_t j = 0; j < my; ++j)
    for (std::size_t i = 0; i < mx; ++i)
      real[j * mx + i] = (i == nx_ || j == ny_)
                             ? 0.0
                             : love_rectangle_displacement(offset(i, nx_, dx), offset(j, ny_, dy), 0.5 * dx, 0.5 * dy);
  fft_.forward();
  auto spectrum = fft_.spectrum();
  kernel_.resize(spectrum.size());
  const double norm = 1.0 / static_cast<double>(mx * my);
  for (std::size_t n = 0; n < spectrum.size(); ++n) kernel_[n] = norm * spectrum[n].real();
}

void Compliance::convolve_buffer() {
  if (!periodic_) {
    // Zero padding: the backward FFT of the previous call overwrote it.
    auto real = fft_.real();
    const std::size_t mx = fft_.nx();
    for (std::size_t j = 0; j < ny_; ++j)
      std::fill(real.begin() + static_cast<std::ptrdiff_t>(j * mx + nx_),
                real.begin() + static_cast<std::ptrdiff_t>((j + 1) * mx), 0.0);
    std::fill(real.begin() + static_cast<std::ptrdiff_t>(ny_ * mx), real.end(), 0.0);
  }
  fft_.forward();
  auto spectrum = fft_.spectrum();
  for (std::size_t n = 0; n < spectrum.size(); ++n) spectrum[n] *= kernel_[n];
  fft_.backward();
}

void Compliance::apply(std::span<const double> in, std::span<double> out, double scale) {
  apply([&](std::size_t i) { return in[i]; }, [&](std::size_t i, double v) { out[i] = scale * v; });
}

} // namespace friction_law::model::detail
