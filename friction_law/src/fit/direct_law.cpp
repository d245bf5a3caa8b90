#include "friction_law/fit/direct_law.hpp"

#include "friction_law/fit/law_accuracy.hpp"

#include <cmath>

namespace friction_law::fit {

DirectLaw::DirectLaw(SweepConfig config) : config_(std::move(config)) {}

namespace {
bool inside(const LogAxis& a, double x) { return x >= a.min && x <= a.max; }
} // namespace

runtime::Evaluation DirectLaw::evaluate(double p_n, double R_a, double E) const noexcept {
  runtime::Evaluation e;
  if (!(std::isfinite(p_n) && p_n > 0.0 && std::isfinite(R_a) && R_a > 0.0 && std::isfinite(E) && E > 0.0)) {
    e.status = runtime::Status::invalid_input;
    return e;
  }
  try {
    constexpr double h = 0.01; // ln p_n step: smooth enough for the model, small against its curvature
    const DirectValues at = direct_values(config_, {p_n, R_a, E});
    const DirectValues up = direct_values(config_, {p_n * std::exp(h), R_a, E});
    const DirectValues down = direct_values(config_, {p_n * std::exp(-h), R_a, E});
    const double dp = p_n * (std::exp(h) - std::exp(-h));
    e.tau_s = at.shear_strength;
    e.mu_s = e.tau_s / p_n;
    e.delta_l = at.limiting_displacement;
    e.dtau_dp = (up.shear_strength - down.shear_strength) / dp;
    e.dmu_dp = (e.dtau_dp - e.mu_s) / p_n; // d(τ/p)/dp
    e.ddelta_dp = (up.limiting_displacement - down.limiting_displacement) / dp;
    e.in_range = inside(config_.pressure, p_n) && inside(config_.roughness, R_a) && inside(config_.modulus, E);
    const bool finite = std::isfinite(e.tau_s) && std::isfinite(e.dtau_dp) && std::isfinite(e.delta_l) &&
                        std::isfinite(e.ddelta_dp) && std::isfinite(e.dmu_dp);
    // Outside the configuration's axes the model still applies; it is reported as extrapolated.
    e.status =
        !finite ? runtime::Status::numerical_error : (e.in_range ? runtime::Status::ok : runtime::Status::extrapolated);
    if (!finite) e = runtime::Evaluation{0, 0, 0, 0, 0, 0, false, runtime::Status::numerical_error};
  } catch (...) {
    e = runtime::Evaluation{0, 0, 0, 0, 0, 0, false, runtime::Status::numerical_error};
  }
  return e;
}

} // namespace friction_law::fit
