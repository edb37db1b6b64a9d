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
    case RobustPhase::Member: return "machine";
    case RobustPhase::Robust: return "robust";
  }
  return "unknown";
}

namespace {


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

// The smallest bound proven by any of the searches, and whose it is.
void finish_upper(RobustCubeResult& out) {
  out.edge_upper = std::min(out.nominal.edge_upper, out.robust.edge_upper);
  out.upper_member = -1;
  for (std::size_t i = 0; i < out.members.size(); ++i) {
    if (out.members[i].result.edge_upper < out.edge_upper) {
      out.edge_upper = out.members[i].result.edge_upper;
      out.upper_member = static_cast<int>(i);
    }
  }
}

LargestCubeOptions with_progress(const RobustCubeOptions& options, RobustPhase phase) {
  LargestCubeOptions out = options.search;
  out.progress = nullptr;
  if (options.progress) {
    out.progress = [&options, phase](const CubeProgress& p) { options.progress(phase, p); };
  }
  return out;
}

// The lowest double-precision margin of `mech` at the corners, edge
// midpoints and face centres of the cube (a cheap guess at how far the machine's workspace
// shrinks there; it orders the members and proves nothing).
double margin_on_cube(const Mechanism& mech, const Criteria& criteria, const Point& center, double half, int dim) {
  double lowest = std::numeric_limits<double>::infinity();
  const int n = dim == 2 ? 9 : 27;
  for (int code = 0; code < n; ++code) {
    Point p = center;
    int rest = code;
    bool interior = true;
    for (int k = 0; k < dim; ++k) {
      const int step = rest % 3 - 1;  // -1, 0, +1: a corner, an edge, a face or the centre
      rest /= 3;
      p[k] += step * half;
      interior = interior && step == 0;
    }
    if (!interior) lowest = std::min(lowest, point_margins(mech, p, criteria).margin());
  }
  return lowest;
}

// The members most likely to shrink the workspace first, at most `cap`.
std::vector<MemberSearch> rank_members(const RobustCubeOptions& options, const Criteria& criteria,
                                       const LargestCubeResult& nominal) {
  std::vector<MemberSearch> out;
  for (std::size_t i = 0; i < options.members.size(); ++i) {
    MemberSearch m;
    m.index = i;
    m.margin = nominal.center
                   ? margin_on_cube(*options.members[i], criteria, *nominal.center, nominal.edge / 2, nominal.dimension)
                   : 0.0;
    if (std::isnan(m.margin)) m.margin = -std::numeric_limits<double>::infinity();
    out.push_back(std::move(m));
  }
  std::stable_sort(out.begin(), out.end(), [](const MemberSearch& a, const MemberSearch& b) { return a.margin < b.margin; });
  if (out.size() > options.max_members) out.resize(options.max_members);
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
  // Every member is a machine of the family: its optimum bounds the robust
  // one, and so does its proven edge_upper.
  out.members = rank_members(options, criteria, out.nominal);
  double known_upper = out.nominal.edge_upper;
  for (MemberSearch& m : out.members) {
    if (deadline.passed()) break;
    LargestCubeOptions o = with_progress(options, RobustPhase::Member);
    if (deadline.has_time_limit()) o.time_limit = std::max(deadline.seconds_left(), 1e-9);
    m.result = largest_cube(*options.members[m.index], criteria, o);
    if (m.result.stats.boxes > 0) known_upper = std::min(known_upper, m.result.edge_upper);
  }
  // A search the deadline stopped before it began proves nothing: drop it.
  std::erase_if(out.members, [](const MemberSearch& m) { return m.result.stats.boxes == 0; });
  if (out.nominal.center) {
    // A cube a little too large for some machine is rarely proven Outside
    // (its corner is outside only for some machines): a small budget per
    // try keeps those tries short; they count as too large.
    const std::size_t budget = std::min<std::size_t>(options.search.certify_budget, 20'000);
    out.center_edge = robust_edge_at(machines, criteria, *out.nominal.center, out.nominal.dimension,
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
    out.robust.center.reset();
    out.robust.edge = 0.0;
    out.robust.edge_upper = out.nominal.edge_upper;
    out.robust.termination = out.nominal.termination;
    out.robust_searched = false;
    finish_upper(out);
    return out;
  }
  LargestCubeOptions robust = with_progress(options, RobustPhase::Robust);
  robust.accuracy = out.search_accuracy;
  // The members' bound closes the bracket the robust search cannot close
  // itself; and its proposals, cubes of the midpoint machine, are certified
  // a little smaller, found by bisection rather than the ladder of its
  // widened accuracy.
  robust.known_edge_upper = known_upper;
  robust.certificate_bisections = 4;
  // Its bracket closes only when the widened accuracy covers the spread of
  // the enclosures, which it often does not: a budget of its own.
  out.robust_budget = std::min(options.search.max_boxes, std::max<std::size_t>(2000, 20 * out.nominal.stats.boxes));
  robust.max_boxes = out.robust_budget;
  // What is left of the limit; once it has passed, a search that stops
  // at its first check (with TimeLimit or Interrupted, and no cube).
  if (deadline.has_time_limit()) robust.time_limit = std::max(deadline.seconds_left(), 1e-9);
  out.robust = largest_cube(machines, criteria, robust);
  finish_upper(out);
  return out;
}

}  // namespace dexcube
