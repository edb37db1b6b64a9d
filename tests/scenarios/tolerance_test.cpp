// Tolerances: "7/13 ± 0.001" literals, their enclosure from the exact
// ends, where they are accepted and where refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dexcube/scenarios/scenario.hpp"
#include "literal.hpp"
#include "scenario_errors.hpp"
#include "tolerance_scenarios.hpp"

using namespace dexcube;
using namespace dexcube::scenarios;

namespace {

using testing::kOrthoglide;
using testing::kUranesx;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

using testing::error_of;

// The double just above x.
double up(double x) { return std::nextafter(x, INFINITY); }
double down(double x) { return std::nextafter(x, -INFINITY); }

// The exact decimal expansion of a double (%.1074g prints every digit).
std::string exact_decimal(double x) {
  char buf[1200];
  std::snprintf(buf, sizeof buf, "%.1074g", x);
  return buf;
}
bool at_most(const std::string& a, const std::string& b) {  // a <= b, exactly
  return add_literals(b, negate_literal(a)).front() != '-';
}

// x encloses [lower, upper] (exact literals), decided in rational
// arithmetic, and is at most `ulps` wider than needed at each end.
bool encloses_closely(const Interval& x, const std::string& lower, const std::string& upper, int ulps = 4) {
  double inf_limit = x.inf(), sup_limit = x.sup();
  for (int i = 0; i < ulps; ++i) inf_limit = up(inf_limit), sup_limit = down(sup_limit);
  return at_most(exact_decimal(x.inf()), lower) && at_most(upper, exact_decimal(x.sup())) &&
         !at_most(exact_decimal(inf_limit), lower) && !at_most(upper, exact_decimal(sup_limit));
}

}  // namespace

// ---- literals ------------------------------------------------------------------

TEST_CASE("a tolerance is split off its value, with exact ends", "[scenario][literal][tolerance]") {
  struct Case {
    std::string text, value, tolerance, lower, upper;
  };
  const std::vector<Case> cases = {
      {"7/13 \u00b1 0.001", "7/13", "0.001", "6987/13000", "7013/13000"},
      {"7/13 +- 0.001", "7/13", "0.001", "6987/13000", "7013/13000"},
      {"7/13\u00b10.001", "7/13", "0.001", "6987/13000", "7013/13000"},
      {"  1 +-  1/2 ", "1", "1/2", "0.5", "1.5"},
      {"0.1 +- 0.1", "0.1", "0.1", "0", "0.2"},
      {"-1.5e-3 \u00b1 5e-4", "-1.5e-3", "5e-4", "-0.002", "-0.001"},
      {"3/26 \u00b1 0", "3/26", "0", "3/26", "3/26"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    const auto parts = split_tolerance(c.text);
    REQUIRE(parts);
    CHECK(parts->value == c.value);
    CHECK(parts->tolerance == c.tolerance);
    CHECK(parts->lower == c.lower);
    CHECK(parts->upper == c.upper);
  }
  CHECK(!split_tolerance("7/13"));
  CHECK(!split_tolerance("-1.5e-3"));
}

TEST_CASE("bad tolerances are refused with the reason", "[scenario][literal][tolerance]") {
  struct Case {
    std::string text, message;
  };
  const std::vector<Case> cases = {
      {"7/13 \u00b1", "missing the tolerance"},
      {"7/13 +-", "missing the tolerance"},
      {"\u00b1 0.001", "missing the value"},
      {"7/13 \u00b1 -0.001", "tolerance >= 0"},
      {"7/13 +- -1/1000", "tolerance >= 0"},
      {"7/13 \u00b1 \u00b1 0.001", "one tolerance sign"},
      {"7/13 \u00b1+- 0.001", "one tolerance sign"},
      {"7/13 +- 0.001 +- 0.002", "one tolerance sign"},
      {"7/13 \u00b1 x", "tolerance 'x' is not"},
      {"R \u00b1 0.001", "value 'R' is not"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    try {
      (void)split_tolerance(c.text);
      FAIL("accepted");
    } catch (const std::invalid_argument& e) {
      CHECK_THAT(std::string(e.what()), Catch::Contains(c.message));
    }
  }
}

TEST_CASE("a toleranced parameter is the interval between its exact ends", "[scenario][tolerance]") {
  for (const char* sign : {"\u00b1", "+-"}) {
    INFO(sign);
    const Scenario s = parse_scenario(
        replaced(kUranesx, "base_radius = \"7/13\"", std::string("base_radius = \"7/13 ") + sign + " 0.001\""),
        "test.toml");
    const Real& r = *s.mechanism.base_radius;
    CHECK(r.literal == std::string("7/13 ") + sign + " 0.001");  // kept as written
    CHECK(r.nominal == "7/13");
    CHECK(r.tolerance == "0.001");
    CHECK(encloses_closely(r.value, "6987/13000", "7013/13000"));
    CHECK(!s.mechanism.platform_radius->has_tolerance());
    CHECK(s.machine.exact_is_nominal);
    CHECK((*s.machine.exact)[0].factor[0].second == "7/13");  // exact cylinders from the nominal literal
  }
  // Exact ends that are binary numbers are the interval itself.
  const Scenario s = parse_scenario(replaced(kOrthoglide, "leg_length = 1", "leg_length = \"1 +- 0.5\""), "t");
  CHECK(s.mechanism.leg_length->value.inf() == 0.5);
  CHECK(s.mechanism.leg_length->value.sup() == 1.5);
  // the model's squared lengths: [0.5^2, 1.5^2], exact
  CHECK(s.model->length_squared()[0].inf() == 0.25);
  CHECK(s.model->length_squared()[2].sup() == 2.25);
  CHECK(encloses_closely(s.mechanism.leg_length->value, "0.5", "1.5", 1));
}

TEST_CASE("an override takes a tolerance, with or without quotes", "[scenario][tolerance][override]") {
  for (const char* value : {"7/13 \u00b1 0.001", "7/13 +- 0.001", "7/13+-0.001", "\"7/13 \u00b1 0.001\""}) {
    INFO(value);
    const Scenario s = parse_scenario(kUranesx, "test.toml",
                                      {parse_override(std::string("mechanism.base_radius=") + value)});
    CHECK(s.mechanism.base_radius->nominal == "7/13");
    CHECK(encloses_closely(s.mechanism.base_radius->value, "6987/13000", "7013/13000"));
  }
}

TEST_CASE("a tolerance is refused where it means nothing", "[scenario][tolerance][errors]") {
  struct Case {
    std::string text;
    std::vector<Override> overrides;
    std::string key, message;
  };
  const std::string custom = R"(
[mechanism]
preset = "custom"
leg_length = 1
[[mechanism.leg]]
direction = ["1 +- 0.001", 0, 0]
offset = [0, 0, 0]
[[mechanism.leg]]
direction = [0, 1, 0]
offset = [0, 0, 0]
[[mechanism.leg]]
direction = [0, 0, 1]
offset = [0, 0, 0]
[criteria]
psi = [0.5, 2]
[task]
kind = "largest_cube"
accuracy = 0.001
)";
  const std::vector<Case> cases = {
      {replaced(kUranesx, "psi = [0.5, 2]", "psi = [\"0.5 +- 0.01\", 2]"), {}, "criteria.psi[0]",
       "without a tolerance"},
      {replaced(kUranesx, "accuracy = 0.001", "accuracy = \"0.001 \u00b1 0.0001\""), {}, "task.accuracy",
       "without a tolerance"},
      {kUranesx, {parse_override("task.accuracy=1e-3+-1e-4")}, "--set task.accuracy", "without a tolerance"},
      {kUranesx, {parse_override("task.region=[[\"-1 +- 0.1\", 1], [-1, 1]]")}, "--set task.region (task.region[0][0])",
       "without a tolerance"},
      {kUranesx, {parse_override("reference.edge=0.5+-0.1")}, "--set reference.edge", "without a tolerance"},
      {custom, {}, "mechanism.leg[0].direction[0]", "without a tolerance"},
      {kUranesx, {parse_override("mechanism.base_radius=7/13 +- -0.001")}, "--set mechanism.base_radius",
       "tolerance >= 0"},
      {kUranesx, {parse_override("mechanism.base_radius=7/13 +-")}, "--set mechanism.base_radius",
       "missing the tolerance"},
      {kUranesx, {parse_override("mechanism.base_radius=7/13 +- +- 0.001")}, "--set mechanism.base_radius",
       "one tolerance sign"},
      // Every value within tolerance must be valid: r >= 0, L > 0.
      {kUranesx, {parse_override("mechanism.platform_radius=0+-0.001")}, "--set mechanism.platform_radius",
       "expected a number >= 0"},
      {kOrthoglide, {parse_override("mechanism.leg_length=1+-1")}, "--set mechanism.leg_length",
       "expected a number > 0"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    const ScenarioError e = error_of(c.text, c.overrides);
    CHECK(e.key() == c.key);
    CHECK_THAT(e.message(), Catch::Contains(c.message));
  }
}

TEST_CASE("the nominal scenario drops every tolerance", "[scenario][tolerance]") {
  const Scenario s = parse_scenario(kUranesx, "test.toml",
                                    {parse_override("mechanism.base_radius=7/13+-0.001"),
                                     parse_override("mechanism.leg_length=1 \u00b1 1/100")});
  const auto params = toleranced_parameters(s);
  REQUIRE(params.size() == 2);
  CHECK(params[0].first == "mechanism.leg_length");
  CHECK(params[0].second.literal == "1 \u00b1 1/100");
  CHECK(params[1].first == "mechanism.base_radius");
  const Scenario n = nominal_scenario(s);
  CHECK(toleranced_parameters(n).empty());
  CHECK(n.mechanism.base_radius->literal == "7/13");
  CHECK(is_thin(n.model->length_squared()[0]));
  CHECK(!n.machine.exact_is_nominal);
  // The model's squared lengths: [0.99^2, 1.01^2] for the robust one.
  CHECK(s.model->length_squared()[1].inf() < 0.981);
  CHECK(s.model->length_squared()[1].sup() > 1.02);
  CHECK(n.model->length_squared()[1].inf() == 1.0);
}

TEST_CASE("custom legs take tolerances on lengths and offsets", "[scenario][tolerance][custom]") {
  const std::string text = R"(
[mechanism]
preset = "custom"
leg_length = "1 +- 0.001"
[[mechanism.leg]]
direction = [1, 0, 0]
offset = ["0 +- 0.002", 0, 0]
[[mechanism.leg]]
direction = [0, 1, 0]
offset = [0, 0, 0]
length = "1.5 +- 0.001"
[[mechanism.leg]]
direction = [0, 0, 1]
offset = [0, 0, 0]
[criteria]
psi = [0.5, 2]
[task]
kind = "largest_cube"
accuracy = 0.001
)";
  const Scenario s = parse_scenario(text, "test.toml");
  const auto params = toleranced_parameters(s);
  REQUIRE(params.size() == 3);
  CHECK(params[0].first == "mechanism.leg_length");
  CHECK(params[1].first == "mechanism.leg[0].offset[0]");
  CHECK(params[2].first == "mechanism.leg[1].length");
  CHECK(encloses_closely(s.mechanism.legs[0].offset[0].value, "-0.002", "0.002"));
  CHECK(s.model->length_squared()[1].sup() > 2.25);
  CHECK((*s.machine.exact)[1].length == "1.5");
  CHECK(s.machine.exact_is_nominal);
}

TEST_CASE("a reference applies to the problem the file gives, tolerance included", "[scenario][tolerance]") {
  const std::string file = replaced(kUranesx, "base_radius = \"7/13\"", "base_radius = \"7/13 \u00b1 0.001\"") +
                           "\n[reference]\nedge = 0.5\n";
  CHECK(parse_scenario(file, "t").reference->applies());
  // The same tolerance written another way is the same problem.
  CHECK(parse_scenario(file, "t", {parse_override("mechanism.base_radius=7/13+-1/1000")}).reference->applies());
  const Scenario other = parse_scenario(file, "t", {parse_override("mechanism.base_radius=7/13")});
  REQUIRE(!other.reference->applies());
  CHECK_THAT(other.reference->differs[0], Catch::Contains("7/13 vs 7/13 \u00b1 0.001"));
}

TEST_CASE("a sweep by offsets keeps the parameter's tolerance", "[scenario][tolerance][sweep]") {
  const Scenario s = parse_scenario(
      replaced(kUranesx, "base_radius = \"7/13\"", "base_radius = \"7/13 +- 0.001\"") +
          "\n[sweep]\nparameter = \"mechanism.base_radius\"\noffsets = [0, 0.05]\n",
      "test.toml");
  CHECK(s.sweep->values[1].literal == "153/260 \u00b1 0.001");
  const auto points = sweep_points(s);
  CHECK(points[1].mechanism.base_radius->nominal == "153/260");
  CHECK(points[1].mechanism.base_radius->tolerance == "0.001");
}
