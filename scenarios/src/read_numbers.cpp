// Numbers read from TOML nodes as enclosed literals, and their checks
// (reader.hpp).
#include <toml++/toml.h>

#include <cctype>
#include <cmath>
#include <string>

#include "dexcube/rational.hpp"
#include "dexcube/scenarios/format.hpp"
#include "literal.hpp"
#include "reader.hpp"

namespace dexcube::scenarios::detail {

namespace {

// The exact value of a literal the loader has already read (so it parses).
Rational exact_value(const std::string& literal) { return Rational(parse_number(literal)); }

}  // namespace

// a < b for the values the literals denote (neither carries a tolerance).
bool exactly_less(const Real& a, const Real& b) {
  if (certainly_less(a.value, b.value)) return true;  // no GMP for the usual case
  return (exact_value(b.literal) - exact_value(a.literal)).sign() > 0;
}

// A literal as an error message shows it: at most 40 characters, the
// middle elided.
std::string short_text(const std::string& literal) { return shown(literal, 40); }

namespace {

// The enclosure of one number of a parsed literal, refused beyond the doubles.
Interval enclose_number(const Reader& r, const NumberLiteral& number, const std::string& key) {
  const Interval value = enclose_tightly(number);
  if (!std::isfinite(value.inf()) || !std::isfinite(value.sup())) {
    r.fail(key, "expected a number of magnitude at most 1.8e308 (a double), got " + short_text(number.text));
  }
  return value;
}

}  // namespace

// The literal parsed once (dexcube/literal.hpp); its enclosure from the
// exact value, or from the exact ends value -+ tolerance, never from
// rounded doubles: one outward rounding per end.
Real enclose_literal(const Reader& r, std::string literal, const std::string& key,
                     Tolerance tolerance) {
  Literal parsed;
  try {
    parsed = parse_literal(literal);
  } catch (const LiteralError& e) {
    if (!has_tolerance_sign(literal)) {
      if (e.kind() == LiteralError::Kind::Exponent) {
        r.fail(key, "expected a decimal or rational literal with a decimal exponent within \u00b1" +
                        std::to_string(kMaxDecimalExponent) + ", got \"" + short_text(literal) + "\"");
      }
      r.fail(key, "expected a decimal or rational literal such as \"0.086\" or \"3/26\", got \"" +
                      short_text(literal) + "\"");
    }
    r.fail(key, std::string("expected VALUE \u00b1 TOLERANCE (a decimal or rational literal each, the tolerance >= 0): ") +
                    e.what() + ", in \"" + short_text(literal) + "\"");
  }
  Real out;
  if (!parsed.tolerance) {
    out.value = enclose_number(r, parsed.value, key);
    out.nominal = literal;
    out.literal = std::move(literal);
    return out;
  }
  if (tolerance == Tolerance::Refused) {
    r.fail(key, "expected a number without a tolerance (only the machine's dimensions may carry one: its "
                "lengths, radii, leg offsets and custom legs' rail angles; a criterion, a limit or a task value "
                "is a requirement, to be swept instead), got \"" + short_text(literal) + "\"");
  }
  (void)enclose_number(r, parsed.value, key);  // the value itself must be finite
  // The exact ends, written as literals, are enclosed like any literal.
  const ToleranceLiteral parts = tolerance_parts(parsed);
  const Interval lower = enclose_number(r, parse_number(parts.lower), key);
  const Interval upper = enclose_number(r, parse_number(parts.upper), key);
  out.literal = std::move(literal);
  out.value = Interval(lower.inf(), upper.sup());
  out.nominal = parts.value;
  out.tolerance = parts.tolerance;
  return out;
}

namespace {

// How many of a unit make a metre, as an exact fraction 1 / per_metre.
struct LengthUnit {
  const char* name;
  unsigned long per_metre;
};
constexpr LengthUnit kLengthUnits[] = {{"m", 1}, {"cm", 100}, {"mm", 1000}};

const LengthUnit* find_length_unit(std::string_view name) {
  for (const LengthUnit& u : kLengthUnits) {
    if (name == u.name) return &u;
  }
  return nullptr;
}

// A literal's text and the unit word after it: "800 mm" -> ("800", "mm"),
// "0.8m" -> ("0.8", "m"). A word is a unit when a space sets it apart or
// when it is one of the length units; "inf" or "1e" stay whole, for the
// literal's own error.
struct UnitSplit {
  std::string_view number, unit;
};

UnitSplit split_unit(std::string_view text) {
  std::size_t i = text.size();
  while (i > 0 && std::isalpha(static_cast<unsigned char>(text[i - 1])) != 0) --i;
  const std::string_view number = trim(text.substr(0, i));
  const std::string_view unit = text.substr(i);
  if (unit.empty() || number.empty()) return {text, {}};
  const bool spaced = std::isspace(static_cast<unsigned char>(text[i - 1])) != 0;
  if (!spaced && find_length_unit(unit) == nullptr) return {text, {}};
  return {number, unit};
}

std::string scaled(const NumberLiteral& x, const Rational& factor) { return (Rational(x) * factor).to_literal(); }

Real read_number(const Reader& r, const toml::node& n, const std::string& key, Tolerance tolerance, bool length) {
  if (const auto* i = n.as_integer()) return enclose_literal(r, std::to_string(i->get()), key);
  if (const auto* f = n.as_floating_point()) {
    if (!std::isfinite(f->get())) {
      r.fail(key, "expected a finite number, got " + shortest_decimal(f->get()));  // inf or nan
    }
    return enclose_literal(r, r.float_literal(*f), key);
  }
  if (const auto* s = n.as_string()) {
    const std::string_view text = trim(s->get());
    if (length) return enclose_literal(r, length_in_units(r, text, key), key, tolerance);
    const UnitSplit split = split_unit(text);
    if (!split.unit.empty()) {
      r.fail(key, "expected a number without a unit (only lengths take one, such as \"800 mm\"), got \"" +
                      short_text(std::string(text)) + "\"");
    }
    return enclose_literal(r, std::string(text), key, tolerance);
  }
  r.fail(key, std::string("expected a number or a string holding a decimal or rational "
                          "literal (\"3/26\"), got ") +
                  type_name(n));
}

std::vector<Real> read_numbers_at_most(const Reader& r, const toml::node& n, const std::string& key, std::size_t most,
                                       const std::string& why, Tolerance tolerance, bool length) {
  const toml::array& a = read_array(r, n, key, "an array of numbers");
  if (a.size() > most) {
    r.fail(key, "expected at most " + std::to_string(most) + " " + why + ", got " + std::to_string(a.size()));
  }
  std::vector<Real> out;
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(read_number(r, a[i], indexed(key, i), tolerance, length));
  return out;
}

std::vector<Real> read_numbers(const Reader& r, const toml::node& n, const std::string& key, std::size_t count,
                               const std::string& what, Tolerance tolerance, bool length) {
  const toml::array& a = read_array(r, n, key, what);
  if (a.size() != count) {
    r.fail(key, "expected " + what + ", got " + count_of(a.size(), "element"));
  }
  return read_numbers_at_most(r, n, key, count, what, tolerance, length);
}

}  // namespace

const std::vector<std::string>& length_units() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const LengthUnit& u : kLengthUnits) out.emplace_back(u.name);
    return out;
  }();
  return names;
}

bool is_length_unit(const std::string& units) { return find_length_unit(units) != nullptr; }

std::string length_in_units(const Reader& r, std::string_view text, const std::string& key) {
  const UnitSplit split = split_unit(trim(text));
  if (split.unit.empty()) return std::string(trim(text));
  const LengthUnit* given = find_length_unit(split.unit);
  if (given == nullptr) {
    r.fail(key, "unknown length unit \"" + shown(split.unit) + "\"; expected " + quoted_list(length_units()) +
                    ", in \"" + short_text(std::string(text)) + "\"");
  }
  const LengthUnit* declared = find_length_unit(r.units());
  if (declared == nullptr) {
    r.fail(key, "a length with a unit (\"" + short_text(std::string(text)) + "\") needs mechanism.units = " +
                    quoted_list(length_units()) + ", the unit it is converted into and results are given in" +
                    (r.units().empty() ? std::string(" (mechanism.units is not set)")
                                       : " (mechanism.units is the label \"" + shown(r.units()) + "\")"));
  }
  // x given units = x * declared.per_metre / given.per_metre declared units, exactly.
  const Rational factor = Rational::fraction(declared->per_metre, given->per_metre);
  const std::string number(split.number);
  Literal parsed;
  try {
    parsed = parse_literal(number);
  } catch (const LiteralError&) {
    return number;  // enclose_literal says why, naming the key
  }
  if (factor == Rational::fraction(1, 1)) return number;
  std::string out = scaled(parsed.value, factor);
  if (parsed.tolerance) out += " \u00b1 " + scaled(*parsed.tolerance, factor);
  return out;
}

Real read_real(const Reader& r, const toml::node& n, const std::string& key, Tolerance tolerance) {
  return read_number(r, n, key, tolerance, false);
}

Real read_length(const Reader& r, const toml::node& n, const std::string& key, Tolerance tolerance) {
  return read_number(r, n, key, tolerance, true);
}

std::vector<Real> read_reals_at_most(const Reader& r, const toml::node& n, const std::string& key, std::size_t most,
                                     const std::string& why, Tolerance tolerance) {
  return read_numbers_at_most(r, n, key, most, why, tolerance, false);
}

std::vector<Real> read_reals(const Reader& r, const toml::node& n, const std::string& key, std::size_t count,
                             const std::string& what, Tolerance tolerance) {
  return read_numbers(r, n, key, count, what, tolerance, false);
}

std::vector<Real> read_lengths_at_most(const Reader& r, const toml::node& n, const std::string& key, std::size_t most,
                                       const std::string& why, Tolerance tolerance) {
  return read_numbers_at_most(r, n, key, most, why, tolerance, true);
}

std::vector<Real> read_lengths(const Reader& r, const toml::node& n, const std::string& key, std::size_t count,
                               const std::string& what, Tolerance tolerance) {
  return read_numbers(r, n, key, count, what, tolerance, true);
}

void require_positive(const Reader& r, const Real& x, const std::string& key) {
  if (certainly_positive(x.value)) return;
  if (x.value.sup() > 0.0 && x.value.inf() >= 0.0) {
    r.fail(key, "expected a number > 0 that a double can tell from 0 (at least 4.9e-324, the smallest), got " +
                    short_text(x.literal));
  }
  r.fail(key, "expected a number > 0, got " + short_text(x.literal));
}

void require_nonnegative(const Reader& r, const Real& x, const std::string& key) {
  if (!certainly_nonnegative(x.value)) r.fail(key, "expected a number >= 0, got " + short_text(x.literal));
}

void require_sign(const Reader& r, Sign sign, const Real& x, const std::string& key) {
  if (sign == Sign::Positive) require_positive(r, x, key);
  if (sign == Sign::NonNegative) require_nonnegative(r, x, key);
}

}  // namespace dexcube::scenarios::detail
