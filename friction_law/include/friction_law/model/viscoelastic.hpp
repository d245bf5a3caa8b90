#pragma once
// Linear viscoelastic bulk of the rubber (thesis §4.2.1), in Johnson's shear convention:
// for an incompressible body φ = 1/(2G), so Hertz against a rigid flat uses E*(t) = 2/φ(t).
//
// The material is a generalised Kelvin (Prony) creep series
//   φ(t) = J0 + Σ_i J_i (1 − exp(−t/λ_i)),
// of which the Standard Linear Solid (eq. 4.13–4.15) is the one-branch case with
// J0 = 1/g1, J1 = 1/g2, λ1 = η1/g2.
#include <array>
#include <cstddef>
#include <span>

namespace friction_law::model {

// One Kelvin–Voigt element of the creep series.
struct KelvinBranch {
  double compliance;       // J_i [1/Pa]
  double retardation_time; // λ_i [s]
};

// One Maxwell element of the equivalent relaxation series ψ(t) = E∞ + Σ E_k exp(−t/ρ_k).
struct MaxwellBranch {
  double modulus;         // E_k [Pa]
  double relaxation_time; // ρ_k [s]
};

inline constexpr std::size_t max_kelvin_branches = 8;

class ViscoelasticMaterial {
public:
  // Standard Linear Solid: spring g1 in series with (spring g2 ∥ dashpot η1), eq. 4.13.
  static ViscoelasticMaterial standard_linear_solid(double g1, double g2, double eta1);
  // No creep: φ(t) = 1/g1 for all t.
  static ViscoelasticMaterial elastic(double g1);
  // Generalised Kelvin series; at most max_kelvin_branches branches.
  static ViscoelasticMaterial prony(double instantaneous_compliance, std::span<const KelvinBranch> branches);

  // φ(t) [1/Pa] for t >= 0 (eq. 4.14 for the SLS).
  double creep_compliance(double t) const;
  // dφ/dt [1/(Pa s)].
  double creep_compliance_rate(double t) const;
  // ψ(t) [Pa] (eq. 4.15 for the SLS); exact interconversion of the Prony series.
  double relaxation_modulus(double t) const;

  double instantaneous_compliance() const noexcept { return j0_; } // φ(0) = 1/g1
  double relaxed_compliance() const noexcept;                      // φ(∞) = (g1+g2)/(g1 g2)
  // Young's modulus of the instantaneous response, E = 3/(2 φ(0)) (ν = 0.5); 1.5 g1 for the SLS.
  double instantaneous_youngs_modulus() const noexcept { return 1.5 / j0_; }

  std::span<const KelvinBranch> kelvin_branches() const noexcept { return {kelvin_.data(), n_}; }
  // The relaxation series equivalent to the creep series (same number of branches).
  std::span<const MaxwellBranch> maxwell_branches() const noexcept { return {maxwell_.data(), n_}; }
  double relaxed_modulus() const noexcept { return e_inf_; } // ψ(∞) = 1/φ(∞)

  // Same material with every retardation time multiplied by shift_factor (> 0): time–temperature
  // superposition, see wlf.hpp.
  ViscoelasticMaterial time_shifted(double shift_factor) const;
  // Same material with every compliance divided by stiffness_factor (> 0): retardation times kept.
  ViscoelasticMaterial stiffness_scaled(double stiffness_factor) const;

private:
  ViscoelasticMaterial() = default;
  void compute_relaxation_series();

  double j0_ = 0.0;
  std::size_t n_ = 0;
  std::array<KelvinBranch, max_kelvin_branches> kelvin_{};
  std::array<MaxwellBranch, max_kelvin_branches> maxwell_{};
  double e_inf_ = 0.0;
};

} // namespace friction_law::model
