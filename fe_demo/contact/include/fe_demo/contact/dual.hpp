#pragma once
// Forward-mode dual numbers: a value and its gradient with respect to N independent variables.
// The contact geometry is written once, templated on the scalar type, and evaluated with
// Dual<N> to get the exact derivatives the Newton solver needs (a finite-difference tangent
// would cost N extra evaluations and lose half the digits; a hand-derived one of the segment
// projection is long and easy to get wrong).
//
// The arithmetic is plain calculus; it does not guard against singular points (sqrt at 0,
// division by 0): the geometry that calls it checks those, and every public kernel checks its
// results for finiteness before they leave.
#include <array>
#include <cmath>
#include <compare>
#include <cstddef>
#include <type_traits>

namespace fe_demo::contact {

template <int N> struct Dual {
  static_assert(N > 0, "a dual number needs at least one variable");
  double value = 0.0;
  std::array<double, N> grad{};

  // A constant: zero gradient.
  static Dual constant(double v) { return Dual{v, {}}; }
  // The independent variable number `index` (0-based) with value v: gradient e_index.
  static Dual variable(double v, int index) {
    Dual d{v, {}};
    d.grad[static_cast<std::size_t>(index)] = 1.0;
    return d;
  }
};

template <class T> struct is_dual : std::false_type {};
template <int N> struct is_dual<Dual<N>> : std::true_type {};

// The scalar types the templated geometry accepts.
template <class T>
concept Scalar = std::is_same_v<T, double> || is_dual<T>::value;

inline double value_of(double v) { return v; }
template <int N> double value_of(const Dual<N>& d) { return d.value; }

// ---- arithmetic: Dual with Dual ----
template <int N> Dual<N> operator-(const Dual<N>& a) {
  Dual<N> r{-a.value, {}};
  for (int i = 0; i < N; ++i) r.grad[i] = -a.grad[i];
  return r;
}
template <int N> Dual<N> operator+(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r{a.value + b.value, {}};
  for (int i = 0; i < N; ++i) r.grad[i] = a.grad[i] + b.grad[i];
  return r;
}
template <int N> Dual<N> operator-(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r{a.value - b.value, {}};
  for (int i = 0; i < N; ++i) r.grad[i] = a.grad[i] - b.grad[i];
  return r;
}
template <int N> Dual<N> operator*(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r{a.value * b.value, {}};
  for (int i = 0; i < N; ++i) r.grad[i] = a.grad[i] * b.value + a.value * b.grad[i];
  return r;
}
template <int N> Dual<N> operator/(const Dual<N>& a, const Dual<N>& b) {
  // (a/b)' = (a' - (a/b) b')/b: one division per component less than the quotient rule.
  const double q = a.value / b.value;
  Dual<N> r{q, {}};
  for (int i = 0; i < N; ++i) r.grad[i] = (a.grad[i] - q * b.grad[i]) / b.value;
  return r;
}

// ---- arithmetic: Dual with double ----
template <int N> Dual<N> operator+(const Dual<N>& a, double b) { return Dual<N>{a.value + b, a.grad}; }
template <int N> Dual<N> operator+(double a, const Dual<N>& b) { return b + a; }
template <int N> Dual<N> operator-(const Dual<N>& a, double b) { return Dual<N>{a.value - b, a.grad}; }
template <int N> Dual<N> operator-(double a, const Dual<N>& b) { return -b + a; }
template <int N> Dual<N> operator*(const Dual<N>& a, double b) {
  Dual<N> r{a.value * b, {}};
  for (int i = 0; i < N; ++i) r.grad[i] = a.grad[i] * b;
  return r;
}
template <int N> Dual<N> operator*(double a, const Dual<N>& b) { return b * a; }
template <int N> Dual<N> operator/(const Dual<N>& a, double b) {
  Dual<N> r{a.value / b, {}};
  for (int i = 0; i < N; ++i) r.grad[i] = a.grad[i] / b;
  return r;
}
template <int N> Dual<N> operator/(double a, const Dual<N>& b) { return Dual<N>::constant(a) / b; }

template <int N> Dual<N>& operator+=(Dual<N>& a, const Dual<N>& b) { return a = a + b; }
template <int N> Dual<N>& operator-=(Dual<N>& a, const Dual<N>& b) { return a = a - b; }

// ---- functions ----
// d sqrt(a) = da / (2 sqrt(a)): infinite at a = 0, which the caller must keep away from.
template <int N> Dual<N> sqrt(const Dual<N>& a) {
  const double s = std::sqrt(a.value);
  Dual<N> r{s, {}};
  for (int i = 0; i < N; ++i) r.grad[i] = a.grad[i] / (2.0 * s);
  return r;
}

// ---- comparisons: on the value only (branch selection, not differentiation) ----
template <int N> std::partial_ordering operator<=>(const Dual<N>& a, const Dual<N>& b) { return a.value <=> b.value; }
template <int N> bool operator==(const Dual<N>& a, const Dual<N>& b) { return a.value == b.value; }
template <int N> std::partial_ordering operator<=>(const Dual<N>& a, double b) { return a.value <=> b; }
template <int N> bool operator==(const Dual<N>& a, double b) { return a.value == b; }

// True when the value and every gradient component are finite.
inline bool all_finite(double v) { return std::isfinite(v); }
template <int N> bool all_finite(const Dual<N>& d) {
  if (!std::isfinite(d.value)) return false;
  for (double g : d.grad)
    if (!std::isfinite(g)) return false;
  return true;
}

} // namespace fe_demo::contact
