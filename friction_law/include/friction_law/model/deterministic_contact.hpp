#pragma once
// Deterministic multi-asperity contact without bulk deformation (thesis §5.2.1, app. A): a rigid
// flat at separation d from the mean plane of a height map. The contact spots are the connected
// regions of overlap z > d (contact_spots.hpp); adjacent asperities merge into one "equivalent
// asperity" as d falls. Each spot becomes an elliptic paraboloid with the same contact area A and
// overlap volume V (load and energy equivalence, app. A):
//   R_x = A² / (4 π V λ)                (eq. A.1)
//   R_y = R_x λ²                        (eq. A.2)
//   z   = d + (L_x/2)² / (2 R_x)        (eq. A.3)
// with λ = L_y/L_x the ellipticity (axis ratio along y over x, from the second moments of area,
// since an ellipse of semi-axes a_x, a_y has ⟨x²⟩ = a_x²/4) and L_x = 2 sqrt(A/(π λ)) the x-diameter
// of the ellipse of area A and ratio λ. Together these give the indentation δ = z − d = 2V/A and
// the equivalent radius R = sqrt(R_x R_y) = A²/(4 π V), whatever λ is.
//
// Normal load of a spot: viscoelastic Hertz with the equivalent radius under load control at time
// t (eq. B.3, as in the statistical model eq. 5.4), F = (8/3) R^{1/2} δ^{3/2} / φ(t); its contact
// radius a = sqrt(R δ) (so the Hertz area π a² = A/2, half the geometric overlap) and peak pressure
// p0 = 3F/(2π a²).
//
// Because each spot's load goes as V/sqrt(A), the total load drops when spots merge (two equal
// spots lose a factor 1/sqrt(2)) and by ~dA/(2A) each time a grid cell joins a spot; between those
// events it rises as the flat comes down. The separation for a given load is therefore the first
// crossing met when the flat is lowered from the highest point: a downward scan brackets it, then
// a bracketed root finder (on a continuous, rising stretch of F(d)) solves it.
#include "friction_law/model/contact_spots.hpp"
#include "friction_law/model/height_map.hpp"

#include <cstddef>
#include <vector>

namespace friction_law::model {

struct EquivalentAsperity {
  std::size_t cells;             // grid cells of the spot
  double overlap_area;           // A_asp: area of the spot at the cut [m²]
  double volume;                 // V_asp: overlap volume above the cut [m³]
  double ellipticity;            // λ = L_y / L_x [-]
  double radius_x;               // R_x, eq. A.1 [m]
  double radius_y;               // R_y, eq. A.2 [m]
  double equivalent_radius;      // R = sqrt(R_x R_y) [m]
  double height;                 // z of eq. A.3, from the mean plane [m]
  double indentation;            // δ = z − d [m]
  double load;                   // F [N]
  double contact_radius;         // Hertz a = sqrt(R δ) [m]
  double contact_area;           // π a² [m²]
  double peak_pressure;          // p0 [Pa]
  double centroid_x, centroid_y; // [m]
  bool wraps;                    // periodic maps: the spot percolates round the map
};

// Eq. A.1–A.3 and Hertz for one spot cut at separation d (relative to the map's mean plane),
// with the creep compliance φ(t) [1/Pa] (φ = 2/E* for an elastic body).
EquivalentAsperity equivalent_asperity(const SpotMoments& spot, double separation, double compliance);

struct DeterministicContact {
  double separation;    // d from the mean plane of the map [m]
  double load;          // Σ F [N]
  double real_area;     // Σ π a² [m²]
  double overlap_area;  // Σ A_asp [m²]
  double nominal_area;  // map area nx dx ny dy [m²]
  double area_fraction; // real_area / nominal_area
  double peak_pressure; // largest p0 [Pa]
  int iterations;       // load evaluations the search for d made (0 when the separation is given)
  // Under load only: the largest load met on the way down (scan points below the requested load),
  // and whether the load fell below 95 % of it before the flat carried the requested load or one
  // spot covers more than a fifth of the map in overlap. Merging makes the equivalent-asperity
  // load peak once the overlap percolates (near a quarter of the map in overlap); a larger load
  // is only carried with the flat below most of the map, far outside the model's range.
  double scan_peak_load = 0.0;
  bool passed_load_maximum = false;
  std::vector<EquivalentAsperity> asperities;
  std::vector<int> labels; // spot index per cell (−1 outside), HeightMap layout
};

// The contact at separation d from the mean plane.
DeterministicContact deterministic_contact_at_separation(const HeightMap& surface, double separation, double compliance,
                                                         const SpotOptions& options = {});

// The contact that carries `load` [N] (> 0): the largest separation at which the flat, lowered
// from the highest point of the map, carries it. Throws InputError for a bad load or compliance,
// NumericalError when no separation carries it.
DeterministicContact deterministic_contact_under_load(const HeightMap& surface, double load, double compliance,
                                                      const SpotOptions& options = {},
                                                      double relative_tolerance = 1e-10);

} // namespace friction_law::model
