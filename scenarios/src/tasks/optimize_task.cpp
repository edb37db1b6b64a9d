// dexcube solve, task.kind = "optimize": the value of one design parameter
// that maximises the certified cube, with a certified bracket on it and on
// the optimal edge (solver/optimize_design.hpp, docs/method.md §8). This
// answers the paper's question of §4.4 (how large should R' = R + lambda
// be?) over the whole interval instead of at five points.
#include <fmt/core.h>

#include <cmath>
#include <string>

#include "dexcube/optimize_design.hpp"
#include "dexcube/scenarios/output.hpp"
#include "dexcube/scenarios/parameters.hpp"
#include "certificate.hpp"
#include "corner_machines.hpp"
#include "solve_parts.hpp"
#include "task.hpp"

namespace dexcube::scenarios {
namespace {

// What the summary and the JSON call the parameter: lambda = value - base
// for offsets (enclosed outward from the piece's ends), the value itself
// otherwise.
struct Axis {
  const OptimizeParams& o;
  Interval base;  // the scenario's value, subtracted for offsets

  // Within the interval asked for: the pieces' ends are enclosed outward,
  // and no parameter outside the interval was ever in question.
  Interval shown(const Interval& piece) const {
    const Interval given(o.given[0].value.inf(), o.given[1].value.sup());
    if (!o.offsets) return intersect(piece, given);
    return is_thin(piece) ? piece - base : intersect(piece - base, given);
  }
  std::string name() const { return o.offsets ? "λ" : o.parameter; }
  std::string text(const Interval& piece) const {
    const Interval x = shown(piece);
    if (is_thin(piece)) return fmt::format("{} = {:.6g}", name(), mid(x));
    return fmt::format("{} in [{:.6g}, {:.6g}]", name(), x.inf(), x.sup());
  }
  nlohmann::json json(const Interval& piece) const {
    nlohmann::json out = {{"parameter", to_json(piece)}};
    if (o.offsets) out["offset"] = to_json(shown(piece));
    return out;
  }
};

Real base_of(const Scenario& s, const std::string& parameter) { return find_parameter(s, parameter)->value; }

}  // namespace

nlohmann::json run_optimize(const TaskContext& ctx) {
  const Scenario& s = ctx.scenario;
  if (ctx.flags.sampling) {
    throw ScenarioError(s.file, "task.kind", "optimize runs the certified solver only; drop --method sampling");
  }
  if (!s.optimize) throw ScenarioError(s.file, "optimize", "missing; task kind \"optimize\" needs an [optimize] table");
  const auto tolerances = toleranced_parameters(s);
  if (ctx.flags.certificate && !tolerances.empty()) {
    throw ScenarioError(s.file, "--certificate",
                        "an optimize run with tolerances (" + tolerances.front().first + " = " +
                            tolerances.front().second.literal +
                            ") has no certificate yet: its values' robust cubes and its pieces' bounds on the "
                            "corner machines are not what dexcube-check replays (one family per piece); run it "
                            "without --certificate");
  }
  const std::vector<Scenario> corners = tolerances.empty() ? std::vector<Scenario>{} : corner_machines(s);
  const OptimizeParams& o = *s.optimize;
  const Axis axis{o, base_of(s, o.parameter).value};
  // Every end enclosed outward: the pieces cover the exact interval.
  const Interval range(o.range[0].value.inf(), o.range[1].value.sup());

  OptimizeDesignOptions options;
  options.search.accuracy = s.task.accuracy->value.inf();
  if (!s.task.region.empty()) options.search.region = task_region(s);
  options.search.threads = s.task.threads;
  options.search.time_limit = s.task.time_limit;
  options.search.local = ctx.flags.local;
  if (s.task.max_boxes) options.search.max_boxes = *s.task.max_boxes;
  options.search.stop = &interrupt_flag();
  options.search.record_evidence = ctx.certificate != nullptr;
  if (o.min_width) options.min_width = o.min_width->value.inf();
  if (o.max_pieces) options.max_pieces = *o.max_pieces;

  const DesignFamily family = [&s, &o](const Interval& piece) { return model_with(s, o.parameter, piece); };
  if (!tolerances.empty()) {
    // Each value's lower bound is its robust cube; the pieces' families
    // keep the tolerances' intervals, so their bounds hold for every machine.
    TaskContext quiet = ctx;
    quiet.show_progress = false;
    options.point_search = [quiet, &s, &o](const Interval& value, const LargestCubeOptions& search) {
      return robust_as_cube(solve_robust(quiet, scenario_with(s, o.parameter, value), "", &search).result);
    };
    // Up to four corners, else the two with every tolerance at the same end.
    std::vector<std::size_t> picked;
    for (std::size_t i = 0; i < corners.size(); ++i) picked.push_back(i);
    if (corners.size() > 4) picked = {0, corners.size() - 1};
    for (const std::size_t i : picked) {
      const Scenario* corner = &corners[i];
      options.upper_families.push_back(
          [corner, &o](const Interval& piece) { return model_with(*corner, o.parameter, piece); });
    }
  }

  const std::string shape = s.dimension == 2 ? "square" : "cube";
  const std::string range_text =
      o.offsets ? fmt::format("{} = {} + λ, λ in [{}, {}]", o.parameter, base_of(s, o.parameter).literal,
                              o.given[0].literal, o.given[1].literal)
                : fmt::format("{} in [{}, {}]", o.parameter, o.given[0].literal, o.given[1].literal);
  const std::string robust_text = tolerance_list(tolerances);  // "" without tolerances
  fmt::print(ctx.report, "dexcube optimize: largest {} of {}{} over {}, {}, accuracy {}\n", shape, machine_text(s),
             robust_text.empty() ? "" : " for every machine within tolerance (" + robust_text + ")", range_text,
             psi_range_text(s, {}), s.task.accuracy->literal);
  const std::string within = tolerances.empty() ? "" : " and every machine within tolerance";
  const OptimizeDesignResult r = optimize_design(family, range, solver_criteria(s), options);
  const bool found = r.center.has_value();
  const std::string unit = length_unit(s);

  fmt::print(ctx.report, "  optimum: {} (the hull of the {} pieces left: every maximiser lies in it)\n",
             axis.text(r.bracket), r.pieces.size());
  if (found) {
    std::string center;
    for (int k = 0; k < r.dimension; ++k) center += (k ? ", " : "") + fixed((*r.center)[static_cast<std::size_t>(k)], 6);
    fmt::print(ctx.report, "  certified {}: edge {}{} at centre ({}) for the machine with {}{}\n", shape,
               fixed_down(r.edge, 6), unit, center, axis.text(r.edge_piece), within);
    fmt::print(ctx.report, "  certified for every machine with {}{}: edge {}{} at the same centre\n",
               axis.text(r.bracket), within, fixed_down(r.bracket_edge, 6), unit);
  } else {
    fmt::print(ctx.report, "  no {} certified\n", shape);
  }
  fmt::print(ctx.report, "  proven: no {} in the interval has a {} with an edge above {}{} (gap {:.2g}, accuracy {})\n",
             axis.name(), shape, fixed_up(r.edge_upper, 6), unit, r.edge_upper - r.edge, s.task.accuracy->literal);
  fmt::print(ctx.report, "  {}: {} pieces searched, {} discarded, {} verifications, {:.3g} s\n",
             to_string(r.termination), r.stats.pieces, r.stats.discarded, r.stats.verifications, r.stats.seconds);

  nlohmann::json out = result_header(s, "optimize");
  out["parameter"] = o.parameter;
  out["form"] = o.offsets ? "offsets" : "values";
  out["range"] = axis.json(range);
  out["range_literals"] = {o.given[0].literal, o.given[1].literal};
  out["bracket"] = axis.json(r.bracket);
  out["edge"] = r.edge;
  out["edge_upper"] = bound_json(r.edge_upper);
  out["gap"] = bound_json(r.edge_upper - r.edge);
  out["edge_piece"] = axis.json(r.edge_piece);
  out["bracket_edge"] = r.bracket_edge;
  out["center"] = point_json(r.center, r.dimension);
  out["termination"] = to_string(r.termination);
  nlohmann::json pieces = nlohmann::json::array();
  for (const DesignPiece& p : r.pieces) {
    nlohmann::json j = axis.json(p.parameter);
    j["point_edge"] = p.point_edge;
    j["upper"] = bound_json(p.upper);
    pieces.push_back(std::move(j));
  }
  out["pieces"] = pieces;
  add_robust_fields(out, s);
  if (ctx.certificate != nullptr) *ctx.certificate = optimize_certificate(s, r);
  out["stats"] = {{"seconds", r.stats.seconds},
                  {"pieces", r.stats.pieces},
                  {"discarded", r.stats.discarded},
                  {"verifications", r.stats.verifications}};
  return out;
}

}  // namespace dexcube::scenarios
