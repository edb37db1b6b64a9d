#include "dexcube/literal.hpp"

#include <cctype>
#include <cstdlib>

namespace dexcube {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

[[noreturn]] void malformed(std::string_view whole) {
  throw LiteralError(LiteralError::Kind::Malformed,
                     "not a decimal or rational literal: '" + std::string(whole) + "'");
}

[[noreturn]] void exponent_range(std::string_view whole) {
  throw LiteralError(LiteralError::Kind::Exponent, "decimal exponent beyond \u00b1" +
                                                       std::to_string(kMaxDecimalExponent) + " in '" +
                                                       std::string(whole) + "'");
}

// One decimal of `whole` (the text named in errors).
Decimal parse_decimal(std::string_view text, std::string_view whole) {
  const std::string_view s = trim(text);
  Decimal out;
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) out.negative = (s[i++] == '-');
  std::string digits;
  long exponent = 0;
  bool written_too_large = false;
  while (i < s.size() && is_digit(s[i])) digits += s[i++];
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && is_digit(s[i])) {
      digits += s[i++];
      --exponent;  // a digit count: it cannot overflow
    }
  }
  if (digits.empty()) malformed(whole);
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = (s[i++] == '-');
    if (i == s.size() || !is_digit(s[i])) malformed(whole);
    long e = 0;
    while (i < s.size() && is_digit(s[i])) {
      // Saturated: beyond the limit the value no longer matters.
      if (e <= kMaxDecimalExponent) e = e * 10 + (s[i] - '0');
      ++i;
    }
    written_too_large = e > kMaxDecimalExponent;
    exponent += negative ? -e : e;
  }
  if (i != s.size()) malformed(whole);
  if (written_too_large) exponent_range(whole);  // as written, even for a zero
  const auto first = digits.find_first_not_of('0');
  if (first == std::string::npos) return out;  // zero, whatever its exponent
  digits.erase(0, first);
  // Trailing zeros move into the exponent, so that "2500" and "0.25e4"
  // are the same two digits.
  const auto last = digits.find_last_not_of('0');
  exponent += static_cast<long>(digits.size() - 1 - last);
  digits.erase(last + 1);
  if (exponent > kMaxDecimalExponent || exponent < -kMaxDecimalExponent) exponent_range(whole);
  out.digits = std::move(digits);
  out.exponent = exponent;
  return out;
}

constexpr std::string_view kPlusMinus = "\u00b1";
constexpr std::string_view kAsciiPlusMinus = "+-";

// Where the first tolerance sign starts and how wide it is, and how many
// signs there are.
struct Signs {
  std::size_t count = 0;
  std::size_t at = std::string_view::npos;
  std::size_t width = 0;
};

Signs find_signs(std::string_view text) {
  Signs out;
  for (std::size_t i = 0; i < text.size();) {
    std::size_t width = 0;
    if (text.substr(i, kPlusMinus.size()) == kPlusMinus) {
      width = kPlusMinus.size();
    } else if (text.substr(i, kAsciiPlusMinus.size()) == kAsciiPlusMinus) {
      width = kAsciiPlusMinus.size();
    }
    if (width == 0) {
      ++i;
      continue;
    }
    if (out.count++ == 0) out.at = i, out.width = width;
    i += width;
  }
  return out;
}

[[noreturn]] void bad_tolerance(const std::string& what) {
  throw LiteralError(LiteralError::Kind::Tolerance, what);
}

}  // namespace

double nearest_double(const Decimal& decimal) {
  if (decimal.is_zero()) return 0.0;
  // strtod rounds correctly (to nearest), the digits and exponent being
  // the decimal's exact value.
  const std::string text = (decimal.negative ? "-" : "") + decimal.digits + "e" + std::to_string(decimal.exponent);
  return std::strtod(text.c_str(), nullptr);
}

int NumberLiteral::sign() const {
  if (numerator.is_zero()) return 0;
  return numerator.negative == denominator.value_or(Decimal{}).negative ? 1 : -1;
}

NumberLiteral parse_number(std::string_view text) {
  const std::string_view s = trim(text);
  NumberLiteral out;
  out.text = std::string(s);
  const auto slash = s.find('/');
  if (slash == std::string_view::npos) {
    out.numerator = parse_decimal(s, s);
    return out;
  }
  out.numerator = parse_decimal(s.substr(0, slash), s);
  out.denominator = parse_decimal(s.substr(slash + 1), s);
  if (out.denominator->is_zero()) {
    throw LiteralError(LiteralError::Kind::ZeroDenominator, "zero denominator in '" + std::string(s) + "'");
  }
  return out;
}

bool has_tolerance_sign(std::string_view text) { return find_signs(text).count > 0; }

Literal parse_literal(std::string_view text) {
  const std::string_view s = trim(text);
  Literal out;
  out.text = std::string(s);
  // Every sign is counted, so that "1 ± ± 2" and "1 +- 2 +- 3" are
  // refused, not read as a value with a strange tolerance.
  const Signs signs = find_signs(s);
  if (signs.count == 0) {
    out.value = parse_number(s);
    return out;
  }
  if (signs.count > 1) {
    bad_tolerance("expected one tolerance sign ('\u00b1' or '+-'), got " + std::to_string(signs.count));
  }
  const std::string_view value = trim(s.substr(0, signs.at));
  const std::string_view tolerance = trim(s.substr(signs.at + signs.width));
  if (value.empty()) bad_tolerance("missing the value before the tolerance sign");
  if (tolerance.empty()) bad_tolerance("missing the tolerance after the tolerance sign");
  const auto part = [](std::string_view t, const char* name) {
    try {
      return parse_number(t);
    } catch (const LiteralError& e) {
      if (e.kind() != LiteralError::Kind::Malformed) throw;
      throw LiteralError(LiteralError::Kind::Malformed, std::string("the ") + name + " '" + std::string(t) +
                                                            "' is not a decimal or rational literal");
    }
  };
  out.value = part(value, "value");
  out.tolerance = part(tolerance, "tolerance");
  if (out.tolerance->sign() < 0) bad_tolerance("expected a tolerance >= 0, got " + std::string(tolerance));
  return out;
}

}  // namespace dexcube
