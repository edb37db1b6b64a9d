// One literal table fed to the three layers that read numbers: the
// interval enclosure (Interval::enclose), the scenario loader (parse_real
// and a toleranced mechanism key) and the exact CGAL cylinder check. They
// share one grammar (dexcube/literal.hpp); this checks that they accept
// and refuse the same texts for the same reason, and read the same value:
// the tightest double interval around the exact value (dexcube/rational.hpp)
// holds the value CGAL decides with and lies in the loader's enclosure,
// which lies in Interval::enclose.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "dexcube/interval.hpp"
#include "dexcube/literal.hpp"
#include "dexcube/models/exact_check.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/rational.hpp"
#include "dexcube/scenarios/scenario.hpp"
#include "literal.hpp"
#include "tolerance_scenarios.hpp"

using namespace dexcube;
using namespace dexcube::scenarios;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Three equal cylinders along z, centred on the axis, of radius `length`:
// the point (x, 0) lies in them exactly when |x| <= length.
PkmSpec cylinders_of_radius(const std::string& length) {
  PkmSpec spec = orthoglide_spec("1");
  spec.has_exact = true;
  spec.exact_is_nominal = false;
  for (ExactCylinder& c : spec.exact) c = ExactCylinder{.axis = 2, .length = length};
  return spec;
}

// Whether CGAL finds x <= length (x >= 0).
bool exact_at_most(const std::string& length, double x) {
  Box b;
  b[0] = Interval(x);
  b[1] = Interval(0.0);
  b[2] = Interval(0.0);
  return exact_box_in_cylinders(cylinders_of_radius(length), b, 2).inside;
}

// What a layer said of a text: accepted, or refused with its message.
struct Answer {
  bool accepted = false;
  std::string message;
};

template <typename F>
Answer ask(F&& f) {
  try {
    f();
    return {true, ""};
  } catch (const std::exception& e) {
    return {false, e.what()};
  }
}

}  // namespace

TEST_CASE("the interval, scenario and exact layers agree on every literal", "[literal][agreement]") {
  const std::vector<std::string> table = {
      // plain decimals, signs, exponents
      "0.086", "1", "+5", "-2.5", "1e-3", "-1.5e-3", "2500", ".5", "5.", "1E+2", "0.1", "1e22", "1e23",
      "9007199254740993", "123456789012345678901234567890", std::string(400, '7') + "e-398",
      // extremes
      "1e308", "1.7976931348623157e308", "1.7976931348623158e308", "1.7976931348623159e308", "1e400", "-1e400",
      "1e100000", "2.2250738585072014e-308", "4.9e-324", "5e-324", "-5e-324", "2.4703282292062327e-324",
      "1e-320", "1e-400", "1e-100000",
      // zeros
      "0", "-0", "-0.0", "0e-5", "0/7",
      // fractions
      "7/13", "-3/26", "3/-26", "1e-3/7e2", " 14 / 26 ", "1/3e-300", "1/1e-400", "1e400/1e399",
      // refused by the grammar
      "", "abc", "1..2", "nan", "inf", "1e", "1/", "1/0", "0/0", "1/2/3", "0x10", "1,5", "3/26x", "sqrt(3)/2",
      "1e100001", "1e-100001", "0e100001", "1/1e100001", "7/13 \u00b1 0.001", "1 +- 0"};
  for (const std::string& text : table) {
    INFO("literal '" << text << "'");
    std::optional<NumberLiteral> parsed;
    const Answer grammar = ask([&] { parsed = parse_number(text); });
    const Answer interval = ask([&] { (void)Interval::enclose(text); });
    Real real;
    const Answer scenario = ask([&] { real = parse_real(text, "key"); });
    // The CGAL check reads a length > 0, so it gets |value| (the literal
    // with its sign flipped textually when negative).
    const bool negative = parsed && parsed->sign() < 0;
    const std::string magnitude = negative ? negate_literal(text) : text;
    const Answer exact = ask([&] { (void)exact_at_most(magnitude, 0.0); });

    CHECK(interval.accepted == grammar.accepted);
    CHECK(interval.message == grammar.message);
    if (!grammar.accepted) {
      CHECK_FALSE(scenario.accepted);
      CHECK_FALSE(exact.accepted);
      CHECK(exact.message.find(grammar.message) != std::string::npos);
      continue;
    }
    // A zero is a literal that no cylinder has as its radius.
    if (parsed->sign() == 0) {
      CHECK(exact.message.find("length must be > 0") != std::string::npos);
    } else {
      CHECK(exact.accepted);
    }
    // The loader refuses exactly the values beyond the doubles (a
    // parameter must be one), with that reason.
    const std::optional<std::array<double, 2>> tight = Rational(*parsed).tightest_enclosure();
    CHECK(scenario.accepted == tight.has_value());
    if (!scenario.accepted) {
      CHECK(scenario.message.find("magnitude at most 1.8e308") != std::string::npos);
      CHECK_FALSE(is_bounded(Interval::enclose(text)));
      if (!negative) CHECK(exact_at_most(text, std::numeric_limits<double>::max()));
      continue;
    }
    // The loader's enclosure is the quick one where that is bounded and
    // away from zero, and it holds the tightest one.
    const Interval tightest((*tight)[0], (*tight)[1]);
    CHECK(is_equal(real.value, enclose_tightly(*parsed)));
    CHECK(is_subset(tightest, real.value));
    CHECK(is_subset(real.value, Interval::enclose(text)));
    if (parsed->sign() == 0) {
      CHECK(is_equal(real.value, Interval(0.0)));
      continue;
    }
    // The value CGAL decides with lies in the tightest enclosure: at or
    // above its lower end, below the next double up from its upper end,
    // and below the upper end itself when the value is not a double.
    const Interval m = negative ? -tightest : tightest;
    CHECK(exact_at_most(magnitude, m.inf()));
    const double above = std::nextafter(m.sup(), kInf);
    if (std::isfinite(above)) CHECK_FALSE(exact_at_most(magnitude, above));
    if (!is_thin(m)) CHECK_FALSE(exact_at_most(magnitude, m.sup()));
  }
}

TEST_CASE("a toleranced literal: the loader's, and refused by the one-number layers", "[literal][agreement]") {
  for (const std::string text : {"1 \u00b1 0.001", "7/8 +- 1/1000", "1.5e0 \u00b1 0"}) {
    INFO(text);
    const Literal parsed = parse_literal(text);
    REQUIRE(parsed.tolerance);
    CHECK_THROWS_AS(Interval::enclose(text), LiteralError);
    CHECK_THROWS_AS(exact_at_most(text, 0.0), std::invalid_argument);
    CHECK_THROWS_AS(parse_real(text, "key"), ScenarioError);  // a key that takes no tolerance
    std::string source = testing::kOrthoglide;
    source.replace(source.find("leg_length = 1"), 14, "leg_length = \"" + text + "\"");
    const Scenario s = parse_scenario(source, "agreement.toml");
    REQUIRE(s.mechanism.leg_length);
    const LiteralEnds ends = exact_ends(parsed);
    const auto lower = ends.lower.tightest_enclosure(), upper = ends.upper.tightest_enclosure();
    REQUIRE(lower);
    REQUIRE(upper);
    // Enclosed from the exact ends, each through the same enclosure as a
    // plain literal.
    const Interval lo = enclose_tightly(parse_number(ends.lower.to_literal()));
    const Interval hi = enclose_tightly(parse_number(ends.upper.to_literal()));
    CHECK(is_equal(s.mechanism.leg_length->value, Interval(lo.inf(), hi.sup())));
    CHECK(s.mechanism.leg_length->value.inf() <= (*lower)[0]);
    CHECK(s.mechanism.leg_length->value.sup() >= (*upper)[1]);
    CHECK(s.mechanism.leg_length->nominal == parsed.value.text);
  }
}
