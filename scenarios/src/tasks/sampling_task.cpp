// dexcube solve --method sampling (sampling_task.hpp).
#include "sampling_task.hpp"

#include <fmt/core.h>

#include <stdexcept>

#include "dexcube/scenarios/output.hpp"

namespace dexcube::scenarios {

SamplePattern parse_sample_pattern(const std::string& text) {
  if (text == "grid") return SamplePattern::Grid;
  if (text == "sobol") return SamplePattern::Sobol;
  throw std::invalid_argument("--pattern: expected grid or sobol, got '" + text + "'");
}

nlohmann::json run_largest_cube_sampling(const TaskContext& ctx, const SamplingRequest& request) {
  const Scenario& s = ctx.scenario;
  if (s.task.kind != TaskKind::LargestCube) {
    throw ScenarioError(s.file, "task.kind",
                        fmt::format("--method sampling solves largest_cube, not {}",
                                    to_string(s.task.kind)));
  }
  const int dim = s.dimension;
  SamplingOptions options{.samples = request.samples, .pattern = request.pattern,
                          .region = task_region(s), .threads = s.task.threads};
  const SamplingResult r = largest_cube_sampling(*s.model, solver_criteria(s), options);

  const char* shape = dim == 2 ? "square" : "cube";
  fmt::print(ctx.report, "dexcube solve --method sampling: {} ({}D), psi in [{}, {}]\n",
             s.model->name(), dim, s.criteria.psi_min.literal, s.criteria.psi_max.literal);
  fmt::print(ctx.report, "  {} {} samples ({} dextrous), spacing {:.3g}\n", r.samples_evaluated,
             to_string(request.pattern), r.dextrous_samples, r.spacing);
  if (r.termination == Termination::Empty) {
    fmt::print(ctx.report, "  no sample is dextrous\n");
  } else if (dim == 2) {
    fmt::print(ctx.report, "  estimated largest {}: edge {:.6f} centred at ({:.6f}, {:.6f})\n",
               shape, r.edge, r.center[0], r.center[1]);
  } else {
    fmt::print(ctx.report, "  estimated largest {}: edge {:.6f} centred at ({:.6f}, {:.6f}, {:.6f})\n",
               shape, r.edge, r.center[0], r.center[1], r.center[2]);
  }
  fmt::print(ctx.report, "  NOT CERTIFIED: an estimate from the samples, typically too large; "
                         "check it with dexcube verify --bisect\n");
  fmt::print(ctx.report, "  {:.3g} s on {} thread{}\n", r.seconds, r.threads,
             r.threads == 1 ? "" : "s");

  nlohmann::json out = result_header(s, "largest_cube");
  out["method"] = "sampling";
  out["certified"] = false;
  out["dimension"] = dim;
  nlohmann::json center = nlohmann::json::array();
  for (int k = 0; k < dim; ++k) {
    const double c = r.center[static_cast<std::size_t>(k)];
    center.push_back(r.termination == Termination::Empty ? nlohmann::json(nullptr) : nlohmann::json(c));
  }
  out["center"] = center;
  out["edge"] = r.edge;
  out["termination"] = to_string(r.termination);
  out["samples"] = r.samples_evaluated;
  out["pattern"] = to_string(request.pattern);
  out["spacing"] = r.spacing;
  out["dextrous_samples"] = r.dextrous_samples;
  out["stats"] = {{"seconds", r.seconds}, {"threads", r.threads}, {"samples", r.samples_evaluated}};
  return out;
}

}  // namespace dexcube::scenarios
