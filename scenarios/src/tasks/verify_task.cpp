// dexcube verify: one cube, one verdict (the paper's module M(B), §4.1),
// proven piece by piece by default (prove_cube), or by one verification
// (--single).
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "certificate.hpp"
#include "dexcube/prove_cube.hpp"
#include "dexcube/scenarios/parameters.hpp"
#include "dexcube/scenarios/output.hpp"
#include "dexcube/verify.hpp"
#include "solve_parts.hpp"
#include "task.hpp"

namespace dexcube::scenarios {
namespace {

std::string verdict_meaning(BoxVerdict v, const std::string& shape) {
  switch (v) {
    case BoxVerdict::Inside: return "proven: every point of the " + shape + " is dextrous";
    case BoxVerdict::Outside: return "proven: no point of the " + shape + " is dextrous";
    case BoxVerdict::NotInside: return "proven: a point of the " + shape + " is not dextrous";
    case BoxVerdict::Unknown: return "neither could be proven";
  }
  return "";
}

BoxVerdict from_single(Verdict v) {
  switch (v) {
    case Verdict::Inside: return BoxVerdict::Inside;
    case Verdict::Outside: return BoxVerdict::Outside;
    case Verdict::Unknown: break;
  }
  return BoxVerdict::Unknown;
}

std::string literal_list(const std::vector<Real>& xs) {
  std::string out;
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + xs[i].literal;
  return out;
}

// Whether p lies in the real cube [c - e/2, c + e/2] (not only in the box
// that encloses it, whose faces are rounded outward): certainly, from the
// enclosures of the centre and edge literals.
bool certainly_in_cube(const Scenario& s, const Point& p) {
  const Interval h = s.task.edge->value * Interval(0.5);
  for (std::size_t k = 0; k < s.task.center.size(); ++k) {
    const Interval& c = s.task.center[k].value;
    if (!((c - h).sup() <= p[k] && p[k] <= (c + h).inf())) return false;
  }
  return true;
}

// Why the bisection stopped before deciding, for the summary line.
std::string stop_text(const Scenario& s, Termination t) {
  switch (t) {
    case Termination::BoxLimit:
      return fmt::format("; the budget task.max_boxes = {} is spent",
                         s.task.max_boxes ? *s.task.max_boxes : ProveOptions{}.max_boxes);
    case Termination::TimeLimit: return fmt::format("; stopped by task.time_limit = {} s", s.task.time_limit);
    case Termination::Interrupted: return "; interrupted";
    default: return "";
  }
}

// What fails at the witness, in double precision (the piece around it is
// proven outside W; this says which criterion, for the reader).
std::string witness_text(const Scenario& s, const Binding& b) {
  const PointMargins& m = b.margins;
  if (!m.in_cylinders) return b.text + " (no ψ)";
  const std::string psi = fmt::format("ψ = {:.6f}, {:.6f}, {:.6f}", m.psi[0], m.psi[1], m.psi[2]);
  if (m.margin() >= 0.0) {
    // The interval proof is right; double precision is a rounding off.
    return psi + " and every limit met in double precision: the point is within rounding of W's boundary";
  }
  if (b.constraint == "psi_min" || b.constraint == "psi_max") {
    const bool limit_too = s.limits && m.joints < 0.0;
    return b.text + " (" + psi + " in double precision" + (limit_too ? "; a joint limit fails too" : "") + ")";
  }
  return b.text + " (" + psi + ", all in [" + s.criteria.psi_min.literal + ", " + s.criteria.psi_max.literal +
         "], in double precision)";
}

}  // namespace

nlohmann::json run_verify(const TaskContext& ctx) {
  const Scenario& s = ctx.scenario;
  const Box box = task_cube(s);
  const Criteria criteria = solver_criteria(s);
  const char* shape = s.dimension == 2 ? "square" : "cube";

  const auto t0 = std::chrono::steady_clock::now();
  ProveResult r;
  if (ctx.flags.single) {
    r.verdict = from_single(verify(*s.model, box, criteria));
    r.verifications = 1;
    // One verification: the box is its own single leaf.
    if (r.verdict == BoxVerdict::Inside) r.inside_leaves = {box};
    if (r.verdict == BoxVerdict::Outside) r.outside_leaves = {box};
  } else {
    ProveOptions options;
    if (s.task.max_boxes) options.max_boxes = *s.task.max_boxes;
    options.record_leaves = ctx.certificate != nullptr;
    // task.time_limit and the first Ctrl-C stop the bisection as they stop
    // pave and solve; the verdict is then what was proven (unknown unless
    // decided).
    options.deadline = Deadline::after(s.task.time_limit, ctx.start, &interrupt_flag());
    r = prove_cube(*s.model, box, criteria, options);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // A not_inside claim is about the real cube; the witness is a point of
  // the enclosing box, so it must be shown to lie in the cube itself.
  // (It is a piece's centre, so it misses only for a cube narrower than
  // the pieces' minimum width; the sound answer is then unknown.)
  if (r.verdict == BoxVerdict::NotInside && !(r.witness && certainly_in_cube(s, *r.witness))) {
    r.verdict = BoxVerdict::Unknown;
    r.witness.reset();
    r.witness_piece.reset();
  }
  if (ctx.certificate != nullptr) *ctx.certificate = verify_certificate(s, box, r);

  fmt::print(ctx.report, "dexcube verify: {}, {}\n", machine_text(s), psi_range_text(s, {}));
  fmt::print(ctx.report, "  {} centred at ({}), edge {}\n", shape, literal_list(s.task.center),
             s.task.edge->literal);
  fmt::print(ctx.report, "  verdict: {} ({})\n", to_string(r.verdict), verdict_meaning(r.verdict, shape));

  std::optional<Binding> failing;  // what fails at the witness
  if (r.witness) {
    failing = classify_binding(s, *r.witness);
    fmt::print(ctx.report, "  witness {}: {}\n", point_text(*r.witness, s.dimension), witness_text(s, *failing));
  }
  if (ctx.flags.single) {
    fmt::print(ctx.report, "  1 verification in {:.3g} s (--single)\n", seconds);
    if (r.verdict == BoxVerdict::Unknown) {
      fmt::print(ctx.report, "  one verification of the whole {} decides only small or clear cases; "
                 "without --single it is proven piece by piece\n", shape);
    }
  } else {
    fmt::print(ctx.report, "  {} in {:.3g} s (bisecting: center {}, {} inside, {} outside){}\n",
               count_of(r.verifications, "verification"), seconds, r.center_dextrous ? "dextrous" : "undecided",
               count_of(r.inside_pieces, "piece"),
               r.outside_pieces,
               stop_text(s, r.termination));
  }

  nlohmann::json out = result_header(s, "verify");
  nlohmann::json center = nlohmann::json::array();
  nlohmann::json center_literal = nlohmann::json::array();
  for (const Real& c : s.task.center) {
    center.push_back(nearest_double(c));
    center_literal.push_back(c.literal);
  }
  nlohmann::json rows = nlohmann::json::array();
  for (int k = 0; k < s.dimension; ++k) rows.push_back(to_json(box[static_cast<std::size_t>(k)]));
  out["center"] = center;
  out["center_literal"] = center_literal;
  out["edge"] = nearest_double(*s.task.edge);
  out["edge_literal"] = s.task.edge->literal;
  out["box"] = rows;
  out["method"] = ctx.flags.single ? "verify" : "prove_cube";
  out["verdict"] = to_string(r.verdict);
  if (r.witness) {
    nlohmann::json point = nlohmann::json::array();
    for (int k = 0; k < s.dimension; ++k) point.push_back((*r.witness)[static_cast<std::size_t>(k)]);
    nlohmann::json psi = nlohmann::json::array();
    for (double p : failing->margins.psi) psi.push_back(std::isfinite(p) ? nlohmann::json(p) : nlohmann::json(nullptr));
    out["witness"] = {{"point", point},
                      {"in_cylinders", failing->margins.in_cylinders},
                      {"constraint", failing->margins.margin() >= 0.0 ? "none_in_double_precision" : failing->constraint},
                      {"psi", psi},
                      {"thin_box_verdict", to_string(r.witness_verdict)}};
  }
  out["stats"] = {{"seconds", seconds}, {"verifications", r.verifications}};
  if (!ctx.flags.single) {
    out["stats"]["center_dextrous"] = r.center_dextrous;
    out["stats"]["inside_pieces"] = r.inside_pieces;
    out["stats"]["outside_pieces"] = r.outside_pieces;
    out["termination"] = to_string(r.termination);
  }
  return out;
}

}  // namespace dexcube::scenarios
