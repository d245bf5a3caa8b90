#include "fe_demo/measure/bend_measurement.hpp"

#include <string>

namespace fe_demo::measure {

CircleFit fit_bend_arc(const Points& midline, std::size_t first, std::size_t last,
                       const BendMeasurementOptions& options) {
  if (last < first + 2 || last >= static_cast<std::size_t>(midline.cols()))
    throw FitError("bend arc: points " + std::to_string(first) + ".." + std::to_string(last) +
                   " must be at least 3 of the polyline's " + std::to_string(midline.cols()));
  const Points selected =
      midline.middleCols(static_cast<Eigen::Index>(first), static_cast<Eigen::Index>(last - first + 1));
  return options.centre_on_axis ? fit_circle_centre_on_axis(selected, options.axis_x) : fit_circle(selected);
}

BendMeasurement measure_bend_radius(const Points& midline, const BendMeasurementOptions& options) {
  const ArcSelection arc = select_constant_curvature_arc(midline, options.arc);
  return BendMeasurement{arc, fit_bend_arc(midline, arc.first, arc.last, options)};
}

} // namespace fe_demo::measure
