#pragma once
// Internal: the bridge from solve_contact(bem) to the boundary-element solver, defined in
// bem_spots.cpp. Kept free of the solver's own types so that contact_model.cpp does not need them.
#include "friction_law/model/contact_spots.hpp"
#include "friction_law/model/height_map.hpp"
#include "friction_law/model/pressure_spots.hpp"

namespace friction_law::model::detail {

struct BemContactOutcome {
  PressureSpots spots;
  HeightMap pressure;  // [Pa] as "heights", same grid as the surface
  double total_load;   // Σ p dA [N]
  double contact_area; // [m²]
  double mean_gap;     // [m]
  double max_pressure; // [Pa]
  int iterations;
  double residual;
};

// Load-controlled BEM solve with E* = 2/φ; throws NumericalError when it does not converge.
BemContactOutcome solve_bem_contact(const HeightMap& surface, double compliance, double total_load,
                                    const SpotOptions& spots, double relative_tolerance, int max_iterations);

} // namespace friction_law::model::detail
