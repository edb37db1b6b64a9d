// dexcube solve --method sampling: the largest cube estimated from sampled
// points (dexcube/sampling.hpp), the uncertified baseline. The solve task
// calls it in place of the certified largest_cube() when asked to.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

#include "dexcube/sampling.hpp"
#include "task.hpp"

namespace dexcube::scenarios {

struct SamplingRequest {
  std::size_t samples = 100'000;
  SamplePattern pattern = SamplePattern::Sobol;
};

// "grid" or "sobol"; throws std::invalid_argument naming the choices.
SamplePattern parse_sample_pattern(const std::string& text);

// For task.kind = largest_cube; the JSON has the certified solve's fields
// (task, dimension, center, edge, termination, stats) with "method":
// "sampling" and "certified": false, and the sampling's own (samples,
// pattern, spacing, dextrous_samples). Throws ScenarioError for any
// other task kind.
nlohmann::json run_largest_cube_sampling(const TaskContext& ctx, const SamplingRequest& request);

}  // namespace dexcube::scenarios
