#include "friction_law/model/viscoelastic.hpp"

#include "friction_law/model/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace friction_law::model {

ViscoelasticMaterial ViscoelasticMaterial::standard_linear_solid(double g1, double g2, double eta1) {
  require_positive("g1", g1);
  require_positive("g2", g2);
  require_positive("eta1", eta1);
  const KelvinBranch branch{1.0 / g2, eta1 / g2}; // retardation time T2 = η/g2 (eq. 4.14)
  return prony(1.0 / g1, std::span<const KelvinBranch>(&branch, 1));
}

ViscoelasticMaterial ViscoelasticMaterial::elastic(double g1) { return prony(1.0 / g1, {}); }

ViscoelasticMaterial ViscoelasticMaterial::prony(double instantaneous_compliance,
                                                 std::span<const KelvinBranch> branches) {
  require_positive("instantaneous compliance J0", instantaneous_compliance);
  if (branches.size() > max_kelvin_branches)
    throw InputError("number of Kelvin branches", static_cast<double>(branches.size()),
                     "[0, " + std::to_string(max_kelvin_branches) + "]");
  ViscoelasticMaterial m;
  m.j0_ = instantaneous_compliance;
  for (const auto& b : branches) {
    require_positive("Kelvin branch compliance J_i", b.compliance);
    require_positive("Kelvin branch retardation time lambda_i", b.retardation_time);
    m.kelvin_[m.n_++] = b;
  }
  // Longest retardation time first: the interconversion brackets rely on that order.
  std::sort(m.kelvin_.begin(), m.kelvin_.begin() + static_cast<std::ptrdiff_t>(m.n_),
            [](const KelvinBranch& a, const KelvinBranch& b) { return a.retardation_time > b.retardation_time; });
  m.compute_relaxation_series();
  return m;
}

double ViscoelasticMaterial::creep_compliance(double t) const {
  double phi = j0_;
  for (std::size_t i = 0; i < n_; ++i) phi += kelvin_[i].compliance * -std::expm1(-t / kelvin_[i].retardation_time);
  return phi;
}

double ViscoelasticMaterial::creep_compliance_rate(double t) const {
  double rate = 0.0;
  for (std::size_t i = 0; i < n_; ++i)
    rate += kelvin_[i].compliance / kelvin_[i].retardation_time * std::exp(-t / kelvin_[i].retardation_time);
  return rate;
}

double ViscoelasticMaterial::relaxed_compliance() const noexcept {
  double phi = j0_;
  for (std::size_t i = 0; i < n_; ++i) phi += kelvin_[i].compliance;
  return phi;
}

double ViscoelasticMaterial::relaxation_modulus(double t) const {
  double psi = e_inf_;
  for (std::size_t k = 0; k < n_; ++k) psi += maxwell_[k].modulus * std::exp(-t / maxwell_[k].relaxation_time);
  return psi;
}

// Exact interconversion. In Laplace space s·φ̄(s) = J0 + Σ J_i/(1 + s λ_i) and ψ̄(s) = 1/(s² φ̄(s)).
// With x = −s, f(x) = J0 + Σ J_i/(1 − x λ_i) rises monotonically between its poles x = 1/λ_i, so it
// has exactly one root x_k in each interval (1/λ_k, 1/λ_{k+1}) and in (1/λ_n, ∞). The residues give
// ψ(t) = 1/f(0) + Σ_k exp(−x_k t) / (x_k f'(x_k)); for one branch this is eq. 4.15.
void ViscoelasticMaterial::compute_relaxation_series() {
  e_inf_ = 1.0 / relaxed_compliance();
  auto f = [this](double x) {
    double v = j0_;
    for (std::size_t i = 0; i < n_; ++i) v += kelvin_[i].compliance / (1.0 - x * kelvin_[i].retardation_time);
    return v;
  };
  auto df = [this](double x) {
    double v = 0.0;
    for (std::size_t i = 0; i < n_; ++i) {
      const double d = 1.0 - x * kelvin_[i].retardation_time;
      v += kelvin_[i].compliance * kelvin_[i].retardation_time / (d * d);
    }
    return v;
  };
  for (std::size_t k = 0; k < n_; ++k) {
    double lo = 1.0 / kelvin_[k].retardation_time;
    double hi = (k + 1 < n_) ? 1.0 / kelvin_[k + 1].retardation_time : 0.0;
    if (k + 1 == n_) { // last interval is unbounded: expand until f(hi) > 0
      hi = 2.0 * lo;
      while (f(hi) <= 0.0) hi *= 2.0;
    }
    // Bisection on a monotone function with a sign change; 200 halvings reach machine precision.
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (f(mid) < 0.0 ? lo : hi) = mid;
    }
    const double x = 0.5 * (lo + hi);
    maxwell_[k] = MaxwellBranch{1.0 / (x * df(x)), 1.0 / x};
  }
}

ViscoelasticMaterial ViscoelasticMaterial::time_shifted(double shift_factor) const {
  require_positive("time shift factor a_T", shift_factor);
  std::array<KelvinBranch, max_kelvin_branches> shifted = kelvin_;
  for (std::size_t i = 0; i < n_; ++i) shifted[i].retardation_time *= shift_factor;
  return prony(j0_, std::span<const KelvinBranch>(shifted.data(), n_));
}

ViscoelasticMaterial ViscoelasticMaterial::stiffness_scaled(double stiffness_factor) const {
  require_positive("stiffness factor", stiffness_factor);
  std::array<KelvinBranch, max_kelvin_branches> scaled = kelvin_;
  for (std::size_t i = 0; i < n_; ++i) scaled[i].compliance /= stiffness_factor;
  return prony(j0_ / stiffness_factor, std::span<const KelvinBranch>(scaled.data(), n_));
}

} // namespace friction_law::model
