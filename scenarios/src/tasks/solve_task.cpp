// dexcube solve: the largest cube (square for a planar machine) in the
// dextrous workspace with certified bounds (paper §4.3-4.4), its sampling
// baseline, and sweeps over one parameter (Table 1); sweeps over several
// (design maps) are map_task.cpp's, and both solve their points through
// sweep_points_run.cpp.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "dexcube/largest_cube.hpp"
#include "dexcube/robust_cube.hpp"
#include "dexcube/sampling.hpp"
#include "dexcube/scenarios/output.hpp"
#include "dexcube/scenarios/parameters.hpp"
#include "certificate.hpp"
#include "corner_machines.hpp"
#include "exact_step.hpp"
#include "figures_task.hpp"
#include "map_task.hpp"
#include "progress.hpp"
#include "solve_parts.hpp"
#include "sweep_csv.hpp"
#include "sweep_points_run.hpp"
#include "task.hpp"

namespace dexcube::scenarios {

// Shared with the design maps (solve_parts.hpp).
nlohmann::json point_json(const Point& p, int dim) {
  nlohmann::json out = nlohmann::json::array();
  // + 0.0: a centre coordinate -0.0 is written 0.
  for (int k = 0; k < dim; ++k) out.push_back(p[static_cast<std::size_t>(k)] + 0.0);
  return out;
}

nlohmann::json point_json(const std::optional<Point>& p, int dim) {
  return p ? point_json(*p, dim) : nlohmann::json(nullptr);
}

std::string point_text(const Point& p, int dim) {
  std::string out = "(";
  for (int k = 0; k < dim; ++k) out += (k ? ", " : "") + fixed(p[static_cast<std::size_t>(k)], 6);
  return out + ")";
}

std::string point_text(const std::optional<Point>& p, int dim) { return p ? point_text(*p, dim) : "-"; }

std::string short_key(const std::string& parameter) {
  const std::string prefix = "mechanism.";
  return parameter.rfind(prefix, 0) == 0 ? parameter.substr(prefix.size()) : parameter;
}

double accuracy_of(const Scenario& s) {
  if (!s.task.accuracy) {
    throw ScenarioError(s.file, "task.accuracy", "missing; the largest cube needs an accuracy > 0");
  }
  // The lower end: the run stops no later than the literal asks.
  return s.task.accuracy->value.inf();
}

LargestCubeOptions search_options(const TaskContext& ctx, const Scenario& s) {
  LargestCubeOptions options;
  options.accuracy = accuracy_of(s);
  options.region = task_region(s);
  options.threads = s.task.threads;
  options.time_limit = s.task.time_limit;
  options.local = ctx.flags.local;
  options.record_evidence = ctx.flags.certificate;
  if (s.task.max_boxes) options.max_boxes = *s.task.max_boxes;
  options.stop = &interrupt_flag();
  return options;
}

LargestCubeResult solve_certified(const TaskContext& ctx, const Scenario& s, const std::string& label) {
  if (!toleranced_parameters(s).empty()) return robust_as_cube(solve_robust(ctx, s, label).result);
  LargestCubeOptions options = search_options(ctx, s);
  ProgressLine progress(ctx.show_progress, ctx.progress_sink);
  if (ctx.show_progress) {
    options.progress = [&progress, &label](const CubeProgress& p) {
      progress.show(fmt::format("{}{:.1f} s, {} centre boxes, {} open, edge in [{}, {}]", label, p.seconds,
                                p.boxes, p.open_boxes, fixed_down(p.edge, 6), fixed_up(p.edge_upper, 6)));
    };
  }
  LargestCubeResult r = largest_cube(*s.model, solver_criteria(s), options);
  progress.clear();
  return r;
}

RobustSolve solve_robust(const TaskContext& ctx, const Scenario& s, const std::string& label,
                         const LargestCubeOptions* search) {
  RobustSolve out{nominal_scenario(s), corner_machines(s), {}};
  const Scenario& nominal = out.nominal;
  const std::vector<Scenario>& corners = out.corners;
  RobustCubeOptions options;
  options.search = search != nullptr ? *search : search_options(ctx, s);
  for (const Scenario& c : corners) options.members.push_back(c.model.get());
  // Without task.region each search takes its own machine's workspace
  // bounds, so the nominal search is exactly the solve without tolerances.
  if (s.task.region.empty()) options.search.region.reset();
  ProgressLine progress(ctx.show_progress, ctx.progress_sink);
  if (ctx.show_progress) {
    options.progress = [&progress, &label](RobustPhase phase, const CubeProgress& p) {
      progress.show(fmt::format("{}({}) {:.1f} s, {} centre boxes, {} open, edge in [{}, {}]", label,
                                to_string(phase), p.seconds, p.boxes, p.open_boxes, fixed_down(p.edge, 6),
                                fixed_up(p.edge_upper, 6)));
    };
  }
  out.result = robust_largest_cube(*s.model, *nominal.model, solver_criteria(s), options);
  progress.clear();
  return out;
}

std::string tolerance_list(const std::vector<std::pair<std::string, Real>>& params) {
  std::string out;
  for (const auto& [key, x] : params) out += (out.empty() ? "" : ", ") + key + " = " + x.literal;
  return out;
}

void add_robust_fields(nlohmann::json& out, const Scenario& s) {
  const auto params = toleranced_parameters(s);
  if (params.empty()) return;
  nlohmann::json tolerances = nlohmann::json::array();
  for (const auto& [key, x] : params) tolerances.push_back({{"key", key}, {"literal", x.literal}});
  out["robust"] = true;
  out["tolerances"] = std::move(tolerances);
}

LargestCubeResult robust_as_cube(const RobustCubeResult& rr) {
  LargestCubeResult out = rr.robust;
  out.edge_upper = rr.edge_upper;
  const Termination t = rr.robust.termination;
  out.termination = t == Termination::TimeLimit || t == Termination::Interrupted ? t : rr.nominal.termination;
  return out;
}

namespace {

// v, beyond `limit` (below it when `below`), to 6 decimals: to nearest,
// unless that would print the limit itself or a value within it
// (-0.350000 for -0.35000022 below -0.35); then rounded away from the
// range, so the printed comparison holds.
std::string beyond(double v, double limit, bool below) {
  const std::string near = fixed(v, 6);
  const double shown = std::strtod(near.c_str(), nullptr);
  if (below ? shown < limit : shown > limit) return near;
  return below ? fixed_down(v, 6) : fixed_up(v, 6);
}

// Which joint limit w violates most, in the units of the margins
// (point_margins: joints() coordinates, passive cosines).
void classify_limit(const Scenario& s, const Point& w, Binding& b) {
  const LimitsParams& limits = *s.limits;
  int worst = 0;
  double most = 0.0;
  bool passive = false;
  if (limits.joint_bounds) {
    const Vec3<double> q = s.model->joints(w);
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& row = (*limits.joint_bounds)[i];
      const double over = std::max(mid(row[0]) - q[i], q[i] - mid(row[1]));
      if (over > most) {
        most = over;
        worst = static_cast<int>(i);
      }
    }
  }
  if (limits.passive_cos) {
    const Vec3<double> c = s.model->passive_cosines(w);
    for (std::size_t i = 0; i < 3; ++i) {
      const double over = mid(*limits.passive_cos) - c[i];
      if (over > most) {
        most = over;
        worst = static_cast<int>(i);
        passive = true;
      }
    }
  }
  const auto k = static_cast<std::size_t>(worst);
  const bool deg = limits.angle_units == "deg";
  const double per_radian = deg ? 180.0 / M_PI : 1.0;
  const char* unit = deg ? "°" : " rad";
  if (passive || !limits.joint_bounds) {
    b.constraint = "passive_limit";
    b.text = fmt::format("leg {}'s passive joint angle {}{} above its limit {}{}", worst + 1,
                         beyond(per_radian * std::acos(std::clamp(s.model->passive_cosines(w)[k], -1.0, 1.0)),
                                nearest_double(*limits.passive), false),
                         unit, limits.passive->literal, unit);
  } else if (limits.theta) {
    // theta = 2 atan t (models/delta.hpp), in double precision for the text
    const auto& row = (*limits.theta)[k];
    b.constraint = "theta_limit";
    const double theta = per_radian * 2.0 * std::atan(s.model->joints(w)[k]);
    const bool below = theta < nearest_double(row[0]);
    b.text = fmt::format("θ{} = {}{} outside its limits [{}, {}]", worst + 1,
                         beyond(theta, nearest_double(below ? row[0] : row[1]), below), unit, row[0].literal,
                         row[1].literal);
  } else {
    const auto& row = (*limits.rho)[k];
    b.constraint = "rho_limit";
    const double rho = s.model->joints(w)[k];
    const bool below = rho < nearest_double(row[0]);
    b.text = fmt::format("ρ{} = {} outside its limits [{}, {}]", worst + 1,
                         beyond(rho, nearest_double(below ? row[0] : row[1]), below), row[0].literal, row[1].literal);
  }
}

}  // namespace

Binding classify_binding(const Scenario& s, const Point& w) {
  Binding b;
  b.margins = point_margins(*s.model, w, solver_criteria(s));
  const PointMargins& m = b.margins;
  if (!m.in_cylinders) {
    int leg = 0;
    for (int i = 1; i < 3; ++i) {
      if (m.clearance[i] < m.clearance[leg]) leg = i;
    }
    b.constraint = "reach";
    b.text = s.machine.actuation == Actuation::Revolute ? fmt::format("leg {} cannot reach it", leg + 1)
                                           : fmt::format("it is outside leg {}'s cylinder", leg + 1);
  } else if (s.limits && m.joints < 0.0 && m.lower >= 0.0 && m.upper >= 0.0) {
    classify_limit(s, w, b);
  } else if (s.criteria.kappa && m.kappa < 0.0 && m.lower >= 0.0 && m.upper >= 0.0) {
    b.constraint = "kappa";
    b.text = fmt::format("κ = ψ₃/ψ₁ = {} > κmax = {}",
                         beyond(m.psi[2] / m.psi[0], nearest_double(*s.criteria.kappa), false), s.criteria.kappa->literal);
  } else if (m.lower < 0.0 && (m.lower <= m.upper)) {
    b.constraint = "psi_min";
    b.text = fmt::format("ψ₁ = {} < ψmin = {}", beyond(m.psi[0], nearest_double(s.criteria.psi_min), true),
                         s.criteria.psi_min.literal);
  } else {
    b.constraint = "psi_max";
    b.text = fmt::format("ψ₃ = {} > ψmax = {}", beyond(m.psi[2], nearest_double(s.criteria.psi_max), false),
                         s.criteria.psi_max.literal);
  }
  return b;
}

namespace {

// The enclosure of joint i over the cube. Under arm-angle limits it is
// narrowed to them: the cube is proven inside W, where every t_i is within
// its limits, so both enclosures hold (the search's own, over the whole
// cube at once, is wider than the limits for the Delta's t).
Interval joint_range(const Scenario& s, const LargestCubeResult& r, int i) {
  const Interval& j = r.joint_ranges[static_cast<std::size_t>(i)];
  if (!s.limits || !s.limits->theta) return j;
  const auto& bounds = (*s.limits->joint_bounds)[static_cast<std::size_t>(i)];
  const Interval narrowed = intersect(j, Interval(bounds[0].inf(), bounds[1].sup()));
  return is_empty(narrowed) ? j : narrowed;
}

// The cube to draw, with what its binding point violates.
std::optional<figures::CubeFigure> cube_to_draw(const SolvedCube& solved) {
  std::optional<figures::CubeFigure> c = cube_figure(solved.search);
  if (c && solved.binding) c->binding_constraint = solved.binding->text;
  return c;
}

}  // namespace

SolvedCube finish_solve(const Scenario& s, LargestCubeResult r) {
  SolvedCube out;
  if (r.center && r.binding_point) out.binding = classify_binding(s, *r.binding_point);
  out.exact = exact_cylinder_step(s, r);
  if (r.termination == Termination::Empty && !unreachable_region(s)) out.psi_seen = psi_seen(s, 12);
  out.search = std::move(r);
  return out;
}

std::optional<double> add_paper_edge(nlohmann::json& row, const Scenario& p, bool has_paper,
                                     std::vector<std::string>& not_applicable) {
  if (!has_paper || !p.reference || !p.reference->edge) return std::nullopt;
  row["paper_edge"] = nearest_double(*p.reference->edge);
  row["paper_applicable"] = p.reference->applies();
  if (p.reference->applies()) return nearest_double(*p.reference->edge);
  row["paper_differs"] = p.reference->differs;
  not_applicable = p.reference->differs;
  return std::nullopt;
}

// Every field a certified result carries, shared by solve and sweep rows.
nlohmann::json cube_json(const Scenario& s, const SolvedCube& solved, LocalSolver local) {
  const LargestCubeResult& r = solved.search;
  const int dim = r.dimension;
  nlohmann::json out;
  out["method"] = "certified";
  out["certified"] = true;
  out["dimension"] = dim;
  out["termination"] = to_string(r.termination);
  out["center"] = point_json(r.center, dim);
  out["edge"] = r.edge;
  out["edge_upper"] = bound_json(r.edge_upper);  // "inf" before any bound is proven
  out["gap"] = bound_json(r.edge_upper - r.edge);
  out["accuracy"] = nearest_double(*s.task.accuracy);  // the literal's value; the run stops at its enclosure's inf
  out["accuracy_literal"] = s.task.accuracy->literal;
  if (const std::optional<UnreachableRegion> u = unreachable_region(s)) {
    out["region_unreachable"] = {{"workspace_empty", u->workspace_empty}, {"why", u->why}};
  } else if (solved.psi_seen) {
    const PsiSeen& seen = *solved.psi_seen;
    nlohmann::json ranges = nlohmann::json::array();
    for (std::size_t q = 0; q < 3 && seen.points > 0; ++q) ranges.push_back({seen.lo[q], seen.hi[q]});
    out["psi_seen"] = {{"points", seen.points}, {"psi", ranges}};
  }
  if (r.center) {
    nlohmann::json joints = nlohmann::json::array();
    nlohmann::json strokes = nlohmann::json::array();
    for (int i = 0; i < 3; ++i) {
      joints.push_back(to_json(joint_range(s, r, i)));
      strokes.push_back(r.strokes[static_cast<std::size_t>(i)]);
    }
    out["joint_ranges"] = joints;
    out["strokes"] = strokes;
    nlohmann::json psi = nlohmann::json::array();
    for (const Interval& p : r.psi_range) psi.push_back(to_json(p));
    out["psi_range"] = psi;
    if (solved.binding) {
      const Binding& b = *solved.binding;
      nlohmann::json point = nlohmann::json::array();
      for (int k = 0; k < dim; ++k) point.push_back((*r.binding_point)[static_cast<std::size_t>(k)]);
      out["binding"] = {{"constraint", b.constraint},
                        {"point", point},
                        {"distance", r.binding_distance},
                        {"psi", b.margins.in_cylinders ? nlohmann::json(b.margins.psi) : nlohmann::json(nullptr)}};
    }
    if (solved.exact) out["exact_cylinder_check"] = to_json(*solved.exact);
  }
  out["stats"] = {{"seconds", r.stats.seconds},
                  {"threads", r.stats.threads},
                  {"boxes", r.stats.boxes},
                  {"verifications", r.stats.verifications},
                  {"proposals_tried", r.stats.proposals_tried},
                  {"proposals_accepted", r.stats.proposals_accepted},
                  {"witnesses", r.stats.witnesses},
                  {"local_solver", to_string(local)}};
  return out;
}

namespace {

std::string region_text(const Scenario& s) {
  const std::string out = box_text(task_region(s), s.dimension);
  if (!s.task.region.empty()) return out + " (task.region)";
  return out + (s.machine.below_base ? " (the workspace bounds below the base)" : " (the workspace bounds)");
}

std::size_t max_boxes_of(const Scenario& s) {
  return s.task.max_boxes ? *s.task.max_boxes : LargestCubeOptions{}.max_boxes;
}

// `accuracy`: the one its search ran at, as written: task.accuracy's
// literal, or a robust search's widened accuracy (docs/method.md §7).
// `own_budget`: a search's box budget when it is not task.max_boxes (the
// robust search's), so a box_limit says which budget was spent.
// `machine`: which machine a tolerance run's part is about, so that its
// "limited by" says for which machine the point is proven outside W.
enum class Machine { Only, Family, Nominal };

// `closing_upper`: a tighter bound than the search's own, proven by other
// searches (the robust search's bracket is closed by the machines'
// bounds), said beside the search's own so that "converged" is true.
void print_cube(std::FILE* report, const Scenario& s, const SolvedCube& solved, const std::string& accuracy,
                std::optional<std::size_t> own_budget = std::nullopt, Machine machine = Machine::Only,
                std::optional<double> closing_upper = std::nullopt) {
  const LargestCubeResult& r = solved.search;
  const int dim = r.dimension;
  const char* shape = dim == 2 ? "square" : "cube";
  const std::string units = length_unit(s);
  const std::optional<UnreachableRegion> unreachable = unreachable_region(s);
  if (!r.center) {
    if (unreachable) {
      fmt::print(report, "  no certified {}: {}\n", shape, unreachable->why);
    } else {
      fmt::print(report, "  no certified {} ({})\n", shape, to_string(r.termination));
      // Proven empty of dextrous points: say how far psi was from the range.
      if (solved.psi_seen) fmt::print(report, "  {}\n", solved.psi_seen->text(s));
    }
  } else {
    fmt::print(report, "  certified {}: centre {}, edge {}{}\n", shape, point_text(*r.center, dim),
               fixed_down(r.edge, 6), units);
  }
  // An empty workspace has no region of centres to name.
  const bool closed_by_others = closing_upper && *closing_upper < r.edge_upper;
  if (closed_by_others) {
    fmt::print(report, "  proven by this search: no {} centred in {} has an edge above {}{} for every machine "
               "(gap {:.2g}: the interval model's own bound, loose); the machines within tolerance prove the "
               "tighter bound {}{} (gap {:.2g}, accuracy {})\n",
               shape, region_text(s), fixed_up(r.edge_upper, 6), units, r.edge_upper - r.edge,
               fixed_up(*closing_upper, 6), units, *closing_upper - r.edge, accuracy);
  } else if (!unreachable || !unreachable->workspace_empty) {
    fmt::print(report, "  proven: no {} centred in {} has an edge above {}{} (gap {:.2g}, accuracy {})\n",
               shape, region_text(s), fixed_up(r.edge_upper, 6), units, r.edge_upper - r.edge, accuracy);
  }
  if (r.center) {
    for (int i = 0; i < 3; ++i) {
      const Interval j = joint_range(s, r, i);
      if (s.machine.actuation == Actuation::Revolute) {
        // The proven enclosure is of t = tan(theta / 2) (models/delta.hpp);
        // theta = 2 atan t is increasing, its ends shown in double precision.
        const double to_degrees = 360.0 / M_PI;
        fmt::print(report, "  actuator {}: t{} = tan(θ{}/2) ∈ [{}, {}], so θ{} ∈ [{:.3f}°, {:.3f}°]\n", i + 1, i + 1,
                   i + 1, fixed_down(j.inf(), 6), fixed_up(j.sup(), 6), i + 1, to_degrees * std::atan(j.inf()),
                   to_degrees * std::atan(j.sup()));
        continue;
      }
      // Enclosures printed outward, the stroke (an upper bound) up.
      fmt::print(report, "  actuator {}: ρ{} ∈ [{}, {}], stroke {}\n", i + 1, i + 1, fixed_down(j.inf(), 6),
                 fixed_up(j.sup(), 6), fixed_up(r.strokes[static_cast<std::size_t>(i)], 6));
    }
    if (dim == 2) {
      fmt::print(report, "  (a planar stroke is the edge plus ρ's travel over the square: the travel that "
                 "sweeps the square at every height from 0 to the edge, paper §4.4)\n");
    }
    const auto range4 = [](const Interval& x) { return "[" + fixed_down(x.inf(), 4) + ", " + fixed_up(x.sup(), 4) + "]"; };
    fmt::print(report, "  ψ over the {}: ψ₁ ∈ {}, ψ₂ ∈ {}, ψ₃ ∈ {}\n", shape, range4(r.psi_range[0]),
               range4(r.psi_range[1]), range4(r.psi_range[2]));
    if (solved.binding) {
      // The family's witness is proven outside W for every machine within
      // tolerance (an interval-model verdict Outside); its double-precision
      // text is computed at the parameters' midpoints, the nominal machine.
      const char* whose = machine == Machine::Family ? " (the nominal machine's, in double precision)" : "";
      const char* outside = machine == Machine::Family    ? "outside W for every machine within tolerance"
                            : machine == Machine::Nominal ? "outside the nominal machine's W"
                                                          : "outside W";
      // The nearest witness bounds the cube about this centre (a cube of
      // half-edge >= its distance holds it), not the edge certified: the
      // two differ by what the search left undecided between them.
      fmt::print(report, "  limited by: {}{} at {}, the nearest point proven {}: {:.6f}{} from the centre (max "
                 "norm), so no {} about this centre with an edge of {}{} or more is inside W{}\n",
                 solved.binding->text, whose, point_text(*r.binding_point, dim), outside, r.binding_distance, units,
                 shape, fixed_up(2.0 * r.binding_distance, 6), units,
                 machine == Machine::Family ? " for any of them" : "");
    }
    if (solved.exact) fmt::print(report, "  {}\n", exact_step_text(*solved.exact, units));
  }
  const std::size_t budget = own_budget ? *own_budget : max_boxes_of(s);
  const bool budget_spent = r.termination == Termination::BoxLimit && r.stats.boxes >= budget;
  const std::string budget_text = own_budget ? fmt::format(" (its own budget of {} centre boxes is spent)", budget)
                                             : fmt::format(" (the budget task.max_boxes = {} is spent)", budget);
  const std::string stopped =
      closed_by_others && r.termination == Termination::Converged
          ? fmt::format("converged (its edge is within its accuracy of the machines' bound {}{}, not of its own)",
                        fixed_up(*closing_upper, 6), units)
          : to_string(r.termination);
  fmt::print(report, "  {}: {} centre boxes, {} verifications, {}/{} proposals accepted, {} witnesses, "
             "{:.3g} s on {} thread{}{}\n",
             stopped, r.stats.boxes, r.stats.verifications, r.stats.proposals_accepted,
             r.stats.proposals_tried, r.stats.witnesses, r.stats.seconds, r.stats.threads,
             r.stats.threads == 1 ? "" : "s",
             budget_spent ? budget_text : std::string());
}

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "; " : "") + parts[i];
  return out;
}

// Where the paper's value stands against the certified bracket, or why it
// does not apply to this problem.
std::string reference_verdict(const Reference& ref, double edge, double edge_upper) {
  if (!ref.applies()) return "not applicable (" + joined(ref.differs) + ")";
  const double paper = nearest_double(*ref.edge);
  return paper > edge_upper ? "above the proven upper bound"
         : paper < edge     ? "below the certified edge"
                            : "within the certified bracket";
}

void add_reference(nlohmann::json& out, const Scenario& s, double edge, double edge_upper) {
  if (!s.reference || !s.reference->edge) return;
  const double paper = nearest_double(*s.reference->edge);
  nlohmann::json ref = {{"edge", paper}, {"edge_literal", s.reference->edge->literal}};
  if (!s.reference->center.empty()) {
    nlohmann::json c = nlohmann::json::array();
    for (const Real& x : s.reference->center) c.push_back(nearest_double(x));
    ref["center"] = c;
  }
  ref["applicable"] = s.reference->applies();
  ref["differs"] = s.reference->differs;
  ref["verdict"] = reference_verdict(*s.reference, edge, edge_upper);
  out["reference"] = ref;
}

// The figure's own paving, when it made one: a limit that stopped it is
// exit status 3 (main.cpp reads "figure_paving").
void add_figure_paving(nlohmann::json& out, const TaskContext& ctx, const std::optional<FigurePavingEnd>& t) {
  if (!t) return;
  out["figure_paving"] = {{"termination", to_string(t->termination)},
                          {"accuracy", ctx.flags.figure_accuracy},
                          {"accuracy_near_cube", t->accuracy_near_cube ? nlohmann::json(*t->accuracy_near_cube)
                                                                       : nlohmann::json(nullptr)}};
}

nlohmann::json run_sampling(const TaskContext& ctx) {
  const Scenario& s = ctx.scenario;
  SamplingOptions options;
  options.samples = ctx.flags.samples;
  options.pattern = ctx.flags.pattern;
  options.region = task_region(s);
  options.threads = s.task.threads;
  options.time_limit = s.task.time_limit;
  // Refused before any work rather than ending in std::bad_alloc.
  const std::size_t budget = max_memory_of(s);
  if (options.samples > budget / kSamplingBytesPerSample) {
    throw ScenarioError(s.file, "--samples",
                        fmt::format("{} samples need about {:.3g} GB (about {} bytes each), more than "
                                    "task.max_memory = {:.3g} GB; at most {}",
                                    options.samples,
                                    static_cast<double>(options.samples) * kSamplingBytesPerSample / 1e9,
                                    kSamplingBytesPerSample, static_cast<double>(budget) / 1e9,
                                    budget / kSamplingBytesPerSample));
  }
  const SamplingResult r = largest_cube_sampling(*s.model, solver_criteria(s), options);
  const int dim = r.dimension;
  fmt::print(ctx.report, "dexcube solve (sampling, NOT certified): {}, {}\n",
             machine_text(s), psi_range_text(s, {}));
  fmt::print(ctx.report, "  {} {} samples ({} dextrous), spacing {:.3g}\n", r.samples_evaluated,
             to_string(ctx.flags.pattern), r.dextrous_samples, r.spacing);
  if (r.center) {
    fmt::print(ctx.report, "  estimated {}: centre {}, edge {:.6f} (an estimate: nothing is proven)\n",
               dim == 2 ? "square" : "cube", point_text(*r.center, dim), r.edge);
  } else if (const std::optional<UnreachableRegion> u = unreachable_region(s)) {
    fmt::print(ctx.report, "  no dextrous sample: {}\n", u->why);
  } else {
    fmt::print(ctx.report, "  no dextrous sample\n");
  }
  if (r.termination == Termination::TimeLimit) {
    fmt::print(ctx.report, "  time_limit: stopped by task.time_limit = {} s after {} of {} samples\n",
               s.task.time_limit, r.samples_evaluated, ctx.flags.samples);
  }
  fmt::print(ctx.report, "  {:.3g} s on {} thread{}\n", r.seconds, r.threads, r.threads == 1 ? "" : "s");
  nlohmann::json out = result_header(s, "largest_cube");
  out["method"] = "sampling";
  out["certified"] = false;
  out["dimension"] = dim;
  out["termination"] = to_string(r.termination);
  out["center"] = point_json(r.center, dim);
  out["edge"] = r.edge;
  out["samples"] = {{"requested", ctx.flags.samples},
                    {"evaluated", r.samples_evaluated},
                    {"dextrous", r.dextrous_samples},
                    {"pattern", to_string(ctx.flags.pattern)},
                    {"spacing", bound_json(r.spacing)}};  // "inf" over an empty region
  out["stats"] = {{"seconds", r.seconds}, {"threads", r.threads}};
  return out;
}


// A machine with tolerances: the largest cube inside W for every machine
// within them (the search on the interval model), and the nominal design's
// search, whose edge_upper bounds the robust cube too (docs/method.md §7).
nlohmann::json run_robust_cube(const TaskContext& ctx) {
  const Scenario& s = ctx.scenario;
  const auto params = toleranced_parameters(s);
  const RobustSolve solved = solve_robust(ctx, s, "solve: ");
  const Scenario& nominal = solved.nominal;
  const std::vector<Scenario>& corners = solved.corners;
  const RobustCubeResult& rr = solved.result;
  const SolvedCube robust = finish_solve(s, rr.robust);
  const SolvedCube nominal_cube = finish_solve(nominal, rr.nominal);
  const LargestCubeResult& r = robust.search;
  const LargestCubeResult& n = nominal_cube.search;
  const char* shape = r.dimension == 2 ? "square" : "cube";
  const std::string units = length_unit(s);
  fmt::print(ctx.report, "dexcube solve: largest {} of {} for every machine within tolerance ({}), {}, "
             "local solver {}\n",
             shape, machine_text(s), tolerance_list(params), psi_range_text(s, {}), to_string(ctx.flags.local));
  if (rr.robust_searched) {
    fmt::print(ctx.report, "robust (the search on the interval model, accuracy widened to {:.6f}):\n",
               rr.search_accuracy);
    print_cube(ctx.report, s, robust, fmt::format("{:.6f}, widened from {}", rr.search_accuracy,
                                                  s.task.accuracy->literal), rr.robust_budget, Machine::Family,
               rr.edge_upper);
  } else {
    fmt::print(ctx.report, "robust: no {} proven for every machine, not even of edge {:.2g} at the nominal centre: "
               "the tolerances are too wide for the interval enclosures (each occurrence of a parameter varies on "
               "its own); the robust search was skipped\n",
               shape, accuracy_of(s) / 4);
  }
  fmt::print(ctx.report, "nominal (every tolerance 0):\n");
  print_cube(ctx.report, nominal, nominal_cube, nominal.task.accuracy->literal, std::nullopt, Machine::Nominal);
  const bool robust_found = r.center.has_value();
  const bool nominal_found = n.center.has_value();
  const std::string upper_source =
      rr.upper_member >= 0
          ? "the bound of the machine " + corner_text(corner_values(s, rr.members[static_cast<std::size_t>(rr.upper_member)].index))
          : rr.edge_upper == n.edge_upper ? std::string("the nominal machine's bound")
                                          : std::string("the robust search's own bound");
  const double gap = rr.edge_upper - r.edge;
  const std::string gap_text =
      gap <= accuracy_of(s) ? fmt::format("gap {:.2g}, within task.accuracy = {}", gap, s.task.accuracy->literal)
      : rr.robust_searched && gap <= rr.search_accuracy
          ? fmt::format("gap {:.2g}: wider than task.accuracy = {}, within the robust search's widened accuracy "
                        "{:.6f}", gap, s.task.accuracy->literal, rr.search_accuracy)
      : rr.robust_searched
          ? fmt::format("gap {:.2g}: wider than the robust search's accuracy {:.6f}, not converged (it stopped: {})",
                        gap, rr.search_accuracy, to_string(r.termination))
          : fmt::format("gap {:.2g}: not converged, the robust search was skipped", gap);
  fmt::print(ctx.report, "  robust {}: edge {}{} certified for every machine within tolerance; no {} with an "
             "edge above {}{} is inside W for all of them ({}; {})\n",
             shape, fixed_down(r.edge, 6), units, shape, fixed_up(rr.edge_upper, 6), units,
             upper_source, gap_text);
  if (!corners.empty()) {
    fmt::print(ctx.report, "  machines within tolerance searched for the bound: {} of {} corners (at most {}):\n",
               rr.members.size(), corners.size(), RobustCubeOptions{}.max_members);
    for (const MemberSearch& m : rr.members) {
      fmt::print(ctx.report, "    {}: edge {} to {}{}, {}\n", corner_text(corner_values(s, m.index)),
                 fixed_down(m.result.edge, 6), fixed_up(m.result.edge_upper, 6), units,
                 to_string(m.result.termination));
    }
  }
  if (nominal_found) {
    fmt::print(ctx.report, "  nominal edge {}{}; the tolerance costs {:.6f}{} (nominal edge - robust edge; proven "
               "at most {}, nominal edge_upper - robust edge)\n",
               fixed_down(n.edge, 6), units, n.edge - r.edge, units, fixed_up(n.edge_upper - r.edge, 6));
    fmt::print(ctx.report, "  at the nominal centre the robust edge is {}{}\n", fixed_down(rr.center_edge, 6), units);
  }

  nlohmann::json out = result_header(s, "largest_cube");
  const nlohmann::json fields = cube_json(s, robust, ctx.flags.local);
  for (const auto& [k, v] : fields.items()) out[k] = v;
  // The best proven bound on the robust cube: the nominal machine's is one.
  out["edge_upper"] = bound_json(rr.edge_upper);  // "inf" before any bound is proven
  out["gap"] = bound_json(rr.edge_upper - r.edge);
  // The nominal search decides the bound's accuracy; the robust one has a
  // budget of its own (robust.termination), and only a time limit or an
  // interrupt that stopped it makes the run stop early.
  out["termination"] = to_string(robust_as_cube(rr).termination);
  nlohmann::json tolerances = nlohmann::json::array();
  for (const auto& [key, x] : params) {
    tolerances.push_back({{"key", key},
                          {"literal", x.literal},
                          {"nominal", x.nominal},
                          {"tolerance", x.tolerance},
                          {"enclosure", to_json(x.value)}});
  }
  out["tolerances"] = tolerances;
  // The machines within tolerance whose searches bound the robust cube,
  // and the one whose bound is edge_upper (null: the nominal machine's or
  // the robust search's own).
  nlohmann::json machines = nlohmann::json::array();
  for (const MemberSearch& m : rr.members) {
    nlohmann::json values = nlohmann::json::array();
    for (const auto& [key, v] : corner_values(s, m.index)) values.push_back({{"key", key}, {"value", v}});
    machines.push_back({{"parameters", values},
                        {"edge", m.result.edge},
                        {"edge_upper", bound_json(m.result.edge_upper)},
                        {"termination", to_string(m.result.termination)}});
  }
  const nlohmann::json upper_machine =
      rr.upper_member >= 0 ? machines[static_cast<std::size_t>(rr.upper_member)] : nlohmann::json(nullptr);
  out["robust"] = {{"edge", r.edge},
                   {"edge_upper", bound_json(r.edge_upper)},
                   {"search_accuracy", rr.search_accuracy},
                   {"center_edge", rr.center_edge},
                   {"searched", rr.robust_searched},
                   {"box_budget", rr.robust_budget},
                   {"termination", rr.robust_searched ? to_string(r.termination) : "not_run"},
                   {"machine_cap", RobustCubeOptions{}.max_members},
                   {"corners", corners.size()},
                   {"machines", machines},
                   {"upper_machine", upper_machine}};
  out["nominal"] = cube_json(nominal, nominal_cube, ctx.flags.local);
  out["nominal_edge"] = n.edge;
  out["nominal_edge_upper"] = bound_json(n.edge_upper);
  out["tolerance_cost"] = nominal_found && robust_found ? nlohmann::json(n.edge - r.edge) : nlohmann::json(nullptr);
  out["tolerance_cost_upper"] = robust_found ? bound_json(n.edge_upper - r.edge) : nlohmann::json(nullptr);
  add_reference(out, s, r.edge, rr.edge_upper);
  if (out.contains("reference")) fmt::print(ctx.report, "  paper: {}\n", out["reference"]["verdict"].get<std::string>());
  add_figure_paving(out, ctx, draw_figures(ctx, nullptr, cube_to_draw(robust)));
  if (ctx.certificate != nullptr) {
    // The bound's own search and machine, as finish_upper chose them: a
    // corner, else the nominal machine, else the robust search's own.
    const LargestCubeResult* upper = &rr.robust;
    std::optional<UpperMachine> machine;
    if (rr.upper_member >= 0) {
      const MemberSearch& m = rr.members[static_cast<std::size_t>(rr.upper_member)];
      upper = &m.result;
      machine = UpperMachine{corner_values(s, m.index)};
    } else if (rr.edge_upper == rr.nominal.edge_upper) {
      upper = &rr.nominal;
      machine = UpperMachine{};
      for (const auto& [key, x] : params) machine->parameters.emplace_back(key, x.nominal);
    }
    *ctx.certificate = robust_cube_certificate(s, r, rr.edge_upper, out["termination"].get<std::string>(), *upper,
                                               machine);
  }
  return out;
}

// The swept parameter in the paper's symbols: "λ (R′ = 7/13 + λ)" for
// offsets, "R" for values; with the units when they are not normalized.
std::string sweep_axis_label(const Scenario& s, const SweepParams& sweep) {
  const std::optional<Parameter> p = find_parameter(s, sweep.parameter);
  const std::string symbol = p ? p->symbol : sweep.parameter;
  std::string label = symbol;
  if (sweep.offsets && p) label = "\u03bb (" + symbol + "\u2032 = " + p->value.nominal + " + \u03bb)";
  const std::string unit = p && p->quantity == Quantity::Length ? length_unit(s) : "";
  return unit.empty() ? label : label + " [" + unit.substr(1) + "]";
}

}  // namespace

nlohmann::json run_largest_cube(const TaskContext& ctx) {
  if (ctx.flags.sampling && ctx.flags.certificate) {
    throw ScenarioError(ctx.scenario.file, "--certificate", "--method sampling proves nothing to certify");
  }
  if (ctx.flags.sampling) return run_sampling(ctx);
  refuse_outputs_of_empty_workspace(ctx, unreachable_region(ctx.scenario));
  if (!toleranced_parameters(ctx.scenario).empty()) return run_robust_cube(ctx);
  const Scenario& s = ctx.scenario;
  const SolvedCube solved = finish_solve(s, solve_certified(ctx, s, "solve: "));
  const LargestCubeResult& r = solved.search;
  fmt::print(ctx.report, "dexcube solve: largest {} of {}, {}, local solver {}\n",
             r.dimension == 2 ? "square" : "cube", machine_text(s), psi_range_text(s, {}), to_string(ctx.flags.local));
  print_cube(ctx.report, s, solved, s.task.accuracy->literal);
  nlohmann::json out = result_header(s, "largest_cube");
  const nlohmann::json fields = cube_json(s, solved, ctx.flags.local);
  for (const auto& [k, v] : fields.items()) out[k] = v;
  add_reference(out, s, r.edge, r.edge_upper);
  if (out.contains("reference")) {
    if (s.reference->applies()) {
      fmt::print(ctx.report, "  paper: edge {} ({})\n", s.reference->edge->literal,
                 out["reference"]["verdict"].get<std::string>());
    } else {
      fmt::print(ctx.report, "  paper: {}\n", out["reference"]["verdict"].get<std::string>());
    }
  }
  add_figure_paving(out, ctx, draw_figures(ctx, nullptr, cube_to_draw(solved)));
  if (ctx.certificate != nullptr) *ctx.certificate = largest_cube_certificate(s, r);
  return out;
}

nlohmann::json run_sweep(const TaskContext& ctx) {
  const Scenario& s = ctx.scenario;
  if (ctx.flags.sampling) {
    throw ScenarioError(s.file, "task.kind", "sweep runs the certified solver only; drop --method sampling");
  }
  refuse_certificate_under_mpi(ctx);
  if (s.sweep->is_map()) return run_map(ctx);
  const std::vector<Scenario> points = sweep_points(s);
  refuse_certificate_of_tolerances(ctx, points);
  const SweepParams& sweep = *s.sweep;
  fmt::print(ctx.report, "dexcube sweep: {} over {} ({} points), {}, accuracy {}{}\n", machine_text(s),
             sweep.parameter, points.size(), psi_range_text(s, {sweep.parameter}),
             s.task.accuracy ? s.task.accuracy->literal : "?", robust_points_text(points));
  const char* given_name = sweep.offsets ? "offset" : "value";  // the JSON key of the given column
  // The columns: the offset and the parameter it gives, or the parameter
  // as written and the decimal nearest it (the literal may be "7/13").
  const std::string given_head = sweep.offsets ? "offset" : short_key(sweep.parameter);
  const std::string value_head = sweep.offsets ? short_key(sweep.parameter) : "\u2248 decimal";
  const std::size_t given_width = std::max<std::size_t>(8, given_head.size());
  const std::size_t value_width = std::max<std::size_t>(12, value_head.size());
  fmt::print(ctx.report, "  {:>{}}  {:>{}}  {:>24}  {:>9}  {:>10}  {:>7}  {:>8}  {}\n", given_head, given_width,
             value_head, value_width, "center", "edge", "edge_upper", "paper", "time (s)", "termination");
  std::size_t limited = 0;  // rows stopped by a time or box limit
  nlohmann::json rows = nlohmann::json::array();
  std::vector<figures::SweepPointFigure> plot;
  std::vector<std::string> not_applicable;  // why the paper column does not apply
  SweepCsv csv({{sweep.parameter, sweep.offsets}});
  // Each row is printed as soon as it and the rows before it are done.
  const auto print_row = [&](std::size_t n, const LargestCubeResult& r) {
    const Scenario& p = points[n];
    const SolvedCube solved = finish_solve(p, r);
    nlohmann::json row = cube_json(p, solved, ctx.flags.local);
    add_robust_fields(row, p);
    row["parameter"] = sweep.parameter;
    row["value"] = nearest_double(sweep.values[n]);
    row["value_literal"] = sweep.values[n].literal;
    row[given_name] = nearest_double(sweep.given[n]);
    const std::optional<double> paper = add_paper_edge(row, p, n < sweep.paper.size(), not_applicable);
    if (n < sweep.paper_centers.size()) {
      nlohmann::json c = nlohmann::json::array();
      for (const Real& x : sweep.paper_centers[n]) c.push_back(nearest_double(x));
      row["paper_center"] = c;
    }
    const std::optional<Point>& c = r.center;
    fmt::print(ctx.report, "  {:>{}}  {:>{}.6g}  {:>24}  {:>9}  {:>10}  {:>7}  {:>8.3g}  {}\n",
               sweep.given[n].literal, given_width, nearest_double(sweep.values[n]), value_width,
               point_text(c, r.dimension), fixed_down(r.edge, 6),
               fixed_up(r.edge_upper, 6),
               paper ? fmt::format("{:.3f}", *paper) : std::string("-"), r.stats.seconds,
               to_string(r.termination));
    if (r.termination == Termination::TimeLimit || r.termination == Termination::BoxLimit ||
        r.termination == Termination::Interrupted) {
      ++limited;
    }
    csv.add_row({&sweep.values[n]}, {&sweep.given[n]}, r, paper);
    plot.push_back({nearest_double(sweep.given[n]), r.edge, r.edge_upper, paper});
    rows.push_back(std::move(row));
  };
  const SweepRun run = run_sweep_points(ctx, points, print_row);
  if (ctx.certificate != nullptr) *ctx.certificate = sweep_certificate(s, points, run.results);
  if (interrupt_flag().load()) {
    fmt::print(ctx.report, "  interrupted: {} of {} rows run\n", rows.size(), points.size());
  }
  if (!not_applicable.empty()) {
    fmt::print(ctx.report, "  paper: not applicable ({})\n", joined(not_applicable));
  }
  if (limited > 0) {
    fmt::print(ctx.report, "  {} of {} rows did not converge (stopped by task.time_limit, task.max_boxes or an "
               "interrupt): their [edge, edge_upper] are valid but wider than the accuracy\n", limited, rows.size());
  } else {
    fmt::print(ctx.report, "  every row converged or is empty\n");
  }
  nlohmann::json out = result_header(s, "sweep");
  out["parameter"] = sweep.parameter;
  out["rows"] = rows;
  out["termination"] = sweep_termination(run, points.size());
  out["stats"] = sweep_stats_json(run, points.size());
  if (ctx.csv != nullptr) *ctx.csv = csv.text();
  draw_sweep_figure(ctx, plot, sweep_axis_label(s, sweep));
  return out;
}

}  // namespace dexcube::scenarios
