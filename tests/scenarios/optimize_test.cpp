// task.kind = "optimize": the certified bracket on the UraneSX's base
// radius R' = 7/13 + lambda, lambda in [0, 0.2] (paper §4.4), against a
// fine sweep of the same machines, and its certified cubes re-proven on
// machines built on their own.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "dexcube/optimize_design.hpp"
#include "dexcube/scenarios/scenario.hpp"
#include "dexcube/verify.hpp"

using namespace dexcube;
using namespace dexcube::scenarios;

namespace {

struct Optimum {
  Scenario scenario;
  OptimizeDesignResult result;
};

Optimum optimize_shipped() {
  Scenario s = load_scenario(std::string(DEXCUBE_SCENARIO_DIR) + "/uranesx-optimize.toml");
  const OptimizeParams& o = *s.optimize;
  OptimizeDesignOptions options;
  options.search.accuracy = s.task.accuracy->value.inf();
  options.search.threads = 2;
  const Interval range(o.range[0].value.inf(), o.range[1].value.sup());
  const DesignFamily family = [&s](const Interval& piece) {
    return model_with(s, s.optimize->parameter, piece);
  };
  OptimizeDesignResult r = optimize_design(family, range, solver_criteria(s), options);
  return {std::move(s), std::move(r)};
}

}  // namespace

TEST_CASE("optimize brackets the best base radius of a fine sweep and bounds every sweep edge", "[optimize]") {
  const Optimum run = optimize_shipped();
  const Scenario& s = run.scenario;
  const OptimizeDesignResult& r = run.result;
  const std::string& parameter = s.optimize->parameter;
  const Criteria criteria = solver_criteria(s);
  const double accuracy = s.task.accuracy->value.sup();
  const double base = s.mechanism.base_radius->value.inf();  // 7/13, rounded down
  INFO("bracket [" << r.bracket.inf() << ", " << r.bracket.sup() << "], edge " << r.edge << ", upper "
                   << r.edge_upper);
  REQUIRE(r.termination == DesignTermination::Converged);
  REQUIRE(r.center);
  CHECK(r.edge > 0.5);
  CHECK(r.edge <= r.edge_upper);
  CHECK(r.edge_upper - r.edge <= accuracy);
  CHECK(r.bracket.inf() >= s.optimize->range[0].value.inf());
  CHECK(r.bracket.sup() <= s.optimize->range[1].value.sup());
  CHECK(width(r.bracket) < 0.01);  // of the 0.2 asked about

  // The certified cube, again, on its machine built on its own.
  REQUIRE(is_thin(r.edge_piece));
  const Box cube = cube_box(r.center.value(), r.edge / 2, r.dimension);
  CHECK(certify_inside(*model_with(s, parameter, r.edge_piece), cube, criteria).verdict == Verdict::Inside);
  // The bracket's cube, on machines at its ends and inside it.
  REQUIRE(r.bracket_edge > 0.0);
  CHECK(r.bracket_edge <= r.edge);
  const Box robust = cube_box(r.center.value(), r.bracket_edge / 2, r.dimension);
  for (double t : {0.0, 0.3, 0.5, 0.8, 1.0}) {
    const double x = r.bracket.inf() + t * width(r.bracket);
    INFO("machine at " << x);
    CHECK(certify_inside(*model_with(s, parameter, Interval(x)), robust, criteria).verdict == Verdict::Inside);
  }

  // A sweep of lambda = 0, 0.0125, ..., 0.2, each point solved on its own.
  // Theorems: every certified edge is at most the proven bound, and a point
  // outside the bracket has a smaller optimum than the best edge.
  double best_edge = -1.0, best_lambda = -1.0;
  for (int k = 0; k <= 16; ++k) {
    const double lambda = 0.0125 * k;
    const double x = k == 0 ? s.optimize->range[0].value.sup() : base + lambda;
    LargestCubeOptions options;
    options.accuracy = accuracy;
    options.threads = 2;
    const LargestCubeResult point = largest_cube(*model_with(s, parameter, Interval(x)), criteria, options);
    INFO("lambda " << lambda << ": edge " << point.edge << ", upper " << point.edge_upper);
    CHECK(point.edge <= r.edge_upper);
    if (!contains(r.bracket, x)) CHECK(point.edge < r.edge);
    if (point.edge > best_edge) {
      best_edge = point.edge;
      best_lambda = x;
    }
  }
  // The best sweep point lies in the bracket, and the optimiser's certified
  // edge is as good as the sweep's best within the accuracy.
  CHECK(contains(r.bracket, best_lambda));
  CHECK(r.edge >= best_edge - accuracy);
}
