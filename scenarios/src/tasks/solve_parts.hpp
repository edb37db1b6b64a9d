// Pieces of `dexcube solve` (solve_task.cpp) that the sweeps and design
// maps share: one point's search, and its result as JSON and text.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "dexcube/largest_cube.hpp"
#include "task.hpp"

namespace dexcube::scenarios {

nlohmann::json point_json(const Point& p, int dim);
std::string point_text(const Point& p, int dim);  // "(0.123456, -0.012345)"

// The search as the scenario asks for it (accuracy, region, threads,
// limits, the interrupt flag).
LargestCubeOptions search_options(const TaskContext& ctx, const Scenario& s);

// One certified search, with a progress line prefixed by `label`.
LargestCubeResult solve_certified(const TaskContext& ctx, const Scenario& s, const std::string& label);

// Every field a certified result carries (a solve's or a sweep row's).
nlohmann::json cube_json(const Scenario& s, const LargestCubeResult& r, LocalSolver local);

}  // namespace dexcube::scenarios
