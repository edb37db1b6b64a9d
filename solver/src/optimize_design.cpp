#include "dexcube/optimize_design.hpp"

#include "dexcube/deadline.hpp"
#include "dexcube/verify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>

namespace dexcube {

const char* to_string(DesignTermination t) {
  switch (t) {
    case DesignTermination::Converged: return "converged";
    case DesignTermination::WidthLimit: return "width_limit";
    case DesignTermination::PieceLimit: return "piece_limit";
    case DesignTermination::TimeLimit: return "time_limit";
    case DesignTermination::Interrupted: return "interrupted";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Open {
  DesignPiece piece;
  std::size_t seq = 0;
};

struct LargestUpperFirst {
  bool operator()(const Open& a, const Open& b) const {
    if (a.piece.upper != b.piece.upper) return a.piece.upper < b.piece.upper;
    return a.seq > b.seq;  // the older piece on ties, for determinism
  }
};

bool stopped(Termination t) { return t == Termination::TimeLimit || t == Termination::Interrupted; }

class DesignSearch {
 public:
  DesignSearch(const DesignFamily& family, const Criteria& criteria, const OptimizeDesignOptions& options)
      : family_(family), criteria_(criteria), options_(options), start_(Clock::now()),
        deadline_(Deadline::after(options.search.time_limit, start_, options.search.stop)) {}

  OptimizeDesignResult run(const Interval& range) {
    OptimizeDesignResult out;
    out.edge_piece = range;
    const double min_width = options_.min_width > 0.0 ? options_.min_width : width(range) / 1024;
    std::priority_queue<Open, std::vector<Open>, LargestUpperFirst> open;
    std::vector<DesignPiece> narrow;  // evaluated, too narrow to split
    std::size_t seq = 0;
    const auto consider = [&](const DesignPiece& p) {
      out.dimension = dimension_;
      if (p.point_edge > out.edge) {
        out.edge = p.point_edge;
        out.edge_piece = Interval(mid(p.parameter));
        out.center = p.point_center;
        out.edge_evidence = p.point_evidence;
      }
    };
    const auto add = [&](const DesignPiece& p) {
      consider(p);
      open.push({p, seq++});
    };

    out.termination = DesignTermination::Converged;
    if (auto p = evaluate(range, kInf)) {
      add(*p);
    } else {
      // Stopped before any bound: the whole interval is left, unbounded.
      DesignPiece root;
      root.parameter = range;
      root.upper = kInf;
      open.push({root, seq++});
      out.termination = termination_;
    }
    while (termination_ == DesignTermination::Converged) {
      // Discard what cannot hold a maximiser.
      while (!open.empty() && open.top().piece.upper < out.edge) {
        keep_bound(out, open.top().piece);
        open.pop();
        ++stats_.discarded;
      }
      double upper = open.empty() ? -kInf : open.top().piece.upper;
      for (const DesignPiece& p : narrow) upper = std::max(upper, p.upper);
      if (upper - out.edge <= options_.search.accuracy) break;
      if (open.empty()) {
        out.termination = DesignTermination::WidthLimit;
        break;
      }
      DesignPiece p = open.top().piece;
      open.pop();
      if (!(width(p.parameter) > min_width)) {
        narrow.push_back(p);
        continue;
      }
      if (stats_.pieces + 2 > options_.max_pieces) {
        open.push({p, seq++});
        out.termination = DesignTermination::PieceLimit;
        break;
      }
      const double m = mid(p.parameter);
      bool complete = true;
      for (const Interval& half : {Interval(p.parameter.inf(), m), Interval(m, p.parameter.sup())}) {
        // The half's machines are among the piece's, so the piece's bound holds for them.
        if (auto h = evaluate(half, p.upper, p.bound)) {
          add(*h);
        } else {
          complete = false;
        }
      }
      if (!complete) {
        // Stopped inside a half: keep the piece whole, with its own bound.
        open.push({p, seq++});
        out.termination = termination_;
      }
    }
    if (termination_ != DesignTermination::Converged) out.termination = termination_;

    // The pieces left: every piece whose bound reaches the best edge.
    while (!open.empty()) {
      narrow.push_back(open.top().piece);
      open.pop();
    }
    for (const DesignPiece& p : narrow) {
      keep_bound(out, p);
      if (p.upper >= out.edge) {
        out.pieces.push_back(p);
      } else {
        ++stats_.discarded;
      }
    }
    std::sort(out.pieces.begin(), out.pieces.end(),
              [](const DesignPiece& a, const DesignPiece& b) { return a.parameter.inf() < b.parameter.inf(); });
    out.edge_upper = out.edge;
    if (!out.pieces.empty()) {
      out.bracket = out.pieces.front().parameter;
      for (const DesignPiece& p : out.pieces) {
        out.bracket = hull(out.bracket, p.parameter);
        out.edge_upper = std::max(out.edge_upper, p.upper);
      }
    } else {
      // Every piece fell below the best edge (each covers its machines,
      // and the best edge's own piece reaches it, so this does not happen).
      out.bracket = out.edge_piece;
    }
    // Not after a time limit or an interrupt: the bisection is more work.
    if (out.center && termination_ == DesignTermination::Converged) {
      out.bracket_edge = bracket_edge(out.bracket, *out.center, out.edge);
      if (deadline_.passed()) {
        // The bisection may have been cut short: its edge is certified, but
        // it is not the largest one to accuracy / 4.
        out.termination =
            deadline_.stop_requested() ? DesignTermination::Interrupted : DesignTermination::TimeLimit;
      }
    }
    stats_.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    out.stats = stats_;
    return out;
  }

 private:
  // The proof of a piece of the final partition, once each.
  static void keep_bound(OptimizeDesignResult& out, const DesignPiece& p) {
    if (!p.bound) return;
    for (const auto& b : out.bounds) {
      if (b == p.bound) return;
    }
    out.bounds.push_back(p.bound);
  }

  // The searches on one piece; nullopt when a time limit or an interrupt
  // struck (termination_ says which).
  std::optional<DesignPiece> evaluate(const Interval& piece, double inherited_upper,
                                      std::shared_ptr<const DesignBound> inherited_bound = nullptr) {
    if (options_.search.stop && options_.search.stop->load()) {
      termination_ = DesignTermination::Interrupted;
      return std::nullopt;
    }
    LargestCubeOptions search = options_.search;
    search.progress = nullptr;
    // Tighter than the bracket asked for, so that the pieces' bounds can
    // close it: each search's own gap is at most a quarter of it.
    search.accuracy = options_.search.accuracy / 4;
    if (!set_time_left(search)) return std::nullopt;
    ++stats_.pieces;
    DesignPiece p;
    p.parameter = piece;
    p.upper = inherited_upper;
    p.bound = std::move(inherited_bound);
    // The one machine at the midpoint.
    const Interval value(mid(piece));
    const LargestCubeResult point = options_.point_search ? options_.point_search(value, search)
                                                          : largest_cube(*family_(value), criteria_, search);
    stats_.verifications += point.stats.verifications;
    dimension_ = point.dimension;
    if (stopped(point.termination)) return halt(point.termination);
    p.point_edge = point.edge;
    p.point_center = point.center;
    if (point.evidence) p.point_evidence = std::make_shared<const LargestCubeEvidence>(*point.evidence);
    if (is_thin(piece)) {
      if (point.edge_upper < p.upper || !p.bound) own_bound(p, piece, point);
      p.upper = std::min(p.upper, point.edge_upper);
      return p;
    }
    // The family's bound comes from points outside W for every machine of
    // the piece, so it bounds each machine's optimum. Its bracket cannot
    // close below the spread of the machines' optima, so it proposes no
    // cube (the machine at the midpoint gave the lower bound) and has a
    // budget of its own.
    LargestCubeOptions family = search;
    family.propose = false;
    family.max_boxes = std::min(options_.search.max_boxes, std::max<std::size_t>(500, 10 * point.stats.boxes));
    const std::vector<DesignFamily> own{family_};
    for (const DesignFamily& f : options_.upper_families.empty() ? own : options_.upper_families) {
      // What the searches before left of the limit, not what it started with.
      if (!set_time_left(family)) return std::nullopt;
      const std::shared_ptr<const Mechanism> machines = f(piece);
      family.witness_model = nullptr;
      const LargestCubeResult all = largest_cube(*machines, criteria_, family);
      stats_.verifications += all.stats.verifications;
      if (stopped(all.termination)) return halt(all.termination);
      const bool stalled = !(all.edge_upper < p.upper);
      if (all.edge_upper < p.upper || !p.bound) own_bound(p, piece, all);
      p.upper = std::min(p.upper, all.edge_upper);
      // Nothing better than the piece's inherited bound: where the
      // parameter grows the reach, the midpoint machine's witnesses lie
      // inside the larger machines' W. Searched again with the witnesses of
      // the machine that reaches farthest (LargestCubeOptions::witness_model).
      const std::shared_ptr<const Mechanism> farthest = stalled ? farthest_end(f, piece) : nullptr;
      if (farthest == nullptr) continue;
      if (!set_time_left(family)) return std::nullopt;
      family.witness_model = farthest.get();
      const LargestCubeResult far = largest_cube(*machines, criteria_, family);
      stats_.verifications += far.stats.verifications;
      if (stopped(far.termination)) return halt(far.termination);
      if (far.edge_upper < p.upper) own_bound(p, piece, far);
      p.upper = std::min(p.upper, far.edge_upper);
    }
    return p;
  }

  // The machine at the end of the piece whose workspace bounds contain the
  // other end's (LargestCubeOptions::witness_model): the parameter then
  // grows the machine's reach, as a leg length does. Null when neither's
  // contains the other's.
  static std::shared_ptr<const Mechanism> farthest_end(const DesignFamily& f, const Interval& piece) {
    std::shared_ptr<const Mechanism> lo = f(Interval(piece.inf())), hi = f(Interval(piece.sup()));
    const auto contains_box = [](const Mechanism& outer, const Mechanism& inner) {
      const Box a = outer.workspace_bounds(), b = inner.workspace_bounds();
      bool larger = false;
      for (int k = 0; k < outer.dimension(); ++k) {
        if (!(a[k].inf() <= b[k].inf() && b[k].sup() <= a[k].sup())) return false;
        larger = larger || a[k].inf() < b[k].inf() || b[k].sup() < a[k].sup();
      }
      return larger;
    };
    if (contains_box(*hi, *lo)) return hi;
    if (contains_box(*lo, *hi)) return lo;
    return nullptr;
  }

  // The piece's bound is its own search's (with evidence recorded).
  static void own_bound(DesignPiece& p, const Interval& piece, const LargestCubeResult& r) {
    if (!r.evidence) return;
    p.bound = std::make_shared<const DesignBound>(DesignBound{piece, r.edge_upper, *r.evidence});
  }

  // The largest edge (to accuracy / 4, by bisection) of a cube at `center`
  // certified for every machine of `bracket`; 0 when none is. A cube a
  // little too large for some machine is rarely proven Outside (its corner
  // is outside only for some machines), so each try has a small budget and
  // counts as too large when it runs out.
  double bracket_edge(const Interval& bracket, const Point& center, double edge) {
    const std::shared_ptr<const Mechanism> machines = family_(bracket);
    const auto certified = [&](double e) {
      const CertifyResult r =
          certify_inside(*machines, cube_box(center, e / 2, dimension_), criteria_, {20'000, 1e-9, false, deadline_});
      stats_.verifications += r.boxes;
      return r.verdict == Verdict::Inside;
    };
    if (certified(edge)) return edge;
    double lo = 0.0, hi = edge;
    // Cut short by the deadline: the largest edge certified so far.
    while (hi - lo > options_.search.accuracy / 4 && !deadline_.passed()) {
      const double e = 0.5 * (lo + hi);
      (certified(e) ? lo : hi) = e;
    }
    return lo;
  }

  // search.time_limit = what is left of the whole run's limit; false (and
  // termination_ TimeLimit) when nothing is left.
  bool set_time_left(LargestCubeOptions& search) {
    if (!deadline_.has_time_limit()) return true;
    const double left = deadline_.seconds_left();
    if (left <= 0.0) {
      termination_ = DesignTermination::TimeLimit;
      return false;
    }
    search.time_limit = left;
    return true;
  }

  std::optional<DesignPiece> halt(Termination t) {
    termination_ = t == Termination::Interrupted ? DesignTermination::Interrupted : DesignTermination::TimeLimit;
    return std::nullopt;
  }

  const DesignFamily& family_;
  const Criteria& criteria_;
  const OptimizeDesignOptions& options_;
  Clock::time_point start_;
  Deadline deadline_;  // options.search.time_limit from start_, for every step
  DesignTermination termination_ = DesignTermination::Converged;
  OptimizeDesignStats stats_;
  int dimension_ = 3;
};

}  // namespace

OptimizeDesignResult optimize_design(const DesignFamily& family, const Interval& range, const Criteria& criteria,
                                     const OptimizeDesignOptions& options) {
  return DesignSearch(family, criteria, options).run(range);
}

}  // namespace dexcube
