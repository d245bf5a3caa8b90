#include "friction_law/model/random_surface_theory.hpp"

#include "friction_law/model/input_error.hpp"

#include <cmath>
#include <numbers>

namespace friction_law::model {

SummitPrediction nayak_summit_prediction(const SpectralMoments& m) {
  require_positive("m0", m.m0);
  require_positive("m2", m.m2);
  require_positive("m4", m.m4);
  const double alpha = m.m0 * m.m4 / (m.m2 * m.m2);
  constexpr double nayak_constant = 0.8968; // σ_s² = (1 − 0.8968/α) m0 (Nayak 1971)
  if (!(alpha > nayak_constant)) throw InputError("alpha", alpha, "> 0.8968 (Nayak's σ_s² would be negative)");
  const double pi = std::numbers::pi;
  SummitPrediction p{};
  p.density = m.m4 / (6.0 * pi * std::sqrt(3.0) * m.m2);
  p.mean_curvature = 8.0 / 3.0 * std::sqrt(m.m4 / pi);
  p.mean_height = 4.0 * std::sqrt(m.m0 / (pi * alpha));
  p.sigma = std::sqrt((1.0 - nayak_constant / alpha) * m.m0);
  return p;
}

} // namespace friction_law::model
