#include "real_fft_2d.hpp"

#include <fftw3.h>

#include <array>
#include <mutex>
#include <new>
#include <string>

namespace friction_law::model::detail {
namespace {

std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

// The plan pair of a grid; a null plan on failure. Under the planner mutex.
std::array<fftw_plan, 2> plan_pair(std::size_t nx, std::size_t ny, double* real, std::complex<double>* spectrum,
                                   unsigned flags) {
  auto* c = reinterpret_cast<fftw_complex*>(spectrum);
  // Row-major with x fastest: FFTW's n0 is the slow (y) dimension.
  return {fftw_plan_dft_r2c_2d(static_cast<int>(ny), static_cast<int>(nx), real, c, flags),
          fftw_plan_dft_c2r_2d(static_cast<int>(ny), static_cast<int>(nx), c, real, flags)};
}

// The real and the half-spectrum arrays of an nx × ny pair, from fftw_malloc (the alignment FFTW's
// plans and wisdom assume); std::complex<double> and fftw_complex are layout-compatible (FFTW
// manual §4.1.1). Both or neither: throws std::bad_alloc.
void allocate_pair(std::size_t nx, std::size_t ny, double*& real, std::complex<double>*& spectrum) {
  real = static_cast<double*>(fftw_malloc(sizeof(double) * nx * ny));
  spectrum = static_cast<std::complex<double>*>(fftw_malloc(sizeof(fftw_complex) * ny * (nx / 2 + 1)));
  if (!real || !spectrum) {
    fftw_free(real);
    fftw_free(spectrum);
    real = nullptr, spectrum = nullptr;
    throw std::bad_alloc();
  }
}

} // namespace

RealFft2d::RealFft2d(std::size_t nx, std::size_t ny, const char* wisdom) : nx_(nx), ny_(ny) {
  const std::lock_guard lock(planner_mutex());
  allocate_pair(nx, ny, real_, spectrum_);
  // With wisdom, FFTW_ESTIMATE uses the plans FFTW_MEASURE found when it was made; only that wisdom
  // is present while planning, so the plans depend on the string alone.
  if (wisdom) {
    fftw_forget_wisdom();
    fftw_import_wisdom_from_string(wisdom);
  }
  const auto plans = plan_pair(nx, ny, real_, spectrum_, FFTW_ESTIMATE);
  if (wisdom) fftw_forget_wisdom();
  forward_plan_ = plans[0];
  backward_plan_ = plans[1];
  if (!forward_plan_ || !backward_plan_) {
    if (forward_plan_) fftw_destroy_plan(static_cast<fftw_plan>(forward_plan_));
    if (backward_plan_) fftw_destroy_plan(static_cast<fftw_plan>(backward_plan_));
    fftw_free(real_);
    fftw_free(spectrum_);
    throw std::bad_alloc();
  }
}

std::string RealFft2d::measure_wisdom(std::span<const std::array<std::size_t, 2>> grids) {
  const std::lock_guard lock(planner_mutex());
  fftw_forget_wisdom();
  for (const auto& [nx, ny] : grids) {
    // The constructor's allocation, so the wisdom matches its arrays' alignment.
    double* real = nullptr;
    std::complex<double>* spectrum = nullptr;
    allocate_pair(nx, ny, real, spectrum);
    for (fftw_plan p : plan_pair(nx, ny, real, spectrum, FFTW_MEASURE))
      if (p) fftw_destroy_plan(p);
    fftw_free(real);
    fftw_free(spectrum);
  }
  char* text = fftw_export_wisdom_to_string();
  fftw_forget_wisdom();
  if (!text) throw std::bad_alloc();
  std::string out(text);
  fftw_free(text);
  return out;
}

RealFft2d::~RealFft2d() {
  const std::lock_guard lock(planner_mutex());
  fftw_destroy_plan(static_cast<fftw_plan>(forward_plan_));
  fftw_destroy_plan(static_cast<fftw_plan>(backward_plan_));
  fftw_free(real_);
  fftw_free(spectrum_);
}

void RealFft2d::forward() { fftw_execute(static_cast<fftw_plan>(forward_plan_)); }
void RealFft2d::backward() { fftw_execute(static_cast<fftw_plan>(backward_plan_)); }

} // namespace friction_law::model::detail
