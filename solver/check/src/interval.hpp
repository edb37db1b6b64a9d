// Intervals for the checker: MPFI (correctly rounded, outward), and
// forward-mode dual numbers over them for gradients. Nothing here comes
// from dexcube's own interval code.
#pragma once

#include <mpfi.h>

#include <array>
#include <string>

namespace check {

// 64 bits: every double is exact, and products of the model's few terms
// stay tighter than the solver's double intervals.
constexpr mpfr_prec_t kPrecision = 64;

class I {
 public:
  I() { mpfi_init2(x_, kPrecision); mpfi_set_si(x_, 0); }
  I(double d) {  // NOLINT: exact, a double is a thin interval
    mpfi_init2(x_, kPrecision);
    mpfi_set_d(x_, d);
  }
  I(double lo, double hi) {
    mpfi_init2(x_, kPrecision);
    mpfi_interv_d(x_, lo, hi);
  }
  I(const I& o) {
    mpfi_init2(x_, kPrecision);
    mpfi_set(x_, o.x_);
  }
  I& operator=(const I& o) {
    mpfi_set(x_, o.x_);
    return *this;
  }
  ~I() { mpfi_clear(x_); }

  // An enclosure of a decimal ("0.086", "1e-3") or rational ("3/26")
  // literal; false when the text is neither.
  static bool from_literal(const std::string& text, I& out);

  friend I operator+(const I& a, const I& b) { I r; mpfi_add(r.x_, a.x_, b.x_); return r; }
  friend I operator-(const I& a, const I& b) { I r; mpfi_sub(r.x_, a.x_, b.x_); return r; }
  friend I operator*(const I& a, const I& b) { I r; mpfi_mul(r.x_, a.x_, b.x_); return r; }
  friend I operator/(const I& a, const I& b) { I r; mpfi_div(r.x_, a.x_, b.x_); return r; }
  friend I operator-(const I& a) { I r; mpfi_neg(r.x_, a.x_); return r; }
  friend I sqr(const I& a) { I r; mpfi_sqr(r.x_, a.x_); return r; }
  friend I sqrt(const I& a) { I r; mpfi_sqrt(r.x_, a.x_); return r; }
  friend I abs(const I& a) { I r; mpfi_abs(r.x_, a.x_); return r; }
  friend I intersect(const I& a, const I& b) { I r; mpfi_intersect(r.x_, a.x_, b.x_); return r; }
  friend I tan(const I& a) { I r; mpfi_tan(r.x_, a.x_); return r; }
  friend I cos(const I& a) { I r; mpfi_cos(r.x_, a.x_); return r; }
  friend I sin(const I& a) { I r; mpfi_sin(r.x_, a.x_); return r; }
  static I pi() { I r; mpfi_const_pi(r.x_); return r; }

  bool certainly_positive() const { return mpfi_is_strictly_pos(x_) > 0; }
  bool certainly_negative() const { return mpfi_is_strictly_neg(x_) > 0; }
  bool is_empty() const { return mpfi_is_empty(x_) > 0; }
  // Both ends finite and not NaN (a literal such as "1e999999999" is not).
  bool is_bounded() const { return mpfi_bounded_p(x_) != 0 && mpfi_nan_p(x_) == 0; }
  // Every element is >= (<=) every element of b; strictly below (above).
  // The mpfr_*_p predicates are false when an end is NaN (mpfr_cmp would
  // return 0, which `>= 0` would take for a proof).
  bool certainly_at_least(const I& b) const { return mpfr_greaterequal_p(&x_->left, &b.x_->right) != 0; }
  bool certainly_at_most(const I& b) const { return mpfr_lessequal_p(&x_->right, &b.x_->left) != 0; }
  bool certainly_below(const I& b) const { return mpfr_less_p(&x_->right, &b.x_->left) != 0; }
  bool certainly_above(const I& b) const { return mpfr_greater_p(&x_->left, &b.x_->right) != 0; }
  double inf_down() const { return mpfr_get_d(&x_->left, MPFR_RNDD); }
  double sup_up() const { return mpfr_get_d(&x_->right, MPFR_RNDU); }

 private:
  mpfi_t x_;
};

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

inline D operator+(const D& a, const D& b) { return {a.v + b.v, {a.d[0] + b.d[0], a.d[1] + b.d[1], a.d[2] + b.d[2]}}; }
inline D operator-(const D& a, const D& b) { return {a.v - b.v, {a.d[0] - b.d[0], a.d[1] - b.d[1], a.d[2] - b.d[2]}}; }
inline D operator-(const D& a) { return {-a.v, {-a.d[0], -a.d[1], -a.d[2]}}; }
inline D operator*(const D& a, const D& b) {
  return {a.v * b.v, {a.d[0] * b.v + a.v * b.d[0], a.d[1] * b.v + a.v * b.d[1], a.d[2] * b.v + a.v * b.d[2]}};
}
inline D operator*(const I& c, const D& a) { return {c * a.v, {c * a.d[0], c * a.d[1], c * a.d[2]}}; }
// sqr of the value, not v * v: an interval's square is >= 0 (x in [-1, 2]
// gives [0, 4], not [-2, 4]).
inline D sqr(const D& a) {
  const I twice = a.v + a.v;
  return {sqr(a.v), {twice * a.d[0], twice * a.d[1], twice * a.d[2]}};
}
// Only where b.v excludes 0: d (a / b) = (d a - (a / b) d b) / b.
inline D operator/(const D& a, const D& b) {
  const I r = a.v / b.v;
  return {r, {(a.d[0] - r * b.d[0]) / b.v, (a.d[1] - r * b.d[1]) / b.v, (a.d[2] - r * b.d[2]) / b.v}};
}
// Only where a.v > 0: d sqrt(a) = d a / (2 sqrt(a)).
inline D sqrt(const D& a) {
  const I s = sqrt(a.v);
  const I twice = s + s;
  return {s, {a.d[0] / twice, a.d[1] / twice, a.d[2] / twice}};
}

}  // namespace check
