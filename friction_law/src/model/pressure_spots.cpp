#include "friction_law/model/pressure_spots.hpp"

#include "friction_law/model/input_error.hpp"

#include <cmath>
#include <numbers>

namespace friction_law::model {

PressureSpots spots_from_pressure(const SpotField& pressure, double compliance, const SpotOptions& options) {
  require_positive("compliance", compliance);
  SpotLabelling l = find_spots(pressure, 0.0, options);
  PressureSpots out;
  out.labels = std::move(l.labels);
  for (const auto& m : l.spots) {
    PressureSpot s{};
    s.moments = m;
    s.load = m.excess;
    s.contact_area = m.area;
    s.contact_radius = std::sqrt(m.area / std::numbers::pi);
    const double a = s.contact_radius;
    s.equivalent_radius = 8.0 * a * a * a / (3.0 * s.load * compliance); // eq. B.3 solved for R
    s.peak_pressure = m.peak;
    require_finite_result("pressure spot radius", s.equivalent_radius);
    out.spots.push_back(s);
  }
  return out;
}

} // namespace friction_law::model
