#include "fe_demo/contact/rigid_surface.hpp"

#include "friction_law/errors/input_error.hpp"

#include <cmath>

namespace fe_demo::contact {
namespace {

void require_finite(const char* parameter, double value) {
  if (!std::isfinite(value)) throw friction_law::InputError(parameter, value, "finite");
}

} // namespace

void validate(const PunchSurface& s) {
  friction_law::require_positive("punch nose radius (m)", s.nose_radius);
  require_finite("punch tip y (m)", s.tip_y);
}

void validate(const CylinderSurface& s) {
  friction_law::require_positive("cylinder radius (m)", s.radius);
  require_finite("cylinder centre x (m)", s.centre.x());
  require_finite("cylinder centre y (m)", s.centre.y());
}

void validate(const PlaneSurface& s) { require_finite("plane y (m)", s.y); }

void throw_at_circle_centre(const Eigen::Vector2d& centre, double radius) {
  throw friction_law::NumericalError("contact point at the centre (" + friction_law::format_number(centre.x()) + ", " +
                                     friction_law::format_number(centre.y()) + ") m of a rigid circle of radius " +
                                     friction_law::format_number(radius) +
                                     " m: the normal is undefined (penetration of a whole radius)");
}

void require_finite_point(double x, double y) {
  require_finite("contact point x (m)", x);
  require_finite("contact point y (m)", y);
}

void require_finite_gap(double gap) {
  if (!std::isfinite(gap))
    throw friction_law::NumericalError("rigid surface: the gap overflowed (" + friction_law::format_number(gap) +
                                       " m); the point lies impossibly far from the tool");
}

} // namespace fe_demo::contact
