#include "fe_demo/measure/springback.hpp"

#include "fe_demo/measure/bend_measurement.hpp"

#include <cmath>
#include <exception>
#include <utility>

namespace fe_demo::measure {
namespace {

Points as_points(const Midline& midline) {
  Points pts(2, static_cast<Eigen::Index>(midline.size()));
  for (std::size_t i = 0; i < midline.size(); ++i) pts.col(static_cast<Eigen::Index>(i)) = midline[i];
  return pts;
}

} // namespace

FormedArc formed_arc(const Midline& midline) {
  if (midline.size() < 5) return {};
  try {
    const BendMeasurement m = measure_bend_radius(as_points(midline));
    return {true, m.arc.first, m.arc.last, m.fit.circle.radius, m.fit.arc_angle};
  } catch (const std::exception&) {
    return {}; // no curved arc: reported as null
  }
}

double radius_over(const FormedArc& arc, const Midline& midline) {
  if (!arc.found || arc.last >= midline.size()) return std::nan("");
  try {
    return fit_bend_arc(as_points(midline), arc.first, arc.last).circle.radius;
  } catch (const std::exception&) {
    return std::nan("");
  }
}

void Springback::measure_loaded(Midline midline) {
  loaded_ = std::move(midline);
  loaded_arc_ = formed_arc(loaded_);
}

void Springback::measure_released(Midline midline) {
  released_ = std::move(midline);
  radius_ = radius_over(loaded_arc_, released_);
  reselected_radius_ = formed_arc(released_).radius;
}

} // namespace fe_demo::measure
