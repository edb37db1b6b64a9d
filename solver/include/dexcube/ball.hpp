// Midpoint-radius ("ball") arithmetic for fast rigorous point evaluations.
//
// A Ball (m, r) stands for the real set {x : |x - m| <= r}. Every operation
// returns a ball that contains the exact real result of the operation applied
// to any reals in its operand balls, or an invalid ball (m or r not finite),
// which promises nothing: to_interval gives entire. An invalid operand gives
// an invalid result, and an exact result beyond the binary64 range gives an
// invalid ball, never a finite wrong one.
//
// Unlike Interval, nothing is directed: the midpoint operation is rounded to
// nearest and its error is added to the radius with the bound of the standard
// model, in a few branch-free multiplications and additions. Beyond the
// propagated radius and u|m| for the midpoint's rounding, an operation adds a
// relative 2^-48 and an absolute 2^-1022, so on thin operands a ball is a few
// ulps wide like the Interval result; on wide ones a product can be up to 1.5
// times as wide as the exact range (|a.m| b.r + a.r |b.m| + a.r b.r is not
// the range). Use balls for thin or nearly thin evaluations, Interval for boxes.
//
// Error model. u = 2^-53, eta = 2^-1075. If y = fl(x) is the finite result of
// one operation on doubles rounded to nearest, x its exact value, then
// |y - x| <= u|y| when |x| >= 2^-1022 and |y - x| <= eta below. A finite y
// near overflow obeys this too: x rounds to DBL_MAX only when
// x - DBL_MAX < 2^970 <= u DBL_MAX. Hence, for x >= 0,
//   (E)  x <= (1 + u) y + eta.
// A radius is a sum of nonnegative terms, each one rounded operation on
// doubles, added in round to nearest. By (E) and induction over the sum tree,
// if each term passes through at most k roundings (its own included) and n
// roundings happen in all, the exact sum R of the terms satisfies
//   (S)  R <= (1 + u)^k s + n (1 + u)^k eta,   s the computed sum.
// up(s) = fl(fl(c s) + 2^-1022) with c = 1 + 2^-48 satisfies, by (E) twice,
//   up(s) >= c s / (1 + u)^2 + (2^-1022 - 2 eta) / (1 + u),
// and c >= (1 + u)^31 (as (1 + u)^31 <= exp(31u) < 1 + 32u = c), so
// up(s) >= R whenever k <= 29 and n <= 2^51. Below k <= 5 and n <= 8.
//
// Overflow: any rounded operation that overflows gives inf, which stays inf
// (or becomes NaN) through sums and products of nonnegative terms, so the
// result is invalid; a finite result had only finite roundings, where (E)
// holds. NaN and inf operands propagate the same way (inf - inf and 0 * inf
// are NaN, still invalid). No operation uses min, max or fabs of a radius,
// which could drop a NaN; sqrt's domain test is false on NaN.
//
// Fused multiply-adds (if a build contracted) only remove roundings from the
// count above, so they cannot make a radius too small. Nothing here changes
// the rounding mode.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "dexcube/interval.hpp"
#include "dexcube/rounding.hpp"

namespace dexcube {

class Ball {
 public:
  // (0, 0); Eigen and aggregate initialisation need a default.
  constexpr Ball() = default;
  // The exact point x (radius 0); a non-finite x gives an invalid ball.
  constexpr explicit Ball(double x) : m_(x) {}
  // Small integers are exact doubles; lets generic code write T(2).
  constexpr explicit Ball(int n) : m_(n) {}
  // {x : |x - mid| <= rad}. A negative or NaN radius gives an invalid ball.
  constexpr Ball(double mid, double rad)
      : m_(rad >= 0.0 ? mid : std::numeric_limits<double>::quiet_NaN()), r_(rad) {}

  // A ball containing x; invalid for an empty or unbounded x, or when the
  // radius overflows (x wider than DBL_MAX).
  static Ball enclose(const Interval& x);
  static constexpr Ball invalid() { return unchecked(std::numeric_limits<double>::quiet_NaN(), 0.0); }
  // For results whose radius is known to be >= 0, inf or NaN.
  static constexpr Ball unchecked(double mid, double rad) {
    Ball b;
    b.m_ = mid;
    b.r_ = rad;
    return b;
  }

  constexpr double mid() const { return m_; }
  constexpr double rad() const { return r_; }

  Ball& operator+=(const Ball& y);
  Ball& operator-=(const Ball& y);
  Ball& operator*=(const Ball& y);

 private:
  double m_ = 0.0;
  double r_ = 0.0;
};

[[gnu::always_inline]] inline bool is_valid(const Ball& x) {
  return std::isfinite(x.mid()) && std::isfinite(x.rad());
}

// [m - r, m + r] rounded outward; entire for an invalid ball.
inline Interval to_interval(const Ball& x) {
  if (!is_valid(x)) return Interval::entire();
  return Interval(rounding::sub_down(x.mid(), x.rad()), rounding::add_up(x.mid(), x.rad()));
}

inline Ball Ball::enclose(const Interval& x) {
  if (is_empty(x) || !is_bounded(x)) return invalid();
  // mid lies in [inf, sup], so both distances are >= 0 (or +inf on overflow).
  const double m = dexcube::mid(x);
  return unchecked(m, std::max(rounding::sub_up(m, x.inf()), rounding::sub_up(x.sup(), m)));
}

namespace ball_detail {
inline constexpr double kU = 0x1p-53;
inline constexpr double kC = 1.0 + 0x1p-48;
inline constexpr double kMinNormal = 0x1p-1022;

// An upper bound of the exact radius whose computed sum is s (see (S) above).
[[gnu::always_inline]] inline double up(double s) { return kC * s + kMinNormal; }
}  // namespace ball_detail

[[gnu::always_inline]] inline Ball operator+(const Ball& x) { return x; }
[[gnu::always_inline]] inline Ball operator-(const Ball& x) { return Ball::unchecked(-x.mid(), x.rad()); }

// The midpoint sum's error is <= u|m| (a sum in the subnormal range is
// exact); terms a.r + b.r (k = 2), u|m| (k = 2, inexact only when it
// underflows); n = 3.
[[gnu::always_inline]] inline Ball operator+(const Ball& a, const Ball& b) {
  using namespace ball_detail;
  const double m = a.mid() + b.mid();
  return Ball::unchecked(m, up((a.rad() + b.rad()) + kU * std::fabs(m)));
}

[[gnu::always_inline]] inline Ball operator-(const Ball& a, const Ball& b) {
  using namespace ball_detail;
  const double m = a.mid() - b.mid();
  return Ball::unchecked(m, up((a.rad() + b.rad()) + kU * std::fabs(m)));
}

// (a.m + d)(b.m + e) - a.m b.m = a.m e + d b.m + d e with |d| <= a.r,
// |e| <= b.r, plus the midpoint product's error <= u|m| + eta. Four product
// terms added as a balanced tree: k = 3, n = 7 (+ eta, covered likewise).
[[gnu::always_inline]] inline Ball operator*(const Ball& a, const Ball& b) {
  using namespace ball_detail;
  const double m = a.mid() * b.mid();
  const double t1 = std::fabs(a.mid()) * b.rad() + a.rad() * std::fabs(b.mid());
  const double t2 = a.rad() * b.rad() + kU * std::fabs(m);
  return Ball::unchecked(m, up(t1 + t2));
}

// (a.m + d)^2 - a.m^2 = 2 a.m d + d^2: terms 2|a.m| a.r (2|a.m| is exact or
// overflows), a.r^2, u|m| (+ eta): k = 3, n = 5.
[[gnu::always_inline]] inline Ball sqr(const Ball& a) {
  using namespace ball_detail;
  const double am = std::fabs(a.mid());
  const double m = a.mid() * a.mid();
  const double t = (am + am) * a.rad() + a.rad() * a.rad();
  return Ball::unchecked(m, up(t + kU * std::fabs(m)));
}

// Generic code (criterion.hpp, dual.hpp) squares through sqr_of.
[[gnu::always_inline]] inline Ball sqr_of(const Ball& a) { return sqr(a); }

// Defined only for a ball of positive reals: m > r (then m - r > 0 exactly,
// as both are doubles); otherwise the result is invalid, also when the ball
// merely touches zero (the derivative is unbounded there).
//
// For x in [m - r, m + r], with s = fl(sqrt(m)),
//   |sqrt(x) - s| <= |x - m| / (sqrt(x) + sqrt(m)) + |sqrt(m) - s|
//                 <= r / D + u s,   D = sqrt(m - r) + sqrt(m).
// Lower bound of D from the computed g = fl(m - r), h = fl(sqrt(g)),
// e = fl(h + s), each with |fl(x) - x| <= u|x| (no underflow: a difference of
// doubles in the subnormal range is exact, and a square root of a positive
// double is >= 2^-537):  m - r >= g / (1 + u), sqrt(m - r) >= h / (1 + u)^1.5,
// sqrt(m) >= s / (1 + u), so D >= (h + s) / (1 + u)^1.5 >= e / (1 + u)^2.5.
// With q = fl(r / e), r / e <= (1 + u) q + eta by (E); u s is exact (s is
// normal). So the exact radius is <= (1 + u)^3.5 q + u s + 2 eta, and with
// w = fl(q + u s) it is <= (1 + u)^4.5 w + 4 eta: (S) with k = 5, n = 4,
// and up(w) bounds it. (h + s > 0 whenever m > r.)
[[gnu::always_inline]] inline Ball sqrt(const Ball& a) {
  using namespace ball_detail;
  const double m = a.mid(), r = a.rad();
  const double s = std::sqrt(m);
  const double h = std::sqrt(m - r);
  const double w = r / (h + s) + kU * s;
  // Fails for NaN and for r = inf, so invalid operands stay invalid.
  const bool positive = m > r;
  return Ball::unchecked(positive ? s : std::numeric_limits<double>::quiet_NaN(), up(w));
}

// Defined only for a divisor certainly away from zero: |b.m| > b.r (exact
// comparison of doubles); otherwise the result is invalid.
//
// For x in a, y in b, with q = fl(a.m / b.m) and D = |b.m| - b.r > 0,
//   |x/y - q| <= |x/y - a.m/b.m| + |a.m/b.m - q|
//             <= (a.r + |a.m/b.m| b.r) / D + u|q| + eta,
// as x/y - a.m/b.m = ((x - a.m) b.m - a.m (y - b.m)) / (y b.m) and |y| >= D.
// Computed: g = fl(|b.m| - b.r) with D >= g (1 - u) (a difference in the
// subnormal range is exact), so 1/D <= (1 + u)^2 / g; |a.m/b.m| <=
// (1 + u)(|q| + 2^-1074) <= (1 + u)^2 s with s = fl(|q| + 2^-1074), which
// holds whether q is normal (relative error) or not (error <= 2^-1075).
// The radius is computed as
//   w = fl(fl(fl(a.r / g) + fl(s fl(b.r / g))) + u|q|),
// dividing before multiplying so that no quotient by the possibly tiny g
// follows a rounding in the subnormal range: a term sees at most 8
// roundings (k = 8 in (S)); the absolute errors (<= eta) of the quotients
// are either added as they are or multiplied by s, where s eta is below
// 2^-1021 u |q| + eta and so inside the slack of up() on a radius >= u|q|.
[[gnu::always_inline]] inline Ball operator/(const Ball& a, const Ball& b) {
  using namespace ball_detail;
  const double q = a.mid() / b.mid();
  const double aq = std::fabs(q);
  const double g = std::fabs(b.mid()) - b.rad();
  const double w = (a.rad() / g + (aq + 0x1p-1074) * (b.rad() / g)) + kU * aq;
  // Fails for NaN and for b.r = inf, so invalid operands stay invalid.
  const bool nonzero = std::fabs(b.mid()) > b.rad();
  return Ball::unchecked(nonzero ? q : std::numeric_limits<double>::quiet_NaN(), up(w));
}

inline Ball& Ball::operator+=(const Ball& y) { return *this = *this + y; }
inline Ball& Ball::operator-=(const Ball& y) { return *this = *this - y; }
inline Ball& Ball::operator*=(const Ball& y) { return *this = *this * y; }

}  // namespace dexcube
