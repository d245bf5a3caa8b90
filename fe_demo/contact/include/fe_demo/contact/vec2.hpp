#pragma once
// A plane vector over any Scalar (double or Dual<N>), for the templated contact geometry.
// Eigen's fixed-size vectors would need NumTraits for the dual type and bring expression
// templates into code that only ever adds and scales two components; the kernels convert at
// their boundary (to_vec2, to_eigen).
#include "fe_demo/contact/dual.hpp"

#include <Eigen/Core>

#include <utility>

namespace fe_demo::contact {

template <Scalar T> struct Vec2 {
  T x{};
  T y{};
};

template <class A, class B> using Sum = decltype(std::declval<A>() + std::declval<B>());
template <class A, class B> using Product = decltype(std::declval<A>() * std::declval<B>());

template <Scalar A, Scalar B> Vec2<Sum<A, B>> operator+(const Vec2<A>& a, const Vec2<B>& b) {
  return {a.x + b.x, a.y + b.y};
}
template <Scalar A, Scalar B> Vec2<Sum<A, B>> operator-(const Vec2<A>& a, const Vec2<B>& b) {
  return {a.x - b.x, a.y - b.y};
}
template <Scalar T> Vec2<T> operator-(const Vec2<T>& a) { return {-a.x, -a.y}; }
template <Scalar S, Scalar T> Vec2<Product<S, T>> operator*(const S& s, const Vec2<T>& v) { return {s * v.x, s * v.y}; }
template <Scalar S, Scalar T> Vec2<Product<S, T>> operator/(const Vec2<T>& v, const S& s) { return {v.x / s, v.y / s}; }

template <Scalar A, Scalar B> Product<A, B> dot(const Vec2<A>& a, const Vec2<B>& b) { return a.x * b.x + a.y * b.y; }
template <Scalar T> T norm(const Vec2<T>& a) {
  using std::sqrt;
  return sqrt(dot(a, a));
}

// The vector turned by +90 degrees (counter-clockwise): (-a_y, a_x).
template <Scalar T> Vec2<T> rotate_left(const Vec2<T>& a) { return {-a.y, a.x}; }
// The vector turned by -90 degrees (clockwise): (a_y, -a_x). The contact tangent is the
// normal turned this way (rigid_surface.hpp).
template <Scalar T> Vec2<T> rotate_right(const Vec2<T>& a) { return {a.y, -a.x}; }

inline Vec2<double> to_vec2(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }
inline Eigen::Vector2d to_eigen(const Vec2<double>& v) { return {v.x, v.y}; }
template <int N> Eigen::Vector2d value_of(const Vec2<Dual<N>>& v) { return {v.x.value, v.y.value}; }

} // namespace fe_demo::contact
