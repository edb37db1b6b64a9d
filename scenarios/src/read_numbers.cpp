// Numbers read from TOML nodes as enclosed literals, and their checks
// (reader.hpp).
#include <toml++/toml.h>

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
    r.fail(key, "expected a number without a tolerance (only mechanism lengths, radii and leg offsets may carry "
                "one), got \"" + short_text(literal) + "\"");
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

Real read_real(const Reader& r, const toml::node& n, const std::string& key,
               Tolerance tolerance) {
  if (const auto* i = n.as_integer()) return enclose_literal(r, std::to_string(i->get()), key);
  if (const auto* f = n.as_floating_point()) {
    if (!std::isfinite(f->get())) {
      r.fail(key, "expected a finite number, got " + shortest_decimal(f->get()));  // inf or nan
    }
    return enclose_literal(r, r.float_literal(*f), key);
  }
  if (const auto* s = n.as_string()) return enclose_literal(r, std::string(trim(s->get())), key, tolerance);
  r.fail(key, std::string("expected a number or a string holding a decimal or rational "
                          "literal (\"3/26\"), got ") +
                  type_name(n));
}

// An array of reals, refused when it holds more than `most` elements
// before any element is converted (`why` says where the cap comes from).
std::vector<Real> read_reals_at_most(const Reader& r, const toml::node& n, const std::string& key, std::size_t most,
                                     const std::string& why, Tolerance tolerance) {
  const toml::array& a = read_array(r, n, key, "an array of numbers");
  if (a.size() > most) {
    r.fail(key, "expected at most " + std::to_string(most) + " " + why + ", got " + std::to_string(a.size()));
  }
  std::vector<Real> out;
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(read_real(r, a[i], indexed(key, i), tolerance));
  return out;
}

// A fixed number of reals (a vector or a [min, max] pair).
std::vector<Real> read_reals(const Reader& r, const toml::node& n, const std::string& key,
                             std::size_t count, const std::string& what,
                             Tolerance tolerance) {
  const toml::array& a = read_array(r, n, key, what);
  if (a.size() != count) {
    r.fail(key, "expected " + what + ", got " + count_of(a.size(), "element"));
  }
  return read_reals_at_most(r, n, key, count, what, tolerance);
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
