#include "task.hpp"

#include <fmt/core.h>

#include "../figures/figure_files.hpp"

namespace dexcube::scenarios {

TaskFunction find_task(TaskKind kind) {
  switch (kind) {
    case TaskKind::Verify: return run_verify;
    case TaskKind::Pave: return run_pave;
    case TaskKind::LargestCube: return run_largest_cube;
    case TaskKind::Sweep: return run_sweep;
    case TaskKind::Optimize: return run_optimize;
  }
  return nullptr;
}

std::string box_text(const Box& box, int dim) {
  std::string out;
  for (int k = 0; k < dim; ++k) {
    const Interval& x = box[static_cast<std::size_t>(k)];
    out += fmt::format("{}[{:.6g}, {:.6g}]", k ? " x " : "", x.inf(), x.sup());
  }
  return out;
}

std::optional<UnreachableRegion> unreachable_region(const Scenario& s) {
  const Box bounds = s.model->workspace_bounds();
  const bool revolute = s.machine.actuation == Actuation::Revolute;
  const char* legs = revolute ? "the three legs' reach balls" : "the three leg cylinders";
  for (int k = 0; k < s.dimension; ++k) {
    if (!is_empty(bounds[static_cast<std::size_t>(k)])) continue;
    return UnreachableRegion{
        true, fmt::format("the workspace is empty: {} do not intersect (the box that holds their intersection "
                          "is empty in {}), so no platform position is reachable",
                          legs, "xyz"[k])};
  }
  if (s.task.region.empty()) return std::nullopt;
  const Box region = task_region(s);
  for (int k = 0; k < s.dimension; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (!is_empty(intersect(region[i], bounds[i]))) continue;
    return UnreachableRegion{
        false, fmt::format("task.region {} does not meet the workspace bounds {} (the box that holds every "
                           "point inside {}; they are apart in {}), so no point of the region is reachable",
                           box_text(region, s.dimension), box_text(bounds, s.dimension),
                           revolute ? "all three reach balls" : "all three leg cylinders", "xyz"[k])};
  }
  return std::nullopt;
}

void refuse_outputs_of_empty_workspace(const TaskContext& ctx, const std::optional<UnreachableRegion>& u) {
  if (!u || !u->workspace_empty) return;
  const Scenario& s = ctx.scenario;
  if (ctx.certificate != nullptr) {
    throw ScenarioError(s.file, "--certificate", u->why + "; there is nothing to certify");
  }
  using figures::FigureFormat;
  for (const FigureFormat f : {FigureFormat::Svg, FigureFormat::Vtk, FigureFormat::Obj}) {
    if (ctx.figures != nullptr && ctx.figures->wants(f)) {
      throw ScenarioError(s.file, figures::flag_name(f), u->why + "; there is nothing to draw");
    }
  }
}

}  // namespace dexcube::scenarios
