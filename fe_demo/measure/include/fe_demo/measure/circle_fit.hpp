#pragma once
// Circle fits to 2D points (docs/fe-demo-measure.md).
//  * kasa_fit:    algebraic, linear least squares on x² + y² + Bx + Cy + D. Kept as the
//                 reference for its known flaw: on short noisy arcs its radius is biased low.
//  * taubin_fit:  algebraic with Taubin's gradient normalisation (a 3×3 generalised eigen-
//                 problem); nearly unbiased, and a good start for the geometric fit.
//  * refine_geometric: Levenberg–Marquardt on the orthogonal distances ‖p − c‖ − R, the
//                 maximum-likelihood fit for isotropic Gaussian noise.
//  * fit_circle:  Taubin, then refine_geometric. The default.
//  * fit_circle_centre_on_axis: the centre constrained to the line x = axis_x (the symmetry
//                 axis of a half model). Linear in (b, R² − b²); refined geometrically.
// All throw FitError on degenerate input (fewer than three points, coincident, collinear).
#include "fe_demo/measure/circle.hpp"

namespace fe_demo::measure {

struct GeometricFitOptions {
  int max_iterations = 100;
  double step_tolerance = 1e-13; // stop when the step is below this times the radius
};

Circle kasa_fit(const Points& points);
Circle taubin_fit(const Points& points);
CircleFit refine_geometric(const Points& points, const Circle& start, const GeometricFitOptions& options = {});
CircleFit fit_circle(const Points& points, const GeometricFitOptions& options = {});

// Centre at (axis_x, b). `refine` = false returns the linear (algebraic) solution.
CircleFit fit_circle_centre_on_axis(const Points& points, double axis_x = 0.0, bool refine = true,
                                    const GeometricFitOptions& options = {});

} // namespace fe_demo::measure
