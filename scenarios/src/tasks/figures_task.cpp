#include "figures_task.hpp"

#include <fmt/core.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>

#include "../figures/figure_files.hpp"
#include "dexcube/scenarios/output.hpp"
#include "dexcube/verify.hpp"
#include "progress.hpp"

namespace dexcube::scenarios {

using figures::CubeFigure;
using figures::FigureFormat;

std::optional<CubeFigure> reference_cube(const Scenario& s) {
  // A reference for another problem is not drawn as if it were this one's.
  if (!s.reference || !s.reference->applies() || !s.reference->edge || s.reference->center.size() != static_cast<std::size_t>(s.dimension)) {
    return std::nullopt;
  }
  CubeFigure c;
  for (std::size_t k = 0; k < s.reference->center.size(); ++k) {
    c.center[k] = nearest_double(s.reference->center[k]);
  }
  c.edge = nearest_double(*s.reference->edge);
  return c;
}

std::optional<CubeFigure> cube_figure(const LargestCubeResult& r) {
  if (!(r.edge > 0) || !r.center) return std::nullopt;
  return CubeFigure{*r.center, r.edge, r.edge_upper, r.binding_point, {}};
}

namespace {

// Certified bounds shown rounded the safe way: the edge down, the bound up.
std::string down4(double x) { return fmt::format("{:.4f}", std::floor(x * 1e4) / 1e4); }
std::string up4(double x) { return fmt::format("{:.4f}", std::ceil(x * 1e4) / 1e4); }
// Four significant digits, rounded down (a volume of 0.0022 m^3 keeps its
// digits): x is first shrunk by a few ulps so the product's rounding cannot
// lift it to the next digit.
std::string down_digits4(double x) {
  if (!(x > 0)) return "0";
  const int d = std::max(0, 3 - static_cast<int>(std::floor(std::log10(x))));
  std::string q = fmt::format("{:.0f}", std::floor(x * (1 - 0x1p-50) * std::pow(10.0, d)));
  if (d == 0) return q;
  if (q.size() <= static_cast<std::size_t>(d)) q.insert(0, static_cast<std::size_t>(d) + 1 - q.size(), '0');
  q.insert(q.size() - static_cast<std::size_t>(d), ".");
  return q;
}
// A coordinate, without the "-0.0000" of a tiny negative.
std::string coord4(double x) {
  const std::string s = fmt::format("{:.4f}", x);
  return s == "-0.0000" ? "0.0000" : s;
}

// The subtitle's second line: the point that limits the cube, what it
// violates and, for the sections, where they cut.
std::string binding_line(const CubeFigure& cube, int dimension, bool sections_chosen) {
  const Point& w = *cube.binding;
  std::string line = "limited by the binding point (" + coord4(w[0]) + ", " + coord4(w[1]) +
                     (dimension == 2 ? ")" : ", " + coord4(w[2]) + ")") + ", proven outside W";
  if (!cube.binding_constraint.empty()) line += ": " + cube.binding_constraint;
  if (dimension == 3 && sections_chosen) {
    line += "; sections through it where not chosen (--section)";
  } else if (dimension == 3) {
    // How far the point lies beyond the cube's faces the sections are moved
    // to (0 when it lies within the cube's span on every axis).
    double beyond = 0.0;
    for (std::size_t k = 0; k < 3; ++k) beyond = std::max(beyond, std::abs(w[k] - cube.center[k]) - cube.edge / 2);
    line += "; sections through it";
    if (beyond > 0) line += fmt::format(", moved onto the cube's faces ({:.2g} beyond them)", beyond);
  }
  return line;
}

// The figure paving's options over `region` at `accuracy`, within what is
// left of task.time_limit.
PaveOptions figure_pave_options(const TaskContext& ctx, const Box& region, double accuracy) {
  const Scenario& s = ctx.scenario;
  PaveOptions options;
  options.accuracy = accuracy;
  options.region = region;
  options.threads = s.task.threads;
  options.max_memory = max_memory_of(s);
  options.stop = &interrupt_flag();
  if (s.task.time_limit > 0.0) {
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx.start).count();
    // Already spent: stop at once (a time limit of 0 would mean none).
    options.time_limit = std::max(s.task.time_limit - spent, 1e-9);
  }
  return options;
}

// Refinement around the cube (issue 23): at the figure accuracy the cube's
// corner, and on the Delta most of its faces, lie in boundary boxes, which
// the certifier decides with its own, finer bisection. Each boundary box
// that meets the cube grown by kNearCube figure accuracies is paved again,
// as a region of its own, at accuracy / kRefineBy; its leaves replace it,
// so the boxes still tile the region and every box keeps the paver's own
// verdict (inner and outer proven, boundary undecided at the finer width).
constexpr double kNearCube = 2.0;
constexpr double kRefineBy = 4.0;

// Returns how the refinement ended; nullopt when no boundary box was near.
std::optional<Termination> refine_near_cube(const TaskContext& ctx, PaveResult& r, const CubeFigure& cube, double accuracy) {
  const int dim = r.dimension;
  const Box near = cube_box(cube.center, cube.edge / 2 + kNearCube * accuracy, dim);
  const auto meets = [&](const Box& x) {
    for (int k = 0; k < dim; ++k) {
      if (!(x[k].inf() < near[k].sup() && near[k].inf() < x[k].sup())) return false;
    }
    return true;
  };
  std::vector<Box> kept, again;
  for (const Box& x : r.boundary) (meets(x) ? again : kept).push_back(x);
  if (again.empty()) return std::nullopt;
  const double fine = accuracy / kRefineBy;
  const auto t0 = std::chrono::steady_clock::now();
  // One box a task, each paved on one thread: a paving's own start-up
  // (its thread arena) costs more than these small regions' verifications.
  const auto criteria = solver_criteria(ctx.scenario);
  // What task.max_memory leaves after the boxes kept, shared equally: the
  // refinements run at once, so none may take it all.
  const std::size_t budget = max_memory_of(ctx.scenario);
  const std::size_t used = (r.inner.size() + r.boundary.size() + r.outer.size()) * kPaveBytesPerBox;
  const std::size_t share = budget > used ? std::max<std::size_t>((budget - used) / again.size(), 1) : 1;
  std::vector<PaveResult> parts(again.size());
  // Progress as the boxes are done, from whichever thread ends one (at
  // most every 0.2 s, and never two threads at once).
  ProgressLine progress(ctx.show_progress, ctx.progress_sink);
  std::atomic<std::size_t> done{0};
  std::mutex showing;
  auto shown = std::chrono::steady_clock::now();
  tbb::task_arena arena(ctx.scenario.task.threads > 0 ? ctx.scenario.task.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, again.size(), [&](std::size_t i) {
      PaveOptions options = figure_pave_options(ctx, again[i], fine);
      options.threads = 1;
      if (budget > 0) options.max_memory = share;
      parts[i] = pave(*ctx.scenario.model, criteria, options);
      const std::size_t d = ++done;
      if (ctx.show_progress && showing.try_lock()) {
        const std::lock_guard lock(showing, std::adopt_lock);
        const auto now = std::chrono::steady_clock::now();
        if (now - shown >= std::chrono::milliseconds(200)) {
          shown = now;
          progress.show(fmt::format("figures: paving again near the {}, {} of {} boxes, {:.1f} s",
                                    dim == 2 ? "square" : "cube", d, again.size(),
                                    std::chrono::duration<double>(now - t0).count()));
        }
      }
    });
  });
  progress.clear();
  // Joined in the boxes' order, so the figure does not depend on the
  // thread count (unless a limit stopped some parts).
  std::size_t inner = 0, boundary = 0, outer = 0, left = 0;
  Termination stopped = Termination::Converged;
  for (const PaveResult& p : parts) {
    if (p.termination != Termination::Converged && p.termination != Termination::Empty) {
      stopped = p.termination;
      left += p.unfinished.size();
    }
    r.inner.insert(r.inner.end(), p.inner.begin(), p.inner.end());
    r.outer.insert(r.outer.end(), p.outer.begin(), p.outer.end());
    // A box left unfinished by a limit is undecided, drawn as boundary.
    kept.insert(kept.end(), p.boundary.begin(), p.boundary.end());
    kept.insert(kept.end(), p.unfinished.begin(), p.unfinished.end());
    r.inner_volume = r.inner_volume + p.inner_volume;
    r.verifications += p.verifications;
    inner += p.inner.size(), boundary += p.boundary.size() + p.unfinished.size(), outer += p.outer.size();
  }
  r.boundary = std::move(kept);
  Interval volume(0.0);
  for (const Box& x : r.boundary) volume = volume + measure_enclosure(x, dim);
  r.boundary_volume = volume;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print(ctx.report,
             "  figures: the {} boundary boxes near the {} paved again at accuracy {}: {} inner, {} boundary, {} outer "
             "boxes ({:.3g} s)\n",
             again.size(), dim == 2 ? "square" : "cube", fine, inner, boundary, outer, seconds);
  if (stopped != Termination::Converged) {
    fmt::print(ctx.report, "  figures: that refinement stopped ({}): {} boxes near the {} are left unfinished, drawn as boundary boxes\n",
               to_string(stopped), left, dim == 2 ? "square" : "cube");
  }
  return stopped;
}

PaveResult figure_paving(const TaskContext& ctx) {
  const Scenario& s = ctx.scenario;
  PaveOptions options = figure_pave_options(ctx, task_region(s), ctx.flags.figure_accuracy);
  ProgressLine progress(ctx.show_progress, ctx.progress_sink);
  if (ctx.show_progress) {
    options.progress = [&progress](const PaveProgress& p) {
      progress.show(fmt::format("figures: paving, {:.1f} s, {} boxes done, {} pending", p.seconds,
                                p.boxes_done, p.boxes_pending));
    };
  }
  PaveResult r = pave(*s.model, solver_criteria(s), options);
  progress.clear();
  fmt::print(ctx.report, "  figures: paved at accuracy {} ({} inner, {} boundary, {} outer boxes, {:.3g} s)\n",
             options.accuracy, r.inner.size(), r.boundary.size(), r.outer.size(), r.seconds);
  if (!r.unfinished.empty()) {
    fmt::print(ctx.report, "  figures: the paving stopped ({}): its {} unfinished boxes are drawn as boundary boxes\n",
               to_string(r.termination), r.unfinished.size());
    r.boundary.insert(r.boundary.end(), r.unfinished.begin(), r.unfinished.end());
    r.unfinished.clear();
  }
  return r;
}

}  // namespace

std::optional<FigurePavingEnd> draw_figures(const TaskContext& ctx, const PaveResult* paving,
                                            const std::optional<CubeFigure>& cube) {
  if (ctx.figures == nullptr || !ctx.figures->any()) return std::nullopt;
  const Scenario& s = ctx.scenario;
  std::optional<PaveResult> own;
  std::optional<double> refined;  // the accuracy near the cube, when finer
  if (paving == nullptr) {
    own = figure_paving(ctx);
    // Refined only when the whole region was paved (a limit that stopped
    // it has left no time), the finer accuracy then said in the subtitle.
    if (cube && (own->termination == Termination::Converged || own->termination == Termination::Empty)) {
      if (const auto t = refine_near_cube(ctx, *own, *cube, ctx.flags.figure_accuracy)) {
        refined = ctx.flags.figure_accuracy / kRefineBy;
        if (*t != Termination::Converged) own->termination = *t;
      }
    }
    paving = &*own;
  }
  figures::FigureInfo info = figures::figure_info(s);
  const bool planar = s.dimension == 2;
  // A pave task's own paving was made at task.accuracy; one made here for
  // the figures at --figure-accuracy.
  const std::string accuracy = own || !s.task.accuracy ? fmt::format("{:.4g}", ctx.flags.figure_accuracy)
                                                      : s.task.accuracy->literal;
  // Lengths in the scenario's unit (none for normalized ones), the inner
  // volume (an area for a planar machine) in its power, rounded down.
  const std::string unit = length_unit(s);
  const std::string power = unit.empty() ? "" : unit + (planar ? "\u00b2" : "\u00b3");
  const std::string near = refined ? fmt::format(" ({:.4g}{} near the {})", *refined, unit, planar ? "square" : "cube") : "";
  std::string sub = fmt::format("paving \u03b5 = {}{}{}: {} inner, {} boundary, {} outer boxes; inner {} {}{}", accuracy,
                                unit, near, paving->inner.size(), paving->boundary.size(), paving->outer.size(),
                                planar ? "area" : "volume", down_digits4(paving->inner_volume.inf()), power);
  if (cube) {
    // On a line of its own: the first would not fit beside the legend.
    sub += fmt::format("\ncertified {} edge {}{}", planar ? "square" : "cube", down4(cube->edge), unit);
    if (cube->edge_upper) sub += fmt::format(" (none larger than {}{})", up4(*cube->edge_upper), unit);
    sub += " at (" + coord4(cube->center[0]) + ", " + coord4(cube->center[1]) +
           (planar ? ")" : ", " + coord4(cube->center[2]) + ")");
  }
  const bool chosen = std::any_of(ctx.flags.section.begin(), ctx.flags.section.end(),
                                  [](const std::optional<double>& t) { return t.has_value(); });
  if (cube && cube->binding) sub.append("\n").append(binding_line(*cube, s.dimension, chosen));
  info.subtitle = sub;
  info.unit = length_unit(s).empty() ? std::string() : length_unit(s).substr(1);
  const std::optional<CubeFigure> reference = reference_cube(s);

  if (ctx.figures->wants(FigureFormat::Svg)) {
    // Each boundary box drawn is judged again criterion by criterion, to
    // colour it by the ones that leave it undecided.
    const CriterionVerifier criteria(*s.model, solver_criteria(s));
    figures::PavingSvgOptions options;
    options.view = ctx.flags.whole_region ? figures::View::Region : figures::View::Workspace;
    options.undecided_by = [&criteria](const Box& box) {
      std::vector<std::string> names;
      for (const CriterionVerdict& v : criteria(box)) {
        if (v.verdict != Verdict::Inside) names.emplace_back(v.name);
      }
      return names;
    };
    if (planar) {
      ctx.figures->set(FigureFormat::Svg, figures::paving_svg(*paving, info, cube, reference, options));
    } else {
      // Through the cube, else through the paper's cube, else the region's centre.
      const Point center = cube ? cube->center : reference ? reference->center : mid(task_region(s));
      options.section_at = ctx.flags.section;
      ctx.figures->set(FigureFormat::Svg, figures::sections_svg(*paving, info, center, cube, reference, options));
    }
  }
  const std::string title = info.title + (planar ? " (squares extruded to z in [0, h])" : "");
  // The 3D files go to their temporary files as they are made.
  using figures::Emit;
  if (ctx.figures->wants(FigureFormat::Vtk)) {
    using VtkFile = figures::FigureFiles::VtkFile;
    const VtkFile kind = ctx.figures->vtk_file();
    ctx.figures->stream(FigureFormat::Vtk, [&](const Emit& emit) {
      if (kind == VtkFile::Grid) {
        const figures::BoxMargins margins = figures::box_margins(*s.model, solver_criteria(s), *paving);
        figures::write_paving_vtu(emit, *paving, cube, title, 0.0, &margins);
      } else if (kind == VtkFile::Surfaces) {
        figures::write_paving_vtp(emit, *paving, cube, title);
      } else {
        figures::write_paving_vtk(emit, *paving, cube, title);
      }
    });
  }
  if (ctx.figures->wants(FigureFormat::Obj)) {
    ctx.figures->stream(FigureFormat::Obj, [&](const Emit& emit) {
      if (ctx.figures->ply()) {
        figures::write_paving_ply(emit, *paving, cube, title);
      } else {
        figures::write_paving_obj(emit, *paving, cube, title);
      }
    });
  }
  if (own) return FigurePavingEnd{own->termination, refined};
  return std::nullopt;
}

void draw_sweep_figure(const TaskContext& ctx, const std::vector<figures::SweepPointFigure>& points,
                       const std::string& xlabel) {
  if (ctx.figures == nullptr || !ctx.figures->wants(FigureFormat::Svg)) return;
  const Scenario& s = ctx.scenario;
  const std::string title = s.model->name() + ": largest dextrous " +
                            (s.dimension == 2 ? "square" : "cube") + ", \u03c8 \u2208 [" +
                            s.criteria.psi_min.literal + ", " + s.criteria.psi_max.literal + "]";
  const std::string unit = length_unit(s);
  const std::string ylabel = std::string(s.dimension == 2 ? "square" : "cube") + " edge" +
                             (unit.empty() ? " (normalized)" : " [" + unit.substr(1) + "]");
  ctx.figures->set(FigureFormat::Svg, figures::sweep_svg(points, title, xlabel, ylabel));
}

}  // namespace dexcube::scenarios
