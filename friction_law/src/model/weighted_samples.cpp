#include "weighted_samples.hpp"

#include "friction_law/model/input_error.hpp"

namespace friction_law::model::detail {

WeightedSamples select_samples(const RelaxationCurve& curve, double t_max, FitWeighting weighting,
                               const std::vector<double>& weights, std::size_t min_points, const std::string& why) {
  validate_relaxation_curve(curve);
  if (!(t_max > 0.0)) throw InputError("fit window t_max", t_max, "> 0 s");
  if (!weights.empty() && weights.size() != curve.size())
    throw InputError("number of fit weights", static_cast<double>(weights.size()),
                     "0 or the number of samples (" + std::to_string(curve.size()) + ")");
  for (std::size_t i = 0; i < weights.size(); ++i)
    require_non_negative("fit weight[" + std::to_string(i) + "]", weights[i]);
  WeightedSamples s;
  for (std::size_t i = 0; i < curve.size() && curve.time[i] <= t_max; ++i) {
    double w = weights.empty() ? 1.0 : weights[i];
    if (weighting == FitWeighting::relative) w /= curve.modulus[i] * curve.modulus[i];
    if (w == 0.0) continue;
    s.t.push_back(curve.time[i]);
    s.y.push_back(curve.modulus[i]);
    s.w.push_back(w);
  }
  if (s.size() < min_points)
    throw InputError("number of weighted samples with t <= t_max", static_cast<double>(s.size()),
                     ">= " + std::to_string(min_points) + " (" + why + ")");
  return s;
}

} // namespace friction_law::model::detail
