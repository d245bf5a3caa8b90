#pragma once
// Summit statistics predicted from the spectral moments of an isotropic Gaussian surface
// (Nayak 1971; McCool 1986), the continuous-surface reference against which the discrete
// nine-point summits of surface_analysis.hpp are checked. With profile moments m0, m2, m4 and
// α = m0 m4/m2²:
//   η   = m4/(6π√3 m2)              summit density (exact for any α)
//   κ̄   = (8/3) sqrt(m4/π)          mean summit curvature (κ1+κ2)/2 (exact for any α)
//   s_a = 4 sqrt(m0/(π α))          mean summit height = (3 m2/(2 m4))·κ̄ (exact for any α)
//   σ_s² = (1 − 0.8968/α) m0        summit height variance (Nayak's constant)
// The constants were checked independently (docs/theory/rough-surfaces.md): the summit
// density and curvature follow from the Hessian distribution alone, and a Monte Carlo
// integration of Nayak's joint density gave 0.19242 m4 for E[|det H|; H < 0] (theory
// 1/(3√3) = 0.19245), 1.5042 √m4 for κ̄ (theory 1.5045) and 0.8971 for the σ_s constant.
#include "friction_law/model/surface_analysis.hpp"

namespace friction_law::model {

struct SummitPrediction {
  double density;        // η [1/m²]
  double mean_curvature; // [1/m]
  double mean_height;    // s_a [m]
  double sigma;          // σ_s [m]
};

// Throws InputError unless m0, m2, m4 > 0 and α > 0.8968.
SummitPrediction nayak_summit_prediction(const SpectralMoments& moments);

} // namespace friction_law::model
