#pragma once
// Random rough surfaces for the sweeps of thesis ch. 7 ("Gaussian height distribution and an
// exponentially decreasing autocorrelation function", §7.1), plus band-limited self-affine
// surfaces as the modern alternative. Both are periodic on the nx × ny grid.
//
// Pitfall (docs/theory/rough-surfaces.md): an exponential ACF has a spectrum falling only as
// q^-3, so slopes, curvatures and summit density of such a surface depend on the grid spacing
// (bandwidth α ≈ β/Δx). Every generated map therefore records β/Δx (or the cut-offs over the
// spacing) in its metadata; a sweep must hold that ratio fixed.
#include "friction_law/model/height_map.hpp"

#include <cstddef>
#include <cstdint>

namespace friction_law::model {

// R(τx, τy) = Rq² exp(−sqrt((τx/βx)² + (τy/βy)²)); βx = βy is isotropic.
struct ExponentialSurfaceSpec {
  std::size_t nx = 256, ny = 256; // grid points, each in [2, 16384], nx·ny <= 2^26
  double dx = 1e-6, dy = 1e-6;    // spacing [m]
  double rq = 1e-6;               // requested R_q [m]; the result has exactly this R_q
  double beta_x = 1e-5;           // correlation length along x [m] (ACF = 1/e), in (0, nx·dx/2]
  double beta_y = 1e-5;           // along y [m], in (0, ny·dy/2]
  std::uint64_t seed = 1;
};

// Hu & Tonder (1992) Fourier filtering: the periodic target ACF is transformed to a PSD S, and
// white noise is filtered with H = sqrt(S) (negative round-off in S clipped to zero). The mean is
// removed and the heights rescaled to exactly R_q. Bit-for-bit reproducible for a seed on a
// given build. Metadata: generator, seed, Rq, beta_x, beta_y, beta_x_over_dx, beta_y_over_dy.
HeightMap generate_exponential_surface(const ExponentialSurfaceSpec& spec);

// Isotropic band-limited self-affine surface: PSD C(q) ∝ q^−2(1+H) for 2π/λ_long <= |q| <= 2π/λ_short,
// zero elsewhere; deterministic amplitudes sqrt(C) with independent uniform random phases.
struct SelfAffineSurfaceSpec {
  std::size_t nx = 256, ny = 256;
  double dx = 1e-6, dy = 1e-6; // [m]
  double rq = 1e-6;            // [m]
  double hurst = 0.8;          // Hurst exponent H in (0, 1]
  double lambda_short = 8e-6;  // short-wavelength cut-off [m], >= 2·max(dx, dy) (Nyquist)
  double lambda_long = 6.4e-5; // long-wavelength cut-off [m], in (lambda_short, min(nx·dx, ny·dy)]
  std::uint64_t seed = 1;
};

// Metadata: generator, seed, Rq, hurst, lambda_short, lambda_long, lambda_short_over_dx, lambda_long_over_dx.
HeightMap generate_self_affine_surface(const SelfAffineSurfaceSpec& spec);

// R_q of a Gaussian height distribution with average roughness R_a: R_q = sqrt(π/2)·R_a.
double rq_from_ra_gaussian(double ra);

} // namespace friction_law::model
