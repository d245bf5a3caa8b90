#pragma once
// Rigid analytic tool surfaces of the plane forming model and the closest point of a point x
// of the deformable body, templated on the scalar so that Dual<N> gives exact derivatives.
//
// Conventions (all surfaces):
//  - gap g > 0 separated, g < 0 penetrating (signed distance to the surface, in m);
//  - normal n: unit, out of the rigid body towards the deformable one;
//  - tangent t = (n_y, -n_x): n turned clockwise by 90 degrees. On the plane (n = (0, 1)),
//    t = (1, 0); under the punch nose (n = (0, -1)), t = (-1, 0). The slip increment and the
//    friction traction are measured along this t.
#include "fe_demo/contact/vec2.hpp"

#include <Eigen/Core>

namespace fe_demo::contact {

// The punch of the half model: the symmetry axis is x = 0; the punch is the disk of radius R
// around (0, tip_y + R) together with the flank strip {0 <= x <= R, y >= tip_y + R}; the
// deformable body lies outside it (below and beside). tip_y [m] moves with the stroke.
// Points are expected at x >= 0 (the half model); x < 0 is the mirror image and not checked.
struct PunchSurface {
  double nose_radius; // R [m], > 0
  double tip_y;       // lowest point of the nose [m]
  double centre_y() const { return tip_y + nose_radius; }
};

// A rigid cylinder (a circle in the plane); the body lies outside it.
struct CylinderSurface {
  Eigen::Vector2d centre; // [m]
  double radius;          // [m], > 0
};

// The rigid half-plane y <= y0; the body lies above it.
struct PlaneSurface {
  double y; // y0 [m]
};

template <Scalar T> struct SurfacePoint {
  T gap;
  Vec2<T> normal;
  Vec2<T> tangent;
};

// Throw friction_law::InputError for non-finite or non-positive parameters.
void validate(const PunchSurface& s);
void validate(const CylinderSurface& s);
void validate(const PlaneSurface& s);

// A point at the centre of a circle has no normal: friction_law::NumericalError.
[[noreturn]] void throw_at_circle_centre(const Eigen::Vector2d& centre, double radius);
// friction_law::InputError for a non-finite point.
void require_finite_point(double x, double y);
// friction_law::NumericalError for a gap that overflowed (a point near 1e308 m).
void require_finite_gap(double gap);

template <Scalar T> SurfacePoint<T> checked(const SurfacePoint<T>& p) {
  require_finite_gap(value_of(p.gap));
  return p;
}

// closest_point(surface, x) below: throws friction_law::InputError for a non-finite x and
// friction_law::NumericalError at a circle's centre or for an overflowing gap. The surface's
// parameters are checked by validate(), which the contact kernels call.

template <Scalar T> Vec2<T> contact_tangent(const Vec2<T>& normal) { return rotate_right(normal); }

// Body outside the circle (centre c, radius R): g = |x - c| - R, n = (x - c)/|x - c|.
template <Scalar T>
SurfacePoint<T> closest_point_on_circle(const Vec2<double>& centre, double radius, const Vec2<T>& x) {
  require_finite_point(value_of(x.x), value_of(x.y));
  const Vec2<T> d = x - centre;
  const T r = norm(d);
  if (!(value_of(r) > 0.0)) throw_at_circle_centre(to_eigen(centre), radius);
  const Vec2<T> n = d / r;
  return checked(SurfacePoint<T>{r - radius, n, contact_tangent(n)});
}

template <Scalar T> SurfacePoint<T> closest_point(const CylinderSurface& s, const Vec2<T>& x) {
  return closest_point_on_circle(to_vec2(s.centre), s.radius, x);
}

template <Scalar T> SurfacePoint<T> closest_point(const PlaneSurface& s, const Vec2<T>& x) {
  require_finite_point(value_of(x.x), value_of(x.y));
  const Vec2<T> n{T{0.0}, T{1.0}};
  return checked(SurfacePoint<T>{x.y - s.y, n, contact_tangent(n)});
}

// Below the nose centre (y <= centre_y) the closest point is on the circle; above it, on the
// flank x = R, with g = x - R and n = (1, 0). On the seam y = centre_y both give g = x - R and
// n = (1, 0) for x > 0, so g and n are continuous there (the curvature term of the tangent
// jumps, as the curvature of the surface does).
template <Scalar T> SurfacePoint<T> closest_point(const PunchSurface& s, const Vec2<T>& x) {
  require_finite_point(value_of(x.x), value_of(x.y));
  if (value_of(x.y) <= s.centre_y()) return closest_point_on_circle({0.0, s.centre_y()}, s.nose_radius, x);
  const Vec2<T> n{T{1.0}, T{0.0}};
  return checked(SurfacePoint<T>{x.x - s.nose_radius, n, contact_tangent(n)});
}

} // namespace fe_demo::contact
