#include "fe_demo/contact/rigid_contact.hpp"

#include "fe_demo/contact/contact_activity.hpp"

#include "friction_law/errors/input_error.hpp"

#include <cmath>

namespace fe_demo::contact {
namespace {

using D = Dual<2>; // the two coordinates of x

void require_finite(const char* parameter, const Eigen::Vector2d& v) {
  for (int i = 0; i < 2; ++i)
    if (!std::isfinite(v[i])) throw friction_law::InputError(parameter, v[i], "finite");
}

void validate_input(const RigidContactInput& in) {
  require_finite("contact point x (m)", in.x);
  require_finite("contact point x_start (m)", in.x_start);
  require_finite("rigid surface increment (m)", in.rigid_increment);
  friction_law::require_positive("contact weight (m)", in.weight);
  friction_law::require_positive("penalty (Pa/m)", in.normal.penalty);
  friction_law::require_non_negative("penalty smoothing (m)", in.normal.smoothing);
}

void require_finite_result(const RigidContactResult& r) {
  const bool finite = r.force.allFinite() && r.dforce_dx.allFinite() && std::isfinite(r.pressure) &&
                      std::isfinite(r.traction) && std::isfinite(r.slip_increment) && std::isfinite(r.gap);
  if (!finite)
    throw friction_law::NumericalError("rigid contact point: non-finite force or tangent at gap " +
                                       friction_law::format_number(r.gap) + " m");
}

void store_force(const Vec2<D>& f, RigidContactResult& r) {
  r.force = value_of(f);
  for (int j = 0; j < 2; ++j) {
    r.dforce_dx(0, j) = f.x.grad[j];
    r.dforce_dx(1, j) = f.y.grad[j];
  }
}

template <class Surface>
RigidContactResult contact_point(const Surface& surface, const RigidContactInput& in, const FrictionSettings& friction,
                                 const ContactPointState& committed) {
  validate(surface);
  validate_input(in);
  const Vec2<D> x{D::variable(in.x.x(), 0), D::variable(in.x.y(), 1)};
  const SurfacePoint<D> sp = closest_point(surface, x);

  RigidContactResult r{};
  r.gap = sp.gap.value;
  r.normal = value_of(sp.normal);
  r.tangent = value_of(sp.tangent);
  r.dforce_dx.setZero();
  r.force.setZero();
  if (!is_closed(sp.gap.value, in.activity)) {
    r.trial = released(committed);
    r.law_status = FRICTION_LAW_OK;
    require_finite_result(r);
    return r;
  }

  const D pressure = normal_pressure(sp.gap, in.normal); // < 0 only when held closed
  const Vec2<double> relative_motion = to_vec2(in.x_start + in.rigid_increment);
  const D slip = dot(sp.tangent, x - relative_motion);
  const FrictionResponse f = update_friction(friction, pressure.value, slip.value, committed.slip);
  const D tau = traction_dual(f, pressure, slip);
  store_force(in.weight * (pressure * sp.normal - tau * sp.tangent), r);

  r.pressure = pressure.value;
  r.traction = f.traction;
  r.slip_increment = slip.value;
  r.active = true;
  r.trial = committed;
  r.trial.slip = f.state;
  r.trial.active = true;
  r.law_status = f.law_status;
  r.mu = f.mu;
  r.dissipation_increment = f.dissipation_increment;
  require_finite_result(r);
  return r;
}

} // namespace

RigidContactResult rigid_contact_point(const PunchSurface& surface, const RigidContactInput& in,
                                       const FrictionSettings& friction, const ContactPointState& committed) {
  return contact_point(surface, in, friction, committed);
}

RigidContactResult rigid_contact_point(const CylinderSurface& surface, const RigidContactInput& in,
                                       const FrictionSettings& friction, const ContactPointState& committed) {
  return contact_point(surface, in, friction, committed);
}

RigidContactResult rigid_contact_point(const PlaneSurface& surface, const RigidContactInput& in,
                                       const FrictionSettings& friction, const ContactPointState& committed) {
  return contact_point(surface, in, friction, committed);
}

} // namespace fe_demo::contact
