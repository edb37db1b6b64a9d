// Number literals as a scenario writes them, parsed once: "0.086",
// "-1.5e-3", "7/13", "1e-3/7e2", and with a tolerance "7/13 ± 0.001" (or
// ASCII "7/13 +- 0.001").
//
// This is the one grammar of the project. The interval enclosure
// (Interval::enclose), the exact GMP rationals (dexcube/rational.hpp: the
// scenario's exact sums and tolerance ends, and the CGAL cylinder check),
// the scenario loader and the JSON's nearest doubles all read a parsed
// Literal, so they accept the same texts, refuse the same texts for the
// same reason, and mean the same value:
//
//   literal  = number [ ("±" | "+-") number ]     the tolerance >= 0
//   number   = decimal [ "/" decimal ]            the denominator != 0
//   decimal  = [+-] mantissa [ (e|E) [+-] digit+ ]
//   mantissa = digit+ [ "." digit* ] | "." digit+
//
// White space around the whole text and around each part is ignored.
// A decimal is read exactly, digits * 10^exponent; an exponent beyond
// +-kMaxDecimalExponent, as written or once the point's digits are counted
// in, is refused, since 10^|e| costs 3.3 |e| bits in exact arithmetic and
// no machine parameter is near 10^100000. Symbolic forms (sqrt(3)/2) are not
// literals; docs/scenarios.md says so.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dexcube {

inline constexpr long kMaxDecimalExponent = 100000;

// (-1)^negative * digits * 10^exponent. `digits` has no leading or
// trailing zeros (they move into the exponent), so a short value keeps a
// short digit string; zero is the empty string, with exponent 0 and
// `negative` as written ("-0" is zero all the same).
struct Decimal {
  bool negative = false;
  std::string digits;
  long exponent = 0;

  bool is_zero() const { return digits.empty(); }
};

// The double nearest the decimal (ties to even): +-inf beyond the doubles,
// +-0 below half the smallest subnormal.
double nearest_double(const Decimal& decimal);

// A decimal or a quotient of two decimals, as exact rational p/q.
struct NumberLiteral {
  std::string text;  // as written, trimmed
  Decimal numerator;
  std::optional<Decimal> denominator;  // never zero

  // The sign of the exact value: -1, 0 or +1.
  int sign() const;
};

// A number with an optional tolerance: the closed interval
// [value - tolerance, value + tolerance].
struct Literal {
  std::string text;  // as written, trimmed
  NumberLiteral value;
  std::optional<NumberLiteral> tolerance;  // >= 0
};

// Why a text is not a literal; what() says it in words, naming the text.
class LiteralError : public std::invalid_argument {
 public:
  enum class Kind {
    Malformed,        // not the grammar above
    ZeroDenominator,  // "1/0"
    Exponent,         // |exponent| > kMaxDecimalExponent
    Tolerance,        // a tolerance that is missing, repeated or negative
  };
  LiteralError(Kind kind, const std::string& what) : std::invalid_argument(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// A number without a tolerance. Throws LiteralError (a text with a
// tolerance sign is Malformed here: it is not one number).
NumberLiteral parse_number(std::string_view text);

// A number with or without a tolerance. Throws LiteralError; a part that
// is not a number is reported as the value's or the tolerance's.
Literal parse_literal(std::string_view text);

// Whether the text holds a tolerance sign ('±' or "+-") at all.
bool has_tolerance_sign(std::string_view text);

}  // namespace dexcube
