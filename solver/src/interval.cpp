#include "dexcube/interval.hpp"

#include <cstdlib>
#include <ostream>
#include <string>

namespace dexcube {

using rounding::div_down;
using rounding::div_up;
using rounding::kInf;

Interval operator/(const Interval& x, const Interval& y) {
  if (is_empty(x) || is_empty(y)) return Interval::empty();
  const double a = x.inf(), b = x.sup(), c = y.inf(), d = y.sup();
  if (c == 0.0 && d == 0.0) return Interval::empty();
  if (c > 0.0) {  // y > 0
    if (a >= 0.0) return make_unchecked(div_down(a, d), div_up(b, c));
    if (b <= 0.0) return make_unchecked(div_down(a, c), div_up(b, d));
    return make_unchecked(div_down(a, c), div_up(b, c));
  }
  if (d < 0.0) {  // y < 0
    if (a >= 0.0) return make_unchecked(div_down(b, d), div_up(a, c));
    if (b <= 0.0) return make_unchecked(div_down(b, c), div_up(a, d));
    return make_unchecked(div_down(b, d), div_up(a, d));
  }
  // 0 is in y and y is not [0, 0].
  if (a == 0.0 && b == 0.0) return Interval(0.0);
  if ((a < 0.0 && 0.0 < b) || (c < 0.0 && 0.0 < d)) return Interval::entire();
  // x >= 0 or x <= 0 (a zero bound included), y = [0, d] or [c, 0]: one
  // half-line. With a zero bound of x the finite end is 0, as in
  // [0, 30] / [0, 3] = [0, +inf]; div_down(0, .) and div_up(0, .) give it.
  if (a >= 0.0) {
    if (c == 0.0) return make_unchecked(div_down(a, d), kInf);
    return make_unchecked(-kInf, div_up(a, c));
  }
  if (c == 0.0) return make_unchecked(-kInf, div_up(b, d));
  return make_unchecked(div_down(b, c), kInf);
}

Interval abs(const Interval& x) {
  if (is_empty(x)) return x;
  if (x.inf() >= 0.0) return x;
  if (x.sup() <= 0.0) return -x;
  return make_unchecked(0.0, std::max(-x.inf(), x.sup()));
}

Interval min(const Interval& x, const Interval& y) {
  if (is_empty(x) || is_empty(y)) return Interval::empty();
  return make_unchecked(std::min(x.inf(), y.inf()), std::min(x.sup(), y.sup()));
}

Interval max(const Interval& x, const Interval& y) {
  if (is_empty(x) || is_empty(y)) return Interval::empty();
  return make_unchecked(std::max(x.inf(), y.inf()), std::max(x.sup(), y.sup()));
}

namespace {

double scale_down(double v, int k) {
  const double r = std::ldexp(v, k);
  if (std::isinf(v) || v == 0.0) return r;
  const double back = std::ldexp(r, -k);
  if (back == v) return r;  // exact
  if (std::isinf(r)) return r > 0.0 ? rounding::kMax : r;
  // r underflowed, so it is subnormal or zero and back = r * 2^-k is exact
  // (or overflows, on the side of r away from v): it tells on which side of
  // the exact v * 2^k the rounded r lies.
  return back > v ? rounding::next_down(r) : r;
}

// The decimal read exactly by parse_number (dexcube/literal.hpp).
Interval enclose_decimal(const Decimal& dec) {
  if (dec.is_zero()) return Interval(0.0);
  Interval value;
  if (dec.digits.size() <= 15 && dec.exponent >= -22 && dec.exponent <= 22) {
    // digits < 10^15 < 2^53 and 10^|e| <= 10^22 are exact doubles, so one
    // outward-rounded product or quotient encloses the value.
    const Interval m(std::strtod(dec.digits.c_str(), nullptr));
    const Interval p(std::strtod(("1e" + std::to_string(dec.exponent < 0 ? -dec.exponent : dec.exponent)).c_str(), nullptr));
    value = dec.exponent < 0 ? m / p : m * p;
  } else {
    // strtod rounds correctly (to nearest), so one ulp either side encloses.
    const std::string t = dec.digits + "e" + std::to_string(dec.exponent);
    const double r = std::strtod(t.c_str(), nullptr);
    value = make_unchecked(rounding::next_down(r), rounding::next_up(r));
  }
  return dec.negative ? -value : value;
}

}  // namespace

Interval Interval::enclose(std::string_view text) { return enclose(parse_number(text)); }

Interval Interval::enclose(const NumberLiteral& literal) {
  const Interval num = enclose_decimal(literal.numerator);
  // A zero numerator is exactly +0 ("0/7"; div_up(0, 7) would give -0).
  if (!literal.denominator || literal.numerator.is_zero()) return num;
  Interval den = enclose_decimal(*literal.denominator);
  // The parser proved the denominator nonzero; an enclosure that still
  // holds 0 (a denominator below the subnormals, "1/1e-400") is cut to the
  // denominator's side of 0, and the quotient becomes a half-line, still
  // an enclosure.
  if (possibly_zero(den)) {
    den = intersect(den, literal.denominator->negative ? Interval(-kInf, 0.0) : Interval(0.0, kInf));
  }
  return num / den;
}

Interval scale(const Interval& x, int k) {
  if (is_empty(x)) return x;
  return make_unchecked(scale_down(x.inf(), k), -scale_down(-x.sup(), k));
}

std::ostream& operator<<(std::ostream& os, const Interval& x) {
  if (is_empty(x)) return os << "[empty]";
  const auto old = os.precision(17);
  os << '[' << x.inf() << ", " << x.sup() << ']';
  os.precision(old);
  return os;
}

}  // namespace dexcube
