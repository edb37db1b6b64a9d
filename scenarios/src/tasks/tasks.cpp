#include "task.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <limits>

#include "../figures/figure_files.hpp"

namespace dexcube::scenarios {

TaskFunction find_task(TaskKind kind) {
  switch (kind) {
    case TaskKind::Verify: return run_verify;
    case TaskKind::Pave: return run_pave;
    case TaskKind::LargestCube: return run_largest_cube;
    case TaskKind::Sweep: return run_sweep;
    case TaskKind::Optimize: return run_optimize;
    case TaskKind::Compare: return run_compare;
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

PsiSeen psi_seen(const Scenario& s, int per_axis) {
  PsiSeen out;
  out.lo.fill(std::numeric_limits<double>::infinity());
  out.hi.fill(-std::numeric_limits<double>::infinity());
  const Box region = task_region(s);
  for (int k = 0; k < s.dimension; ++k) {
    if (is_empty(region[static_cast<std::size_t>(k)])) return out;
  }
  const Criteria criteria = solver_criteria(s);
  const int nz = s.dimension == 3 ? per_axis : 1;
  for (int i = 0; i < per_axis; ++i) {
    for (int j = 0; j < per_axis; ++j) {
      for (int l = 0; l < nz; ++l) {
        const std::array<int, 3> at{i, j, l};
        Point p{0.0, 0.0, 0.0};
        for (int k = 0; k < s.dimension; ++k) {
          const Interval& x = region[static_cast<std::size_t>(k)];
          // cell centres, so no point sits on the region's boundary
          p[static_cast<std::size_t>(k)] = x.inf() + (x.sup() - x.inf()) * (at[static_cast<std::size_t>(k)] + 0.5) / per_axis;
        }
        const PointMargins m = point_margins(*s.model, p, criteria);
        if (!m.in_cylinders) continue;
        ++out.points;
        for (std::size_t q = 0; q < 3; ++q) {
          out.lo[q] = std::min(out.lo[q], m.psi[q]);
          out.hi[q] = std::max(out.hi[q], m.psi[q]);
        }
      }
    }
  }
  return out;
}

std::string PsiSeen::text(const Scenario& s) const {
  if (points == 0) return "no sampled point lies inside every leg cylinder";
  return fmt::format("at {} sampled points inside the leg cylinders (double precision, not proven): "
                     "\u03c8\u2081 in [{:.4g}, {:.4g}], \u03c8\u2082 in [{:.4g}, {:.4g}], \u03c8\u2083 in "
                     "[{:.4g}, {:.4g}], against psi in [{}, {}]",
                     points, lo[0], hi[0], lo[1], hi[1], lo[2], hi[2], s.criteria.psi_min.literal,
                     s.criteria.psi_max.literal);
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
  // Png first: wants(Svg) also holds for --png alone.
  for (const FigureFormat f : {FigureFormat::Png, FigureFormat::Svg, FigureFormat::Vtk, FigureFormat::Obj}) {
    if (ctx.figures != nullptr && ctx.figures->wants(f)) {
      throw ScenarioError(s.file, figures::flag_name(f), u->why + "; there is nothing to draw");
    }
  }
}

void refuse_certificate_of_tolerances(const Scenario& s) {
  const auto tolerances = toleranced_parameters(s);
  if (tolerances.empty()) return;
  throw ScenarioError(s.file, tolerances.front().first,
                      "--certificate: a tolerance has no certificate yet for this task: only a largest cube's "
                      "(solve), verify's and pave's are replayed over the parameter box (docs/certificate.md, "
                      "\"Not yet\")");
}

std::string certificate_refusal(TaskFunction task, const Scenario& s, bool sampling) {
  // dexcube-check replays tolerances in largest-cube (a solve with
  // tolerances, run_robust_cube), verify and pave certificates.
  if (task != run_largest_cube && task != run_verify && task != run_pave) refuse_certificate_of_tolerances(s);
  const bool writes = task == run_verify || task == run_pave || task == run_sweep || task == run_compare ||
                      task == run_optimize || (task == run_largest_cube && !sampling);
  if (writes) return "";
  return "only verify, pave, a certified largest_cube solve, a sweep, a comparison and optimize write a "
         "certificate (docs/certificate.md)";
}

}  // namespace dexcube::scenarios
