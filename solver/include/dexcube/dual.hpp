// Forward-mode automatic differentiation: a value and its N partial
// derivatives, over any scalar with + - * / (double, Interval).
//
// Over Interval, Dual<Interval, N> evaluated on a box X encloses both f(X)
// and the gradient range grad f(X), which is what a mean-value form needs.
#pragma once

#include <array>
#include <concepts>
#include <cmath>

#include "dexcube/interval.hpp"

namespace dexcube {

// sqr for plain scalars, so generic code can call it on T and on Dual<T, N>.
inline double sqr_of(double x) { return x * x; }
inline Interval sqr_of(const Interval& x) { return sqr(x); }

template <class T, int N>
struct Dual {
  T v{};
  std::array<T, N> d{};

  Dual() = default;
  explicit Dual(const T& value) : v(value) {}
  // From an integer only: a double must not reach it by conversion (for
  // T = Interval, Dual(0.7) would become Dual(0)); it takes the value
  // constructor above instead.
  template <std::integral Int>
  explicit Dual(Int n) : v(T(n)) {}
  // The variable number k (0 <= k < N) with value `value`.
  static Dual variable(const T& value, int k) {
    Dual x(value);
    x.d[k] = T(1);
    return x;
  }

  Dual& operator+=(const Dual& y) { return *this = *this + y; }
  Dual& operator-=(const Dual& y) { return *this = *this - y; }
  Dual& operator*=(const Dual& y) { return *this = *this * y; }
};

template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& x) {
  Dual<T, N> r(-x.v);
  for (int k = 0; k < N; ++k) r.d[k] = -x.d[k];
  return r;
}

template <class T, int N>
Dual<T, N> operator+(const Dual<T, N>& x, const Dual<T, N>& y) {
  Dual<T, N> r(x.v + y.v);
  for (int k = 0; k < N; ++k) r.d[k] = x.d[k] + y.d[k];
  return r;
}

template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& x, const Dual<T, N>& y) {
  Dual<T, N> r(x.v - y.v);
  for (int k = 0; k < N; ++k) r.d[k] = x.d[k] - y.d[k];
  return r;
}

template <class T, int N>
Dual<T, N> operator*(const Dual<T, N>& x, const Dual<T, N>& y) {
  Dual<T, N> r(x.v * y.v);
  for (int k = 0; k < N; ++k) r.d[k] = x.d[k] * y.v + x.v * y.d[k];
  return r;
}

template <class T, int N>
Dual<T, N> operator/(const Dual<T, N>& x, const Dual<T, N>& y) {
  Dual<T, N> r(x.v / y.v);
  // (x/y)' = (x' - (x/y) y') / y
  for (int k = 0; k < N; ++k) r.d[k] = (x.d[k] - r.v * y.d[k]) / y.v;
  return r;
}

// Scalar on either side of a product (constants of the model).
template <class T, int N>
Dual<T, N> operator*(const T& a, const Dual<T, N>& y) {
  Dual<T, N> r(a * y.v);
  for (int k = 0; k < N; ++k) r.d[k] = a * y.d[k];
  return r;
}

template <class T, int N>
Dual<T, N> sqr(const Dual<T, N>& x) {
  Dual<T, N> r(sqr_of(x.v));
  const T two_v = x.v + x.v;
  for (int k = 0; k < N; ++k) r.d[k] = two_v * x.d[k];
  return r;
}

template <class T, int N>
Dual<T, N> sqrt(const Dual<T, N>& x) {
  using std::sqrt;
  Dual<T, N> r(sqrt(x.v));
  const T twice = r.v + r.v;
  for (int k = 0; k < N; ++k) r.d[k] = x.d[k] / twice;
  return r;
}

template <class T, int N>
Dual<T, N> sqr_of(const Dual<T, N>& x) { return sqr(x); }

// The value part, whatever the nesting.
inline double value_of(double x) { return x; }
inline const Interval& value_of(const Interval& x) { return x; }
template <class T, int N>
const T& value_of(const Dual<T, N>& x) { return x.v; }

}  // namespace dexcube
