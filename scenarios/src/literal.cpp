#include "literal.hpp"

#include <gmp.h>

#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dexcube::scenarios {
namespace {

// An mpq_t that frees itself.
class Rational {
 public:
  Rational() { mpq_init(q_); }
  ~Rational() { mpq_clear(q_); }
  Rational(const Rational&) = delete;
  Rational& operator=(const Rational&) = delete;
  mpq_ptr get() { return q_; }
  mpq_srcptr get() const { return q_; }

 private:
  mpq_t q_;
};

// Exponents beyond this are not parameters anyone writes; refusing them
// keeps 10^|e| from exhausting memory.
constexpr long kMaxExponent = 4000;

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

[[noreturn]] void not_a_literal(std::string_view text) {
  throw std::invalid_argument("not a decimal or rational literal: '" + std::string(text) + "'");
}

// [+-]digits[.digits][(e|E)[+-]digits], the grammar Interval::enclose reads.
void parse_decimal(std::string_view text, Rational& out) {
  const std::string_view s = trim(text);
  std::size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = (s[i++] == '-');
  std::string digits;
  long exponent = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) digits += s[i++];
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      digits += s[i++];
      --exponent;
    }
  }
  if (digits.empty()) not_a_literal(text);
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) eneg = (s[i++] == '-');
    if (i == s.size()) not_a_literal(text);
    long e = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      if (e <= kMaxExponent) e = e * 10 + (s[i] - '0');
      ++i;
    }
    exponent += eneg ? -e : e;
  }
  if (i != s.size()) not_a_literal(text);
  if (exponent > kMaxExponent || exponent < -kMaxExponent) {
    throw std::invalid_argument("exponent too large in '" + std::string(text) + "'");
  }
  mpz_t num, den;
  mpz_init_set_str(num, digits.c_str(), 10);
  mpz_init(den);
  mpz_ui_pow_ui(den, 10, static_cast<unsigned long>(exponent < 0 ? -exponent : 0));
  if (exponent > 0) {
    mpz_t scale;
    mpz_init(scale);
    mpz_ui_pow_ui(scale, 10, static_cast<unsigned long>(exponent));
    mpz_mul(num, num, scale);
    mpz_clear(scale);
  }
  if (negative) mpz_neg(num, num);
  mpq_set_num(out.get(), num);
  mpq_set_den(out.get(), den);
  mpq_canonicalize(out.get());
  mpz_clear(num);
  mpz_clear(den);
}

void parse_literal(std::string_view text, Rational& out) {
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) {
    parse_decimal(text, out);
    return;
  }
  Rational den;
  parse_decimal(text.substr(0, slash), out);
  parse_decimal(text.substr(slash + 1), den);
  if (mpq_sgn(den.get()) == 0) {
    throw std::invalid_argument("zero denominator in '" + std::string(text) + "'");
  }
  mpq_div(out.get(), out.get(), den.get());
}

std::string to_literal(const Rational& q) {
  // A reduced denominator 2^a 5^b makes a terminating decimal with
  // max(a, b) digits after the point.
  mpz_t den, rest, two, five;
  mpz_init_set(den, mpq_denref(q.get()));
  mpz_init(rest);
  mpz_init_set_ui(two, 2);
  mpz_init_set_ui(five, 5);
  const unsigned long twos = mpz_remove(rest, den, two);
  const unsigned long fives = mpz_remove(rest, rest, five);
  const bool terminating = mpz_cmp_ui(rest, 1) == 0;
  mpz_clear(two);
  mpz_clear(five);
  std::string out;
  if (!terminating) {
    char* s = mpq_get_str(nullptr, 10, q.get());
    out = s;
    void (*free_fn)(void*, std::size_t);
    mp_get_memory_functions(nullptr, nullptr, &free_fn);
    free_fn(s, std::char_traits<char>::length(s) + 1);
  } else {
    const unsigned long places = twos > fives ? twos : fives;
    mpz_t scaled, scale;
    mpz_init(scaled);
    mpz_init(scale);
    mpz_ui_pow_ui(scale, 10, places);
    mpz_mul(scaled, mpq_numref(q.get()), scale);
    mpz_divexact(scaled, scaled, den);
    const bool negative = mpz_sgn(scaled) < 0;
    mpz_abs(scaled, scaled);
    std::string digits(mpz_sizeinbase(scaled, 10) + 2, '\0');
    mpz_get_str(digits.data(), 10, scaled);
    digits.resize(std::char_traits<char>::length(digits.c_str()));
    if (places > 0) {
      if (digits.size() <= places) digits.insert(0, places - digits.size() + 1, '0');
      digits.insert(digits.size() - places, 1, '.');
    }
    if (negative) digits.insert(0, 1, '-');
    out = digits;
    mpz_clear(scaled);
    mpz_clear(scale);
  }
  mpz_clear(den);
  mpz_clear(rest);
  return out;
}

}  // namespace

std::string add_literals(std::string_view a, std::string_view b) {
  Rational x, y;
  parse_literal(a, x);
  parse_literal(b, y);
  mpq_add(x.get(), x.get(), y.get());
  return to_literal(x);
}

std::string range_literal(std::string_view from, std::string_view to, unsigned long i, unsigned long n) {
  Rational a, b, t;
  parse_literal(from, a);
  parse_literal(to, b);
  // from + (to - from) * i / n, every step exact
  mpq_sub(b.get(), b.get(), a.get());
  mpq_set_ui(t.get(), i, n);
  mpq_canonicalize(t.get());
  mpq_mul(b.get(), b.get(), t.get());
  mpq_add(a.get(), a.get(), b.get());
  return to_literal(a);
}

std::string negate_literal(std::string_view a) {
  const std::string_view s = trim(a);
  if (s.empty()) not_a_literal(a);
  if (s.front() == '-') return std::string(s.substr(1));
  // (built by append: GCC 12 warns falsely about "-" + std::string)
  std::string out(1, '-');
  out.append(s.front() == '+' ? s.substr(1) : s);
  return out;
}

std::optional<ToleranceLiteral> split_tolerance(std::string_view text) {
  static constexpr std::string_view kPlusMinus = "\u00b1";
  static constexpr std::string_view kAscii = "+-";
  // Every sign, so that "1 ± ± 2" and "1 +- 2 +- 3" are refused, not read
  // as a value with a strange tolerance.
  std::size_t signs = 0, at = std::string_view::npos, width = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (text.substr(i, kPlusMinus.size()) == kPlusMinus) {
      ++signs;
      if (at == std::string_view::npos) at = i, width = kPlusMinus.size();
      i += kPlusMinus.size();
    } else if (text.substr(i, kAscii.size()) == kAscii) {
      ++signs;
      if (at == std::string_view::npos) at = i, width = kAscii.size();
      i += kAscii.size();
    } else {
      ++i;
    }
  }
  if (signs == 0) return std::nullopt;
  if (signs > 1) throw std::invalid_argument("expected one tolerance sign ('±' or '+-'), got " + std::to_string(signs));
  ToleranceLiteral out;
  out.value = std::string(trim(text.substr(0, at)));
  out.tolerance = std::string(trim(text.substr(at + width)));
  if (out.value.empty()) throw std::invalid_argument("missing the value before the tolerance sign");
  if (out.tolerance.empty()) throw std::invalid_argument("missing the tolerance after the tolerance sign");
  Rational value, tolerance;
  try {
    parse_literal(out.value, value);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("the value '" + out.value + "' is not a decimal or rational literal");
  }
  try {
    parse_literal(out.tolerance, tolerance);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("the tolerance '" + out.tolerance + "' is not a decimal or rational literal");
  }
  if (mpq_sgn(tolerance.get()) < 0) {
    throw std::invalid_argument("expected a tolerance >= 0, got " + out.tolerance);
  }
  Rational bound;
  mpq_sub(bound.get(), value.get(), tolerance.get());
  out.lower = to_literal(bound);
  mpq_add(bound.get(), value.get(), tolerance.get());
  out.upper = to_literal(bound);
  return out;
}

std::optional<std::array<double, 2>> exact_enclosure(std::string_view text) {
  Rational q;
  try {
    parse_literal(text, q);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
  Rational d;
  const auto cmp = [&](double x) {
    mpq_set_d(d.get(), x);
    return mpq_cmp(q.get(), d.get());
  };
  constexpr double kMax = std::numeric_limits<double>::max();
  if (cmp(kMax) > 0 || cmp(-kMax) < 0) return std::nullopt;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // lo: the largest double <= q, a step or two from the guess (mpq_get_d
  // truncates toward zero, and may give 0 for a subnormal).
  double lo = mpq_get_d(q.get());
  if (!std::isfinite(lo)) return std::nullopt;
  while (cmp(lo) < 0) lo = std::nextafter(lo, -kInf);
  while (std::isfinite(std::nextafter(lo, kInf)) && cmp(std::nextafter(lo, kInf)) >= 0) lo = std::nextafter(lo, kInf);
  if (cmp(lo) == 0) return std::array<double, 2>{lo, lo};
  const double hi = std::nextafter(lo, kInf);
  if (!std::isfinite(lo) || !std::isfinite(hi)) return std::nullopt;
  return std::array<double, 2>{lo, hi};
}

}  // namespace dexcube::scenarios
