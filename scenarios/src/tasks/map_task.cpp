// A design map: the largest certified cube at every design of a grid of
// two or more parameters ([[sweep.axes]]), each point exactly the solve
// with the corresponding --set's, solved across cores (and MPI processes)
// by sweep_points_run.cpp; the table, CSV, JSON and, for two parameters,
// a heat map.
#include "map_task.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "../figures/figure_files.hpp"
#include "../figures/figures.hpp"
#include "../literal.hpp"
#include "dexcube/scenarios/output.hpp"
#include "dexcube/scenarios/parameters.hpp"
#include "certificate.hpp"
#include "solve_parts.hpp"
#include "sweep_csv.hpp"
#include "sweep_points_run.hpp"

namespace dexcube::scenarios {
namespace {

// The grid position of point n, the last axis fastest (as sweep_points()).
std::vector<std::size_t> grid_index(const SweepParams& sweep, std::size_t n) {
  std::vector<std::size_t> at(sweep.axes.size());
  for (std::size_t k = sweep.axes.size(); k-- > 0;) {
    at[k] = n % sweep.axes[k].values.size();
    n /= sweep.axes[k].values.size();
  }
  return at;
}

// How an axis is drawn: the paper's symbol and the values plotted. The
// UraneSX's base radius is drawn as R - r (paper §4.4 asks how large R - r
// should be) when r is not swept too; the plotted values are doubles near
// the exact differences, for the picture only.
struct AxisView {
  std::string label;
  std::vector<double> plotted;
};

AxisView axis_view(const Scenario& s, const SweepParams& sweep, std::size_t k) {
  const SweepAxis& axis = sweep.axes[k];
  const MechanismParams& m = s.mechanism;
  AxisView v;
  const bool r_swept = std::any_of(sweep.axes.begin(), sweep.axes.end(),
                                   [](const SweepAxis& a) { return a.parameter == "mechanism.platform_radius"; });
  const bool r_minus = axis.parameter == "mechanism.base_radius" && m.platform_radius && !r_swept;
  for (const Real& x : axis.values) {
    if (r_minus) {
      Real difference;
      difference.literal = difference.nominal = add_literals(x.nominal, negate_literal(m.platform_radius->nominal));
      difference.value = Interval::enclose(difference.literal);
      v.plotted.push_back(nearest_double(difference));
    } else {
      v.plotted.push_back(nearest_double(x));
    }
  }
  const std::optional<Parameter> p = find_parameter(s, axis.parameter);
  if (r_minus) {
    v.label = "R \u2212 r (r = " + m.platform_radius->nominal + ")";
  } else {
    v.label = p ? p->symbol : axis.parameter;
  }
  const std::string unit = p && p->quantity == Quantity::Length ? length_unit(s) : "";
  if (!unit.empty()) v.label += " [" + unit.substr(1) + "]";
  return v;
}

std::string indexed_key(const std::string& key, std::size_t i) { return key + "[" + std::to_string(i) + "]"; }

bool limited(Termination t) {
  return t == Termination::TimeLimit || t == Termination::BoxLimit || t == Termination::Interrupted;
}

nlohmann::json sweep_parameters(const SweepParams& sweep) {
  nlohmann::json out = nlohmann::json::array();
  for (const SweepAxis& a : sweep.axes) out.push_back(a.parameter);
  return out;
}

}  // namespace

nlohmann::json run_map(const TaskContext& ctx) {
  const Scenario& s = ctx.scenario;
  const SweepParams& sweep = *s.sweep;
  const std::size_t dims = sweep.axes.size();
  const bool heat_map = ctx.figures != nullptr && ctx.figures->wants(figures::FigureFormat::Svg);
  // Refused before the run, not after a long map.
  if (heat_map && dims != 2) {
    throw ScenarioError(s.file, "--svg", fmt::format("a heat map shows a map of two parameters; this one has {}", dims));
  }
  std::vector<AxisView> views;
  if (heat_map) {
    for (std::size_t k = 0; k < dims; ++k) {
      views.push_back(axis_view(s, sweep, k));
      const std::vector<double>& v = views.back().plotted;
      if (!std::is_sorted(v.begin(), v.end()) || std::adjacent_find(v.begin(), v.end()) != v.end()) {
        throw ScenarioError(s.file, indexed_key("sweep.axes", k),
                            "a heat map draws each axis's values in increasing order; sort them");
      }
    }
  }
  const std::vector<Scenario> points = sweep_points(s);
  refuse_certificate_of_tolerances(ctx, points);
  std::string over;
  for (const SweepAxis& a : sweep.axes) {
    over += fmt::format("{}{} ({} {})", over.empty() ? "" : " \u00d7 ", a.parameter, a.values.size(),
                        a.offsets ? "offsets" : "values");
  }
  std::vector<std::string> varied;
  for (const SweepAxis& a : sweep.axes) varied.push_back(a.parameter);
  fmt::print(ctx.report, "dexcube sweep: {} over {} = {} points, {}, accuracy {}{}\n", machine_text(s), over,
             points.size(), psi_range_text(s, varied), s.task.accuracy ? s.task.accuracy->literal : "?",
             robust_points_text(points));
  std::vector<std::size_t> widths;
  std::string header = " ";
  for (const SweepAxis& a : sweep.axes) {
    widths.push_back(std::max<std::size_t>(10, short_key(a.parameter).size()));
    header += fmt::format(" {:>{}}", short_key(a.parameter), widths.back());
  }
  fmt::print(ctx.report, "{}  {:>24}  {:>9}  {:>10}  {:>8}  {}\n", header, "center", "edge", "edge_upper",
             "time (s)", "termination");

  std::vector<CsvAxis> csv_axes;
  for (const SweepAxis& a : sweep.axes) csv_axes.push_back({a.parameter, a.offsets});
  SweepCsv csv(std::move(csv_axes));
  nlohmann::json rows = nlohmann::json::array();
  std::size_t not_converged = 0;
  std::vector<std::string> not_applicable;
  const auto add_row = [&](std::size_t n, const LargestCubeResult& r) {
    const Scenario& p = points[n];
    const std::vector<std::size_t> at = grid_index(sweep, n);
    nlohmann::json row = cube_json(p, finish_solve(p, r), ctx.flags.local);
    add_robust_fields(row, p);
    nlohmann::json index = nlohmann::json::array(), values = nlohmann::json::array(),
                   literals = nlohmann::json::array(), given = nlohmann::json::array();
    std::string line = " ";
    std::vector<const Real*> csv_values, csv_given;
    for (std::size_t k = 0; k < dims; ++k) {
      const SweepAxis& a = sweep.axes[k];
      index.push_back(at[k]);
      values.push_back(nearest_double(a.values[at[k]]));
      literals.push_back(a.values[at[k]].literal);
      given.push_back(a.given[at[k]].literal);
      line += fmt::format(" {:>{}}", a.values[at[k]].literal, widths[k]);
      csv_values.push_back(&a.values[at[k]]);
      csv_given.push_back(&a.given[at[k]]);
    }
    row["index"] = index;
    row["parameters"] = sweep_parameters(sweep);
    row["values"] = values;
    row["value_literals"] = literals;
    row["given_literals"] = given;
    const std::optional<double> paper = add_paper_edge(row, p, n < sweep.paper.size(), not_applicable);
    const std::optional<Point>& c = r.center;
    fmt::print(ctx.report, "{}  {:>24}  {:>9}  {:>10}  {:>8.3g}  {}\n", line,
               point_text(c, r.dimension), fixed_down(r.edge, 6),
               fixed_up(r.edge_upper, 6), r.stats.seconds, to_string(r.termination));
    if (limited(r.termination)) ++not_converged;
    csv.add_row(csv_values, csv_given, r, paper);
    rows.push_back(std::move(row));
  };
  const SweepRun run = run_sweep_points(ctx, points, add_row);
  if (ctx.certificate != nullptr) *ctx.certificate = sweep_certificate(s, points, run.results);
  fmt::print(ctx.report, "  {} process{}, {} point{} at a time in each, {} thread{} per point, {:.3g} s\n",
             run.processes, run.processes == 1 ? "" : "es", run.parallel, run.parallel == 1 ? "" : "s",
             run.threads_per_point, run.threads_per_point == 1 ? "" : "s", run.seconds);
  if (interrupt_flag().load()) {
    fmt::print(ctx.report, "  interrupted: {} of {} points run\n", run.results.size(), points.size());
  }

  // The best design of the grid: the largest certified edge (the first in
  // grid order on a tie). It is the grid's optimum, proven, when no other
  // design's proven bound exceeds its edge.
  std::optional<std::size_t> best;
  double max_upper = 0.0;
  for (std::size_t n = 0; n < run.results.size(); ++n) {
    const LargestCubeResult& r = run.results[n];
    max_upper = std::max(max_upper, r.edge_upper);
    if (r.center && (!best || r.edge > run.results[*best].edge)) best = n;
  }
  nlohmann::json out = result_header(s, "sweep");
  out["parameters"] = sweep_parameters(sweep);
  nlohmann::json shape = nlohmann::json::array();
  for (const SweepAxis& a : sweep.axes) shape.push_back(a.values.size());
  out["shape"] = shape;
  out["rows"] = rows;
  out["max_edge_upper"] = bound_json(max_upper);
  std::string best_label;
  if (best) {
    const LargestCubeResult& b = run.results[*best];
    bool decided = true;
    for (std::size_t n = 0; n < run.results.size(); ++n) {
      // Not `edge_upper > b.edge`: a bound that is not a number decides nothing.
      if (n != *best && !(run.results[n].edge_upper <= b.edge)) decided = false;
    }
    decided = decided && run.results.size() == points.size();
    std::string where;
    for (std::size_t k = 0; k < dims; ++k) {
      where += fmt::format("{}{} = {}", k ? ", " : "", sweep.axes[k].parameter,
                           rows[*best]["value_literals"][k].get<std::string>());
    }
    fmt::print(ctx.report, "  best design: {} with edge {}{} (certified); no design {} has a {} above "
               "{} (proven){}\n",
               where, fixed_down(b.edge, 6), length_unit(s), run.results.size() == points.size() ? "of the grid" : "run",
               s.dimension == 2 ? "square" : "cube", fixed_up(max_upper, 6),
               decided ? "; this design is the grid's optimum (proven: no other design's bound exceeds its edge)"
                       : "");
    out["best"] = {{"point", *best},
                   {"index", rows[*best]["index"]},
                   {"value_literals", rows[*best]["value_literals"]},
                   {"center", point_json(*b.center, b.dimension)},
                   {"edge", b.edge},
                   {"edge_upper", bound_json(b.edge_upper)},
                   {"proven_optimum", decided}};
    if (dims == 2 && views.size() == 2) {
      // In the figure's symbols and plotted values (R - r rather than R).
      const std::vector<std::size_t> at = grid_index(sweep, *best);
      const auto symbol = [](const std::string& label) { return label.substr(0, label.find(" (")); };
      best_label = fmt::format("ringed: the best design, edge {} at {} = {:.4g}, {} = {:.4g}{}", fixed_down(b.edge, 4),
                               symbol(views[0].label), views[0].plotted[at[0]], symbol(views[1].label),
                               views[1].plotted[at[1]], decided ? " (the grid's optimum, proven)" : "");
    }
  } else {
    fmt::print(ctx.report, "  no design of the grid has a certified {}\n", s.dimension == 2 ? "square" : "cube");
    out["best"] = nullptr;
  }
  if (!not_applicable.empty()) {
    std::string why;
    for (const std::string& d : not_applicable) why += (why.empty() ? "" : "; ") + d;
    fmt::print(ctx.report, "  paper: not applicable ({})\n", why);
  }
  if (not_converged > 0) {
    fmt::print(ctx.report, "  {} of {} points did not converge (stopped by task.time_limit, task.max_boxes or an "
               "interrupt): their [edge, edge_upper] are valid but wider than the accuracy\n",
               not_converged, rows.size());
  } else {
    fmt::print(ctx.report, "  every point converged or is empty\n");
  }
  out["not_converged"] = not_converged;
  out["termination"] = sweep_termination(run, points.size());
  out["stats"] = sweep_stats_json(run, points.size());
  if (ctx.csv != nullptr) *ctx.csv = csv.text();

  if (heat_map) {
    figures::MapFigure fig;
    const AxisView& x = views[0];
    const AxisView& y = views[1];
    fig.xs = x.plotted;
    fig.ys = y.plotted;
    fig.xlabel = x.label;
    fig.ylabel = y.label;
    fig.value_label = std::string("certified edge") + (length_unit(s).empty() ? "" : " [" + length_unit(s).substr(1) + "]");
    fig.title = s.model->name() + ": largest dextrous " + (s.dimension == 2 ? "square" : "cube") + ", \u03c8 \u2208 [" +
                s.criteria.psi_min.literal + ", " + s.criteria.psi_max.literal + "]";
    fig.edge.assign(points.size(), std::nullopt);
    fig.edge_upper.assign(points.size(), 0.0);
    fig.converged.assign(points.size(), true);
    for (std::size_t n = 0; n < run.results.size(); ++n) {
      fig.edge[n] = run.results[n].edge;
      fig.edge_upper[n] = run.results[n].edge_upper;
      fig.converged[n] = !limited(run.results[n].termination);
    }
    fig.best = best;
    fig.best_label = best_label;
    ctx.figures->set(figures::FigureFormat::Svg, figures::map_svg(fig));
  }
  return out;
}

}  // namespace dexcube::scenarios
