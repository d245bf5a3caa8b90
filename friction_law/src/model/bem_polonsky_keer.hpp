#pragma once
// Internal: Polonsky & Keer's (Wear 231, 1999) constrained conjugate gradients for the contact of a
// rigid flat with an elastic half-space, under load control (their algorithm) or with the flat held
// at a fixed height (the same iteration without the load constraint). Symbols as in bem_contact.hpp:
// gap g = z_f − h + u, u = K p / E*.
#include "bem_compliance.hpp"

#include <span>
#include <vector>

namespace friction_law::model::detail {

struct PkProblem {
  std::span<const double> heights; // h, nx·ny values
  double inverse_modulus;          // 1/E* [1/Pa]
  bool load_controlled;            // true: Σp = pressure_sum; false: the flat at flat_height
  double pressure_sum = 0.0;       // Σ p over cells [Pa] (= W/(dx dy))
  double flat_height = 0.0;        // z_f [m], heights' coordinate
  double tolerance;                // on the residual of BemOptions
  int max_iterations;
};

// The solve's work arrays (displacement, gap, direction), kept between the solves of one BemSolver:
// allocating and first touching them cost each 512² solve about a tenth of its time. (K t stays in
// the compliance's FFT buffer.)
struct PkWorkspace {
  std::vector<double> u, g, t;
};

struct PkResult {
  std::vector<double> pressure;         // p [Pa]
  std::span<const double> displacement; // u = K p / E* [m], recomputed exactly at the end (in the workspace)
  double flat_height;                   // z_f [m] (the load constraint's multiplier under load control)
  int iterations;
  double residual;
  bool converged;
};

// initial_pressure: nx·ny values >= 0; under load control with a positive sum (it is rescaled).
// The result's displacement lives in `work` until its next solve.
PkResult solve_polonsky_keer(Compliance& compliance, const PkProblem& problem, std::vector<double> initial_pressure,
                             PkWorkspace& work);

} // namespace friction_law::model::detail
