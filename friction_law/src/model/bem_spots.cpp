// Adapter from the boundary-element solver (bem_contact.hpp) to the contact models: solves the
// load-controlled contact with E* = 2/φ(t) and extracts the spots of the contact set (p > 0).
#include "bem_contact_model.hpp"

#include "friction_law/model/bem_contact.hpp"
#include "friction_law/model/input_error.hpp"

#include <string>

namespace friction_law::model::detail {

BemContactOutcome solve_bem_contact(const HeightMap& surface, double compliance, double total_load,
                                    const SpotOptions& spots, double relative_tolerance, int max_iterations) {
  BemOptions options;
  options.periodic = spots.periodic;
  options.relative_tolerance = relative_tolerance;
  options.max_iterations = max_iterations;
  const BemSolution s = solve_bem_under_load(surface, 2.0 / compliance, total_load, options);
  if (!s.converged) // a failed solve is an error with its residual, never a result
    throw NumericalError("BEM solve did not converge: residual " + std::to_string(s.residual) + " after " +
                         std::to_string(s.iterations) + " iterations");
  BemContactOutcome out{spots_from_pressure({s.nx, s.ny, s.dx, s.dy, s.pressure}, compliance, spots),
                        HeightMap(s.nx, s.ny, s.dx, s.dy, s.pressure),
                        s.total_load,
                        s.contact_area,
                        s.mean_gap,
                        s.max_pressure,
                        s.iterations,
                        s.residual};
  return out;
}

} // namespace friction_law::model::detail
