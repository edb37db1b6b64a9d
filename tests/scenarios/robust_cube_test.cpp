// The robust cube: certified for every machine within tolerance, checked
// at the nominal machine and at machines built from literals sampled
// within the tolerances, and shrinking as the tolerance grows.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "dexcube/robust_cube.hpp"
#include "dexcube/scenarios/scenario.hpp"
#include "dexcube/verify.hpp"
#include "literal.hpp"
#include "tolerance_scenarios.hpp"

using namespace dexcube;
using namespace dexcube::scenarios;

namespace {

using testing::kOrthoglide;
using testing::kUranesx;

// a <= b, exactly (rational arithmetic on the literals).
bool at_most(const std::string& a, const std::string& b) {
  return add_literals(b, negate_literal(a)).front() != '-';
}

}  // namespace

// ---- the robust cube -----------------------------------------------------------

namespace {

// Decimal literals drawn inside [lower, upper] (exact ends), checked in
// rational arithmetic, plus the two ends themselves.
std::vector<std::string> samples_within(const Real& x, int count, std::mt19937& rng) {
  const auto parts = split_tolerance(x.literal);
  REQUIRE(parts);
  std::vector<std::string> out{parts->lower, parts->upper};
  if (parts->lower == parts->upper) {  // tolerance 0: the one machine
    out.resize(static_cast<std::size_t>(count) + 2, parts->lower);
    return out;
  }
  std::uniform_real_distribution<double> u(x.value.inf(), x.value.sup());
  while (static_cast<int>(out.size()) < count + 2) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9f", u(rng));
    if (at_most(parts->lower, buf) && at_most(buf, parts->upper)) out.emplace_back(buf);
  }
  return out;
}

struct Robust {
  RobustCubeResult result;
  Scenario scenario;
};

Robust solve_robust(const std::string& text, const std::vector<Override>& overrides) {
  Scenario s = parse_scenario(text, "test.toml", overrides);
  const Scenario nominal = nominal_scenario(s);
  RobustCubeOptions options;
  options.search.accuracy = s.task.accuracy->value.inf();
  options.search.threads = 2;
  RobustCubeResult r = robust_largest_cube(*s.model, *nominal.model, solver_criteria(s), options);
  return {std::move(r), std::move(s)};
}

// The robust cube of `r` is Inside for the nominal machine and for
// machines built from literals sampled within every tolerance.
void check_certified_within(const Robust& r, int samples) {
  const LargestCubeResult& cube = r.result.robust;
  REQUIRE(cube.center);
  const Box box = cube_box(cube.center.value(), cube.edge / 2, cube.dimension);
  const Criteria criteria = solver_criteria(r.scenario);
  const Scenario nominal = nominal_scenario(r.scenario);
  CHECK(certify_inside(*nominal.model, box, criteria).verdict == Verdict::Inside);
  std::mt19937 rng(13);
  const auto params = toleranced_parameters(r.scenario);
  std::vector<std::vector<std::string>> values;
  for (const auto& [key, x] : params) values.push_back(samples_within(x, samples, rng));
  // Both ends of every parameter together (the corners), then mixed samples.
  for (int corner = 0; corner < (1 << params.size()); ++corner) {
    std::vector<Override> set;
    for (std::size_t k = 0; k < params.size(); ++k) {
      set.push_back({params[k].first, "\"" + values[k][(corner >> k) & 1] + "\"", ""});
    }
    const Scenario machine = parse_scenario(*r.scenario.source, "sample.toml", set);
    INFO("corner " << corner);
    CHECK(certify_inside(*machine.model, box, criteria).verdict == Verdict::Inside);
  }
  for (int n = 0; n < samples; ++n) {
    std::vector<Override> set;
    std::string which;
    for (std::size_t k = 0; k < params.size(); ++k) {
      const std::string& v = values[k][2 + (static_cast<std::size_t>(n) + k * 3) % samples];
      set.push_back({params[k].first, "\"" + v + "\"", ""});
      which += params[k].first + "=" + v + " ";
    }
    const Scenario machine = parse_scenario(*r.scenario.source, "sample.toml", set);
    INFO(which);
    CHECK(certify_inside(*machine.model, box, criteria).verdict == Verdict::Inside);
  }
}

void check_robust_family(const std::string& text, const std::vector<std::string>& keys,
                         const std::vector<std::string>& tolerances) {
  std::vector<Robust> runs;
  for (const std::string& t : tolerances) {
    std::vector<Override> set;
    for (const std::string& key : keys) {
      const Scenario base = parse_scenario(text, "test.toml");
      const Real& x = key == "mechanism.leg_length"    ? *base.mechanism.leg_length
                      : key == "mechanism.base_radius" ? *base.mechanism.base_radius
                                                       : *base.mechanism.platform_radius;
      set.push_back({key, "\"" + x.literal + " \u00b1 " + t + "\"", ""});
    }
    runs.push_back(solve_robust(text, set));
    const RobustCubeResult& r = runs.back().result;
    INFO("tolerance " << t << ": robust edge " << r.robust.edge << ", nominal " << r.nominal.edge
                      << " upper " << r.nominal.edge_upper << ", center edge " << r.center_edge);
    CHECK(r.nominal.termination == Termination::Converged);
    REQUIRE(r.robust_searched);
    CHECK(r.robust.edge > 0.0);
    CHECK(r.robust.edge <= r.edge_upper);
    CHECK(r.edge_upper <= r.nominal.edge_upper);
    check_certified_within(runs.back(), 6);
  }
  const double accuracy = runs[0].scenario.task.accuracy->value.sup();
  // Tolerance 0 is the nominal machine: the same search twice.
  CHECK(runs[0].result.robust.edge == runs[0].result.nominal.edge);
  // Nested families: a cube for every machine within the widest tolerance
  // is one for every machine within the middle one, so the robust optimum shrinks; the certified
  // edges follow it within the searches' accuracy, and each stays below
  // the bound of the smaller tolerance (a theorem: it can fail only if a
  // proof is wrong).
  CHECK(runs[1].result.robust.edge <= runs[0].result.edge_upper);
  CHECK(runs[2].result.robust.edge <= runs[1].result.edge_upper);
  CHECK(runs[1].result.robust.edge <= runs[0].result.robust.edge + accuracy);
  CHECK(runs[2].result.robust.edge < runs[1].result.robust.edge);
  const LargestCubeResult& wide = runs[2].result.robust;
  CHECK(certify_inside(*runs[1].scenario.model, cube_box(wide.center.value(), wide.edge / 2, wide.dimension),
                       solver_criteria(runs[1].scenario))
            .verdict == Verdict::Inside);
}

}  // namespace

TEST_CASE("the UraneSX's robust square holds for every machine within tolerance on R, r and L",
          "[tolerance][robust]") {
  // 1e-3 on all three is decided by the mean-value form in the parameters
  // (docs/method.md §7); 1e-2 is beyond it (the CLI test
  // solve_uranesx_tolerance_too_wide).
  check_robust_family(kUranesx, {"mechanism.leg_length", "mechanism.base_radius", "mechanism.platform_radius"},
                      {"0", "0.0003", "0.001"});
}

TEST_CASE("the Orthoglide's robust cube holds for every leg length within tolerance", "[tolerance][robust]") {
  check_robust_family(kOrthoglide, {"mechanism.leg_length"}, {"0", "0.001", "0.01"});
}

// ---- the bound from machines within tolerance ---------------------------------

TEST_CASE("the corner machines' searches bound the robust cube of the Orthoglide", "[tolerance][robust]") {
  const Scenario s = parse_scenario(kOrthoglide, "test.toml", {{"mechanism.leg_length", "\"1 \u00b1 0.001\"", ""}});
  const Scenario nominal = nominal_scenario(s);
  // Bit 0 of the corner is the one parameter: L = 0.999, then L = 1.001.
  const Scenario shorter = corner_scenario(s, 0), longer = corner_scenario(s, 1);
  CHECK(shorter.mechanism.leg_length->literal == "0.999");
  CHECK(longer.mechanism.leg_length->literal == "1.001");
  CHECK_FALSE(shorter.mechanism.leg_length->has_tolerance());
  RobustCubeOptions options;
  options.search.accuracy = s.task.accuracy->value.inf();
  options.search.threads = 2;
  options.members = {longer.model.get(), shorter.model.get()};
  const RobustCubeResult r = robust_largest_cube(*s.model, *nominal.model, solver_criteria(s), options);
  REQUIRE(r.robust_searched);
  REQUIRE(r.members.size() == 2);
  // The ranking puts the shorter legs first: their workspace is the
  // smaller (0.999 W); and it is the shorter machine's bound that counts.
  CHECK(r.members[0].index == 1);
  REQUIRE(r.upper_member == 0);
  const LargestCubeResult& bounding = r.members[0].result;
  CHECK(r.edge_upper == bounding.edge_upper);
  INFO("robust edge " << r.robust.edge << ", bound " << r.edge_upper << ", nominal bound " << r.nominal.edge_upper);
  // Below the nominal machine's bound by about the tolerance's share of
  // the edge (0.6438 x 0.001), less the two searches' accuracies.
  CHECK(r.edge_upper < r.nominal.edge_upper - 0.0002);
  CHECK(r.edge_upper < r.robust.edge_upper);
  // The robust search stops once its cube is within its accuracy of the
  // members' bound (LargestCubeOptions::known_edge_upper), so the bracket
  // closes; and the cube is within 0.003 of it (0.635 before the
  // second-order forms, docs/method.md §7).
  CHECK(r.robust.termination == Termination::Converged);
  CHECK(r.edge_upper - r.robust.edge <= r.search_accuracy);
  CHECK(r.robust.edge > r.edge_upper - 0.003);
  // Theorems: the robust cube is a cube of every machine, so its edge is
  // below every bound proven for one of them; the shorter machine's own
  // certified cube is below its optimum, which is below its bound.
  CHECK(r.robust.edge <= r.edge_upper);
  for (const MemberSearch& m : r.members) CHECK(r.robust.edge <= m.result.edge_upper);
  const Scenario plain = parse_scenario(kOrthoglide, "plain.toml", {{"mechanism.leg_length", "0.999", ""}});
  LargestCubeOptions o;
  o.accuracy = options.search.accuracy;
  o.threads = 2;
  const LargestCubeResult alone = largest_cube(*plain.model, solver_criteria(plain), o);
  CHECK(alone.edge <= r.edge_upper);
  CHECK(alone.edge_upper == bounding.edge_upper);  // the same machine, the same search
  // The robust cube is one of the shorter machine's cubes.
  const LargestCubeResult& cube = r.robust;
  CHECK(certify_inside(*plain.model, cube_box(cube.center.value(), cube.edge / 2, cube.dimension), solver_criteria(plain))
            .verdict == Verdict::Inside);
}

TEST_CASE("corner_scenario takes each toleranced parameter to the end its bit names", "[tolerance]") {
  const Scenario s = parse_scenario(kUranesx, "test.toml",
                                    {{"mechanism.leg_length", "\"1 \u00b1 0.001\"", ""},
                                     {"mechanism.base_radius", "\"7/13 \u00b1 0.001\"", ""}});
  const auto params = toleranced_parameters(s);
  REQUIRE(params.size() == 2);
  REQUIRE(params[0].first == "mechanism.leg_length");
  // bit 0: L at its upper end; bit 1 clear: R at its lower end, exactly.
  const Scenario c = corner_scenario(s, 1);
  CHECK(c.mechanism.leg_length->literal == "1.001");
  CHECK(c.mechanism.base_radius->literal == "6987/13000");
  CHECK(c.mechanism.platform_radius->literal == "3/26");
  CHECK(toleranced_parameters(c).empty());
  // enclosed from the exact end, like the literal written out
  const Interval end = Interval::enclose("6987/13000");
  CHECK(c.mechanism.base_radius->value.inf() == end.inf());
  CHECK(c.mechanism.base_radius->value.sup() == end.sup());
  CHECK(width(end) < 1e-15);
}
