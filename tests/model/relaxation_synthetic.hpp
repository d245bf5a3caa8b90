#pragma once
// Generator of tests/data/relaxation_pu95_synthetic.csv: the 30 s Standard Linear Solid of the
// thesis's Table 4.2 (PU 95 Shore A: g1 = 6.43e7 Pa, g2 = 2.34e8 Pa, η1 = 1.49e9 Pa s) sampled every
// 0.25 s over 0–180 s, plus deterministic uniform noise in ±0.15 MPa (σ = 0.15/√3 ≈ 0.087 MPa,
// ≈ 0.15 % of ψ) from a SplitMix64 stream with a fixed seed, written in MPa with a unit header.
// Regenerate with: FRICTION_LAW_WRITE_TEST_DATA=1 build/bin/model_tests --gtest_filter='SyntheticData.*'
#include "friction_law/model/relaxation_curve.hpp"
#include "friction_law/model/relaxation_fit.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ostream>

namespace synthetic {

inline constexpr double g1 = 6.43e7, g2 = 2.34e8, eta1 = 1.49e9; // Table 4.2, t = 30 s
inline constexpr double dt = 0.25, t_end = 180.0;                // [s]
inline constexpr double noise_amplitude = 0.15e6;                // [Pa], uniform in ±amplitude
inline const double noise_sigma = noise_amplitude / std::sqrt(3.0);

// SplitMix64 (Steele, Lea & Flood 2014): fully specified, so the data are the same everywhere.
class SplitMix64 {
public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform_pm1() { return static_cast<double>(next() >> 11) * 0x1.0p-52 - 1.0; } // [-1, 1)

private:
  std::uint64_t state_;
};

// The curve of Table 4.2 (30 s) with `amplitude` noise; amplitude 0 gives the exact eq. 4.15.
inline friction_law::model::RelaxationCurve make_curve(double amplitude = noise_amplitude, double t_max = t_end) {
  SplitMix64 rng(20060101);
  friction_law::model::RelaxationCurve c;
  for (int i = 0; i * dt <= t_max + 1e-12; ++i) {
    const double t = i * dt;
    c.time.push_back(t);
    c.modulus.push_back(friction_law::model::sls_relaxation_modulus(g1, g2, eta1, t) + amplitude * rng.uniform_pm1());
  }
  return c;
}

// ψ(t) of any material sampled every dt over [0, t_end], without noise.
inline friction_law::model::RelaxationCurve sample_material(const friction_law::model::ViscoelasticMaterial& m,
                                                            double dt, double t_end) {
  friction_law::model::RelaxationCurve c;
  for (int i = 0; i * dt <= t_end + 1e-12; ++i) {
    c.time.push_back(i * dt);
    c.modulus.push_back(m.relaxation_modulus(i * dt));
  }
  return c;
}

inline void write_csv(std::ostream& out) {
  out << "# Synthetic relaxation curve of PU 95 Shore A: SLS of Table 4.2 (30 s fit),\n"
      << "# g1 = 6.43e7 Pa, g2 = 2.34e8 Pa, eta1 = 1.49e9 Pa s, plus uniform noise in +-0.15 MPa\n"
      << "# (SplitMix64, seed 20060101). Made by tests/model/relaxation_synthetic.hpp.\n"
      << "time_s,psi_MPa\n";
  const auto c = make_curve();
  char line[64];
  for (std::size_t i = 0; i < c.size(); ++i) {
    std::snprintf(line, sizeof line, "%.2f,%.6f\n", c.time[i], c.modulus[i] * 1e-6);
    out << line;
  }
}

} // namespace synthetic
