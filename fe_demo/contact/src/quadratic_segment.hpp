#pragma once
// A face of a quadratic (Q2) element: a quadratic curve through 3 nodes, ordered
// (start, end, mid) as deal.II orders the support points of a face (two vertices, then the
// line's midpoint), with the parameter xi in [0, 1]:
//   N0 = (1 - xi)(1 - 2 xi),  N1 = xi (2 xi - 1),  N2 = 4 xi (1 - xi).
// The curve is templated on the scalars of the parameter and of the nodes, so that the
// projection can be differentiated with respect to both.
// A private header of fe_demo_contact: plain polynomial arithmetic (NaN in, NaN out); the
// public kernels validate their input and check their results.
#include "fe_demo/contact/vec2.hpp"

#include <array>
#include <optional>

namespace fe_demo::contact {

template <Scalar T> using SegmentNodes = std::array<Vec2<T>, 3>; // start, end, mid

template <Scalar S> std::array<S, 3> shape_values(const S& xi) {
  return {(1.0 - xi) * (1.0 - 2.0 * xi), xi * (2.0 * xi - 1.0), 4.0 * xi * (1.0 - xi)};
}
template <Scalar S> std::array<S, 3> shape_derivatives(const S& xi) {
  return {4.0 * xi - 3.0, 4.0 * xi - 1.0, 4.0 - 8.0 * xi};
}
// Constant: the curve is quadratic.
constexpr std::array<double, 3> shape_second_derivatives{4.0, 4.0, -8.0};

// sum_a N_a y_a
template <Scalar S, Scalar T>
Vec2<Product<S, T>> combine(const std::array<S, 3>& weights, const SegmentNodes<T>& nodes) {
  return weights[0] * nodes[0] + weights[1] * nodes[1] + weights[2] * nodes[2];
}

template <Scalar S, Scalar T> Vec2<Product<S, T>> segment_point(const SegmentNodes<T>& nodes, const S& xi) {
  return combine(shape_values(xi), nodes);
}
template <Scalar S, Scalar T> Vec2<Product<S, T>> segment_derivative(const SegmentNodes<T>& nodes, const S& xi) {
  return combine(shape_derivatives(xi), nodes);
}
template <Scalar T> Vec2<T> segment_second_derivative(const SegmentNodes<T>& nodes) {
  return combine(shape_second_derivatives, nodes);
}

// Outward unit normal of a master segment: the tangent dx/dxi turned counter-clockwise,
// n = (-t_y, t_x)/|t|. The caller orders the master nodes so that this points out of the
// master body (for a boundary traversed counter-clockwise around the body, turn the order
// around: start and end swapped). The unit tangent is then dx/dxi/|dx/dxi| = (n_y, -n_x),
// the same convention as the rigid surfaces.
template <Scalar T> Vec2<T> segment_normal(const Vec2<T>& dx_dxi) { return rotate_left(dx_dxi) / norm(dx_dxi); }

// Residual of the closest-point condition, r(xi) = (x - x_m(xi)) . x_m'(xi), and its
// derivative r'(xi) = -|x_m'|^2 + (x - x_m) . x_m''. -r' is the second derivative of half the
// squared distance: > 0 at a (local) closest point.
template <Scalar S, Scalar T, Scalar U>
auto projection_residual(const SegmentNodes<T>& nodes, const Vec2<U>& x, const S& xi) {
  return dot(x - segment_point(nodes, xi), segment_derivative(nodes, xi));
}
template <Scalar S, Scalar T, Scalar U>
auto projection_slope(const SegmentNodes<T>& nodes, const Vec2<U>& x, const S& xi) {
  const auto d = segment_derivative(nodes, xi);
  return dot(x - segment_point(nodes, xi), segment_second_derivative(nodes)) - dot(d, d);
}

// The parameter of the closest point of x on the (polynomially continued) curve, by Newton
// from xi_guess, in doubles. May lie outside [0, 1]. nullopt when Newton does not converge
// or ends on a point that is not a distance minimum (x beyond the centre of curvature).
std::optional<double> project_onto_segment(const SegmentNodes<double>& nodes, const Vec2<double>& x, double xi_guess);

// A start value for the projection: the projection of x onto the chord, clamped to [0, 1].
double chord_guess(const SegmentNodes<double>& nodes, const Vec2<double>& x);

} // namespace fe_demo::contact
