// The second, exact check of a certified cube as a step of the solve: run
// once, right after the search, on the cube it found; the summary and the
// JSON result only read what it decided.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>

#include "dexcube/largest_cube.hpp"
#include "dexcube/models/exact_check.hpp"
#include "dexcube/scenarios/scenario.hpp"

namespace dexcube::scenarios {

struct ExactStep {
  ExactCheckResult result;
  // The machine the literals describe: with tolerances, the nominal one
  // (PkmSpec::exact_is_nominal), not every machine the cube is proven for.
  bool nominal = false;
};

// Decides, with CGAL's exact arithmetic, that the found cube lies in every
// leg cylinder. nullopt when no cube was found or the machine has no exact
// description (a tilted rail, the Delta). Throws std::runtime_error when
// the certified cube leaves a cylinder: the interval proof and the exact
// one disagree, so the run must not report the cube.
std::optional<ExactStep> exact_cylinder_step(const Scenario& s, const LargestCubeResult& r);

// "exact_cylinder_check" of the JSON result.
nlohmann::json to_json(const ExactStep& step);

// The summary's line, without its indentation; `unit` is the length unit
// with its leading space (" mm") or empty, squared for the clearance.
std::string exact_step_text(const ExactStep& step, const std::string& unit);

}  // namespace dexcube::scenarios
