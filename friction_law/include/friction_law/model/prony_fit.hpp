#pragma once
// Multi-branch fit of a relaxation curve, the "mechanical model with more parameters" the thesis
// mentions under Fig. 4.10: ψ(t) = E∞ + Σ_k E_k exp(−t/ρ_k) with relaxation times ρ_k fixed on a
// log-spaced grid, so the moduli follow from non-negative linear least squares (E∞, E_k >= 0 keeps
// the material admissible). The Maxwell series found is converted exactly to the Kelvin (creep)
// series of ViscoelasticMaterial (relaxation_series.hpp).
#include "friction_law/model/relaxation_curve.hpp"
#include "friction_law/model/relaxation_fit.hpp"
#include "friction_law/model/viscoelastic.hpp"

#include <cstddef>
#include <limits>
#include <vector>

namespace friction_law::model {

struct PronyFitOptions {
  // 1..max_kelvin_branches grid points ρ_k. A fixed grid approximates a relaxation time that falls
  // between its points only roughly (one SLS on 0.25–180 s: 0.1 % of ψ(0) RMS with 8 points, 0.6 %
  // with 4), hence the densest grid the material class allows as default.
  std::size_t branches = max_kelvin_branches;
  double tau_min = 0.0;                                   // shortest ρ [s]; 0: the first sample spacing in the window
  double tau_max = 0.0;                                   // longest ρ [s]; 0: the time span of the window
  double t_max = std::numeric_limits<double>::infinity(); // fit window 0 <= t <= t_max [s]
  FitWeighting weighting = FitWeighting::uniform;
  std::vector<double> weights; // optional per-sample weights, as in RelaxationFitOptions
};

struct PronyFit {
  double relaxed_modulus = 0.0;        // E∞ [Pa]
  std::vector<MaxwellBranch> branches; // only those with E_k > 0 (NNLS sets the others to zero)
  double rms_residual = 0.0;           // [Pa], weighted as in SlsFit
  double relative_rms = 0.0;
  double r_squared = 0.0;
  std::size_t points_used = 0;

  double relaxation_modulus(double t) const;
  // Throws NumericalError if E∞ = 0 (the window shows no equilibrium: widen it or shorten tau_max).
  ViscoelasticMaterial material() const;
};

// Throws InputError for a bad curve or options, or fewer samples in the window than unknowns + 1.
PronyFit fit_prony_series(const RelaxationCurve& curve, const PronyFitOptions& options = {});

} // namespace friction_law::model
