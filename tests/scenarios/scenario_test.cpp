// The scenario loader: shipped files, error messages, overrides, literals.
#include <mpfr.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dexcube/scenarios/output.hpp"
#include "dexcube/scenarios/parameters.hpp"
#include "dexcube/scenarios/scenario.hpp"
#include "literal.hpp"
#include "scenario_errors.hpp"

using namespace dexcube;
using namespace dexcube::scenarios;

namespace {

std::string shipped(const std::string& name) { return std::string(DEXCUBE_SCENARIO_DIR) + "/" + name; }

const std::string kOrthoglide = R"(
[mechanism]
preset = "orthoglide"
leg_length = 1

[criteria]
psi = [0.5, 2]

[task]
kind = "pave"
accuracy = 0.01
)";

const std::string kUranesx = R"(
[mechanism]
preset = "uranesx"
leg_length = 1
base_radius = "7/13"
platform_radius = "3/26"

[criteria]
psi = [0.5, 2]

[task]
kind = "pave"
accuracy = 0.01
)";

// base with `lines` ("key = value" each) in [table]: a key already there
// is replaced, others are added, and a missing table is appended.
std::string with(const std::string& base, const std::string& table, const std::string& lines) {
  const std::string header = "[" + table + "]\n";
  std::string text = base;
  auto at = text.find(header);
  if (at == std::string::npos) return text + "\n" + header + lines + "\n";
  at += header.size();
  std::size_t from = 0;
  while (from < lines.size()) {
    const auto nl = lines.find('\n', from);
    const std::string line = lines.substr(from, nl == std::string::npos ? nl : nl - from);
    from = nl == std::string::npos ? lines.size() : nl + 1;
    const std::string key = line.substr(0, line.find(' ')) + " =";
    const auto end_of_table = text.find("\n[", at);
    const auto old = text.find("\n" + key, at - 1);
    if (old != std::string::npos && old < end_of_table) {
      const auto old_end = text.find('\n', old + 1);
      text.replace(old + 1, old_end - old - 1, line);
    } else {
      text.insert(at, line + "\n");
    }
  }
  return text;
}

using testing::error_of;

Override set(const std::string& assignment) { return parse_override(assignment); }

// p/q lies in x, decided exactly (a double times a small integer is exact
// in 128 bits).
bool contains_rational(const Interval& x, long p, long q) {
  mpfr_t a, b;
  mpfr_inits2(128, a, b, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_d(a, x.inf(), MPFR_RNDN);
  mpfr_mul_si(a, a, q, MPFR_RNDN);
  mpfr_set_d(b, x.sup(), MPFR_RNDN);
  mpfr_mul_si(b, b, q, MPFR_RNDN);
  const bool in = mpfr_cmp_si(a, p) <= 0 && mpfr_cmp_si(b, p) >= 0;
  mpfr_clears(a, b, static_cast<mpfr_ptr>(nullptr));
  return in;
}

bool at_most_ulps(const Interval& x, int n) {
  double hi = x.inf();
  for (int i = 0; i < n; ++i) hi = std::nextafter(hi, INFINITY);
  return x.sup() <= hi;
}

}  // namespace

// ---- shipped scenarios ----------------------------------------------------------

TEST_CASE("the Orthoglide scenario loads as the paper states it", "[scenario]") {
  const Scenario s = load_scenario(shipped("orthoglide.toml"));
  CHECK(s.mechanism.preset == "orthoglide");
  CHECK(s.mechanism.leg_length->literal == "1");
  CHECK(s.mechanism.units == "normalized");
  CHECK(s.dimension == 3);
  CHECK(s.model->name() == "orthoglide");
  CHECK(s.criteria.psi_min.literal == "0.5");
  CHECK(s.criteria.psi_max.literal == "2.0");
  CHECK(s.task.kind == TaskKind::LargestCube);
  CHECK(s.task.accuracy->literal == "0.001");
  REQUIRE(s.reference);
  CHECK(s.reference->edge->literal == "0.644");
  REQUIRE(s.reference->center.size() == 3);
  CHECK(s.reference->center[2].literal == "0.086");
  CHECK(s.machine.exact.has_value());
  const Box region = task_region(s);
  CHECK(region[0].inf() <= -1.0);
  CHECK(region[0].sup() >= 1.0);
}

TEST_CASE("the UraneSX scenario is planar with rational radii", "[scenario]") {
  const Scenario s = load_scenario(shipped("uranesx.toml"));
  CHECK(s.dimension == 2);
  CHECK(s.mechanism.base_radius->literal == "7/13");
  CHECK(s.mechanism.platform_radius->literal == "3/26");
  CHECK(contains_rational(s.mechanism.base_radius->value, 7, 13));
  CHECK(contains_rational(s.mechanism.platform_radius->value, 3, 26));
  CHECK(s.task.kind == TaskKind::LargestCube);
  const Box region = task_region(s);
  CHECK(is_thin(region[2]));
}

TEST_CASE("the paving scenario has its region", "[scenario]") {
  const Scenario s = load_scenario(shipped("orthoglide-pave.toml"));
  CHECK(s.task.kind == TaskKind::Pave);
  CHECK(s.task.accuracy->literal == "0.01");
  REQUIRE(s.task.region.size() == 3);
  CHECK(s.task.region[1][0].literal == "-1");
  const Box region = task_region(s);
  for (int k = 0; k < 3; ++k) {
    CHECK(region[static_cast<std::size_t>(k)].inf() == -1.0);
    CHECK(region[static_cast<std::size_t>(k)].sup() == 1.0);
  }
}

TEST_CASE("the sweep scenario adds exact offsets to R", "[scenario][sweep]") {
  const Scenario s = load_scenario(shipped("uranesx-sweep.toml"));
  CHECK(s.task.kind == TaskKind::Sweep);
  REQUIRE(s.sweep);
  CHECK(s.sweep->parameter == "mechanism.base_radius");
  CHECK(s.sweep->offsets);
  REQUIRE(s.sweep->values.size() == 5);
  // 7/13 + lambda for lambda = 0, 0.05, 0.10, 0.15, 0.20
  const std::vector<std::string> points = {"7/13", "153/260", "83/130", "179/260", "48/65"};
  for (std::size_t i = 0; i < 5; ++i) CHECK(s.sweep->values[i].literal == points[i]);
  CHECK(contains_rational(s.sweep->values[1].value, 153, 260));
  CHECK(at_most_ulps(s.sweep->values[1].value, 2));
  REQUIRE(s.sweep->paper.size() == 5);
  CHECK(s.sweep->paper[0].literal == "0.510");
  REQUIRE(s.sweep->paper_centers.size() == 5);
  CHECK(s.sweep->paper_centers[4][1].literal == "-0.0033");

  const std::vector<Scenario> runs = sweep_points(s);
  REQUIRE(runs.size() == 5);
  CHECK(runs[2].mechanism.base_radius->literal == "83/130");
  CHECK(runs[2].task.kind == TaskKind::LargestCube);
  CHECK(!runs[2].sweep);
  REQUIRE(runs[2].reference);
  CHECK(runs[2].reference->edge->literal == "0.420");
  CHECK(runs[2].reference->center[0].literal == "-0.0225");
  CHECK(runs[2].dimension == 2);
}

TEST_CASE("sweep values are used as given", "[scenario][sweep]") {
  const Scenario s = parse_scenario(
      with(kUranesx, "sweep", "parameter = \"mechanism.platform_radius\"\nvalues = [0.1, \"1/8\"]"),
      "test.toml");
  REQUIRE(s.sweep);
  CHECK(!s.sweep->offsets);
  CHECK(s.sweep->values[1].literal == "1/8");
}

TEST_CASE("a design map: exact range points, the grid with the last axis fastest", "[scenario][sweep]") {
  const Scenario s = load_scenario(shipped("uranesx-map.toml"));
  REQUIRE(s.sweep);
  REQUIRE(s.sweep->is_map());
  REQUIRE(s.sweep->axes.size() == 2);
  const SweepAxis& r = s.sweep->axes[0];
  const SweepAxis& l = s.sweep->axes[1];
  CHECK(r.parameter == "mechanism.base_radius");
  CHECK(r.offsets);
  REQUIRE(r.values.size() == 9);
  // Offsets 0, 0.025, ..., 0.2 exactly, added to 7/13 exactly.
  CHECK(r.given[1].literal == "0.025");
  CHECK(r.given[8].literal == "0.2");
  CHECK(r.values[2].literal == "153/260");
  CHECK(contains_rational(r.values[2].value, 153, 260));
  REQUIRE(l.values.size() == 9);
  CHECK(l.values[0].literal == "0.8");
  CHECK(l.values[3].literal == "0.95");
  CHECK(l.values[8].literal == "1.2");
  CHECK(contains_rational(l.values[3].value, 19, 20));
  CHECK(s.sweep->point_count() == 81);

  const std::vector<Scenario> points = sweep_points(s);
  REQUIRE(points.size() == 81);
  // Point 2 * 9 + 3: R = 153/260, L = 0.95, as --set would give them.
  const Scenario& p = points[2 * 9 + 3];
  CHECK(p.mechanism.base_radius->literal == "153/260");
  CHECK(p.mechanism.leg_length->literal == "0.95");
  CHECK(p.task.kind == TaskKind::LargestCube);
  CHECK(!p.sweep);
  const Scenario set = load_scenario(shipped("uranesx-map.toml"),
                                     {parse_override("task.kind=largest_cube"),
                                      parse_override("mechanism.base_radius=153/260"),
                                      parse_override("mechanism.leg_length=0.95")});
  CHECK(set.mechanism.base_radius->value.inf() == p.mechanism.base_radius->value.inf());
  CHECK(set.mechanism.base_radius->value.sup() == p.mechanism.base_radius->value.sup());
  CHECK(set.mechanism.leg_length->value.inf() == p.mechanism.leg_length->value.inf());
  CHECK(set.mechanism.leg_length->value.sup() == p.mechanism.leg_length->value.sup());
}

TEST_CASE("a range gives exact rational points", "[scenario][sweep]") {
  const Scenario s = parse_scenario(
      with(kUranesx, "sweep", "parameter = \"mechanism.leg_length\"\nvalues = {from = 1, to = 2, steps = 4}"),
      "test.toml");
  REQUIRE(s.sweep);
  REQUIRE(s.sweep->values.size() == 4);
  CHECK(s.sweep->values[0].literal == "1");
  CHECK(s.sweep->values[1].literal == "4/3");
  CHECK(contains_rational(s.sweep->values[1].value, 4, 3));
  CHECK(at_most_ulps(s.sweep->values[1].value, 2));
  CHECK(s.sweep->values[3].literal == "2");
}

// ---- literals ------------------------------------------------------------------

TEST_CASE("a TOML float is enclosed from its decimal text", "[scenario][literal]") {
  const Scenario s = parse_scenario(with(kOrthoglide, "reference", "edge = 0.086"), "test.toml");
  const Interval x = s.reference->edge->value;
  CHECK(s.reference->edge->literal == "0.086");
  CHECK(contains(x, 0.086));
  CHECK(contains_rational(x, 86, 1000));
  CHECK(!is_thin(x));  // 0.086 is not a binary number
  CHECK(at_most_ulps(x, 2));
}

TEST_CASE("float literals keep their exact digits", "[scenario][literal]") {
  struct Case {
    std::string toml, literal;
  };
  const std::vector<Case> cases = {
      {"8.6e-2", "8.6e-2"},
      {"+0.086", "0.086"},
      {"1_000.5", "1000.5"},
      {"0.10000000000000001", "0.10000000000000001"},  // 17 digits, the same double as 0.1
      {"6.02E+2", "6.02E+2"},
  };
  for (const Case& c : cases) {
    const Scenario s = parse_scenario(with(kOrthoglide, "reference", "edge = " + c.toml), "test.toml");
    CHECK(s.reference->edge->literal == c.literal);
  }
  // 0.10000000000000001 and 0.1 round to the same double but are different
  // reals; each enclosure contains its own.
  const Scenario a = parse_scenario(with(kOrthoglide, "reference", "edge = 0.1"), "test.toml");
  CHECK(contains_rational(a.reference->edge->value, 1, 10));
}

TEST_CASE("float literals are found after multi-byte characters", "[scenario][literal]") {
  const std::string text = R"(
mechanism = { units = "mm – ééé", preset = "orthoglide", leg_length = 0.086 }
[criteria]
psi = [0.5, 2]
[task]
kind = "verify"
)";
  const Scenario s = parse_scenario(text, "test.toml");
  CHECK(s.mechanism.leg_length->literal == "0.086");
}

TEST_CASE("integers, strings and rationals are literals too", "[scenario][literal]") {
  const Scenario s = parse_scenario(with(kOrthoglide, "reference", "center = [3, \" 3/26 \", \"-1.5e-3\"]"),
                                    "test.toml");
  CHECK(s.reference->center[0].literal == "3");
  CHECK(is_thin(s.reference->center[0].value));
  CHECK(s.reference->center[1].literal == "3/26");
  CHECK(contains_rational(s.reference->center[1].value, 3, 26));
  CHECK(contains_rational(s.reference->center[2].value, -15, 10000));
}

TEST_CASE("literal sums are exact", "[scenario][literal]") {
  CHECK(add_literals("7/13", "0.05") == "153/260");
  CHECK(add_literals("7/13", "-0.05") == "127/260");
  CHECK(add_literals("0.5", "0.05") == "0.55");
  CHECK(add_literals("1", "2") == "3");
  CHECK(add_literals("1e-3", "-1/1000") == "0");
  CHECK(add_literals("-0.25", "0.125") == "-0.125");
  CHECK(negate_literal("3/26") == "-3/26");
  CHECK(negate_literal("-0.5") == "0.5");
  CHECK_THROWS_AS(add_literals("x", "1"), std::invalid_argument);
}

// ---- errors ----------------------------------------------------------------------

TEST_CASE("bad scenarios name the key and what was expected", "[scenario][errors]") {
  struct Case {
    std::string text, key, message;
  };
  const std::string no_task = kOrthoglide.substr(0, kOrthoglide.find("[task]"));
  const std::vector<Case> cases = {
      {with(kOrthoglide, "mechanism", "leg_lenght = 1"), "mechanism.leg_lenght",
       "did you mean 'mechanism.leg_length'?"},
      {with(kOrthoglide, "criteria", "accuracy = 1"), "criteria.accuracy", "belongs in [task]"},
      {with(kOrthoglide, "extra", "x = 1"), "extra", "unknown key"},
      {"[mechanism]\npreset = \"orthoglyde\"\nleg_length = 1\n", "mechanism.preset",
       "did you mean \"orthoglide\"?"},
      {"[mechanism]\nleg_length = 1\n", "mechanism.preset", "missing"},
      {"[mechanism]\npreset = \"orthoglide\"\nleg_length = true\n", "mechanism.leg_length",
       "expected a number or a string"},
      {"[mechanism]\npreset = \"orthoglide\"\nleg_length = inf\n", "mechanism.leg_length",
       "expected a finite number"},
      {"[mechanism]\npreset = \"orthoglide\"\nleg_length = nan\n", "mechanism.leg_length",
       "expected a finite number"},
      {"[mechanism]\npreset = \"orthoglide\"\nleg_length = 0\n", "mechanism.leg_length",
       "expected a number > 0, got 0"},
      {"[mechanism]\npreset = \"orthoglide\"\nleg_length = \"3/0\"\n", "mechanism.leg_length",
       "decimal or rational literal"},
      {"[mechanism]\npreset = \"orthoglide\"\nleg_length = \"1/3x\"\n", "mechanism.leg_length",
       "decimal or rational literal"},
      {"[mechanism]\npreset = \"orthoglide\"\n", "mechanism.leg_length", "missing"},
      {"mechanism = 3\n", "mechanism", "expected a table"},
      {"", "mechanism", "missing"},
      {with(kOrthoglide, "mechanism", "base_radius = 1"), "mechanism.base_radius",
       "only used by presets \"uranesx\", \"delta\" or \"tsai_3upu\"; preset \"orthoglide\" reads leg_length"},
      {"[mechanism]\npreset = \"uranesx\"\nleg_length = 1\nbase_radius = 0.5\n",
       "mechanism.platform_radius", "missing"},
      {no_task, "task", "missing"},
      {kOrthoglide.substr(kOrthoglide.find("[criteria]")), "mechanism", "missing"},
      {with(no_task, "task", "kind = \"pave\""), "task.accuracy", "missing"},
      {with(no_task, "task", "kind = \"paving\"\naccuracy = 0.1"), "task.kind", "unknown value"},
      {with(no_task, "task", "kind = \"pave\"\naccuracy = 0"), "task.accuracy", "> 0"},
      {with(no_task, "task", "kind = \"pave\"\naccuracy = -1e-3"), "task.accuracy", "> 0"},
      {with(no_task, "task", "kind = \"pave\"\naccuracy = 0.1\nthreads = 1.5"), "task.threads",
       "expected an integer"},
      {with(no_task, "task", "kind = \"pave\"\naccuracy = 0.1\nmax_boxes = 0"), "task.max_boxes",
       "> 0"},
      {with(no_task, "task", "kind = \"pave\"\naccuracy = 0.1\ntime_limit = -1"),
       "task.time_limit", ">= 0"},
      {with(kOrthoglide, "task", "region = [[-1, 1], [1, 1], [-1, 1]]"), "task.region[1]",
       "expected min < max, got [1, 1]"},
      {with(kOrthoglide, "task", "region = [[-1, 1], [-1, 1]]"), "task.region",
       "expected 3 rows"},
      {with(kOrthoglide, "task", "region = [[-1, 1, 2], [-1, 1], [-1, 1]]"), "task.region[0]",
       "a row [min, max], got 3 elements"},
      {with(kUranesx, "task", "region = [[-1, 1], [-1, 1], [-1, 1]]"), "task.region",
       "expected 2 rows [[xmin, xmax], [ymin, ymax]] for the planar uranesx"},
      {with(kUranesx, "reference", "center = [0, 0, 0]"), "reference.center",
       "expected 2 coordinates (x, y)"},
      {with(kOrthoglide, "criteria", "psi = [0, 2]"), "criteria.psi", "psi_min > 0"},
      {with(kOrthoglide, "criteria", "psi = [2, 2]"), "criteria.psi", "psi_min < psi_max"},
      {with(kOrthoglide, "criteria", "psi = [1.5, 0.5]"), "criteria.psi",
       "expected psi_min < psi_max, got [1.5, 0.5]"},
      {with(kOrthoglide, "criteria", "psi = [0.5]"), "criteria.psi", "got 1 element"},
      {with(kOrthoglide, "criteria", "psi = 0.5"), "criteria.psi", "got a float"},
      {with(kOrthoglide, "criteria", "psi = [0.5, \"two\"]"), "criteria.psi[1]",
       "decimal or rational literal"},
      {with(kOrthoglide, "sweep", "parameter = \"mechanism.base_radius\"\nvalues = [1]"),
       "sweep.parameter", "preset \"orthoglide\" has no mechanism.base_radius"},
      {with(kUranesx, "sweep", "parameter = \"mechanism.base_radius\"\nvalues = [1]\noffsets = [0]"),
       "sweep.offsets", "exactly one of"},
      {with(kUranesx, "sweep", "parameter = \"mechanism.base_radius\"\noffsets = [0, -1]"),
       "sweep.offsets[1]", "> 0"},
      {with(kUranesx, "sweep", "parameter = \"mechanism.base_radius\"\nvalues = [1, 2]\npaper = [1]"),
       "sweep.paper", "expected 2 values"},
      {with(kUranesx, "sweep",
            "parameter = \"mechanism.base_radius\"\nvalues = [1]\npaper_centers = [[0, 0, 0]]"),
       "sweep.paper_centers[0]", "expected 2 coordinates"},
      {with(kUranesx, "sweep", "parameter = \"mechanism.base_radiu\"\nvalues = [1]"),
       "sweep.parameter", "did you mean \"mechanism.base_radius\"?"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    const ScenarioError e = error_of(c.text);
    CHECK(e.file() == "test.toml");
    CHECK(e.key() == c.key);
    CHECK_THAT(e.message(), Catch::Contains(c.message));
    CHECK(std::string(e.what()) == "test.toml: " + c.key + ": " + e.message());
  }
}

TEST_CASE("a sweep needs a [sweep] table", "[scenario][errors]") {
  std::string text = kUranesx;
  text.replace(text.find("kind = \"pave\""), 13, "kind = \"sweep\"");
  const ScenarioError e = error_of(text);
  CHECK(e.key() == "sweep");
  CHECK_THAT(e.message(), Catch::Contains("needs a [sweep] table"));
}

TEST_CASE("invalid TOML reports the position", "[scenario][errors]") {
  const ScenarioError e = error_of("[mechanism]\npreset = \"orthoglide\"\nleg_length =\n");
  CHECK_THAT(e.key(), Catch::StartsWith("line 3, column"));
  CHECK_THAT(e.message(), Catch::StartsWith("invalid TOML"));
  CHECK(std::string(e.what()).find('\n') == std::string::npos);
}

TEST_CASE("a missing file is an error naming it", "[scenario][errors]") {
  try {
    load_scenario("no/such/scenario.toml");
    FAIL("loaded a missing file");
  } catch (const ScenarioError& e) {
    CHECK(e.file() == "no/such/scenario.toml");
    CHECK(e.key().empty());
    CHECK_THAT(e.message(), Catch::Contains("no such file"));
  }
}

TEST_CASE("custom mechanisms are checked leg by leg", "[scenario][custom]") {
  const std::string legs = R"(
[mechanism]
preset = "custom"
leg_length = 1
[[mechanism.leg]]
direction = [1, 0, 0]
offset = [0, 0, 0]
[[mechanism.leg]]
direction = ["3/5", "4/5", 0]
offset = [0, 0.5, 0]
length = 1.5
[[mechanism.leg]]
direction = [0, 0, 1]
offset = [0, 0, "-1/4"]
branch = -1
[criteria]
psi = [0.5, 2]
[task]
kind = "verify"
)";
  const Scenario s = parse_scenario(legs, "test.toml");
  REQUIRE(s.mechanism.legs.size() == 3);
  CHECK(s.mechanism.legs[1].length.literal == "1.5");
  CHECK(s.mechanism.legs[0].length.literal == "1");  // from mechanism.leg_length
  CHECK(s.mechanism.legs[2].branch == -1);
  CHECK(!s.machine.exact.has_value());  // leg 1 is not along an axis
  CHECK(s.model->name() == "custom");

  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = legs;
    return t.replace(t.find(from), from.size(), to);
  };
  ScenarioError e = error_of(replaced("[\"3/5\", \"4/5\", 0]", "[0.6, 0.7, 0]"));
  CHECK(e.key() == "mechanism.leg[1].direction");
  CHECK_THAT(e.message(), Catch::Contains("expected a unit vector"));
  e = error_of(replaced("branch = -1", "branch = 2"));
  CHECK(e.key() == "mechanism.leg[2].branch");
  e = error_of(replaced("leg_length = 1\n", ""));
  CHECK(e.key() == "mechanism.leg[0].length");
  e = error_of(replaced("offset = [0, 0.5, 0]", "offset = [0, 0.5]"));
  CHECK(e.key() == "mechanism.leg[1].offset");
  e = error_of(replaced("length = 1.5", "lenght = 1.5"));
  CHECK(e.key() == "mechanism.leg[1].lenght");
  CHECK_THAT(e.message(), Catch::Contains("did you mean 'mechanism.leg[1].length'?"));
  const std::string two_legs = legs.substr(0, legs.rfind("[[mechanism.leg]]")) + legs.substr(legs.find("[criteria]"));
  e = error_of(two_legs);
  CHECK(e.key() == "mechanism.leg");
  CHECK_THAT(e.message(), Catch::Contains("got 2"));
}

TEST_CASE("custom legs along the axes keep exact cylinders", "[scenario][custom]") {
  const Scenario s = load_scenario(std::string(DEXCUBE_TEST_DATA_DIR) + "/custom-orthoglide.toml");
  CHECK(s.machine.exact.has_value());
  CHECK((*s.machine.exact)[1].axis == 1);
  CHECK((*s.machine.exact)[1].length == "1");
  CHECK(s.dimension == 3);
}

// ---- overrides ---------------------------------------------------------------------

TEST_CASE("overrides replace values before validation", "[scenario][override]") {
  const Scenario s = parse_scenario(kOrthoglide, "test.toml",
                                    {set("task.accuracy=1e-4"), set("criteria.psi=[0.5,1.5]"),
                                     set("mechanism.units=\"mm\""), set("reference.edge=0.5")});
  CHECK(s.task.accuracy->literal == "1e-4");
  CHECK(contains_rational(s.task.accuracy->value, 1, 10000));
  CHECK(s.criteria.psi_max.literal == "1.5");
  CHECK(s.mechanism.units == "mm");
  CHECK(s.reference->edge->literal == "0.5");  // a table the file did not have
  CHECK(s.overrides.size() == 4);
}

TEST_CASE("an override can switch the preset", "[scenario][override]") {
  const Scenario s = parse_scenario(
      kOrthoglide, "test.toml",
      {set("mechanism.preset=\"uranesx\""), set("mechanism.base_radius=7/13"),
       set("mechanism.platform_radius=\"3/26\"")});
  CHECK(s.dimension == 2);
  CHECK(s.mechanism.base_radius->literal == "7/13");  // a bare word is a string
  CHECK(contains_rational(s.mechanism.base_radius->value, 7, 13));
}

TEST_CASE("overrides reach array elements", "[scenario][override]") {
  const std::string path = std::string(DEXCUBE_TEST_DATA_DIR) + "/custom-orthoglide.toml";
  const Scenario s = load_scenario(path, {set("mechanism.leg[2].length=1.25"), set("task.center[0]=0")});
  CHECK(s.mechanism.legs[2].length.literal == "1.25");
  CHECK(s.task.center[0].literal == "0");
  const ScenarioError e = [&] {
    try {
      load_scenario(path, {set("mechanism.leg[3].length=1")});
    } catch (const ScenarioError& err) {
      return err;
    }
    throw std::logic_error("accepted leg[3]");
  }();
  CHECK(e.key() == "--set mechanism.leg[3].length");
  CHECK_THAT(e.message(), Catch::Contains("has 3 elements"));
}

TEST_CASE("overridden values are validated and named by their --set", "[scenario][override]") {
  struct Case {
    std::string assignment, key, message;
  };
  const std::vector<Case> cases = {
      {"criteria.psi=[2,0.5]", "--set criteria.psi", "psi_min < psi_max"},
      {"criteria.psi=[0.5,", "--set criteria.psi", "cannot read '[0.5,' as a TOML value"},
      {"criteria.psi=[0.5,\"x\"]", "--set criteria.psi (criteria.psi[1])", "decimal or rational"},
      {"task.acuracy=0.1", "--set task.acuracy", "did you mean 'task.accuracy'?"},
      {"task.accuracy=0", "--set task.accuracy", "> 0"},
      {"task.accuracy=inf", "--set task.accuracy", "finite"},
      {"mechanism.preset=hexapod", "--set mechanism.preset", "unknown value \"hexapod\""},
      {"mechanism=1", "--set mechanism", "expected a table"},
      {"mechanism.leg_length.x=1", "--set mechanism.leg_length.x", "not a table"},
      {"task..kind=1", "--set task..kind", "malformed key"},
      {"criteria={psi=[0,1]}", "--set criteria (criteria.psi)", "psi_min > 0"},
      {"task.accuracy=1\nx=2", "--set task.accuracy", ""},
  };
  for (const Case& c : cases) {
    INFO(c.assignment);
    const ScenarioError e = error_of(kOrthoglide, {set(c.assignment)});
    CHECK(e.key() == c.key);
    CHECK_THAT(e.message(), Catch::Contains(c.message));
  }
}

TEST_CASE("an override names its command-line origin", "[scenario][override]") {
  const ScenarioError e = error_of(kUranesx, {Override{"task.center", "[\"0\", \"0\", \"0\"]", "--center"}});
  CHECK(e.key() == "--center");
  CHECK_THAT(e.message(), Catch::Contains("expected 2 coordinates"));
}

TEST_CASE("KEY=VALUE is split at the first =", "[scenario][override]") {
  const Override o = parse_override(" task.kind = \"a=b\" ");
  CHECK(o.key == "task.kind");
  CHECK(o.value == "\"a=b\"");
  CHECK_THROWS_AS(parse_override("task.accuracy"), ScenarioError);
  CHECK_THROWS_AS(parse_override("=1"), ScenarioError);
  CHECK_THROWS_AS(parse_override("task.accuracy="), ScenarioError);
}

// ---- the verify cube -----------------------------------------------------------------

TEST_CASE("the verify cube contains the real cube", "[scenario][cube]") {
  const Scenario s = parse_scenario(kOrthoglide, "test.toml",
                                    {set("task.center=[0.086, 0.086, \"1/3\"]"), set("task.edge=0.64")});
  const Box b = task_cube(s);
  // [0.086 - 0.32, 0.086 + 0.32] = [-234/1000, 406/1000]
  for (int k = 0; k < 2; ++k) {
    const Interval& x = b[static_cast<std::size_t>(k)];
    CHECK(contains_rational(x, -234, 1000));
    CHECK(contains_rational(x, 406, 1000));
    CHECK(x.inf() > -0.234 - 1e-15);  // and not much more
    CHECK(x.sup() < 0.406 + 1e-15);
  }
  // 1/3 +- 0.32
  CHECK(contains_rational(b[2], 1, 75));
  CHECK(contains_rational(b[2], 49, 75));
  const Scenario missing = parse_scenario(kOrthoglide, "test.toml", {set("task.edge=0.5")});
  CHECK_THROWS_AS(task_cube(missing), ScenarioError);
}

TEST_CASE("a planar cube is a square with thin z", "[scenario][cube]") {
  const Scenario s = parse_scenario(kUranesx, "test.toml", {set("task.center=[0, 0]"), set("task.edge=1")});
  const Box b = task_cube(s);
  CHECK(b[0].inf() == -0.5);
  CHECK(b[1].sup() == 0.5);
  CHECK(is_thin(b[2]));
}

// ---- JSON ----------------------------------------------------------------------------

TEST_CASE("every result echoes the scenario", "[scenario][json]") {
  const Scenario s = load_scenario(shipped("uranesx.toml"), {set("task.accuracy=0.02")});
  const nlohmann::json j = result_header(s, "pave");
  CHECK(j["task"] == "pave");
  CHECK(j["dexcube_version"] == version());
  CHECK(j["mechanism"]["preset"] == "uranesx");
  CHECK(j["mechanism"]["base_radius"] == "7/13");
  CHECK(j["mechanism"]["dimension"] == 2);
  CHECK(j["criteria"]["psi"][1] == "2.0");
  CHECK(j["scenario"]["task"]["kind"] == "largest_cube");
  CHECK(j["scenario"]["task"]["accuracy"] == "0.02");
  CHECK(j["scenario"]["overrides"][0] == "task.accuracy=0.02");
  CHECK(j["scenario"]["file"] == shipped("uranesx.toml"));
}

TEST_CASE("a result file appears only on commit", "[scenario][json]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(DEXCUBE_TEST_OUTPUT_DIR) / "output_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path target = dir / "result.json";
  auto entries = [&] {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
    return n;
  };
  {
    OutputFile out(target.string());
    CHECK(!fs::exists(target));
  }
  CHECK(entries() == 0);  // abandoned: the temporary file is gone too
  {
    OutputFile out(target.string());
    out.commit(nlohmann::json{{"x", 0.1}, {"y", 1.0 / 3.0}});
  }
  REQUIRE(fs::exists(target));
  CHECK(entries() == 1);
  std::ifstream in(target);
  const nlohmann::json back = nlohmann::json::parse(in);
  CHECK(back["x"].get<double>() == 0.1);
  CHECK(back["y"].get<double>() == 1.0 / 3.0);  // full precision
  CHECK_THROWS_AS(OutputFile((dir / "missing" / "x.json").string()), std::runtime_error);
  fs::remove_all(dir);
}

namespace {

// f(x) of a rational or decimal literal at 256 bits: tan(x / 2) of an angle
// (degrees when `deg`), or cos(x).
bool angle_function_in(const std::string& literal, bool deg, bool tan_half, const Interval& y) {
  mpfr_t x, pi, q;
  mpfr_inits2(256, x, pi, q, static_cast<mpfr_ptr>(nullptr));
  const auto slash = literal.find('/');
  mpfr_set_str(x, literal.substr(0, slash).c_str(), 10, MPFR_RNDN);
  if (slash != std::string::npos) {
    mpfr_set_str(q, literal.substr(slash + 1).c_str(), 10, MPFR_RNDN);
    mpfr_div(x, x, q, MPFR_RNDN);
  }
  if (deg) {
    mpfr_const_pi(pi, MPFR_RNDN);
    mpfr_mul(x, x, pi, MPFR_RNDN);
    mpfr_div_ui(x, x, 180, MPFR_RNDN);
  }
  if (tan_half) {
    mpfr_div_2ui(x, x, 1, MPFR_RNDN);
    mpfr_tan(x, x, MPFR_RNDN);
  } else {
    mpfr_cos(x, x, MPFR_RNDN);
  }
  // relative width: near a half turn cos(theta / 2) is small (8e-4 at
  // 3.14) and its absolute rounding error of about 1e-15 becomes relative
  const double magnitude = std::max(1.0, std::fabs(mpfr_get_d(x, MPFR_RNDN)));
  const bool in = mpfr_cmp_d(x, y.inf()) >= 0 && mpfr_cmp_d(x, y.sup()) <= 0 && width(y) < 1e-11 * magnitude;
  mpfr_clears(x, pi, q, static_cast<mpfr_ptr>(nullptr));
  return in;
}

const std::string kDelta = R"(
[mechanism]
preset = "delta"
base_radius = 0.2
platform_radius = 0.05
arm_length = 0.35
forearm_length = 0.8
[criteria]
psi = [0.15, 0.6]
[task]
kind = "largest_cube"
accuracy = 0.001
)";

}  // namespace

TEST_CASE("angle limits become enclosures of tan(theta/2) and cos(passive)", "[scenario][limits]") {
  SECTION("radians, three rows") {
    const Scenario s = parse_scenario(
        kDelta + "[limits]\ntheta = [[\"-1/3\", 0.5], [-1, 1], [\"-0.25\", 3.14]]\npassive = \"3/4\"\n", "t.toml");
    REQUIRE(s.limits);
    REQUIRE(s.limits->joint_bounds);
    const auto& b = *s.limits->joint_bounds;
    CHECK(angle_function_in("-1/3", false, true, b[0][0]));
    CHECK(angle_function_in("0.5", false, true, b[0][1]));
    CHECK(angle_function_in("3.14", false, true, b[2][1]));  // near a half turn, tan(theta/2) = 1256
    REQUIRE(s.limits->passive_cos);
    CHECK(angle_function_in("3/4", false, false, *s.limits->passive_cos));
    // the solver's criterion takes them as they are
    const Criteria c = solver_criteria(s);
    REQUIRE(c.joint_lo);
    CHECK(is_equal((*c.joint_lo)[2], b[2][0]));
    CHECK(is_equal(*c.passive_cos_min, *s.limits->passive_cos));
  }
  SECTION("degrees, one row") {
    const Scenario s =
        parse_scenario(kDelta + "[limits]\ntheta = [-20, 60]\npassive = 50\nangle_units = \"deg\"\n", "t.toml");
    const auto& b = *s.limits->joint_bounds;
    for (int i = 0; i < 3; ++i) {
      CHECK(angle_function_in("-20", true, true, b[static_cast<std::size_t>(i)][0]));
      CHECK(angle_function_in("60", true, true, b[static_cast<std::size_t>(i)][1]));
    }
    CHECK(angle_function_in("50", true, false, *s.limits->passive_cos));
  }
}

// ---- hostile input (issue 18) -----------------------------------------------------

TEST_CASE("shown() escapes what a terminal would act on and cuts long text", "[scenario][messages]") {
  CHECK(shown("plain 7/13 \u00b1 0.001") == "plain 7/13 \u00b1 0.001");  // printable UTF-8 kept
  CHECK(shown("a\x1b[2J\r\nb\tc\x7f") == "a\\x1b[2J\\r\\nb\\tc\\x7f");
  CHECK(shown("\xc2\x9b" "31m") == "\\u009b31m");            // C1 CSI
  CHECK(shown("x\u202ey") == "x\\u202ey");                  // bidi override
  CHECK(shown("\xff\xc3") == "\\xff\\xc3");                // not UTF-8
  CHECK(shown("\xe0\x80\x80") == "\\xe0\\x80\\x80");       // overlong
  CHECK(shown(shown("a\x1b")) == shown("a\x1b"));          // idempotent
  const std::string long_text(1 << 20, 'x');
  const std::string cut = shown(long_text);
  CHECK(cut == std::string(38, 'x') + "..." + std::string(38, 'x') + " (1048576 characters)");
  CHECK(shown(long_text, std::string_view::npos).size() == long_text.size());
  // Cut at code points, never inside one.
  std::string accents;
  for (int i = 0; i < 100; ++i) accents += "\u00e9";
  std::string eighteen;
  for (int i = 0; i < 18; ++i) eighteen += "\u00e9";
  CHECK(shown(accents, 40) == eighteen + "..." + eighteen + " (100 characters)");
}

TEST_CASE("a ScenarioError is one bounded, printable line", "[scenario][messages]") {
  const ScenarioError e("f\nx.toml", std::string(10000, 'k') + "\x1b", std::string(1 << 20, 'm') + "\r");
  const std::string line = e.what();
  CHECK(line.find_first_of("\n\r\x1b") == std::string::npos);
  CHECK(line.size() < 4096 + 160 + 2048 + 200);
  CHECK(e.file() == "f\\nx.toml");
  // The unknown value of a file is echoed escaped and cut.
  const std::string text = with(kOrthoglide, "mechanism", "preset = \"" + std::string(5000, 'p') + "\\u001b\"");
  const std::string message = error_of(text).what();
  CHECK(message.find("(5001 characters)") != std::string::npos);
  CHECK(message.find("\\x1b") != std::string::npos);
  CHECK(message.size() < 400);
}

TEST_CASE("nesting beyond 32 is refused before toml++ parses it", "[scenario][limits]") {
  std::string deep = "a";
  for (int i = 0; i < 50000; ++i) deep += ".a";
  CHECK(std::string(error_of(deep + " = 1\n").what()) ==
        "test.toml: line 1, column 66: nested more than 32 deep (each open [ or {, and each segment of a dotted "
        "key, counts one); a scenario needs at most 5");
  CHECK(error_of("# c\n[" + deep + "]\n").key() == "line 2, column 65");
  CHECK(error_of(std::string(40, '[') + "\n").key() == "line 1, column 33");
  // 32 levels are fine for the scanner (toml++ then reads them; the keys are unknown).
  std::string ok = "a";
  for (int i = 0; i < 31; ++i) ok += ".a";
  CHECK(error_of(ok + " = 1\n").message().find("unknown key") != std::string::npos);
  // Dots and brackets in strings and comments do not count.
  const std::string strings = with(kOrthoglide, "task", "description = \"" + std::string(100, '.') + "\"") +
                              "# " + std::string(100, '[') + "\nx = '''" + std::string(100, '{') + "'''\n";
  CHECK(error_of(strings).message().find("unknown key") != std::string::npos);
  // A --set value and a --set key.
  CHECK(error_of(kOrthoglide, {set("task.region=" + std::string(40, '[') + std::string(40, ']'))}).message() ==
        "the value is nested more than 32 deep (each open [ or {, and each segment of a dotted key, counts one); "
        "a scenario needs at most 5");
  CHECK(error_of(kOrthoglide, {set(deep + "=1")}).message().find("more than 32 segments") != std::string::npos);
}

TEST_CASE("lists are capped before their elements are read", "[scenario][limits]") {
  std::string values;
  for (int i = 0; i < 10001; ++i) values += "0.5, ";
  const std::string sweep = with(kUranesx, "task", "kind = \"sweep\"") +
                            "[sweep]\nparameter = \"mechanism.base_radius\"\nvalues = [" + values + "]\n";
  CHECK(error_of(sweep).message() ==
        "expected at most 10000 values (the most a sweep axis may have, as a range's steps), got 10001");
  std::string rows;
  for (int i = 0; i < 100000; ++i) rows += "[0, 1], ";
  CHECK(error_of(with(kOrthoglide, "task", "region = [" + rows + "]")).message() ==
        "expected an array of rows [min, max], one per coordinate, at most 3, got 100000 rows");
  CHECK(error_of(kOrthoglide, {set("task.center=[0,0,0,0]")}).message() == "expected at most 3 coordinates, got 4");
}

TEST_CASE("an accuracy the doubles near the region cannot reach is refused", "[scenario][limits]") {
  const ScenarioError e = error_of(kOrthoglide, {set("task.accuracy=5e-324")});
  CHECK(e.key() == "--set task.accuracy");
  CHECK(e.message() ==
        "expected at least 9.1e-13 (2^-40 times 1, the largest coordinate of the region: doubles cannot resolve "
        "finer), got 5e-324");
  // The value printed is accepted, and the floor follows the region.
  CHECK_NOTHROW(parse_scenario(kOrthoglide, "test.toml", {set("task.accuracy=9.1e-13")}));
  CHECK(error_of(kOrthoglide, {set("task.region=[[-1000,1],[0,1],[0,1]]"), set("task.accuracy=9e-10")}).message() ==
        "expected at least 9.1e-10 (2^-40 times 1000, the largest coordinate of the region: doubles cannot "
        "resolve finer), got 9e-10");
  CHECK_NOTHROW(parse_scenario(kOrthoglide, "test.toml",
                               {set("task.region=[[-1000,1],[0,1],[0,1]]"), set("task.accuracy=9.1e-10")}));
}

TEST_CASE("psi, region and limit rows compare the literals exactly", "[scenario][literal]") {
  const Scenario s = parse_scenario(kOrthoglide, "test.toml", {set("criteria.psi=[\"0.5\", \"0.50000000000000000000000001\"]")});
  // Both enclosures hold 0.5: nothing is certified inside, soundly.
  CHECK(s.criteria.psi_min.value.sup() >= s.criteria.psi_max.value.inf());
  CHECK(error_of(kOrthoglide, {set("criteria.psi=[\"0.50000000000000000000000001\", \"0.5\"]")}).message() ==
        "expected psi_min < psi_max, got [0.50000000000000000000000001, 0.5]");
  CHECK(error_of(kOrthoglide, {set("criteria.psi=[\"1/2\", \"0.5\"]")}).message() ==
        "expected psi_min < psi_max, got [1/2, 0.5]");
  CHECK_NOTHROW(parse_scenario(kOrthoglide, "test.toml",
                               {set("task.region=[[\"0.1\", \"0.10000000000000000000001\"], [0, 1], [0, 1]]")}));
  CHECK(error_of(kOrthoglide, {set("limits.rho=[\"-0.5\", \"-1/2\"]")}).message() == "expected min < max, got [-0.5, -1/2]");
}

// A rail given as azimuth and elevation (issue 19): the loader's unit vector
// (cos e cos a, cos e sin a, sin e) holds the exact one, computed by MPFR at
// 256 bits, for degrees and radians, and is narrow.
TEST_CASE("a leg's direction from azimuth and elevation encloses the exact unit vector", "[scenario][parameters]") {
  const struct {
    const char* azimuth;
    const char* elevation;
    const char* units;
  } cases[] = {{"30", "20", "deg"}, {"-135", "-45", "deg"}, {"1/3", "0.7", "rad"}, {"0", "90", "deg"}};
  for (const auto& c : cases) {
    std::string text = R"(
[mechanism]
preset = "custom"
leg_length = 1
[[mechanism.leg]]
direction = [1, 0, 0]
offset = [0, 0, 0]
[[mechanism.leg]]
direction = [0, 1, 0]
offset = [0, 0, 0]
[[mechanism.leg]]
offset = [0, 0, 0]
)";
    text += std::string("azimuth = \"") + c.azimuth + "\"\nelevation = \"" + c.elevation + "\"\nangle_units = \"" +
            c.units + "\"\n[criteria]\npsi = [0.5, 2.0]\n[task]\nkind = \"pave\"\naccuracy = 0.1\n";
    CAPTURE(c.azimuth, c.elevation, c.units);
    const Scenario s = parse_scenario(text, "angles.toml");
    const Vec3<Interval> e = leg_direction(s.mechanism.legs[2]);
    mpfr_t a, el, pi, x, y, z, ce;
    mpfr_inits2(256, a, el, pi, x, y, z, ce, static_cast<mpfr_ptr>(nullptr));
    const auto read = [&](mpfr_t out, const char* literal) {
      const std::string t = literal;
      const auto slash = t.find('/');
      if (slash == std::string::npos) {
        mpfr_set_str(out, literal, 10, MPFR_RNDN);
      } else {
        mpfr_set_str(out, t.substr(0, slash).c_str(), 10, MPFR_RNDN);
        mpfr_div_si(out, out, std::stol(t.substr(slash + 1)), MPFR_RNDN);
      }
      if (std::string(c.units) == "deg") {
        mpfr_const_pi(pi, MPFR_RNDN);
        mpfr_mul(out, out, pi, MPFR_RNDN);
        mpfr_div_ui(out, out, 180, MPFR_RNDN);
      }
    };
    read(a, c.azimuth);
    read(el, c.elevation);
    mpfr_cos(ce, el, MPFR_RNDN);
    mpfr_cos(x, a, MPFR_RNDN);
    mpfr_mul(x, x, ce, MPFR_RNDN);
    mpfr_sin(y, a, MPFR_RNDN);
    mpfr_mul(y, y, ce, MPFR_RNDN);
    mpfr_sin(z, el, MPFR_RNDN);
    const mpfr_ptr exact[3] = {x, y, z};
    for (std::size_t k = 0; k < 3; ++k) {
      CAPTURE(k, e[k].inf(), e[k].sup());
      CHECK(mpfr_cmp_d(exact[k], e[k].inf()) >= 0);
      CHECK(mpfr_cmp_d(exact[k], e[k].sup()) <= 0);
      CHECK(e[k].sup() - e[k].inf() < 1e-14);
    }
    mpfr_clears(a, el, pi, x, y, z, ce, static_cast<mpfr_ptr>(nullptr));
    // the parameter table has the angles, not the direction
    const auto names = parameter_names(s);
    CHECK(std::find(names.begin(), names.end(), "mechanism.leg[2].azimuth") != names.end());
    CHECK(std::find(names.begin(), names.end(), "mechanism.leg[2].elevation") != names.end());
    CHECK(std::find(names.begin(), names.end(), "mechanism.leg[0].azimuth") == names.end());
  }
}

// ---- the conditioning criterion (issue 20) -------------------------------------

TEST_CASE("criteria.kappa: read, echoed, a parameter, and refused when not above 1", "[scenario][kappa]") {
  const Scenario s = load_scenario(shipped("orthoglide-kappa.toml"));
  REQUIRE(s.criteria.kappa.has_value());
  CHECK(s.criteria.kappa->literal == "2");
  CHECK_FALSE(s.criteria.psi_defaulted);
  REQUIRE(solver_criteria(s).kappa_max.has_value());
  CHECK(contains_rational(*solver_criteria(s).kappa_max, 2, 1));
  CHECK(find_parameter(s, "criteria.kappa").has_value());
  CHECK(psi_range_text(s, {}) == "psi in [0.5, 2.0], kappa <= 2");
  for (const char* bad : {"1", "0.5", "\"-3\""}) {
    const ScenarioError e = error_of(with(kOrthoglide, "criteria", std::string("kappa = ") + bad));
    CHECK(e.key() == "criteria.kappa");
    CHECK_THAT(e.message(), Catch::Contains("expected a condition number bound > 1"));
  }
}

TEST_CASE("criteria.kappa alone keeps psi in a wide range, and says so", "[scenario][kappa]") {
  std::string text = kOrthoglide;
  text.replace(text.find("psi = [0.5, 2]"), 14, "kappa = \"3/2\"");
  const Scenario s = parse_scenario(text, "test.toml");
  CHECK(s.criteria.psi_defaulted);
  CHECK(s.criteria.psi_min.literal == kKappaAlonePsi[0]);
  CHECK(s.criteria.psi_max.literal == kKappaAlonePsi[1]);
  CHECK_THAT(psi_range_text(s, {}), Catch::StartsWith("kappa <= 3/2 alone (psi in [1e-9, 1e9]"));
  // neither psi nor kappa: psi is missing
  text.replace(text.find("kappa = \"3/2\""), 13, "");
  const ScenarioError e = error_of(text);
  CHECK(e.key() == "criteria.psi");
  CHECK_THAT(e.message(), Catch::Contains("missing"));
}
