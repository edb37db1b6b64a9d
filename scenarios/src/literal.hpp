// Exact arithmetic on decimal and rational literals ("0.05", "-1.5e-3",
// "7/13"), so that a swept parameter R + lambda is still an exact literal
// that the certifier can enclose and the exact predicates can read.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace dexcube::scenarios {

// The exact sum as a literal: a decimal when the reduced denominator
// divides a power of ten ("0.55"), "p/q" otherwise ("153/260").
// Throws std::invalid_argument when either operand is not a literal.
std::string add_literals(std::string_view a, std::string_view b);

// -a, written without a double sign.
std::string negate_literal(std::string_view a);

// The tightest double interval around the literal's exact value (GMP),
// for values the quick enclosure through doubles loses: a subnormal such
// as 5e-324, DBL_MAX, a ratio of integers beyond DBL_MAX. nullopt when the
// text is not a literal or its value is beyond the doubles.
std::optional<std::array<double, 2>> exact_enclosure(std::string_view text);

}  // namespace dexcube::scenarios
