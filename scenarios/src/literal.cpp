#include "literal.hpp"

#include <cctype>
#include <string>

#include "dexcube/rational.hpp"

namespace dexcube::scenarios {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string add_literals(std::string_view a, std::string_view b) {
  return (Rational(parse_number(a)) + Rational(parse_number(b))).to_literal();
}

std::string range_literal(std::string_view from, std::string_view to, unsigned long i, unsigned long n) {
  // from + (to - from) * i / n, every step exact
  const Rational a(parse_number(from)), b(parse_number(to));
  return (a + (b - a) * Rational::fraction(i, n)).to_literal();
}

std::string negate_literal(std::string_view a) {
  const std::string_view s = trim(a);
  if (s.empty()) (void)parse_number(s);  // throws: not a literal
  if (s.front() == '-') return std::string(s.substr(1));
  // (built by append: GCC 12 warns falsely about "-" + std::string)
  std::string out(1, '-');
  out.append(s.front() == '+' ? s.substr(1) : s);
  return out;
}

ToleranceLiteral tolerance_parts(const Literal& literal) {
  const LiteralEnds ends = exact_ends(literal);
  return {literal.value.text, literal.tolerance ? literal.tolerance->text : std::string("0"),
          ends.lower.to_literal(), ends.upper.to_literal()};
}

std::optional<ToleranceLiteral> split_tolerance(std::string_view text) {
  if (!has_tolerance_sign(text)) return std::nullopt;
  return tolerance_parts(parse_literal(text));
}

std::optional<std::array<double, 2>> exact_enclosure(std::string_view text) {
  try {
    return Rational(parse_number(text)).tightest_enclosure();
  } catch (const LiteralError&) {
    return std::nullopt;
  }
}

}  // namespace dexcube::scenarios
