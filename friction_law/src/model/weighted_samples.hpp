#pragma once
// Internal to the relaxation fits (SLS and Prony): the samples inside the fit window with their
// weights, and the goodness-of-fit statistics both fits report. Not part of the public API.
#include "friction_law/model/relaxation_curve.hpp"
#include "friction_law/model/relaxation_fit.hpp"

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace friction_law::model::detail {

struct WeightedSamples {
  std::vector<double> t, y, w;
  std::size_t size() const noexcept { return t.size(); }
};

// Validates the curve, t_max (> 0) and the per-sample weights (empty, or one >= 0 per sample), and
// keeps the samples with t <= t_max and non-zero weight = user weight × (1/ψ² if relative).
// Throws InputError if fewer than `min_points` remain; `why` explains the minimum.
WeightedSamples select_samples(const RelaxationCurve& curve, double t_max, FitWeighting weighting,
                               const std::vector<double>& weights, std::size_t min_points, const std::string& why);

struct FitQuality {
  double rms_residual = 0.0; // sqrt(Σ w r² / Σ w) [Pa]
  double relative_rms = 0.0; // rms_residual / (Σ w y / Σ w)
  double r_squared = 0.0;    // 1 − SS_res/SS_tot, both weighted
};

template <class Model> FitQuality fit_quality(const WeightedSamples& s, Model psi) {
  double sum_w = 0.0, sum_wy = 0.0, ss_res = 0.0, ss_tot = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r = psi(s.t[i]) - s.y[i];
    sum_w += s.w[i], sum_wy += s.w[i] * s.y[i], ss_res += s.w[i] * r * r;
  }
  const double mean = sum_wy / sum_w;
  for (std::size_t i = 0; i < s.size(); ++i) ss_tot += s.w[i] * (s.y[i] - mean) * (s.y[i] - mean);
  FitQuality q;
  q.rms_residual = std::sqrt(ss_res / sum_w);
  q.relative_rms = q.rms_residual / mean;
  q.r_squared = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 0.0;
  return q;
}

} // namespace friction_law::model::detail
