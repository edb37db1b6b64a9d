// Exact arithmetic on decimal and rational literals ("0.05", "-1.5e-3",
// "7/13"), so that a swept parameter R + lambda is still an exact literal
// that the certifier can enclose and the exact predicates can read. The
// grammar is dexcube/literal.hpp's and the arithmetic dexcube/rational.hpp's;
// these are the scenario's words for them, on texts.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "dexcube/literal.hpp"

namespace dexcube::scenarios {

// The exact sum as a literal: a decimal when the reduced denominator
// divides a power of ten ("0.55"), "p/q" otherwise ("153/260").
// Throws LiteralError (a std::invalid_argument) when either operand is not
// a literal.
std::string add_literals(std::string_view a, std::string_view b);

// The i-th of n + 1 evenly spaced points from `from` to `to` (i = 0 is
// `from`, i = n is `to`), exact: from + (to - from) * i / n, so that a
// range in a sweep (from, to, steps) gives literals like "0.55" or "1/3".
// Throws std::invalid_argument as add_literals does; n must be > 0.
std::string range_literal(std::string_view from, std::string_view to, unsigned long i, unsigned long n);

// -a, written without a double sign.
std::string negate_literal(std::string_view a);

// A literal with a tolerance, "7/13 ± 0.001" or "7/13 +- 0.001": the
// closed interval [value - tolerance, value + tolerance].
struct ToleranceLiteral {
  std::string value;      // "7/13", trimmed
  std::string tolerance;  // "0.001", trimmed; a literal >= 0
  std::string lower;      // value - tolerance, exact ("6987/13000")
  std::string upper;      // value + tolerance, exact ("7013/13000")
};

// The parts of a parsed literal (tolerance "0" and lower == upper when it
// has none).
ToleranceLiteral tolerance_parts(const Literal& literal);

// Splits a literal at its tolerance sign (U+00B1 '±', or ASCII "+-");
// nullopt when there is none. Throws LiteralError saying what is wrong: a
// missing value or tolerance, more than one sign, a part that is not a
// decimal or rational literal, a negative tolerance.
std::optional<ToleranceLiteral> split_tolerance(std::string_view text);
// The tightest double interval around the literal's exact value (GMP),
// for values the quick enclosure through doubles loses: a subnormal such
// as 5e-324, DBL_MAX, a ratio of integers beyond DBL_MAX. nullopt when the
// text is not a literal or its value is beyond the doubles.
std::optional<std::array<double, 2>> exact_enclosure(std::string_view text);

}  // namespace dexcube::scenarios
