// A design map: a sweep over two or more parameters ([[sweep.axes]]),
// solved as the full grid (docs/scenarios.md, "Design maps").
#pragma once

#include <nlohmann/json.hpp>

#include "task.hpp"

namespace dexcube::scenarios {

nlohmann::json run_map(const TaskContext& ctx);

}  // namespace dexcube::scenarios
