// Laplace domain, as in viscoelastic.cpp but the other way round: s ψ̄(s) = E∞ + Σ E_k sρ_k/(1 + sρ_k)
// and s φ̄(s) = 1/(s ψ̄(s)). With x = −s, h(x) = E∞ − Σ E_k xρ_k/(1 − xρ_k) falls monotonically
// between its poles x = 1/ρ_k (h' = −Σ E_k ρ_k/(1 − xρ_k)² < 0) and starts at h(0) = E∞ > 0, so it has
// one root in (0, 1/ρ_1) and one in each (1/ρ_k, 1/ρ_{k+1}) (ρ sorted longest first) — n roots in all,
// none beyond 1/ρ_n where h → E∞ + Σ E_k > 0. Each root x_i gives a Kelvin branch with retardation
// time λ_i = 1/x_i and compliance J_i = 1/(x_i |h'(x_i)|); J0 = 1/(E∞ + Σ E_k) = 1/ψ(0).
#include "friction_law/model/relaxation_series.hpp"

#include "friction_law/model/input_error.hpp"

#include <algorithm>
#include <array>
#include <string>

namespace friction_law::model {
namespace {

// Bisection on a function that falls from > 0 at lo to < 0 at hi; 200 halvings reach rounding.
template <class F> double falling_root(F h, double lo, double hi) {
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (h(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

} // namespace

ViscoelasticMaterial material_from_relaxation_series(double relaxed_modulus, std::span<const MaxwellBranch> branches) {
  require_positive("relaxed modulus E_inf", relaxed_modulus);
  if (branches.size() > max_kelvin_branches)
    throw InputError("number of Maxwell branches", static_cast<double>(branches.size()),
                     "[0, " + std::to_string(max_kelvin_branches) + "]");
  std::array<MaxwellBranch, max_kelvin_branches> m{};
  std::copy(branches.begin(), branches.end(), m.begin());
  const std::size_t n = branches.size();
  double psi0 = relaxed_modulus;
  for (std::size_t k = 0; k < n; ++k) {
    require_positive("Maxwell branch modulus E_k", m[k].modulus);
    require_positive("Maxwell branch relaxation time rho_k", m[k].relaxation_time);
    psi0 += m[k].modulus;
  }
  std::sort(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(n),
            [](const MaxwellBranch& a, const MaxwellBranch& b) { return a.relaxation_time > b.relaxation_time; });
  for (std::size_t k = 1; k < n; ++k)
    if (!(m[k].relaxation_time < m[k - 1].relaxation_time))
      throw InputError("Maxwell branch relaxation time rho_k", m[k].relaxation_time,
                       "distinct from the other branches");
  auto h = [&](double x) {
    double v = relaxed_modulus;
    for (std::size_t k = 0; k < n; ++k) v -= m[k].modulus * x * m[k].relaxation_time / (1.0 - x * m[k].relaxation_time);
    return v;
  };
  auto slope = [&](double x) { // |h'(x)|
    double v = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double d = 1.0 - x * m[k].relaxation_time;
      v += m[k].modulus * m[k].relaxation_time / (d * d);
    }
    return v;
  };
  std::array<KelvinBranch, max_kelvin_branches> kelvin{};
  for (std::size_t i = 0; i < n; ++i) {
    const double lo = i == 0 ? 0.0 : 1.0 / m[i - 1].relaxation_time;
    const double x = falling_root(h, lo, 1.0 / m[i].relaxation_time);
    kelvin[i] = KelvinBranch{1.0 / (x * slope(x)), 1.0 / x};
  }
  return ViscoelasticMaterial::prony(1.0 / psi0, std::span<const KelvinBranch>(kelvin.data(), n));
}

} // namespace friction_law::model
