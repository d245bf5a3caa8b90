#pragma once
// Internal: the surface compliance of an elastic half-space on a grid, applied by FFT:
// u = K p for E* = 1 (divide by E* afterwards). Two kernels (docs/theory/bem.md):
//  * periodic: ũ(q) = 2 p̃(q)/|q| (Johnson, Contact Mechanics; the q = 0 term is set to zero, so
//    u has zero mean over the period);
//  * non-periodic DC-FFT (Liu, Wang & Liu, Wear 243, 2000): Love's displacement of a uniformly
//    loaded dx × dy rectangle as influence coefficients, wrapped onto a 2nx × 2ny grid, and the
//    pressure zero-padded to that grid, so the circular convolution equals the linear one.
// The kernel's transform is computed once in the constructor; the FFT plans come from the
// committed wisdom of bem_fft_wisdom.hpp where it covers the grid.
#include "real_fft_2d.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace friction_law::model::detail {

// Love (1929), Johnson eq. 3.25 with 1/E* for (1−ν²)/E: displacement at offset (x, y) from the
// centre of a 2a × 2b rectangle under unit uniform pressure, for E* = 1 [m per Pa·(Pa)] = [m].
double love_rectangle_displacement(double x, double y, double a, double b);

class Compliance {
public:
  Compliance(std::size_t nx, std::size_t ny, double dx, double dy, bool periodic);

  std::size_t nx() const noexcept { return nx_; }
  std::size_t ny() const noexcept { return ny_; }
  std::size_t size() const noexcept { return nx_ * ny_; }
  bool periodic() const noexcept { return periodic_; }
  // Displacement of cell i under unit pressure on cell i alone (E* = 1) [m].
  double self_compliance() const noexcept { return self_compliance_; }

  // out = scale · K in (one forward and one backward FFT); in and out hold nx·ny values and may alias.
  void apply(std::span<const double> in, std::span<double> out, double scale);

  // The same with the loops fused into the caller's passes: in(i) yields the input of cell i, and
  // out(i, v) receives K·in at cell i (for E* = 1). Saves the memory passes of copying, which on
  // large grids cost as much as the FFTs.
  template <class In, class Out> void apply(In&& in, Out&& out) {
    auto real = fft_.real();
    const std::size_t mx = fft_.nx();
    for (std::size_t j = 0; j < ny_; ++j)
      for (std::size_t i = 0; i < nx_; ++i) real[j * mx + i] = in(j * nx_ + i);
    convolve_buffer();
    for (std::size_t j = 0; j < ny_; ++j)
      for (std::size_t i = 0; i < nx_; ++i) out(j * nx_ + i, real[j * mx + i]);
  }

  // The same by blocks of consecutive cells, for passes written to vectorise: in(first, count, buffer)
  // writes the input of cells first … first + count − 1 to buffer[0 … count), and out(first, count,
  // buffer) reads K·in from there (for E* = 1). One block of nx·ny cells on a periodic grid, one per
  // row on the padded grid. K·in stays in the buffer until the next apply: see buffer_blocks.
  template <class In, class Out> [[gnu::always_inline]] void apply_blocks(In&& in, Out&& out) {
    buffer_blocks(in);
    convolve_buffer();
    buffer_blocks([&](std::size_t first, std::size_t count, double* buffer) {
      out(first, count, static_cast<const double*>(buffer));
    });
  }
  // f(first, count, buffer) over the blocks of apply_blocks on the buffer as the last apply left it
  // (K·in there, for E* = 1): read, or overwritten.
  template <class F> [[gnu::always_inline]] void buffer_blocks(F&& f) {
    double* real = fft_.real().data();
    const std::size_t mx = fft_.nx();
    if (mx == nx_)
      f(std::size_t{0}, size(), real);
    else
      for (std::size_t j = 0; j < ny_; ++j) f(j * nx_, nx_, real + j * mx);
  }

private:
  void build_periodic_kernel(double dx, double dy);
  void build_love_kernel(double dx, double dy);
  // Zeroes the padding, then forward FFT, kernel product, backward FFT, in the FFT buffer.
  void convolve_buffer();

  std::size_t nx_, ny_;
  bool periodic_;
  RealFft2d fft_;              // nx × ny (periodic) or 2nx × 2ny (padded), planned from bem_fft_wisdom()
  std::vector<double> kernel_; // real half spectrum of K, including FFTW's 1/(count) normalisation
  double self_compliance_ = 0.0;
};

} // namespace friction_law::model::detail
