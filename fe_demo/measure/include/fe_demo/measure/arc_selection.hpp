#pragma once
// The constant-curvature arc of a strip mid-line (docs/fe-demo-measure.md, "Arc selection").
// Local curvature at point i is that of the circle through points i − s, i, i + s (s the
// stencil), signed: positive when the polyline turns anticlockwise. The arc is the longest run
// of consecutive points whose local curvatures all lie within ±tolerance (relative) of a common
// value and are of one sign and at least min_curvature in magnitude.
#include "fe_demo/measure/circle.hpp"

#include <cstddef>

namespace fe_demo::measure {

struct ArcSelectionOptions {
  int stencil = 2;                   // s: points i ± s define the local circle (s ≥ 1)
  double curvature_tolerance = 0.05; // all local curvatures within ±5 % of the run's midrange
  double min_curvature = 1.0;        // [1/m]: flatter than R = 1 m counts as straight
  std::size_t min_points = 5;        // a shorter run is not an arc
};

struct ArcSelection {
  std::size_t first;       // first point of the arc (index into the polyline)
  std::size_t last;        // last point, inclusive
  double median_curvature; // of the local curvatures inside the run [1/m], signed
  double min_curvature;    // smallest local curvature in the run (signed)
  double max_curvature;    // largest
};

// Signed curvature at each point (NaN for the first and last s points, which have no stencil).
Eigen::VectorXd local_curvatures(const Points& polyline, int stencil);

// Throws FitError if the polyline is too short or has no curved run of min_points points.
ArcSelection select_constant_curvature_arc(const Points& polyline, const ArcSelectionOptions& options = {});

} // namespace fe_demo::measure
