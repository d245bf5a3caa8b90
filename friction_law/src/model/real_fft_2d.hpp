#pragma once
// Internal: a 2D real-to-complex FFT pair on an nx × ny row-major grid (x fastest), backed by
// FFTW. FFTW's planner is not thread-safe, so plan creation and destruction take a global
// mutex; executing distinct plans concurrently is safe. FFTW_ESTIMATE keeps planning cheap and
// deterministic (no timing measurements), so the same build gives bit-identical results. A pair
// may instead take its plans from a fixed FFTW wisdom string (the BEM's, bem_fft_wisdom.hpp): plans
// timed once and committed, so again the same in every run, and faster than FFTW_ESTIMATE's.
#include <array>
#include <complex>
#include <cstddef>
#include <span>
#include <string>

namespace friction_law::model::detail {

class RealFft2d {
public:
  // wisdom: nullptr (FFTW_ESTIMATE), or wisdom as measure_wisdom gives it; FFTW_ESTIMATE plans a
  // grid it does not cover. The wisdom is imported for this planning only (FFTW holds it globally:
  // it is forgotten before and after, so no other plan ever sees it).
  explicit RealFft2d(std::size_t nx, std::size_t ny, const char* wisdom = nullptr);
  ~RealFft2d();
  RealFft2d(const RealFft2d&) = delete;
  RealFft2d& operator=(const RealFft2d&) = delete;

  // FFTW_MEASURE wisdom for the pairs of these nx × ny grids (FFTW's text form). Times transforms:
  // for generating committed wisdom (scripts/bem_fft_wisdom.sh), never at run time.
  static std::string measure_wisdom(std::span<const std::array<std::size_t, 2>> grids);

  std::size_t nx() const noexcept { return nx_; }
  std::size_t ny() const noexcept { return ny_; }
  std::size_t nx_half() const noexcept { return nx_ / 2 + 1; } // complex columns kept by r2c

  std::span<double> real() noexcept { return {real_, nx_ * ny_}; }
  // Half spectrum: spectrum()[j·nx_half() + k], k = 0..nx/2 (x wavenumber), j = 0..ny−1.
  std::span<std::complex<double>> spectrum() noexcept { return {spectrum_, ny_ * nx_half()}; }

  // real() → spectrum() (unnormalised, e^{−i…}).
  void forward();
  // spectrum() → real() (unnormalised: forward then backward multiplies by nx·ny). Destroys spectrum().
  void backward();

private:
  std::size_t nx_, ny_;
  double* real_ = nullptr;
  std::complex<double>* spectrum_ = nullptr;
  void* forward_plan_ = nullptr;
  void* backward_plan_ = nullptr;
};

} // namespace friction_law::model::detail
