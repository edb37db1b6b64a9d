#include "dexcube/robust_cube.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dexcube/box.hpp"
#include "dexcube/deadline.hpp"
#include "dexcube/verify.hpp"

namespace dexcube {

const char* to_string(RobustPhase p) {
  switch (p) {
    case RobustPhase::Nominal: return "nominal";
    case RobustPhase::Robust: return "robust";
  }
  return "unknown";
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Bisection on the edge at a fixed centre: only an edge certify_inside()
// proves for every machine is returned (0 when none is). A try the
// deadline cuts short counts as too large, and no further one is made.
double robust_edge_at(const Mechanism& machines, const Criteria& criteria, const Point& center, int dim,
                      double edge, double accuracy, std::size_t budget, const Deadline& deadline) {
  const auto certified = [&](double e) {
    CertifyOptions options;
    options.max_boxes = budget;
    options.deadline = deadline;
    return certify_inside(machines, cube_box(center, e / 2, dim), criteria, options).verdict == Verdict::Inside;
  };
  if (!(edge > 0.0)) return 0.0;
  if (certified(edge)) return edge;
  double lo = 0.0, hi = edge;
  while (hi - lo > accuracy / 4 && !deadline.passed()) {
    const double e = 0.5 * (lo + hi);
    (certified(e) ? lo : hi) = e;
  }
  return lo;
}

LargestCubeOptions with_progress(const RobustCubeOptions& options, RobustPhase phase) {
  LargestCubeOptions out = options.search;
  out.progress = nullptr;
  if (options.progress) {
    out.progress = [&options, phase](const CubeProgress& p) { options.progress(phase, p); };
  }
  return out;
}

}  // namespace

RobustCubeResult robust_largest_cube(const Mechanism& machines, const Mechanism& nominal, const Criteria& criteria,
                                     const RobustCubeOptions& options) {
  RobustCubeResult out;
  // search.time_limit is for the whole of it: the nominal search, the
  // bisection at its centre and the robust search share one deadline.
  const Deadline deadline = Deadline::after(options.search.time_limit, Deadline::Clock::now(), options.search.stop);
  out.nominal = largest_cube(nominal, criteria, with_progress(options, RobustPhase::Nominal));
  const double accuracy = options.search.accuracy;
  if (std::isfinite(out.nominal.center[0])) {
    // A cube a little too large for some machine is rarely proven Outside
    // (its corner is outside only for some machines): a small budget per
    // try keeps those tries short; they count as too large.
    const std::size_t budget = std::min<std::size_t>(options.search.certify_budget, 20'000);
    out.center_edge = robust_edge_at(machines, criteria, out.nominal.center, out.nominal.dimension,
                                     out.nominal.edge, accuracy, budget, deadline);
  }
  out.search_accuracy = accuracy + 2 * std::max(0.0, out.nominal.edge - out.center_edge);
  // (A bisection the deadline cut short proves nothing about the widths:
  // the robust search then runs, and stops at once with TimeLimit.)
  if (!(out.center_edge > 0.0) && !deadline.passed()) {
    // Not even a cube of edge accuracy / 4 at the nominal centre is proven
    // for every machine: the parameter intervals are too wide for their
    // enclosures (each occurrence of a parameter varies on its own), and a
    // search on them would run to its box limit without certifying a cube.
    out.robust.dimension = out.nominal.dimension;
    out.robust.center = {kNaN, kNaN, kNaN};
    out.robust.edge = 0.0;
    out.robust.edge_upper = out.nominal.edge_upper;
    out.robust.termination = out.nominal.termination;
    out.robust_searched = false;
    out.edge_upper = out.nominal.edge_upper;
    return out;
  }
  LargestCubeOptions robust = with_progress(options, RobustPhase::Robust);
  robust.accuracy = out.search_accuracy;
  // Its bracket closes only when the widened accuracy covers the spread of
  // the enclosures, which it often does not: a budget of its own.
  out.robust_budget = std::min(options.search.max_boxes, std::max<std::size_t>(2000, 20 * out.nominal.stats.boxes));
  robust.max_boxes = out.robust_budget;
  // What is left of the limit; once it has passed, a search that stops
  // at its first check (with TimeLimit or Interrupted, and no cube).
  if (deadline.has_time_limit()) robust.time_limit = std::max(deadline.seconds_left(), 1e-9);
  out.robust = largest_cube(machines, criteria, robust);
  out.edge_upper = std::min(out.nominal.edge_upper, out.robust.edge_upper);
  return out;
}

}  // namespace dexcube
