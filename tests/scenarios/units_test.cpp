// Lengths with a unit of their own ("800 mm"), converted exactly into
// mechanism.units when it is "m", "cm" or "mm" (docs/scenarios.md, "Units").
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "dexcube/scenarios/scenario.hpp"
#include "scenario_errors.hpp"

using namespace dexcube;
using namespace dexcube::scenarios;

namespace {

using testing::error_of;

// The UraneSX with `units` and the three lengths as given.
std::string uranesx(const std::string& units, const std::string& leg, const std::string& base,
                    const std::string& platform, const std::string& task = "accuracy = \"0.001\"") {
  const std::string label = units.empty() ? "" : "units = \"" + units + "\"\n";  // "": no units
  return "[mechanism]\npreset = \"uranesx\"\n" + label + "leg_length = " + leg +
         "\nbase_radius = " + base + "\nplatform_radius = " + platform +
         "\n[criteria]\npsi = [0.5, 2]\n[task]\nkind = \"largest_cube\"\n" + task + "\n";
}

bool same_enclosure(const Interval& a, const Interval& b) { return a.inf() == b.inf() && a.sup() == b.sup(); }

}  // namespace

TEST_CASE("a length with a unit is converted exactly into mechanism.units", "[scenario][units]") {
  struct Case {
    std::string units, given, literal;
  };
  for (const Case& c : std::vector<Case>{
           {"m", "\"800 mm\"", "0.8"},
           {"m", "\"800mm\"", "0.8"},
           {"m", "\"0.8 m\"", "0.8"},           // the same unit: the literal as written
           {"m", "\"80 cm\"", "0.8"},
           {"mm", "\"0.8 m\"", "800"},
           {"mm", "\"7/13 m\"", "7000/13"},     // a rational stays exact
           {"cm", "\"1/3 mm\"", "1/30"},
           {"mm", "\"1e-3 m\"", "1"},
           {"mm", "0.8", "0.8"},                // no unit: in mechanism.units
       }) {
    INFO(c.units << " " << c.given);
    const Scenario s = parse_scenario(uranesx(c.units, c.given, "\"7/13\"", "\"3/26\""), "test.toml");
    CHECK(s.mechanism.leg_length->literal == c.literal);
    CHECK(same_enclosure(s.mechanism.leg_length->value, parse_real(c.literal, "x").value));
  }
}

TEST_CASE("a toleranced length converts its value and its tolerance", "[scenario][units][tolerance]") {
  const Scenario s = parse_scenario(uranesx("mm", "\"1 m\"", "\"0.5 \u00b1 0.001 m\"", "\"3/26 m\""), "test.toml");
  CHECK(s.mechanism.base_radius->nominal == "500");
  CHECK(s.mechanism.base_radius->tolerance == "1");
  CHECK(s.mechanism.base_radius->value.inf() == 499.0);
  CHECK(s.mechanism.base_radius->value.sup() == 501.0);
  CHECK(s.mechanism.platform_radius->literal == "1500/13");
}

TEST_CASE("every length of a scenario takes a unit", "[scenario][units]") {
  const std::string text = R"(
[mechanism]
preset = "custom"
units = "m"
leg_length = "1000 mm"
[[mechanism.leg]]
direction = [1, 0, 0]
offset = ["-1000 mm", "0 mm", "0 mm"]
[[mechanism.leg]]
direction = [0, 1, 0]
offset = ["0 mm", "-1000 mm", 0]
length = "90 cm"
[[mechanism.leg]]
direction = [0, 0, 1]
offset = [0, 0, "-100 cm"]
[criteria]
psi = [0.5, 2]
[limits]
rho = ["-1500 mm", "-100 mm"]
[task]
kind = "largest_cube"
accuracy = "1 mm"
region = [["-500 mm", "500 mm"], ["-0.5 m", "0.5 m"], ["-50 cm", "50 cm"]]
[sweep]
parameter = "mechanism.leg[1].length"
values = ["800 mm", "0.9 m"]
)";
  const Scenario s = parse_scenario(text, "test.toml");
  CHECK(s.mechanism.leg_length->literal == "1");
  CHECK(s.mechanism.legs[0].offset[0].literal == "-1");
  CHECK(s.mechanism.legs[1].length.literal == "0.9");
  CHECK(s.mechanism.legs[2].offset[2].literal == "-1");
  CHECK(s.limits->rho->at(0)[0].literal == "-1.5");
  CHECK(s.limits->rho->at(2)[1].literal == "-0.1");
  CHECK(s.task.accuracy->literal == "0.001");
  CHECK(s.task.region[0][0].literal == "-0.5");
  CHECK(s.task.region[2][1].literal == "0.5");
  REQUIRE(s.sweep);
  CHECK(s.sweep->values[0].literal == "0.8");
  const std::vector<Scenario> points = sweep_points(s);
  REQUIRE(points.size() == 2);
  CHECK(points[0].mechanism.legs[1].length.literal == "0.8");
  CHECK(points[1].mechanism.legs[1].length.literal == "0.9");
}

TEST_CASE("an override takes a unit, with or without quotes", "[scenario][units][override]") {
  const std::string text = uranesx("m", "1", "\"7/13\"", "\"3/26\"");
  for (const char* value : {"800 mm", "800mm", "\"800 mm\"", "80 cm"}) {
    INFO(value);
    const Scenario s = parse_scenario(text, "test.toml", {parse_override(std::string("mechanism.leg_length=") + value)});
    CHECK(s.mechanism.leg_length->literal == "0.8");
  }
  const Scenario t = parse_scenario(text, "test.toml", {parse_override("mechanism.base_radius=538 \u00b1 1 mm")});
  CHECK(t.mechanism.base_radius->nominal == "0.538");
  CHECK(t.mechanism.base_radius->tolerance == "0.001");
}

TEST_CASE("a unit is refused where it cannot be converted or means nothing", "[scenario][units][errors]") {
  struct Case {
    std::string text, key, message;
  };
  const std::string base = uranesx("m", "1", "\"7/13\"", "\"3/26\"");
  for (const Case& c : std::vector<Case>{
           {uranesx("normalized", "\"800 mm\"", "\"7/13\"", "\"3/26\""), "mechanism.leg_length",
            "needs mechanism.units = \"m\", \"cm\" or \"mm\", the unit it is converted into and results are given in "
            "(mechanism.units is the label \"normalized\")"},
           {uranesx("", "1", "\"7/13 m\"", "\"3/26\""), "mechanism.base_radius", "needs mechanism.units"},
           {uranesx("m", "\"800 ft\"", "\"7/13\"", "\"3/26\""), "mechanism.leg_length",
            "unknown length unit \"ft\"; expected \"m\", \"cm\" or \"mm\", in \"800 ft\""},
           {uranesx("m", "\"eight mm\"", "\"7/13\"", "\"3/26\""), "mechanism.leg_length",
            "expected a decimal or rational literal"},
           {uranesx("m", "1", "\"7/13\"", "\"3/26\"", "accuracy = \"1 mm\"\ntime_limit = \"5 m\""), "task.time_limit",
            "expected a number without a unit (only lengths take one, such as \"800 mm\"), got \"5 m\""},
       }) {
    INFO(c.text);
    const ScenarioError e = error_of(c.text);
    CHECK(e.key() == c.key);
    CHECK_THAT(e.message(), Catch::Contains(c.message));
  }
  const ScenarioError psi = error_of(base, {parse_override("criteria.psi=[\"0.5 mm\", 2]")});
  CHECK_THAT(psi.message(), Catch::Contains("expected a number without a unit"));
}

TEST_CASE("a machine in mm is the machine in m, scaled", "[scenario][units]") {
  // Linear actuators: psi is dimensionless, so the same criteria hold.
  const Scenario m = parse_scenario(uranesx("m", "\"800 mm\"", "\"430 mm\"", "\"92 mm\""), "test.toml");
  const Scenario mm = parse_scenario(uranesx("mm", "\"0.8 m\"", "430", "\"9.2 cm\"", "accuracy = \"1 mm\""),
                                     "test.toml");
  CHECK(m.mechanism.leg_length->literal == "0.8");
  CHECK(mm.mechanism.leg_length->literal == "800");
  CHECK(m.mechanism.base_radius->literal == "0.43");
  CHECK(mm.mechanism.platform_radius->literal == "92");
  CHECK(mm.task.accuracy->literal == "1");
}
