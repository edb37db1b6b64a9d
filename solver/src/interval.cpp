#include "dexcube/interval.hpp"

#include <cctype>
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

// A decimal literal [+-]digits[.digits][(e|E)[+-]digits], validated strictly.
struct Decimal {
  bool negative = false;
  std::string digits;  // without leading zeros; empty means zero
  long exponent = 0;   // value = digits * 10^exponent
};

bool parse_decimal(std::string_view s, Decimal& out) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) out.negative = (s[i++] == '-');
  std::size_t mantissa_digits = 0;
  std::string digits;
  long exponent = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
    digits += s[i++];
    ++mantissa_digits;
  }
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      digits += s[i++];
      --exponent;
      ++mantissa_digits;
    }
  }
  if (mantissa_digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) eneg = (s[i++] == '-');
    if (i == s.size()) return false;
    long e = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      if (e < 100000) e = e * 10 + (s[i] - '0');
      ++i;
    }
    exponent += eneg ? -e : e;
  }
  if (i != s.size()) return false;
  const auto first = digits.find_first_not_of('0');
  if (first == std::string::npos) {
    digits.clear();
  } else {
    digits.erase(0, first);
    // Trailing zeros move into the exponent so short values stay exact.
    while (!digits.empty() && digits.back() == '0') {
      digits.pop_back();
      ++exponent;
    }
  }
  out.digits = digits;
  out.exponent = exponent;
  return true;
}

Interval enclose_decimal(std::string_view text) {
  Decimal dec;
  if (!parse_decimal(text, dec)) {
    throw std::invalid_argument("not a decimal or rational number: '" + std::string(text) + "'");
  }
  if (dec.digits.empty()) return Interval(0.0);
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

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

Interval Interval::enclose(std::string_view text) {
  const std::string_view s = trim(text);
  const auto slash = s.find('/');
  if (slash == std::string_view::npos) return enclose_decimal(s);
  const Interval num = enclose_decimal(trim(s.substr(0, slash)));
  const Interval den = enclose_decimal(trim(s.substr(slash + 1)));
  if (possibly_zero(den)) {
    throw std::invalid_argument("zero denominator in '" + std::string(text) + "'");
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
