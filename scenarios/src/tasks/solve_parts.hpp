// Pieces of `dexcube solve` (solve_task.cpp) that the sweeps and design
// maps share: one point's search, and its result as JSON and text.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "dexcube/largest_cube.hpp"
#include "dexcube/robust_cube.hpp"
#include "exact_step.hpp"
#include "task.hpp"

namespace dexcube::scenarios {

nlohmann::json point_json(const Point& p, int dim);
nlohmann::json point_json(const std::optional<Point>& p, int dim);  // null when absent
std::string point_text(const Point& p, int dim);  // "(0.123456, -0.012345)"
std::string point_text(const std::optional<Point>& p, int dim);  // "-" when absent
std::string short_key(const std::string& parameter);  // "base_radius" for "mechanism.base_radius"

// The search as the scenario asks for it (accuracy, region, threads,
// limits, the interrupt flag).
LargestCubeOptions search_options(const TaskContext& ctx, const Scenario& s);

// One certified search, with a progress line prefixed by `label`. A
// machine with tolerances gets the robust search (solve_robust), and its
// result as one cube: the robust cube, with the best bound any of its
// searches proved (robust_as_cube); so a sweep's or a map's point may
// carry tolerances.
LargestCubeResult solve_certified(const TaskContext& ctx, const Scenario& s, const std::string& label);

// The robust search of a machine with tolerances, as `dexcube solve` and
// every sweep point run it: the corners of the tolerances' box as the
// members whose bounds close the bracket, each search in its own
// machine's workspace bounds unless task.region is given. `label`
// prefixes the progress line (none when ctx.show_progress is off).
// `search`: the searches' options when not the scenario's (an optimize
// run's point, at its own accuracy and time left).
// Returns the nominal machine and the corners it searched with the result,
// for a caller that reports them.
struct RobustSolve {
  Scenario nominal;
  std::vector<Scenario> corners;
  RobustCubeResult result;
};
RobustSolve solve_robust(const TaskContext& ctx, const Scenario& s, const std::string& label,
                         const LargestCubeOptions* search = nullptr);

// The robust cube with the smallest bound of any of the searches
// (rr.edge_upper), and the termination `dexcube solve` reports: the
// nominal search's, unless a time limit or an interrupt stopped the robust
// one.
LargestCubeResult robust_as_cube(const RobustCubeResult& rr);

// "mechanism.leg_length = 1 ± 0.001, ...": the toleranced parameters as written.
std::string tolerance_list(const std::vector<std::pair<std::string, Real>>& params);

// A result about a machine with tolerances (a sweep's row, an optimize
// run): "robust": true and its "tolerances" as {key, literal}; nothing
// without tolerances.
void add_robust_fields(nlohmann::json& out, const Scenario& s);

// Which constraint the point that limits the cube violates, in double
// precision (the point itself is proven outside W).
struct Binding {
  // "psi_min", "psi_max", "kappa", "rho_limit", "theta_limit", "passive_limit" or "reach"
  std::string constraint;
  std::string text;        // for the summary
  PointMargins margins;
};

// The constraint `w` violates (verify's witness uses it too). The psi
// cases assume it violates one: a point that meets every criterion in
// double precision is classified psi_max.
Binding classify_binding(const Scenario& s, const Point& w);

// A certified search with the steps that follow it, each run once: the
// constraint that limits the cube (double precision) and the exact
// cylinder check (CGAL). The summary and the JSON result only read this.
struct SolvedCube {
  LargestCubeResult search;
  std::optional<Binding> binding;
  std::optional<ExactStep> exact;
  // A search proven empty of dextrous points in a reachable region: the
  // psi_i seen at sampled points, for the summary and the JSON.
  std::optional<PsiSeen> psi_seen;
};

// The steps after a search (throws when the exact check disagrees).
SolvedCube finish_solve(const Scenario& s, LargestCubeResult r);

// A sweep or map row's paper value (`has_paper`: the sweep gives one for
// this point): paper_edge and paper_applicable in `row`; the value when it
// belongs to this problem, else what differs (also left in not_applicable).
std::optional<double> add_paper_edge(nlohmann::json& row, const Scenario& p, bool has_paper,
                                     std::vector<std::string>& not_applicable);

// Every field a certified result carries (a solve's or a sweep row's).
nlohmann::json cube_json(const Scenario& s, const SolvedCube& solved, LocalSolver local);

}  // namespace dexcube::scenarios
