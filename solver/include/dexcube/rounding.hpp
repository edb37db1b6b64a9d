// Directed rounding without touching the floating-point environment.
//
// Every function returns a double that is <= (the *_down ones) or >= (the
// *_up ones) the exact real result of the operation on its double operands.
// The current rounding mode is assumed to be round-to-nearest, which is the
// state every thread starts in and which NLopt and Ipopt rely on too; nothing
// here changes it, so the certifier is thread-safe and safe beside them.
//
// Method: the round-to-nearest result r is corrected by one ulp in the needed
// direction when an error-free transformation (TwoSum, fma residual) shows
// that r lies on the wrong side of the exact value. Where the residual could
// itself be inexact (results near the underflow range, overflow), the result
// is widened by one ulp unconditionally, which is always sound because the
// round-to-nearest error is at most half an ulp.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace dexcube::rounding {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kMax = std::numeric_limits<double>::max();
inline constexpr double kTiny = std::numeric_limits<double>::denorm_min();
// Below this magnitude a product's or quotient's residual may underflow.
inline constexpr double kResidualSafe = 0x1p-960;

// The next double towards +infinity (IEEE 754 nextUp); NaN and +inf stay.
[[gnu::always_inline]] inline double next_up(double x) {
  if (!(x < kInf)) return x;
  if (x == 0.0) return kTiny;
  auto bits = std::bit_cast<std::uint64_t>(x);
  bits = (x > 0.0) ? bits + 1 : bits - 1;
  return std::bit_cast<double>(bits);
}

// The next double towards -infinity (IEEE 754 nextDown).
[[gnu::always_inline]] inline double next_down(double x) { return -next_up(-x); }

// a + b = s + e exactly (Knuth's TwoSum), valid when s is finite.
[[gnu::always_inline]] inline double two_sum_error(double a, double b, double s) {
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb);
}

[[gnu::always_inline]] inline double add_down(double a, double b) {
  const double s = a + b;
  if (std::isinf(s)) {
    // Overflow of finite operands rounds +inf down to the largest double.
    return (s > 0.0 && std::isfinite(a) && std::isfinite(b)) ? kMax : s;
  }
  if (s != s) return s;
  const double e = two_sum_error(a, b, s);
  if (e >= 0.0) return s;
  if (e < 0.0) return next_down(s);
  // e is NaN: TwoSum's s - a overflowed although s is finite (|a| small,
  // |b| near the largest double, e.g. a = -3 * 2^970, b = max). Fast2Sum with
  // the larger operand first is exact and cannot overflow.
  const bool a_big = std::fabs(a) >= std::fabs(b);
  const double big = a_big ? a : b, small = a_big ? b : a;
  return small - (s - big) < 0.0 ? next_down(s) : s;
}

[[gnu::always_inline]] inline double add_up(double a, double b) { return -add_down(-a, -b); }
[[gnu::always_inline]] inline double sub_down(double a, double b) { return add_down(a, -b); }
[[gnu::always_inline]] inline double sub_up(double a, double b) { return add_up(a, -b); }

namespace detail {
// The cases mul_down leaves the fast path for: a zero factor (0 * inf = 0 by
// the interval convention), overflow, NaN, and products near underflow.
inline double mul_down_rare(double a, double b, double p) {
  if (a == 0.0 || b == 0.0) return 0.0;
  if (std::isinf(p)) return (p > 0.0 && std::isfinite(a) && std::isfinite(b)) ? kMax : p;
  if (p != p) return p;
  // |p| < kResidualSafe: the fma residual may be inexact. +0 is a positive
  // product that underflowed, and 0 its tightest lower bound.
  return (p == 0.0 && !std::signbit(p)) ? 0.0 : next_down(p);
}
}  // namespace detail

// Products use the interval convention 0 * inf = 0 (an endpoint product
// whose factor is exactly zero is exactly zero).
[[gnu::always_inline]] inline double mul_down(double a, double b) {
  const double p = a * b;
  const double ap = std::fabs(p);
  if (!(ap >= kResidualSafe && ap <= kMax)) [[unlikely]] return detail::mul_down_rare(a, b, p);
  return std::fma(a, b, -p) < 0.0 ? next_down(p) : p;
}

[[gnu::always_inline]] inline double mul_up(double a, double b) { return -mul_down(-a, b); }

// Quotients of finite b != 0; callers handle zero and infinite divisors.
[[gnu::always_inline]] inline double div_down(double a, double b) {
  if (a == 0.0) return 0.0;
  const double q = a / b;
  if (std::isinf(q)) {
    return (q > 0.0 && std::isfinite(a) && std::isfinite(b)) ? kMax : q;
  }
  if (std::isinf(a) || std::isinf(b)) return q;  // inf/finite, finite/inf: exact
  if (std::fabs(q) < kResidualSafe || std::fabs(a) < kResidualSafe ||
      std::fabs(b) > 0x1p+960) {
    return (q == 0.0 && !std::signbit(q)) ? 0.0 : next_down(q);  // +0: as in mul_down
  }
  // a - q*b is exact here; a/b < q  iff  (a - q*b)/b < 0.
  const double r = std::fma(-q, b, a);
  return ((r < 0.0) != (b < 0.0)) && r != 0.0 ? next_down(q) : q;
}

[[gnu::always_inline]] inline double div_up(double a, double b) { return -div_down(-a, b); }

[[gnu::always_inline]] inline double sqrt_down(double x) {
  if (x <= 0.0) return 0.0;
  const double s = std::sqrt(x);
  if (std::isinf(s)) return s;
  if (x < kResidualSafe) return next_down(s);
  return std::fma(-s, s, x) < 0.0 ? next_down(s) : s;
}

[[gnu::always_inline]] inline double sqrt_up(double x) {
  if (x <= 0.0) return 0.0;
  const double s = std::sqrt(x);
  if (std::isinf(s)) return s;
  if (x < kResidualSafe) return next_up(s);
  return std::fma(-s, s, x) > 0.0 ? next_up(s) : s;
}

}  // namespace dexcube::rounding
