// dexcube pave: the dextrous workspace as inner, boundary and outer boxes
// (paper §4.2).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "dexcube/pave.hpp"
#include "dexcube/scenarios/parameters.hpp"
#include "dexcube/scenarios/output.hpp"
#include "../figures/figure_files.hpp"
#include "certificate.hpp"
#include "figures_task.hpp"
#include "progress.hpp"
#include "task.hpp"

namespace dexcube::scenarios {
namespace {

nlohmann::json box_list(const std::vector<Box>& boxes, int dim) {
  nlohmann::json out = nlohmann::json::array();
  for (const Box& b : boxes) {
    nlohmann::json rows = nlohmann::json::array();
    for (int k = 0; k < dim; ++k) rows.push_back(to_json(b[static_cast<std::size_t>(k)]));
    out.push_back(std::move(rows));
  }
  return out;
}

// A region row as JSON: an empty one (the workspace is empty) as IEEE 1788
// writes the empty interval, ["inf", "-inf"], since JSON has no infinity.
nlohmann::json region_json(const Box& region, int dim) {
  nlohmann::json out = nlohmann::json::array();
  for (int k = 0; k < dim; ++k) {
    const Interval& x = region[static_cast<std::size_t>(k)];
    out.push_back(nlohmann::json::array({bound_json(x.inf()), bound_json(x.sup())}));
  }
  return out;
}

// The inner volume is a proven lower bound on W's volume: its six
// significant digits are rounded down, so the number printed is one too.
std::string lower_bound_text(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return fmt::format("{:.6g}", x);
  const int decimals = std::clamp(5 - static_cast<int>(std::floor(std::log10(x))), 0, 17);
  return fixed_down(x, decimals);
}

double max_unfinished_width(const std::vector<Box>& boxes, int dim) {
  double w = 0.0;
  for (const Box& b : boxes) w = std::max(w, max_width(b, dim));
  return w;
}

}  // namespace

nlohmann::json run_pave(const TaskContext& ctx) {
  const Scenario& s = ctx.scenario;
  if (!s.task.accuracy) {
    throw ScenarioError(s.file, "task.accuracy", "missing; paving needs an accuracy > 0");
  }
  const int dim = s.dimension;
  const char* measure = dim == 2 ? "area" : "volume";

  PaveOptions options;
  // The enclosure's lower end: boundary boxes are then no wider than the
  // literal the user wrote, whatever its binary rounding.
  options.accuracy = s.task.accuracy->value.inf();
  options.region = task_region(s);
  options.threads = s.task.threads;
  options.time_limit = s.task.time_limit;
  if (s.task.max_boxes) options.max_boxes = *s.task.max_boxes;
  options.max_memory = max_memory_of(s);
  if (s.task.peel) options.peel = *s.task.peel;
  if (s.task.refresh_final) options.refresh_final = *s.task.refresh_final;
  if (s.task.forecast) options.forecast = *s.task.forecast;
  options.stop = &interrupt_flag();
  ProgressLine progress(ctx.show_progress, ctx.progress_sink);
  if (ctx.show_progress) {
    options.progress = [&progress, measure](const PaveProgress& p) {
      progress.show(fmt::format("pave: {:.1f} s, {} boxes done, {} pending, inner {} {:.6g}, "
                                "boundary {:.6g}",
                                p.seconds, p.boxes_done, p.boxes_pending, measure,
                                p.inner_volume, p.boundary_volume));
    };
  }
  const std::optional<UnreachableRegion> unreachable = unreachable_region(s);
  const bool workspace_empty = unreachable && unreachable->workspace_empty;
  refuse_outputs_of_empty_workspace(ctx, unreachable);
  // An empty workspace has nothing to pave: no box, no volume, nothing
  // left undecided (the paver would see one unbounded box).
  PaveResult r;
  if (workspace_empty) {
    r.dimension = dim;
    r.termination = Termination::Empty;
  } else {
    r = pave(*s.model, solver_criteria(s), options);
  }
  progress.clear();
  if (ctx.certificate != nullptr) *ctx.certificate = pave_certificate(s, options.region, r);

  fmt::print(ctx.report, "dexcube pave: {}, {}, accuracy {}\n", machine_text(s), psi_range_text(s, {}),
             s.task.accuracy->literal);
  if (workspace_empty) {
    fmt::print(ctx.report, "  region: none; {}\n", unreachable->why);
  } else {
    fmt::print(ctx.report, "  region {}\n", box_text(options.region, dim));
    if (unreachable) fmt::print(ctx.report, "  note: {}\n", unreachable->why);
  }
  fmt::print(ctx.report, "  inner {:<9} {}  (enclosure [{:.17g}, {:.17g}])\n", measure,
             lower_bound_text(r.inner_volume.inf()), r.inner_volume.inf(), r.inner_volume.sup());
  fmt::print(ctx.report, "  boundary {:<6} {:.6g}  (enclosure [{:.17g}, {:.17g}])\n", measure,
             r.boundary_volume.inf(), r.boundary_volume.inf(), r.boundary_volume.sup());
  if (!r.unfinished.empty()) {
    fmt::print(ctx.report, "  unfinished {:<4} {:.6g}  (enclosure [{:.17g}, {:.17g}]; boxes not paved when the run "
               "stopped, up to {:.6g} wide)\n",
               measure, r.unfinished_volume.inf(), r.unfinished_volume.inf(), r.unfinished_volume.sup(),
               max_unfinished_width(r.unfinished, dim));
  }
  fmt::print(ctx.report, "  boxes: {} inner, {} boundary (no wider than {}), {} outer{}\n", r.inner.size(),
             r.boundary.size(), s.task.accuracy->literal, r.outer.size(),
             r.unfinished.empty() ? std::string() : fmt::format(", {} unfinished", r.unfinished.size()));
  if (workspace_empty) {
    fmt::print(ctx.report, "  empty: nothing paved (the workspace is empty)\n");
  } else {
    fmt::print(ctx.report, "  {}: {} verifications in {:.3g} s on {} thread{}{}\n", to_string(r.termination),
               r.verifications, r.seconds, r.threads, r.threads == 1 ? "" : "s",
               r.termination == Termination::BoxLimit
                   ? fmt::format(" (the budget task.max_boxes = {} is spent)", options.max_boxes)
               : r.termination == Termination::MemoryLimit
                   ? fmt::format(" (the budget task.max_memory = {} bytes is spent: {} bytes per box)",
                                 options.max_memory, kPaveBytesPerBox)
                   : std::string());
  }

  nlohmann::json out = result_header(s, "pave");
  out["dimension"] = dim;
  out["accuracy"] = options.accuracy;
  out["region"] = region_json(options.region, dim);
  if (unreachable) out["region_unreachable"] = {{"workspace_empty", workspace_empty}, {"why", unreachable->why}};
  // Volumes for every dimension (for a planar machine they are areas), so
  // scripts can read one key; the enclosures are outward rounded sums.
  out["inner_volume"] = r.inner_volume.inf();
  out["inner_volume_enclosure"] = to_json(r.inner_volume);
  out["boundary_volume"] = r.boundary_volume.inf();
  out["boundary_volume_enclosure"] = to_json(r.boundary_volume);
  if (dim == 2) {
    out["inner_area"] = r.inner_volume.inf();
    out["inner_area_enclosure"] = to_json(r.inner_volume);
    out["boundary_area"] = r.boundary_volume.inf();
    out["boundary_area_enclosure"] = to_json(r.boundary_volume);
  }
  out["unfinished_volume"] = r.unfinished_volume.inf();
  out["unfinished_volume_enclosure"] = to_json(r.unfinished_volume);
  if (dim == 2) {
    out["unfinished_area"] = r.unfinished_volume.inf();
    out["unfinished_area_enclosure"] = to_json(r.unfinished_volume);
  }
  out["unfinished_max_width"] = max_unfinished_width(r.unfinished, dim);
  out["boxes"] = {{"inner", r.inner.size()},
                  {"boundary", r.boundary.size()},
                  {"outer", r.outer.size()},
                  {"unfinished", r.unfinished.size()}};
  out["termination"] = to_string(r.termination);
  out["settings"] = {{"peel", options.peel}, {"peel_both", options.peel_both}, {"refresh_final", options.refresh_final},
                     {"forecast", options.forecast}};
  out["stats"] = {{"seconds", r.seconds},
                  {"threads", r.threads},
                  {"verifications", r.verifications},
                  {"centre_evaluations", r.center_evaluations},
                  {"gradient_evaluations", r.gradient_evaluations}};
  if (ctx.flags.write_boxes) {
    out["inner_boxes"] = box_list(r.inner, dim);
    out["boundary_boxes"] = box_list(r.boundary, dim);
    out["outer_boxes"] = box_list(r.outer, dim);
    out["unfinished_boxes"] = box_list(r.unfinished, dim);
  }
  if (r.unfinished.empty() || ctx.figures == nullptr || !ctx.figures->any()) {
    draw_figures(ctx, &r, std::nullopt);
  } else {
    // The figures have three kinds of box; an unfinished box is drawn as
    // a boundary box (undecided), and the summary says so.
    PaveResult drawn = r;
    drawn.boundary.insert(drawn.boundary.end(), r.unfinished.begin(), r.unfinished.end());
    fmt::print(ctx.report, "  figures: the {} unfinished boxes are drawn as boundary boxes\n", r.unfinished.size());
    draw_figures(ctx, &drawn, std::nullopt);
  }
  return out;
}

}  // namespace dexcube::scenarios
