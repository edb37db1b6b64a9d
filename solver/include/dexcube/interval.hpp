// Closed real intervals with outward rounding (IEEE 1788 set-based flavour).
//
// An Interval is a closed connected subset of the extended reals: empty,
// [inf, sup] with inf <= sup, possibly unbounded. Every operation returns an
// interval that contains the exact set image of its operands; results are
// the tightest binary64 enclosure except where rounding.hpp widens by one
// ulp near the underflow range. Nothing here changes the rounding mode.
#pragma once

#include <algorithm>
#include <cmath>
#include <iosfwd>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "dexcube/literal.hpp"
#include "dexcube/rounding.hpp"

namespace dexcube {

class Interval {
 public:
  // [0, 0]; Eigen and aggregate initialisation need a default.
  constexpr Interval() = default;
  // The thin interval [x, x]: a double is a binary number, so this is exact.
  // A decimal such as 0.1 is not; enclose it with Interval::enclose("0.1").
  // Interval(+inf) is [+inf, +inf]: no real number, yet not empty (the
  // measure of an unbounded box is this), unlike Interval(+inf, +inf).
  constexpr explicit Interval(double x) : inf_(x), sup_(x) {}
  // Small integers are exact doubles; lets generic code write T(2).
  constexpr explicit Interval(int n) : inf_(n), sup_(n) {}
  // [inf, sup]; inf > sup or a NaN endpoint gives the empty interval, as
  // does [+inf, +inf] or [-inf, -inf] (IEEE 1788 numsToInterval).
  constexpr Interval(double inf, double sup) : inf_(inf), sup_(sup) {
    if (!(inf <= sup) || inf == rounding::kInf || sup == -rounding::kInf) {
      inf_ = rounding::kInf;
      sup_ = -rounding::kInf;
    }
  }

  static constexpr Interval empty() { return Interval(Raw{}, rounding::kInf, -rounding::kInf); }
  static constexpr Interval entire() { return Interval(Raw{}, -rounding::kInf, rounding::kInf); }

  // Encloses a decimal ("0.086", "-1.5e-3", "3") or rational ("3/26")
  // literal (the grammar of dexcube/literal.hpp): the exact rational value
  // lies in the result, at most two ulps wide for a decimal, a few for a
  // quotient. A value beyond the binary64 range gives [max, +inf] or
  // [-inf, -max], still an enclosure, so it does not throw; check
  // is_bounded where a finite parameter is needed. Near and below the
  // subnormals the enclosure may reach 0; dexcube/rational.hpp has the
  // tightest one. Throws LiteralError (a std::invalid_argument) when the
  // text is not such a literal.
  static Interval enclose(std::string_view text);
  static Interval enclose(const NumberLiteral& literal);

  constexpr double inf() const { return inf_; }
  constexpr double sup() const { return sup_; }

  Interval& operator+=(const Interval& y);
  Interval& operator-=(const Interval& y);
  Interval& operator*=(const Interval& y);
  Interval& operator/=(const Interval& y);

 private:
  struct Raw {};
  constexpr Interval(Raw, double inf, double sup) : inf_(inf), sup_(sup) {}
  friend Interval make_unchecked(double inf, double sup);

  double inf_ = 0.0;
  double sup_ = 0.0;
};

// For results whose endpoints are already known to be ordered or empty-coded.
inline Interval make_unchecked(double inf, double sup) { return Interval(Interval::Raw{}, inf, sup); }

constexpr bool is_empty(const Interval& x) { return !(x.inf() <= x.sup()); }
constexpr bool is_entire(const Interval& x) {
  return x.inf() == -rounding::kInf && x.sup() == rounding::kInf;
}
constexpr bool is_bounded(const Interval& x) {
  return is_empty(x) || (x.inf() > -rounding::kInf && x.sup() < rounding::kInf);
}
constexpr bool is_thin(const Interval& x) { return x.inf() == x.sup(); }

// ---- set operations and predicates ----------------------------------------

inline Interval hull(const Interval& x, const Interval& y) {
  if (is_empty(x)) return y;
  if (is_empty(y)) return x;
  return make_unchecked(std::min(x.inf(), y.inf()), std::max(x.sup(), y.sup()));
}

inline Interval intersect(const Interval& x, const Interval& y) {
  const double lo = std::max(x.inf(), y.inf());
  const double hi = std::min(x.sup(), y.sup());
  if (is_empty(x) || is_empty(y) || lo > hi) return Interval::empty();
  return make_unchecked(lo, hi);
}

constexpr bool contains(const Interval& x, double v) { return x.inf() <= v && v <= x.sup(); }
constexpr bool is_subset(const Interval& x, const Interval& y) {
  return is_empty(x) || (y.inf() <= x.inf() && x.sup() <= y.sup());
}
// x lies in the interior of y.
constexpr bool is_interior(const Interval& x, const Interval& y) {
  if (is_empty(x)) return true;
  const bool lo = y.inf() < x.inf() || (y.inf() == -rounding::kInf && x.inf() == -rounding::kInf);
  const bool hi = x.sup() < y.sup() || (y.sup() == rounding::kInf && x.sup() == rounding::kInf);
  return lo && hi;
}
constexpr bool is_equal(const Interval& x, const Interval& y) {
  return (is_empty(x) && is_empty(y)) || (x.inf() == y.inf() && x.sup() == y.sup());
}

// Every element is > 0 (false for the empty set: it guarantees nothing).
constexpr bool certainly_positive(const Interval& x) { return !is_empty(x) && x.inf() > 0.0; }
constexpr bool certainly_negative(const Interval& x) { return !is_empty(x) && x.sup() < 0.0; }
constexpr bool certainly_nonnegative(const Interval& x) { return !is_empty(x) && x.inf() >= 0.0; }
constexpr bool possibly_zero(const Interval& x) { return x.inf() <= 0.0 && 0.0 <= x.sup(); }
// Every element of x is < every element of y.
constexpr bool certainly_less(const Interval& x, const Interval& y) {
  return !is_empty(x) && !is_empty(y) && x.sup() < y.inf();
}

// ---- numeric functions (IEEE 1788 numeric.hpp) -----------------------------

// Midpoint, rounded to nearest; finite for unbounded intervals as 1788 says.
inline double mid(const Interval& x) {
  if (is_empty(x)) return std::numeric_limits<double>::quiet_NaN();
  if (is_entire(x)) return 0.0;
  if (x.inf() == -rounding::kInf) return -rounding::kMax;
  if (x.sup() == rounding::kInf) return rounding::kMax;
  const double m = 0.5 * (x.inf() + x.sup());
  if (std::isfinite(m)) return m;
  return 0.5 * x.inf() + 0.5 * x.sup();  // avoid overflow of the sum
}

// Width sup - inf, rounded up.
inline double width(const Interval& x) {
  if (is_empty(x)) return std::numeric_limits<double>::quiet_NaN();
  return rounding::sub_up(x.sup(), x.inf());
}

// Radius: the smallest r with x inside [mid - r, mid + r], rounded up.
inline double rad(const Interval& x) {
  if (is_empty(x)) return std::numeric_limits<double>::quiet_NaN();
  const double m = mid(x);
  return std::max(rounding::sub_up(m, x.inf()), rounding::sub_up(x.sup(), m));
}

// Magnitude max |x| and mignitude min |x|. Both are +inf for the empty set
// (IEEE 1788 says NaN; +inf keeps mag conservative as an upper bound).
inline double mag(const Interval& x) { return std::max(std::fabs(x.inf()), std::fabs(x.sup())); }
inline double mig(const Interval& x) {
  if (possibly_zero(x)) return 0.0;
  return std::min(std::fabs(x.inf()), std::fabs(x.sup()));
}

// ---- arithmetic -------------------------------------------------------------

inline Interval operator+(const Interval& x) { return x; }
inline Interval operator-(const Interval& x) { return make_unchecked(-x.sup(), -x.inf()); }

[[gnu::always_inline]] inline Interval operator+(const Interval& x, const Interval& y) {
  if (is_empty(x) || is_empty(y)) return Interval::empty();
  return make_unchecked(rounding::add_down(x.inf(), y.inf()), rounding::add_up(x.sup(), y.sup()));
}

[[gnu::always_inline]] inline Interval operator-(const Interval& x, const Interval& y) {
  if (is_empty(x) || is_empty(y)) return Interval::empty();
  return make_unchecked(rounding::sub_down(x.inf(), y.sup()), rounding::sub_up(x.sup(), y.inf()));
}

[[gnu::always_inline]] inline Interval operator*(const Interval& x, const Interval& y) {
  using rounding::mul_down;
  using rounding::mul_up;
  if (is_empty(x) || is_empty(y)) return Interval::empty();
  const double a = x.inf(), b = x.sup(), c = y.inf(), d = y.sup();
  // Sign cases: [a,b] >= 0, <= 0, or straddling zero, times the same for [c,d].
  if (a >= 0.0) {
    if (c >= 0.0) return make_unchecked(mul_down(a, c), mul_up(b, d));
    if (d <= 0.0) return make_unchecked(mul_down(b, c), mul_up(a, d));
    return make_unchecked(mul_down(b, c), mul_up(b, d));
  }
  if (b <= 0.0) {
    if (c >= 0.0) return make_unchecked(mul_down(a, d), mul_up(b, c));
    if (d <= 0.0) return make_unchecked(mul_down(b, d), mul_up(a, c));
    return make_unchecked(mul_down(a, d), mul_up(a, c));
  }
  if (c >= 0.0) return make_unchecked(mul_down(a, d), mul_up(b, d));
  if (d <= 0.0) return make_unchecked(mul_down(b, c), mul_up(a, c));
  return make_unchecked(std::min(mul_down(a, d), mul_down(b, c)),
                        std::max(mul_up(a, c), mul_up(b, d)));
}

// Set-based division: [1,2]/[-1,1] is entire, [1,2]/[0,1] is [1,+inf],
// anything / [0,0] is empty (IEEE 1788 div).
Interval operator/(const Interval& x, const Interval& y);

inline Interval& Interval::operator+=(const Interval& y) { return *this = *this + y; }
inline Interval& Interval::operator-=(const Interval& y) { return *this = *this - y; }
inline Interval& Interval::operator*=(const Interval& y) { return *this = *this * y; }
inline Interval& Interval::operator/=(const Interval& y) { return *this = *this / y; }

// x^2, tighter than x*x when x straddles zero.
[[gnu::always_inline]] inline Interval sqr(const Interval& x) {
  if (is_empty(x)) return x;
  const double lo = mig(x), hi = mag(x);
  return make_unchecked(rounding::mul_down(lo, lo), rounding::mul_up(hi, hi));
}

// Square root of x intersected with [0, +inf) (empty when x < 0).
inline Interval sqrt(const Interval& x) {
  if (is_empty(x) || x.sup() < 0.0) return Interval::empty();
  return make_unchecked(rounding::sqrt_down(std::max(x.inf(), 0.0)), rounding::sqrt_up(x.sup()));
}
Interval abs(const Interval& x);
Interval min(const Interval& x, const Interval& y);
Interval max(const Interval& x, const Interval& y);

// x * 2^k exactly (directed only when it overflows or underflows).
Interval scale(const Interval& x, int k);

std::ostream& operator<<(std::ostream& os, const Interval& x);

}  // namespace dexcube
