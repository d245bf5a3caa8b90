#pragma once
// Contact spots of a computed pressure field (a boundary-element solution, thesis §5.2.1 "with
// bulk deformation", Fig. 5.19): the connected regions where p > 0, each with its load
// F = Σ p dx dy and area A = cells · dx dy. Each spot is then given the radius of the Hertz
// sphere that carries F on the same area at time t: with a = sqrt(A/π), a³ = 3 R F φ / 8
// (eq. B.3), so R = 8 a³ / (3 F φ). That radius and load make it one single asperity for the
// static friction model (deterministic_friction.hpp).
#include "friction_law/model/contact_spots.hpp"

#include <vector>

namespace friction_law::model {

struct PressureSpot {
  SpotMoments moments;      // area, load (= excess), centroid, second moments
  double load;              // Σ p dA [N]
  double contact_area;      // A [m²]
  double contact_radius;    // a = sqrt(A/π) [m]
  double equivalent_radius; // R = 8 a³ / (3 F φ) [m]
  double peak_pressure;     // largest p in the spot [Pa]
};

struct PressureSpots {
  std::vector<PressureSpot> spots;
  std::vector<int> labels; // spot index per cell, −1 outside the contact set
};

// Spots of a pressure field [Pa] with the creep compliance φ [1/Pa] that the solution used
// (φ = 2/E*). Cells with p <= 0 are out of contact.
PressureSpots spots_from_pressure(const SpotField& pressure, double compliance, const SpotOptions& options = {});

} // namespace friction_law::model
