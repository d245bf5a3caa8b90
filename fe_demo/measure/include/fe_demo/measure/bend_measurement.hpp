#pragma once
// The formed radius R_f of the strip: select the constant-curvature arc of its mid-line and fit
// a circle to the selected points (REFERENCES §4). In a half model the centre lies on the
// symmetry axis, and the fit constrained to it is the one to use.
#include "fe_demo/measure/arc_selection.hpp"
#include "fe_demo/measure/circle_fit.hpp"

namespace fe_demo::measure {

struct BendMeasurementOptions {
  ArcSelectionOptions arc;
  bool centre_on_axis = true; // half model: centre at (axis_x, b)
  double axis_x = 0.0;        // [m]
};

struct BendMeasurement {
  ArcSelection arc;
  CircleFit fit;
};

// `midline` ordered along the strip (one point per column, metres).
BendMeasurement measure_bend_radius(const Points& midline, const BendMeasurementOptions& options = {});

// The circle fit over points first..last (inclusive) of `midline`, given instead of selected:
// after springback the strip is re-measured over the nodes that formed the loaded arc, because
// its own curvature is no longer constant there (docs/fe-demo-measure.md, "After springback").
// Throws FitError if last < first + 2 or last is outside the polyline.
CircleFit fit_bend_arc(const Points& midline, std::size_t first, std::size_t last,
                       const BendMeasurementOptions& options = {});

} // namespace fe_demo::measure
