// The literal grammar (dexcube/literal.hpp) and the exact values of
// dexcube/rational.hpp: what each text parses to, why a text is refused,
// and the exact arithmetic the scenarios build on it.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "dexcube/literal.hpp"
#include "dexcube/rational.hpp"

using namespace dexcube;

namespace {

constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kDenorm = std::numeric_limits<double>::denorm_min();

LiteralError::Kind kind_of(const std::string& text) {
  try {
    (void)parse_literal(text);
  } catch (const LiteralError& e) {
    return e.kind();
  }
  FAIL("'" << text << "' parsed");
  return LiteralError::Kind::Malformed;
}

}  // namespace

TEST_CASE("a decimal is read as digits times a power of ten", "[literal]") {
  struct Row {
    const char* text;
    bool negative;
    const char* digits;
    long exponent;
  };
  for (const Row& r : {Row{"2500", false, "25", 2}, Row{"0.0250", false, "25", -3}, Row{"-1.5e-3", true, "15", -4},
                       Row{"+5", false, "5", 0}, Row{".5", false, "5", -1}, Row{"5.", false, "5", 0},
                       Row{"1E+2", false, "1", 2}, Row{"  0.086 ", false, "86", -3}, Row{"-0", true, "", 0},
                       Row{"0e-7", false, "", 0}, Row{"000.000", false, "", 0}, Row{"1e-400", false, "1", -400},
                       Row{"1e100000", false, "1", 100000}, Row{"10e99999", false, "1", 100000},
                       Row{"0.1e-99999", false, "1", -100000}}) {
    INFO(r.text);
    const NumberLiteral n = parse_number(r.text);
    CHECK(n.numerator.negative == r.negative);
    CHECK(n.numerator.digits == r.digits);
    CHECK(n.numerator.exponent == r.exponent);
    CHECK_FALSE(n.denominator);
  }
  const NumberLiteral q = parse_number(" -7 / -13e1 ");
  CHECK(q.text == "-7 / -13e1");
  CHECK(q.numerator.digits == "7");
  REQUIRE(q.denominator);
  CHECK(q.denominator->negative);
  CHECK(q.denominator->digits == "13");
  CHECK(q.denominator->exponent == 1);
  CHECK(q.sign() == 1);
  CHECK(parse_number("-7/13").sign() == -1);
  CHECK(parse_number("-0/13").sign() == 0);
}

TEST_CASE("a text that is not a literal is refused, and says why", "[literal]") {
  for (const char* t : {"abc", "", " ", "1..2", "nan", "inf", "-inf", "+", "-", ".", "1e", "1e+", "e5", "1/", "/2",
                        "1/2/3", "0x10", "1,5", "1.5.", "--1", "1 2", "3/26x", "1e5.5", "sqrt(3)/2", "1e+-5",
                        "\u00b1 1", "7/13 \u00b1 0.001"}) {
    INFO("'" << t << "'");
    try {
      (void)parse_number(t);
      FAIL("parsed");
    } catch (const LiteralError& e) {
      CHECK(e.kind() == LiteralError::Kind::Malformed);
      CHECK(std::string(e.what()).find("not a decimal or rational literal") != std::string::npos);
    }
  }
  for (const char* t : {"1/0", "0/0", "1/0.0", "1/-0", "1/0e5", "1 / 000"}) {
    INFO(t);
    CHECK(kind_of(t) == LiteralError::Kind::ZeroDenominator);
  }
  // One exponent limit for every layer: written, or of the value once the
  // point's digits count. A zero is refused for its written exponent too.
  const std::string hundred_thousand_and_one_zeros(100001, '0');
  for (const std::string& t : {std::string("1e100001"), std::string("1e-100001"), std::string("0e100001"),
                               std::string("1e99999999999999999999999"), "1" + hundred_thousand_and_one_zeros,
                               "0." + hundred_thousand_and_one_zeros + "1", std::string("1/1e100001")}) {
    INFO(t.substr(0, 30));
    CHECK(kind_of(t) == LiteralError::Kind::Exponent);
  }
  // Long digit strings are fine as long as the exponent is: 100000 digits
  // after the point, or a 100001-digit integer.
  CHECK(parse_number("0." + std::string(99999, '0') + "1").numerator.exponent == -100000);
  CHECK(parse_number("1" + std::string(100000, '1')).numerator.digits.size() == 100001);
}

TEST_CASE("a tolerance is one sign between two numbers, the second >= 0", "[literal]") {
  const Literal a = parse_literal(" 7/13 \u00b1 0.001 ");
  CHECK(a.text == "7/13 \u00b1 0.001");
  CHECK(a.value.text == "7/13");
  REQUIRE(a.tolerance);
  CHECK(a.tolerance->text == "0.001");
  const Literal b = parse_literal("1+-0");
  CHECK(b.value.text == "1");
  CHECK(b.tolerance->sign() == 0);
  CHECK_FALSE(parse_literal("-1.5e-3").tolerance);
  CHECK(has_tolerance_sign("1 +- 2"));
  CHECK_FALSE(has_tolerance_sign("1e-2"));
  for (const char* t : {"7/13 \u00b1 -0.001", "1 +- -1/1000", "7/13 \u00b1 \u00b1 0.001", "7/13 \u00b1+- 0.001",
                        "1 +- 2 +- 3", "\u00b1 0.1", "0.1 +-"}) {
    INFO(t);
    CHECK(kind_of(t) == LiteralError::Kind::Tolerance);
  }
  CHECK(kind_of("x \u00b1 0.1") == LiteralError::Kind::Malformed);
  CHECK(kind_of("1 \u00b1 1/0") == LiteralError::Kind::ZeroDenominator);
}

TEST_CASE("a literal's exact value", "[literal][rational]") {
  const auto exact = [](const char* t) { return Rational(parse_number(t)); };
  CHECK(exact("7/13").to_literal() == "7/13");
  CHECK(exact("14/26").to_literal() == "7/13");
  CHECK(exact("-2500").to_literal() == "-2500");
  CHECK(exact("1e-3/7e2").to_literal() == "1/700000");
  CHECK(exact("-0.125").to_literal() == "-0.125");
  CHECK(exact("1/-8").to_literal() == "-0.125");
  CHECK(exact("-0").to_literal() == "0");
  CHECK(exact("-0").sign() == 0);
  CHECK(exact("0.1") == exact("1/10"));
  CHECK((exact("7/13") + exact("0.05")).to_literal() == "153/260");
  CHECK((exact("0.5") - exact("0.05")).to_literal() == "0.45");
  CHECK((-exact("3/26")).to_literal() == "-3/26");
  CHECK(exact("1e-20").to_literal() == "0.00000000000000000001");
  const LiteralEnds ends = exact_ends(parse_literal("7/13 \u00b1 0.001"));
  CHECK(ends.lower.to_literal() == "6987/13000");
  CHECK(ends.upper.to_literal() == "7013/13000");
  const LiteralEnds none = exact_ends(parse_literal("3/26"));
  CHECK(none.lower == none.upper);
}

TEST_CASE("the tightest enclosure of a literal, subnormals and DBL_MAX included", "[literal][rational]") {
  using Ends = std::array<double, 2>;
  const auto tight = [](const std::string& t) { return Rational(parse_number(t)).tightest_enclosure(); };
  CHECK(tight("0.5") == Ends{0.5, 0.5});
  CHECK(tight("-0") == Ends{0.0, 0.0});
  CHECK(tight("0.1") == Ends{std::nextafter(0.1, 0.0), 0.1});  // 0.1 rounds up to the double 0.1
  CHECK(tight("4.9406564584124654e-324") == Ends{0.0, kDenorm});  // just below denorm_min
  CHECK(tight("5e-324") == Ends{kDenorm, 2 * kDenorm});
  CHECK(tight("-5e-324") == Ends{-2 * kDenorm, -kDenorm});
  CHECK(tight("1e-400") == Ends{0.0, kDenorm});
  CHECK(tight("1.7976931348623157e308") == Ends{std::nextafter(kMax, 0.0), kMax});
  CHECK(tight("179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878171540458953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075868508455133942304583236903222948165808559332123348274797826204144723168738177180919299881250404026184124858368") == Ends{kMax, kMax});
  CHECK_FALSE(tight("1.7976931348623159e308"));
  CHECK_FALSE(tight("-1e400"));
  CHECK(tight("1e400/1e399") == Ends{10.0, 10.0});
  // enclose_tightly keeps Interval::enclose where that is bounded and
  // away from zero, and decides with the exact value elsewhere.
  CHECK(is_equal(enclose_tightly(parse_number("7/13")), Interval::enclose("7/13")));
  CHECK(is_equal(enclose_tightly(parse_number("5e-324")), Interval(kDenorm, 2 * kDenorm)));
  CHECK(is_equal(enclose_tightly(parse_number("1e400/1e399")), Interval(10.0)));
  CHECK(is_equal(enclose_tightly(parse_number("1e400")), Interval(kMax, std::numeric_limits<double>::infinity())));
}

TEST_CASE("the nearest double of a decimal", "[literal]") {
  const auto nearest = [](const char* t) { return nearest_double(parse_number(t).numerator); };
  CHECK(nearest("0.1") == 0.1);
  CHECK(nearest("-2.5e-3") == -2.5e-3);
  CHECK(nearest("1e400") == std::numeric_limits<double>::infinity());
  CHECK(nearest("5e-324") == kDenorm);
  CHECK(nearest("1e-400") == 0.0);
  CHECK(nearest("1.7976931348623157e308") == kMax);
  CHECK(nearest("9007199254740993") == 9007199254740992.0);  // the tie goes to even
  CHECK_FALSE(std::signbit(nearest("-0")));
}
