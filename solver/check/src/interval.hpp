// Intervals for the checker: pairs of doubles whose ends are rounded
// outward, and forward-mode dual numbers over them for gradients. Nothing
// here comes from dexcube's own interval code.
//
// Why doubles and not MPFI (docs/certificate.md, "How the checker
// decides"): an MPFI temporary allocates its limbs, and the checker's
// model evaluates thousands of temporaries a box; the checks cost about a
// twentieth with these. They stay as rigorous: every end of I's
// operations is the correctly
// rounded directed result (the same double MPFR gives at 53 bits with
// MPFR_RNDD or MPFR_RNDU), obtained in the default round-to-nearest mode
// from error-free transformations (TwoSum; the product's error by fma or
// Dekker's split; the remainders of division and square root), so the
// floating-point environment is never touched and threads need no care.
// Where a transformation could be inexact (overflow, results below
// 2^-900), an end is moved one double outward instead, which is looser,
// never wrong. The build uses -ffp-contract=off (a contracted a * b - p
// would break the transformations). MPFI is kept where it is needed: the
// literals (decimal or p/q, read at 128 bits, then rounded outward), pi,
// cos, sin and tan. The gradients of the dual numbers D take cheaper,
// looser operations (add_loose, mul_loose below: a double or two wider).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace check {

namespace rounding {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMax = std::numeric_limits<double>::max();

// The next double above x (x itself for +inf and NaN).
[[gnu::always_inline]] inline double succ(double x) {
  if (!(x < kInf)) return x;
  if (x == 0.0) return std::numeric_limits<double>::denorm_min();
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = x > 0.0 ? bits + 1 : bits - 1;  // the magnitude's next or previous double
  std::memcpy(&x, &bits, sizeof bits);
  return x;
}
inline double pred(double x) { return -succ(-x); }

// a + b = s + e exactly (Knuth's TwoSum, round to nearest, s finite).
inline double sum_error(double a, double b, double s) {
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb);
}

// a * b = p + e exactly, for p = fl(a * b) away from overflow and underflow.
[[gnu::always_inline]] inline double product_error(double a, double b, double p) {
#ifdef __FMA__
  return std::fma(a, b, -p);
#else
  // Dekker's TwoProduct with Veltkamp's split into 26-bit halves.
  constexpr double kSplit = 134217729.0;  // 2^27 + 1
  const double ca = kSplit * a, cb = kSplit * b;
  const double ah = ca - (ca - a), al = a - ah;
  const double bh = cb - (cb - b), bl = b - bh;
  return ((ah * bh - p) + ah * bl + al * bh) + al * bl;
#endif
}

// Where the transformations above are exact: every magnitude within
// [2^-900, 2^900] (zero is handled apart).
inline bool tame(double x) { return std::fabs(x) >= 0x1p-900 && std::fabs(x) <= 0x1p+900; }

// s = fl(op) of finite operands overflowed to +-inf: the largest finite
// double on the inner side is a bound there.
inline double overflow_down(double s) { return s > 0.0 ? kMax : s; }
inline double overflow_up(double s) { return s < 0.0 ? -kMax : s; }

[[gnu::always_inline]] inline double add_down(double a, double b) {
  const double s = a + b;
  if (!std::isfinite(s)) return std::isfinite(a) && std::isfinite(b) ? overflow_down(s) : s;
  return sum_error(a, b, s) < 0.0 ? pred(s) : s;
}
[[gnu::always_inline]] inline double add_up(double a, double b) {
  const double s = a + b;
  if (!std::isfinite(s)) return std::isfinite(a) && std::isfinite(b) ? overflow_up(s) : s;
  return sum_error(a, b, s) > 0.0 ? succ(s) : s;
}

// The sign of a * b - fl(a * b): -1, 0 or 1; 2 when unknown (then both
// neighbours are taken). a * b is 0 exactly only when a or b is.
[[gnu::always_inline]] inline int product_side(double a, double b, double p) {
  if (a == 0.0 || b == 0.0) return 0;
  if (!tame(p) || !tame(a) || !tame(b)) return 2;
  const double e = product_error(a, b, p);
  return e < 0.0 ? -1 : e > 0.0 ? 1 : 0;
}
// [down, up] of the product a * b, rounded outward.
struct Ends {
  double down, up;
};
[[gnu::always_inline]] inline Ends mul(double a, double b) {
  const double p = a * b;
  if (std::isnan(p)) return {p, p};
  if (std::isinf(p)) {
    return std::isfinite(a) && std::isfinite(b) ? Ends{overflow_down(p), overflow_up(p)} : Ends{p, p};
  }
  const int side = product_side(a, b, p);
  return {side == -1 || side == 2 ? pred(p) : p, side == 1 || side == 2 ? succ(p) : p};
}
[[gnu::always_inline]] inline double mul_down(double a, double b) { return mul(a, b).down; }
[[gnu::always_inline]] inline double mul_up(double a, double b) { return mul(a, b).up; }

// The sign of a / b - fl(a / b), b != 0: the remainder a - q b is a double
// and (a - p) - e computes it exactly (a - p by Sterbenz's lemma).
inline int quotient_side(double a, double b, double q) {
  if (a == 0.0) return 0;
  if (!tame(a) || !tame(b) || !tame(q)) return 2;
  const double p = q * b;
  const double r = (a - p) - product_error(q, b, p);
  if (r == 0.0) return 0;
  return (r > 0.0) == (b > 0.0) ? 1 : -1;
}
inline double div_down(double a, double b) {
  const double q = a / b;
  if (std::isnan(q)) return q;
  if (std::isinf(q)) return std::isfinite(a) && b != 0.0 ? overflow_down(q) : q;
  if (std::isinf(b)) return q == 0.0 ? pred(q) : q;  // a finite: the exact quotient is 0, q is +-0
  const int side = quotient_side(a, b, q);
  return side == -1 || side == 2 ? pred(q) : q;
}
inline double div_up(double a, double b) {
  const double q = a / b;
  if (std::isnan(q)) return q;
  if (std::isinf(q)) return std::isfinite(a) && b != 0.0 ? overflow_up(q) : q;
  if (std::isinf(b)) return q == 0.0 ? succ(q) : q;
  const int side = quotient_side(a, b, q);
  return side == 1 || side == 2 ? succ(q) : q;
}

// The sign of x - s^2 for s = fl(sqrt(x)), x >= 0.
inline int root_side(double x, double s) {
  if (x == 0.0 || std::isinf(x)) return 0;
  if (!tame(x)) return 2;
  const double p = s * s;
  const double r = (x - p) - product_error(s, s, p);
  return r < 0.0 ? -1 : r > 0.0 ? 1 : 0;
}
inline double sqrt_down(double x) {
  const double s = std::sqrt(x);
  const int side = root_side(x, s);
  return side == -1 || side == 2 ? pred(s) : s;
}
inline double sqrt_up(double x) {
  const double s = std::sqrt(x);
  const int side = root_side(x, s);
  return side == 1 || side == 2 ? succ(s) : s;
}

}  // namespace rounding

// A closed interval [lo, hi] of doubles. Empty when lo > hi (what
// intersect gives for disjoint intervals); NaN ends (0 * inf, inf - inf)
// make every certainly_ predicate false and the ends read as -inf and
// +inf, so a NaN never proves anything.
class I {
 public:
  I() = default;
  I(double d) : lo_(d), hi_(d) {}  // NOLINT: exact, a double is a thin interval
  I(double lo, double hi) : lo_(lo < hi ? lo : hi), hi_(lo < hi ? hi : lo) {
    if (std::isnan(lo) || std::isnan(hi)) lo_ = hi_ = std::numeric_limits<double>::quiet_NaN();
  }
  static I from_ends(double lo, double hi) {
    I r;
    r.lo_ = lo;
    r.hi_ = hi;
    return r;
  }
  static I whole() { return from_ends(-rounding::kInf, rounding::kInf); }
  static I nan() { return from_ends(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()); }

  // An enclosure of a decimal ("0.086", "1e-3") or rational ("3/26")
  // literal; false when the text is neither (machine.cpp, by MPFI).
  static bool from_literal(const std::string& text, I& out);

  friend I operator+(const I& a, const I& b) {
    return from_ends(rounding::add_down(a.lo_, b.lo_), rounding::add_up(a.hi_, b.hi_));
  }
  friend I operator-(const I& a, const I& b) {
    return from_ends(rounding::add_down(a.lo_, -b.hi_), rounding::add_up(a.hi_, -b.lo_));
  }
  friend I operator-(const I& a) { return from_ends(-a.hi_, -a.lo_); }
  friend I operator*(const I& a, const I& b) {
    using namespace rounding;
    // Sign cases first: the common ones need two products, not four.
    if (a.lo_ >= 0.0 && b.lo_ >= 0.0) return from_ends(mul_down(a.lo_, b.lo_), mul_up(a.hi_, b.hi_));
    if (a.hi_ <= 0.0 && b.hi_ <= 0.0) return from_ends(mul_down(a.hi_, b.hi_), mul_up(a.lo_, b.lo_));
    if (a.lo_ >= 0.0 && b.hi_ <= 0.0) return from_ends(mul_down(a.hi_, b.lo_), mul_up(a.lo_, b.hi_));
    if (a.hi_ <= 0.0 && b.lo_ >= 0.0) return from_ends(mul_down(a.lo_, b.hi_), mul_up(a.hi_, b.lo_));
    const Ends p[4] = {mul(a.lo_, b.lo_), mul(a.lo_, b.hi_), mul(a.hi_, b.lo_), mul(a.hi_, b.hi_)};
    const double lo[4] = {p[0].down, p[1].down, p[2].down, p[3].down};
    const double hi[4] = {p[0].up, p[1].up, p[2].up, p[3].up};
    return from_ends(min4(lo), max4(hi));
  }
  // The whole line when b may be 0 (the model divides only where it is not).
  friend I operator/(const I& a, const I& b) {
    using namespace rounding;
    if (std::isnan(b.lo_) || std::isnan(b.hi_) || std::isnan(a.lo_) || std::isnan(a.hi_)) return nan();
    if (!(b.lo_ > 0.0 || b.hi_ < 0.0)) return whole();
    const double lo[4] = {div_down(a.lo_, b.lo_), div_down(a.lo_, b.hi_), div_down(a.hi_, b.lo_), div_down(a.hi_, b.hi_)};
    const double hi[4] = {div_up(a.lo_, b.lo_), div_up(a.lo_, b.hi_), div_up(a.hi_, b.lo_), div_up(a.hi_, b.hi_)};
    return from_ends(min4(lo), max4(hi));
  }
  friend I sqr(const I& a) {
    using namespace rounding;
    if (a.lo_ >= 0.0) return from_ends(mul_down(a.lo_, a.lo_), mul_up(a.hi_, a.hi_));
    if (a.hi_ <= 0.0) return from_ends(mul_down(a.hi_, a.hi_), mul_up(a.lo_, a.lo_));
    if (std::isnan(a.lo_) || std::isnan(a.hi_)) return nan();
    const double l = mul(a.lo_, a.lo_).up, h = mul(a.hi_, a.hi_).up;
    return from_ends(0.0, l > h ? l : h);
  }
  // NaN unless a >= 0 (the model takes roots only of positive enclosures,
  // or of ones intersected with [0, inf)).
  friend I sqrt(const I& a) {
    if (!(a.lo_ >= 0.0)) return nan();
    return from_ends(rounding::sqrt_down(a.lo_), rounding::sqrt_up(a.hi_));
  }
  friend I abs(const I& a) {
    if (a.lo_ >= 0.0) return a;
    if (a.hi_ <= 0.0) return -a;
    if (std::isnan(a.lo_) || std::isnan(a.hi_)) return nan();
    return from_ends(0.0, -a.lo_ > a.hi_ ? -a.lo_ : a.hi_);
  }
  friend I intersect(const I& a, const I& b) {
    if (std::isnan(a.lo_) || std::isnan(a.hi_) || std::isnan(b.lo_) || std::isnan(b.hi_)) return nan();
    return from_ends(a.lo_ > b.lo_ ? a.lo_ : b.lo_, a.hi_ < b.hi_ ? a.hi_ : b.hi_);
  }
  // By MPFI (machine.cpp), rounded outward to doubles.
  friend I tan(const I& a);
  friend I cos(const I& a);
  friend I sin(const I& a);
  static I pi();

  bool certainly_positive() const { return lo_ > 0.0 && !is_empty(); }
  bool certainly_negative() const { return hi_ < 0.0 && !is_empty(); }
  bool is_empty() const { return lo_ > hi_; }
  // Both ends finite and not NaN (a literal such as "1e999999999" is not).
  bool is_bounded() const { return std::isfinite(lo_) && std::isfinite(hi_); }
  // Every element is >= (<=) every element of b; strictly below (above).
  // False when an end is NaN.
  bool certainly_at_least(const I& b) const { return lo_ >= b.hi_; }
  bool certainly_at_most(const I& b) const { return hi_ <= b.lo_; }
  bool certainly_below(const I& b) const { return hi_ < b.lo_; }
  bool certainly_above(const I& b) const { return lo_ > b.hi_; }
  // The ends as stored (NaN possible), for the loose operations below.
  double inf_raw() const { return lo_; }
  double sup_raw() const { return hi_; }
  // The ends, already rounded outward (-inf and +inf for NaN ends).
  double inf_down() const { return std::isnan(lo_) ? -rounding::kInf : lo_; }
  double sup_up() const { return std::isnan(hi_) ? rounding::kInf : hi_; }

 private:
  // The least (greatest) of four ends; NaN when any is.
  static double min4(const double (&x)[4]) {
    double m = x[0];
    for (int i = 1; i < 4; ++i) m = x[i] < m ? x[i] : m;
    return any_nan(x) ? std::numeric_limits<double>::quiet_NaN() : m;
  }
  static double max4(const double (&x)[4]) {
    double m = x[0];
    for (int i = 1; i < 4; ++i) m = x[i] > m ? x[i] : m;
    return any_nan(x) ? std::numeric_limits<double>::quiet_NaN() : m;
  }
  static bool any_nan(const double (&x)[4]) {
    return std::isnan(x[0]) || std::isnan(x[1]) || std::isnan(x[2]) || std::isnan(x[3]);
  }

  double lo_ = 0.0, hi_ = 0.0;
};

// Looser and cheaper products and sums, for the gradients of the dual
// numbers below (only the mean-value form uses them, where an end one or
// two doubles wider changes nothing): the ends are computed rounded to
// nearest and then moved outward by e = fl(2^-52 |c|) + 2^-1074, without
// branches. For c in [2^k, 2^(k+1)) the double ulp(c) = 2^(k-52) <= 2^-52
// |c| <= e (and e >= 2^-1074, the spacing of subnormals), so c + e >= the
// next double above c and c - e <= the next below: rounding to nearest
// keeps both beyond those neighbours, which bound the exact result of the
// operation whose rounded value c is. A NaN or infinite end stays NaN or
// becomes NaN (inf - inf): it then reads as unbounded.
namespace rounding {
[[gnu::always_inline]] inline double spread(double c) { return 0x1p-52 * std::fabs(c) + 0x1p-1074; }
}  // namespace rounding

[[gnu::always_inline]] inline I add_loose(const I& a, const I& b) {
  const double lo = a.inf_raw() + b.inf_raw(), hi = a.sup_raw() + b.sup_raw();
  return I::from_ends(lo - rounding::spread(lo), hi + rounding::spread(hi));
}
[[gnu::always_inline]] inline I sub_loose(const I& a, const I& b) {
  const double lo = a.inf_raw() - b.sup_raw(), hi = a.sup_raw() - b.inf_raw();
  return I::from_ends(lo - rounding::spread(lo), hi + rounding::spread(hi));
}
[[gnu::always_inline]] inline I mul_loose(const I& a, const I& b) {
  const double p0 = a.inf_raw() * b.inf_raw(), p1 = a.inf_raw() * b.sup_raw();
  const double p2 = a.sup_raw() * b.inf_raw(), p3 = a.sup_raw() * b.sup_raw();
  if (std::isnan(p0) || std::isnan(p1) || std::isnan(p2) || std::isnan(p3)) return I::nan();
  const double lo = std::min(std::min(p0, p1), std::min(p2, p3));
  const double hi = std::max(std::max(p0, p1), std::max(p2, p3));
  return I::from_ends(lo - rounding::spread(lo), hi + rounding::spread(hi));
}

// f and its gradient with respect to the three coordinates.
struct D {
  I v;
  std::array<I, 3> d;
};

inline D variable(const I& x, int k) {
  D r{x, {I(0.0), I(0.0), I(0.0)}};
  r.d[static_cast<std::size_t>(k)] = I(1.0);
  return r;
}
inline D constant(const I& x) { return {x, {I(0.0), I(0.0), I(0.0)}}; }

// The values exactly rounded, the gradients by the loose operations.
inline std::array<I, 3> add_d(const std::array<I, 3>& a, const std::array<I, 3>& b) {
  return {add_loose(a[0], b[0]), add_loose(a[1], b[1]), add_loose(a[2], b[2])};
}
inline std::array<I, 3> scale_d(const I& c, const std::array<I, 3>& a) {
  return {mul_loose(c, a[0]), mul_loose(c, a[1]), mul_loose(c, a[2])};
}

inline D operator+(const D& a, const D& b) { return {a.v + b.v, add_d(a.d, b.d)}; }
inline D operator-(const D& a, const D& b) {
  return {a.v - b.v, {sub_loose(a.d[0], b.d[0]), sub_loose(a.d[1], b.d[1]), sub_loose(a.d[2], b.d[2])}};
}
inline D operator-(const D& a) { return {-a.v, {-a.d[0], -a.d[1], -a.d[2]}}; }
inline D operator*(const D& a, const D& b) { return {a.v * b.v, add_d(scale_d(b.v, a.d), scale_d(a.v, b.d))}; }
inline D operator*(const I& c, const D& a) { return {c * a.v, scale_d(c, a.d)}; }
// sqr of the value, not v * v: an interval's square is >= 0 (x in [-1, 2]
// gives [0, 4], not [-2, 4]).
inline D sqr(const D& a) {
  const I twice = a.v + a.v;
  return {sqr(a.v), scale_d(twice, a.d)};
}
// Only where b.v excludes 0: d (a / b) = (d a - (a / b) d b) / b.
inline D operator/(const D& a, const D& b) {
  const I r = a.v / b.v;
  const std::array<I, 3> rb = scale_d(r, b.d);
  return {r, {sub_loose(a.d[0], rb[0]) / b.v, sub_loose(a.d[1], rb[1]) / b.v, sub_loose(a.d[2], rb[2]) / b.v}};
}
// Only where a.v > 0: d sqrt(a) = d a / (2 sqrt(a)).
inline D sqrt(const D& a) {
  const I s = sqrt(a.v);
  const I twice = s + s;
  return {s, {a.d[0] / twice, a.d[1] / twice, a.d[2] / twice}};
}

}  // namespace check
