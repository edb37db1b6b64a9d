#include "dexcube/largest_cube.hpp"

#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "dexcube/deadline.hpp"
#include "dexcube/local/local_search.hpp"
#include "dexcube/prove_cube.hpp"
#include "dexcube/verify.hpp"
#include "cube_ranges.hpp"

namespace dexcube {

const char* to_string(LocalSolver s) {
  switch (s) {
    case LocalSolver::Nlopt: return "nlopt";
    case LocalSolver::Ipopt: return "ipopt";
  }
  return "unknown";
}

const char* to_string(BoundProof p) {
  switch (p) {
    case BoundProof::None: return "none";
    case BoundProof::Bounds: return "bounds";
    case BoundProof::Witness: return "witness";
    case BoundProof::MovingBox: return "moving_box";
    case BoundProof::Pair: return "pair";
    case BoundProof::NoDextrousCenter: return "no_dextrous_centre";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Centre boxes processed together; fixed so that the search, and so the
// result, is the same for every thread count.
constexpr std::size_t kBatch = 16;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// max over c in [a, b] of |w - c|, rounded up.
double farthest(double w, const Interval& c) {
  const double to_inf = w >= c.inf() ? rounding::sub_up(w, c.inf()) : rounding::sub_up(c.inf(), w);
  const double to_sup = w >= c.sup() ? rounding::sub_up(w, c.sup()) : rounding::sub_up(c.sup(), w);
  return std::max(to_inf, to_sup);
}

struct Node {
  Box box;
  double ub = kInf;  // proven: h*(c) <= ub for every centre c in box
  // A guess [est_lo, est_hi] at h* of this box's midpoint, carried from the
  // parent's estimate (h* is 1-Lipschitz in the max norm); NaN: none.
  double est_lo = kNaN;
  double est_hi = kNaN;
  int depth = 0;
  // With record_evidence: the proof of ub (index into the evidence's
  // proofs), the node's own or the ancestor's whose bound it carries.
  std::uint32_t proof = 0;
  std::uint64_t seq = 0;
};

struct NodeOrder {
  // Largest upper bound first; the older node on ties, for determinism.
  bool operator()(const Node& a, const Node& b) const {
    if (a.ub != b.ub) return a.ub < b.ub;
    return a.seq > b.seq;
  }
};

// Witnesses bucketed by a uniform grid over the workspace bounds, so that a
// box looks only at the witnesses near it. Which witnesses are looked at
// affects how tight a bound is, never whether it is valid.
class WitnessGrid {
 public:
  static constexpr int kCells = 32;

  void reset(const Box& bounds, int dim) {
    dim_ = dim;
    for (int k = 0; k < 3; ++k) {
      lo_[k] = k < dim ? bounds[k].inf() : 0.0;
      scale_[k] = k < dim ? kCells / (bounds[k].sup() - bounds[k].inf()) : 0.0;
    }
    const int n = dim == 3 ? kCells * kCells * kCells : kCells * kCells;
    cells_.assign(static_cast<std::size_t>(n), {});
  }
  // Monotone in x, clamped: every point of [a, b] maps into [index(a), index(b)].
  int index(int k, double x) const {
    if (k >= dim_) return 0;
    const double t = std::floor((x - lo_[k]) * scale_[k]);
    if (!(t >= 0.0)) return 0;
    return t >= kCells - 1 ? kCells - 1 : static_cast<int>(t);
  }
  const std::vector<std::uint32_t>& cell(int i0, int i1, int i2) const {
    return cells_[static_cast<std::size_t>((i2 * kCells + i1) * kCells + i0)];
  }
  void add(const Point& w, std::uint32_t id) {
    const int i0 = index(0, w[0]), i1 = index(1, w[1]), i2 = index(2, w[2]);
    cells_[static_cast<std::size_t>((i2 * kCells + i1) * kCells + i0)].push_back(id);
  }

 private:
  int dim_ = 3;
  std::array<double, 3> lo_{}, scale_{};
  std::vector<std::vector<std::uint32_t>> cells_;
};

struct Candidate {
  Point center{};
  double half_edge = -kInf;  // -inf: nothing certified
  bool tried = false;        // a cube was sent to the certifier
  // With record_evidence: the pieces of cube(center, half_edge) proven
  // Inside, kept from the certificate itself (not proven a second time at
  // the end, which a time limit could cut short).
  std::vector<Box> leaves;
  std::size_t boxes = 0;  // verifications the accepted certificate took
};

// What processing one centre box found; merged in batch order.
struct Outcome {
  bool split = false;
  double ub = -kInf;  // the node's bound (when dropped: what dropped_max keeps)
  std::array<Node, 2> children{};
  std::vector<Point> witnesses;
  std::size_t verifications = 0;
  // The midpoint's cube that looked dextrous (half_edge -inf: none).
  Point guess_center{};
  double guess_half_edge = -kInf;
  // Where the midpoint's cube first leaves W, relative (|s|_inf = 1).
  bool has_contact = false;
  Point contact{};
  // With record_evidence: the proof of ub when this box lowered it.
  bool new_proof = false;
  BoundEvidence proof{};
};

// The result of a moving witness box: bound = h |s|_inf (rounded up), +inf
// when none was proven.
struct MovingBound {
  double bound = kInf;
  double h = 0.0;
  Point s{};
};

// An estimate of h*(m) for a dextrous point m, in double precision: cube(m,
// lo) looked dextrous to a worst-point search and cube(m, hi) holds the
// non-dextrous point w (when has_w).
struct Estimate {
  double lo = 0.0;
  double hi = kInf;
  bool has_w = false;
  Point w{};
};

// The L-infinity radius of a box (first dim coordinates), rounded up.
double radius_inf(const Box& b, int dim) {
  double r = 0.0;
  for (int k = 0; k < dim; ++k) r = std::max(r, rounding::mul_up(0.5, rounding::sub_up(b[k].sup(), b[k].inf())));
  return r;
}

// Verifications of the quick refutation before a certificate.
constexpr std::size_t kRefuteBudget = 3000;

// Distinct contact places kept for pair certificates.
constexpr std::size_t kMaxContacts = 12;
// Partners tried per box, the farthest from its own contact first.
constexpr std::size_t kPairTries = kMaxContacts;

// Largest open list kept: about 100 bytes a node, so under 200 MB.
constexpr std::size_t kMaxOpen = 1'800'000;

class Search {
 public:
  Search(const Mechanism& mech, const Criteria& criteria, const LargestCubeOptions& options)
      : mech_(mech),
        criteria_(criteria),
        verifier_(mech, criteria),
        model_(local::model_criteria(criteria)),
        model_differs_(!(mid(model_.psi_max) == mid(criteria.psi_max))),
        options_(options),
        dim_(mech.dimension()),
        bounds_(mech.workspace_bounds()),
        backend_(options.local == LocalSolver::Ipopt ? local::Backend::Ipopt
                                                     : local::Backend::Nlopt),
        threads_(options.threads > 0 ? options.threads : tbb::info::default_concurrency()),
        arena_(threads_),
        // A hair under accuracy / 2, so that edge_upper - edge computed in
        // double stays <= accuracy.
        half_accuracy_(0.5 * options.accuracy * (1.0 - 1e-9)),
        lsq_(mech.length_squared()),
        lambda_lo_(criteria.lambda_lo()),
        lambda_hi_(criteria.lambda_hi()),
        record_(options.record_evidence) {}

  // certify_inside() on the 2^dim halves-of-halves of a box in parallel: the
  // same proof, and the same verdict and count for any thread count.
  // The pieces rarely cost the same (under passive joint limits one of the
  // Delta's needs twice its eighth of the budget while the others need a
  // third), so the budget is pooled in two rounds: each piece gets an equal
  // share, and when every piece is Inside but those that ran out of it,
  // what the finished pieces left of the budget is shared among those,
  // which start again (so at most twice the budget is spent). Both rounds
  // depend only on counts, never on which thread ran what.
  CertifyResult certify_split(const Box& box, const Criteria& criteria, std::size_t budget,
                              bool record = false) const {
    std::vector<Box> pieces{box};
    for (int k = 0; k < dim_; ++k) {
      std::vector<Box> next;
      for (const Box& b : pieces) {
        const auto halves = bisect(b, k);
        next.push_back(halves[0]);
        next.push_back(halves[1]);
      }
      pieces = std::move(next);
    }
    std::vector<CertifyResult> parts(pieces.size());
    const std::size_t each = budget / pieces.size() + 1;
    std::size_t spent = 0;
    auto run_round = [&](const std::vector<std::size_t>& which, std::size_t share) {
      auto run = [&](std::size_t j) {
        const std::size_t i = which[j];
        parts[i] = certify_inside(mech_, pieces[i], criteria, {share, 1e-12, record, deadline_});
      };
      if (threads_ > 1) {
        arena_.execute([&] { tbb::parallel_for(std::size_t(0), which.size(), run); });
      } else {
        for (std::size_t j = 0; j < which.size(); ++j) run(j);
      }
      for (const std::size_t i : which) spent += parts[i].boxes;
    };
    std::vector<std::size_t> all(pieces.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    run_round(all, each);
    std::vector<std::size_t> starved;  // Unknown only for want of budget
    bool others_inside = true;
    std::size_t finished = 0;  // spent by the pieces proven Inside
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const CertifyResult& r = parts[i];
      if (r.verdict == Verdict::Unknown && !r.stopped && r.boxes >= each) {
        starved.push_back(i);
      } else if (r.verdict != Verdict::Inside) {
        others_inside = false;
      } else {
        finished += r.boxes;
      }
    }
    if (others_inside && !starved.empty() && finished < budget) {
      const std::size_t share = (budget - finished) / starved.size();
      if (share > each) run_round(starved, share);
    }
    CertifyResult out;
    out.verdict = Verdict::Inside;
    out.boxes = spent;
    for (const CertifyResult& r : parts) {
      out.stopped = out.stopped || r.stopped;
      out.leaves.insert(out.leaves.end(), r.leaves.begin(), r.leaves.end());
      if (r.verdict == Verdict::Outside) out.verdict = Verdict::Outside;
      if (r.verdict == Verdict::Unknown && out.verdict == Verdict::Inside) out.verdict = Verdict::Unknown;
    }
    return out;
  }

  // The proven bound of a centre box from the workspace bounds (the cube
  // lies in W, which lies in bounds_) and the witnesses [0, count).
  double upper_bound(const Box& c, double inherited, std::size_t count, double drop_at) const {
    double u = inherited;
    for (int k = 0; k < dim_; ++k) {
      u = std::min(u, rounding::sub_up(c[k].sup(), bounds_[k].inf()));
      u = std::min(u, rounding::sub_up(bounds_[k].sup(), c[k].inf()));
    }
    if (!(u > drop_at)) return u;
    // Only a witness within |w - mid c|_inf < u of the centre can lower u.
    std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (int k = 0; k < dim_; ++k) {
      lo[k] = grid_.index(k, c[k].sup() - u);
      hi[k] = grid_.index(k, c[k].inf() + u);
    }
    for (int i0 = lo[0]; i0 <= hi[0]; ++i0) {
      for (int i1 = lo[1]; i1 <= hi[1]; ++i1) {
        for (int i2 = lo[2]; i2 <= hi[2]; ++i2) {
          for (const std::uint32_t i : grid_.cell(i0, i1, i2)) {
            if (i >= count) break;  // cells list witnesses in the order found
            u = std::min(u, witness_bound(witnesses_[i], c));
          }
          if (!(u > drop_at)) return u;
        }
      }
    }
    return u;
  }

  // Which of the workspace bounds and the witnesses [0, count) gave the bound
  // u < inherited that upper_bound() returned (for the evidence only; the
  // same candidates, so one of them equals u).
  BoundEvidence explain_bound(const Box& c, double u, std::size_t count) const {
    BoundEvidence e;
    double from_bounds = kInf;
    for (int k = 0; k < dim_; ++k) {
      from_bounds = std::min(from_bounds, rounding::sub_up(c[k].sup(), bounds_[k].inf()));
      from_bounds = std::min(from_bounds, rounding::sub_up(bounds_[k].sup(), c[k].inf()));
    }
    if (from_bounds <= u) {
      e.kind = BoundProof::Bounds;
      return e;
    }
    std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (int k = 0; k < dim_; ++k) {
      lo[k] = grid_.index(k, c[k].sup() - from_bounds);
      hi[k] = grid_.index(k, c[k].inf() + from_bounds);
    }
    for (int i0 = lo[0]; i0 <= hi[0]; ++i0) {
      for (int i1 = lo[1]; i1 <= hi[1]; ++i1) {
        for (int i2 = lo[2]; i2 <= hi[2]; ++i2) {
          for (const std::uint32_t i : grid_.cell(i0, i1, i2)) {
            if (i >= count) break;
            if (witness_bound(witnesses_[i], c) <= u) {
              e.kind = BoundProof::Witness;
              e.point = witnesses_[i];
              return e;
            }
          }
        }
      }
    }
    return e;  // not reached: u came from one of these candidates
  }

  // A cube centred in c that holds the non-dextrous point w is not in W, so
  // h*(c') <= |w - c'|_inf for every c' in c; the max over c, rounded up.
  double witness_bound(const Point& w, const Box& c) const {
    double d = 0.0;
    for (int k = 0; k < dim_; ++k) d = std::max(d, farthest(w[k], c[k]));
    return d;
  }

  // Certifies a cube near a guess: the largest of h - tau, h - 4 tau, h -
  // 16 tau that certify_inside() proves, or nothing; tau is accuracy / 16
  // (less for a cube smaller than the accuracy).
  Candidate certify_proposal(const Point& c, double h, double floor, std::size_t budget,
                             std::size_t& verifications, std::vector<Point>& found) const {
    // Not closer to the guess than 1e-8 h: a cube that touches the boundary
    // that closely costs the whole budget, whatever the accuracy asked.
    const double tau = std::min(std::max(options_.accuracy / 16.0, 1e-8 * h), h / 64.0);
    double step = tau;
    Candidate out;
    for (int attempt = 0; attempt < 3; ++attempt, step *= 4.0) {
      const double try_h = h - step;
      if (!(try_h > 0.0) || try_h <= floor || deadline_.passed()) break;
      out.tried = true;
      const Box cube = cube_box(c, try_h, dim_);
      // Cheap refutations first: a denser worst-point search (5 points per
      // axis, four descents), then a short bisection. certify_inside stops at the first piece
      // it cannot split (where the cube crosses the boundary of W), and a
      // cube across a thin wall of non-dextrous points (near singularities)
      // would spend its whole budget there; a short bisection that goes on
      // past such pieces often finds a piece proven outside instead. Its
      // centre is then a witness that bounds the boxes near it, so that
      // their guesses stop crossing the wall.
      const local::WorstPoint worst = local::worst_point(mech_, model_, cube, local::Backend::Nlopt, true, 0.0, 4);
      if (worst.margin < 0.0) {
        Point w = worst.point;
        if (prove_witness(c, w, verifications)) {
          found.push_back(w);
          break;
        }
      }
      const ProveResult quick = prove_cube(mech_, cube, criteria_, {kRefuteBudget, 1e-9, false, deadline_});
      verifications += quick.verifications;
      if (quick.witness && quick.witness_verdict == Verdict::Outside) {
        found.push_back(*quick.witness);
        break;
      }
      CertifyResult r = certify_split(cube, criteria_, budget, record_);
      verifications += r.boxes;
      if (r.verdict == Verdict::Inside) {
        Candidate proven{c, try_h, true, std::move(r.leaves), r.boxes};
        // Between the proven try and the one that failed before it.
        double failed_h = attempt > 0 ? h - step / 4.0 : try_h;
        for (int b = 0; b < options_.certificate_bisections && attempt > 0 && !deadline_.passed(); ++b) {
          const double mid_h = 0.5 * (proven.half_edge + failed_h);
          CertifyResult m = certify_split(cube_box(c, mid_h, dim_), criteria_, budget, record_);
          verifications += m.boxes;
          if (m.verdict == Verdict::Inside) {
            proven = {c, mid_h, true, std::move(m.leaves), m.boxes};
          } else {
            failed_h = mid_h;
          }
        }
        return proven;
      }
    }
    return out;
  }

  // A local max-min solve from `start`, its cube clamped to the region.
  local::LocalCube local_solve(const Point& start) const {
    local::LocalCubeOptions lo;
    lo.backend = backend_;
    lo.region = region_;
    lo.deadline = deadline_;
    local::LocalCube cube = local::local_largest_cube(mech_, model_, start, lo);
    // The certified centre must lie in the region that edge_upper is about
    // (Ipopt may relax bounds by ~1e-8).
    for (int k = 0; k < dim_; ++k) {
      cube.center[k] = std::clamp(cube.center[k], region_[k].inf(), region_[k].sup());
    }
    return cube;
  }

  // Does cube(m, h) hold a non-dextrous point? A worst-point search: the
  // grid of the cube's corners, edge and face points (5 per axis in the
  // plane), then one local descent.
  bool violated(const Criteria& criteria, const Point& m, double h, Point& w) const {
    const local::WorstPoint wp = local::worst_point(mech_, criteria, cube_box(m, h, dim_), local::Backend::Nlopt,
                                                    dim_ == 2, 0.0, 1);
    if (wp.margin < 0.0) {
      w = wp.point;
      return true;
    }
    return false;
  }

  // Brackets h*(m) to within tol, starting from the parent's bracket and
  // never above the box's proven bound `ub`.
  Estimate estimate(const Criteria& criteria, const Point& m, double hint_lo, double hint_hi, double ub,
                    double tol, int max_tests) const {
    Estimate e;
    e.hi = ub;
    int tests = 0;
    auto test = [&](double h) {
      if (!(h > e.lo && h < e.hi)) return;
      ++tests;
      Point w{};
      if (violated(criteria, m, h, w)) {
        e.hi = h;
        e.w = w;
        e.has_w = true;
      } else {
        e.lo = h;
      }
    };
    if (std::isfinite(hint_lo)) test(hint_lo);
    if (std::isfinite(hint_hi)) test(hint_hi);
    while (e.hi - e.lo > tol && tests < max_tests) {
      const double before = tests;
      test(0.5 * (e.lo + e.hi));
      if (tests == before) break;  // no double strictly between
    }
    return e;
  }

  // Proves w outside W (a thin-box verification), nudging it away from m
  // once when the first try cannot decide.
  bool prove_witness(const Point& m, Point& w, std::size_t& verifications) const {
    ++verifications;
    if (verifier_(thin_box(w)) == Verdict::Outside) return true;
    Point v = w;
    for (int k = 0; k < dim_; ++k) v[k] = w[k] + 1e-6 * (w[k] - m[k]);
    ++verifications;
    if (verifier_(thin_box(v)) == Verdict::Outside) {
      w = v;
      return true;
    }
    return false;
  }

  // (w - m) scaled so that its largest component is exactly +-1.
  Point relative_place(const Point& m, const Point& w) const {
    Point s{0.0, 0.0, 0.0};
    int big = 0;
    for (int k = 1; k < dim_; ++k) {
      if (std::fabs(w[k] - m[k]) > std::fabs(w[big] - m[big])) big = k;
    }
    const double norm = std::fabs(w[big] - m[big]);
    if (!(norm > 0.0)) return s;
    for (int k = 0; k < dim_; ++k) s[k] = k == big ? std::copysign(1.0, w[k] - m[k]) : (w[k] - m[k]) / norm;
    return s;
  }

  // A bound that moves with the centre: with s = (w - m) / |w - m|_inf the
  // relative place where cube(m, .) leaves W, the box O(h) = box + h s holds
  // c + h s for every centre c in the box; when O(h) is proven Outside,
  // every cube of half-edge h centred in the box holds a non-dextrous
  // point, so h bounds h* over the whole box. Where the contact slides
  // along the boundary as c moves (flat optima), this is tight to second
  // order in the box's radius, while a fixed point w costs the radius.
  // Returns the least such h found in [hi, hi + r], or +inf.
  MovingBound moving_bound(const Box& box, const Point& m, const Point& w, double hi, double r,
                           std::size_t& verifications) const {
    Point s{0.0, 0.0, 0.0};
    double norm = 0.0;
    for (int k = 0; k < dim_; ++k) norm = std::max(norm, std::fabs(w[k] - m[k]));
    if (!(norm > 0.0)) return {};
    double s_max = 0.0;  // |s|_inf, about 1
    for (int k = 0; k < dim_; ++k) {
      s[k] = (w[k] - m[k]) / norm;
      s_max = std::max(s_max, std::fabs(s[k]));
    }
    auto outside_at = [&](double h) {
      Box o = box;
      for (int k = 0; k < dim_; ++k) {
        o[k] = Interval(rounding::add_down(box[k].inf(), rounding::mul_down(h, s[k])),
                        rounding::add_up(box[k].sup(), rounding::mul_up(h, s[k])));
      }
      ++verifications;
      return verifier_(o) == Verdict::Outside;
    };
    double bad = hi, good = hi + r;
    if (!outside_at(good)) return {};
    for (int i = 0; i < 4; ++i) {
      const double h = 0.5 * (bad + good);
      (outside_at(h) ? good : bad) = h;
    }
    return {rounding::mul_up(good, s_max), good, s};
  }

  // det of P_lo (which = 0) or P_hi (1): its value at the point y, and an
  // enclosure of its gradient over the box x, which must hold y and lie
  // inside the cylinders.
  struct Linearised {
    bool ok = false;
    Interval value;
    std::array<Interval, 3> grad{};
  };
  Linearised linearise(const Box& x, const Point& y, int which) const {
    Linearised out;
    const Vec3<DualI> p{DualI::variable(x[0], 0), DualI::variable(x[1], 1), DualI::variable(x[2], 2)};
    const LegGram<DualI> g = mech_.legs(p);
    for (int i = 0; i < 3; ++i) {
      if (!certainly_positive(g.clearance[i].v)) return out;
    }
    const DualI d = which == 0 ? det(lower_pencil(g, lsq_, lambda_lo_)) : det(upper_pencil(g, lsq_, lambda_hi_));
    const LegGram<Interval> gy = mech_.legs(thin_box(y));
    out.value = which == 0 ? det(lower_pencil(gy, lsq_, lambda_lo_)) : det(upper_pencil(gy, lsq_, lambda_hi_));
    out.grad = {d.d[0], d.d[1], d.d[2]};
    out.ok = !is_empty(out.value);
    for (const Interval& gk : out.grad) out.ok = out.ok && !is_empty(gk);
    return out;
  }

  // The contact place s of one face, edge or corner of the cube, relative:
  // f_s(c) = det P(c + h s) for the pencil that fails there, linearised
  // over the centre box.
  struct ContactForm {
    bool ok = false;
    int which = 0;  // det P_lo (0) or det P_hi (1)
    Linearised lin;
    std::array<Interval, 3> offset{};  // (m + h s) - y, enclosed: y is m + h s rounded
  };
  ContactForm contact_form(const Box& box, const Point& m, double h, const Point& s) const {
    ContactForm f;
    Point y = m;
    Box x = box;
    for (int k = 0; k < dim_; ++k) {
      y[k] = m[k] + h * s[k];
      x[k] = Interval(rounding::add_down(box[k].inf(), rounding::mul_down(h, s[k])),
                      rounding::add_up(box[k].sup(), rounding::mul_up(h, s[k])));
      f.offset[k] = Interval(m[k]) + Interval(h) * Interval(s[k]) - Interval(y[k]);
      if (!contains(x[k], y[k])) return f;
    }
    const local::SmoothMargins sm = local::smooth_margins(mech_, criteria_, y);
    f.which = sm.g[0] < sm.g[1] ? 0 : 1;
    f.lin = linearise(x, y, f.which);
    f.ok = f.lin.ok;
    return f;
  }

  // Two contacts at once: when a f_1(c) + b f_2(c) < 0 over the centre box
  // for some weights a, b >= 0, then at every centre c one of the points c +
  // h s_j has a negative determinant, so is not dextrous, and h bounds h*
  // over the box. At an optimum held by opposite contacts (a ridge of h*
  // whose slope no single contact can follow) the weights cancel the
  // gradients, and the enclosure is second order in the box's radius.
  // Returns the weight a that worked (b = 1 - a), or nothing.
  std::optional<double> pair_certificate(const Box& box, const Point& m, const ContactForm& f1,
                                         const ContactForm& f2) const {
    std::array<Interval, 3> delta{};
    for (int k = 0; k < dim_; ++k) delta[k] = box[k] - Interval(m[k]);
    std::vector<double> weights{0.0, 1.0};
    for (int k = 0; k < dim_; ++k) {
      const double g1 = mid(f1.lin.grad[k]), g2 = mid(f2.lin.grad[k]);
      if (g2 != g1) {
        const double t = g2 / (g2 - g1);  // a g1 + (1 - a) g2 = 0
        if (t > 0.0 && t < 1.0) weights.push_back(t);
      }
    }
    for (const double t : weights) {
      const Interval a(t), b(1.0 - t);  // both >= 0: any such pair is valid
      Interval total = a * f1.lin.value + b * f2.lin.value;
      for (int k = 0; k < dim_; ++k) {
        total = total + (a * f1.lin.grad[k] + b * f2.lin.grad[k]) * delta[k] +
                a * f1.lin.grad[k] * f1.offset[k] + b * f2.lin.grad[k] * f2.offset[k];
      }
      if (certainly_negative(total)) return t;
    }
    return std::nullopt;
  }

  Outcome process(const Node& node, double h_lower, std::size_t witness_count,
                  std::size_t contact_count) const {
    Outcome out;
    const bool have_lower = h_lower > -kInf;
    const double drop_at = have_lower ? h_lower + half_accuracy_ : -kInf;
    double ub = upper_bound(node.box, node.ub, witness_count, drop_at);
    if (record_ && ub < node.ub) set_proof(out, explain_bound(node.box, ub, witness_count));
    if (ub <= drop_at || ub < 0.0) {
      out.ub = ub < 0.0 ? -kInf : ub;
      return out;
    }
    ++out.verifications;
    if (verifier_(node.box) == Verdict::Outside) {  // no centre is dextrous
      if (record_) set_proof(out, {BoundProof::NoDextrousCenter});
      return out;
    }

    // The box's own bound: a witness near the boundary point that the cube
    // about the midpoint first touches, so that ub falls to about h*(m) +
    // radius whatever the lower bound is.
    const Point m = mid(node.box);
    const double r = radius_inf(node.box, dim_);
    Estimate e;
    bool estimated = false;
    if (local::margin_value(mech_, criteria_, m) < 0.0) {
      e.has_w = true;
      e.w = m;
      e.hi = 0.0;
    } else {
      // Never coarser than an eighth of the bound: an accuracy larger than
      // the problem still brackets h* well enough to propose a cube.
      const double tol = std::max(0.5 * r, std::min(options_.accuracy / 16.0, 0.125 * ub));
      double hint_lo = node.est_lo, hint_hi = node.est_hi;
      if (!(hint_lo >= 0.0)) hint_lo = kNaN;
      // A box that cannot be split is estimated once for all.
      const int k = widest_coordinate(node.box, dim_);
      const double split_at = mid(node.box[k]);
      const bool splittable = node.box[k].inf() < split_at && split_at < node.box[k].sup();
      e = estimate(criteria_, m, hint_lo, hint_hi, ub, tol, splittable ? 12 : 80);
      estimated = true;
    }
    // With psi_max clamped in the model, the scenario's bracket may hold
    // cubes across a singularity's thin wall (the witness side needs
    // them: only points of the true wall are proven outside); the guess
    // comes from the model's own bracket, below it, when it could be
    // worth a proposal.
    double guess = estimated ? e.lo : 0.0;
    if (estimated && model_differs_ && e.lo > 0.0 && (!have_lower || e.lo > h_lower + options_.accuracy / 8.0)) {
      // The model's W lies in the scenario's: its h*(m) is below e.hi.
      Point w{};
      if (violated(model_, m, e.lo, w)) {
        const double tol = std::max(0.5 * r, std::min(options_.accuracy / 16.0, 0.125 * ub));
        guess = estimate(model_, m, kNaN, kNaN, e.lo, tol, 12).lo;
      }
    }
    if (e.has_w && prove_witness(m, e.w, out.verifications)) {
      out.witnesses.push_back(e.w);
      const double from_witness = witness_bound(e.w, node.box);
      if (record_ && from_witness < ub) {
        BoundEvidence why{BoundProof::Witness};
        why.point = e.w;
        set_proof(out, why);
      }
      ub = std::min(ub, from_witness);
      if (estimated && ub > drop_at) {
        const MovingBound moving = moving_bound(node.box, m, e.w, e.hi, r, out.verifications);
        if (record_ && moving.bound < ub) {
          BoundEvidence why{BoundProof::MovingBox};
          why.s = moving.s;
          why.h = moving.h;
          set_proof(out, why);
        }
        ub = std::min(ub, moving.bound);
      }
      if (estimated && e.hi > 0.0) {
        out.contact = relative_place(m, e.w);
        out.has_contact = true;
      }
      // The midpoint's cube is below the drop line but the box is not: try
      // to drop it with its own contact and one seen elsewhere.
      if (out.has_contact && ub > drop_at && e.hi < drop_at && have_lower) {
        const double h_t = drop_at;
        const ContactForm own = contact_form(node.box, m, h_t, out.contact);
        // The partner of a ridge lies across the cube: farthest places first.
        std::array<std::pair<double, std::size_t>, kMaxContacts> order{};
        for (std::size_t j = 0; j < contact_count; ++j) {
          double d = 0.0;
          for (int k = 0; k < dim_; ++k) d = std::max(d, std::fabs(contacts_[j][k] - out.contact[k]));
          order[j] = {-d, j};
        }
        std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(contact_count));
        const std::size_t tries = std::min<std::size_t>(contact_count, kPairTries);
        for (std::size_t t = 0; own.ok && t < tries; ++t) {
          const ContactForm other = contact_form(node.box, m, h_t, contacts_[order[t].second]);
          ++out.verifications;
          const std::optional<double> a = other.ok ? pair_certificate(node.box, m, own, other) : std::nullopt;
          if (a) {
            if (record_) {
              BoundEvidence why{BoundProof::Pair};
              why.s = out.contact;
              why.s2 = contacts_[order[t].second];
              why.h = h_t;
              why.pencils = {own.which, other.which};
              why.weights = {*a, 1.0 - *a};
              set_proof(out, why);
            }
            ub = h_t;
            break;
          }
        }
      }
    }
    if (estimated && guess > 0.0) {
      out.guess_center = m;
      out.guess_half_edge = guess;
    }
    out.ub = ub;
    if (ub <= drop_at) return out;
    const int k = widest_coordinate(node.box, dim_);
    const double split_at = mid(node.box[k]);
    if (!(node.box[k].inf() < split_at && split_at < node.box[k].sup())) return out;  // cannot split: kept as is
    out.split = true;
    const auto halves = bisect(node.box, k);
    for (int i = 0; i < 2; ++i) {
      Node& child = out.children[static_cast<std::size_t>(i)];
      child.box = halves[static_cast<std::size_t>(i)];
      child.ub = ub;
      child.depth = node.depth + 1;
      if (estimated) {
        // |h*(m') - h*(m)| <= |m' - m|_inf for the child's midpoint m'.
        const double shift = std::fabs(mid(child.box[k]) - m[k]);
        child.est_lo = std::max(0.0, e.lo - shift);
        child.est_hi = std::isfinite(e.hi) ? e.hi + shift : kNaN;
      }
    }
    return out;
  }

  LargestCubeResult run();

 private:
  bool out_of_time() const { return deadline_.time_passed(); }

  // False when the deadline cut one of the psi ranges' proofs short.
  bool finish_ranges(LargestCubeResult& result) const;
  static void set_proof(Outcome& out, const BoundEvidence& why) {
    out.new_proof = true;
    out.proof = why;
  }

  const Mechanism& mech_;
  const Criteria& criteria_;
  // verify() with its constants computed once for the whole search (its
  // calls are const and keep no state: shared by the threads).
  BoxVerifier verifier_;
  // The criteria of proposals (local solves, guesses, the refutations'
  // worst points): psi_max clamped to local::kModelPsiMax, where the local
  // model sees the wall of points beyond psi_max along a parallel
  // singularity. Witnesses and every verdict use criteria_.
  Criteria model_;
  bool model_differs_ = false;
  const LargestCubeOptions& options_;
  int dim_;
  Box bounds_;
  Box region_{};
  local::Backend backend_;
  int threads_;
  mutable tbb::task_arena arena_;
  double half_accuracy_;
  // task.time_limit from the start of run(), and the caller's stop flag:
  // every step that can run long (certificates, refutations, local solves,
  // the psi ranges) checks it, so the limit holds for the whole search.
  Deadline deadline_{};
  std::array<Interval, 3> lsq_;
  Interval lambda_lo_, lambda_hi_;
  std::vector<Point> witnesses_;
  // Distinct relative contact places s (|s|_inf = 1) seen so far.
  std::vector<Point> contacts_;
  WitnessGrid grid_;
  bool record_ = false;
};

LargestCubeResult Search::run() {
  const auto t0 = Clock::now();
  deadline_ = Deadline::after(options_.time_limit, t0, options_.stop);
  LargestCubeResult result;
  result.dimension = dim_;
  region_ = options_.region.value_or(bounds_);
  if (dim_ == 2) region_[2] = Interval(0.0);
  const int threads = threads_;
  result.stats.threads = threads;
  tbb::task_arena& arena = arena_;
  grid_.reset(bounds_, dim_);

  double h_lower = -kInf;
  Point best{};  // the certified cube's centre once h_lower > -inf
  std::vector<Box> best_leaves;  // with record_: the certificate of `best`
  // A better cube costs about as much to certify as the last one accepted
  // (its pieces are as fine near the same boundary): the budget follows
  // it, at twice that, so that a proposal is not refused for want of
  // budget again and again (the Delta under a 40° passive limit needs 600k
  // verifications where the default budget is 400k).
  std::size_t certify_budget = options_.certify_budget;
  double dropped_max = -kInf;  // the largest bound of a dropped or stuck box
  std::priority_queue<Node, std::vector<Node>, NodeOrder> open;
  std::uint64_t seq = 0;
  LargestCubeStats& stats = result.stats;

  auto add_witness = [&](const Point& w) {
    grid_.add(w, static_cast<std::uint32_t>(witnesses_.size()));
    witnesses_.push_back(w);
  };
  auto accept = [&](const Candidate& c) {
    stats.proposals_tried += c.tried ? 1 : 0;
    if (c.half_edge > h_lower) {
      h_lower = c.half_edge;
      best = c.center;
      best_leaves = c.leaves;
      certify_budget = std::max(certify_budget, 2 * c.boxes);
      ++stats.proposals_accepted;
    }
  };

  // The evidence: proofs_[0] is None, the bound +inf of the root.
  std::vector<BoundEvidence> proofs;
  std::vector<CenterLeaf> leaves;
  if (record_) proofs.push_back({});

  if (!is_empty(region_)) {
    Node root;
    root.box = region_;
    root.seq = seq++;
    open.push(root);
  }

  auto upper_now = [&]() {
    double u = dropped_max;
    if (!open.empty()) u = std::max(u, open.top().ub);
    return u;
  };
  // What stops the search: its own bound, or one proven elsewhere.
  const double known_upper = 0.5 * options_.known_edge_upper;
  auto bound_now = [&]() { return std::min(upper_now(), known_upper); };
  // A guess is worth a local solve and a certificate only when it beats the
  // lower bound by a share of the gap: a bounded number of certificates.
  auto worth = [&](double guess) {
    if (h_lower == -kInf) return guess > 0.0;
    const double gap = bound_now() - h_lower;
    return guess > h_lower + std::max(options_.accuracy / 8.0, gap / 16.0);
  };
  // Local solves from different guesses often end at the same optimum (to
  // 1e-15 under passive joint limits, where a certificate costs seconds):
  // a cube that failed its certificate is not tried again, nor a larger one
  // about the same centre. This chooses proposals only, never a bound.
  struct Failed {
    Point center;
    double half_edge;
  };
  std::vector<Failed> failed;
  auto failed_before = [&](const Point& c, double h) {
    for (const Failed& f : failed) {
      double d = 0.0;
      for (int k = 0; k < dim_; ++k) d = std::max(d, std::fabs(c[k] - f.center[k]));
      if (d <= 1e-9 * f.half_edge && h >= f.half_edge * (1.0 - 1e-9)) return true;
    }
    return false;
  };
  auto last_report = t0;
  Termination termination = Termination::Converged;
  std::vector<Node> batch;
  std::vector<Outcome> outcomes;
  while (!open.empty()) {
    if (h_lower > -kInf && bound_now() <= h_lower + half_accuracy_) break;
    if (out_of_time()) {
      termination = Termination::TimeLimit;
      break;
    }
    if (options_.stop != nullptr && options_.stop->load()) {
      termination = Termination::Interrupted;
      break;
    }
    if (stats.boxes >= options_.max_boxes || open.size() >= kMaxOpen) {
      termination = Termination::BoxLimit;
      break;
    }
    batch.clear();
    while (!open.empty() && batch.size() < kBatch) {
      batch.push_back(open.top());
      open.pop();
    }
    outcomes.assign(batch.size(), Outcome{});
    const std::size_t witness_count = witnesses_.size();
    const double h_snapshot = h_lower;
    const std::size_t contact_count = contacts_.size();
    auto work = [&](std::size_t i) { outcomes[i] = process(batch[i], h_snapshot, witness_count, contact_count); };
    if (threads > 1) {
      arena.execute([&] {
        tbb::parallel_for(std::size_t(0), batch.size(), [&](std::size_t i) { work(i); }, tbb::simple_partitioner());
      });
    } else {
      for (std::size_t i = 0; i < batch.size(); ++i) work(i);
    }
    // Merge in batch order: the same state for every thread count.
    int best_guess = -1;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      Outcome& o = outcomes[i];
      ++stats.boxes;
      stats.verifications += o.verifications;
      for (const Point& w : o.witnesses) add_witness(w);
      if (o.has_contact && contacts_.size() < kMaxContacts) {
        bool seen = false;
        for (const Point& q : contacts_) {
          double d = 0.0;
          for (int k = 0; k < dim_; ++k) d = std::max(d, std::fabs(q[k] - o.contact[k]));
          seen = seen || d < 0.05;
        }
        if (!seen) contacts_.push_back(o.contact);
      }
      std::uint32_t proof = batch[i].proof;
      if (record_ && o.new_proof) {
        proof = static_cast<std::uint32_t>(proofs.size());
        proofs.push_back(o.proof);
      }
      if (o.split) {
        for (Node& child : o.children) {
          child.seq = seq++;
          child.proof = proof;
          open.push(child);
        }
      } else {
        dropped_max = std::max(dropped_max, o.ub);
        if (record_) leaves.push_back({batch[i].box, o.ub, proof});
      }
      if (o.guess_half_edge > -kInf &&
          (best_guess < 0 || o.guess_half_edge > outcomes[static_cast<std::size_t>(best_guess)].guess_half_edge)) {
        best_guess = static_cast<int>(i);
      }
    }
    // The lower bound, fed by the search: the batch's best guess, improved
    // by a local max-min solve started there (a point proven dextrous), then
    // certified.
    if (options_.propose && best_guess >= 0 && worth(outcomes[static_cast<std::size_t>(best_guess)].guess_half_edge)) {
      const Outcome& o = outcomes[static_cast<std::size_t>(best_guess)];
      ++stats.verifications;
      if (verifier_(thin_box(o.guess_center)) == Verdict::Inside) {
        ++stats.local_solves;
        const local::LocalCube cube = local_solve(o.guess_center);
        Candidate c;
        std::vector<Point> found;
        if (cube.half_edge > o.guess_half_edge && worth(cube.half_edge) && !failed_before(cube.center, cube.half_edge)) {
          c = certify_proposal(cube.center, cube.half_edge, h_lower, certify_budget, stats.verifications, found);
          accept(c);
          if (c.tried && c.half_edge == -kInf) failed.push_back({cube.center, cube.half_edge});
        }
        if (c.half_edge == -kInf) {
          c = certify_proposal(o.guess_center, o.guess_half_edge, h_lower, certify_budget, stats.verifications, found);
          accept(c);
        }
        for (const Point& w : found) add_witness(w);
      }
    }
    if (options_.progress && seconds_since(last_report) > 0.2) {
      last_report = Clock::now();
      options_.progress({seconds_since(t0), stats.boxes, open.size(),
                         h_lower > -kInf ? 2.0 * h_lower : 0.0, 2.0 * std::max(upper_now(), h_lower)});
    }
  }

  const double upper = upper_now();
  stats.witnesses = witnesses_.size();
  if (h_lower > -kInf && termination == Termination::Converged &&
      !(std::min(upper, known_upper) <= h_lower + half_accuracy_)) {
    // Boxes too narrow to split kept their bounds: the accuracy was not
    // reached, though both bounds hold.
    termination = Termination::BoxLimit;
  }
  if (h_lower == -kInf && termination == Termination::Converged) {
    // Every centre box was proven outside W (upper stays -inf) or nothing
    // could be certified although the search was complete.
    termination = upper == -kInf ? Termination::Empty : Termination::BoxLimit;
  }
  result.termination = termination;
  if (h_lower > -kInf) {
    result.center = best;
    result.edge = 2.0 * h_lower;
    result.edge_upper = 2.0 * std::max(upper, h_lower);
    if (!finish_ranges(result) && termination == Termination::Converged) {
      // The bracket converged, but the deadline cut a psi range's proof
      // short (that range is the scenario's bound, valid but looser).
      termination = deadline_.stop_requested() ? Termination::Interrupted : Termination::TimeLimit;
      result.termination = termination;
    }
    double nearest = kInf;
    for (const Point& w : witnesses_) {
      double d = 0.0;
      for (int k = 0; k < dim_; ++k) d = std::max(d, rounding::sub_up(std::max(w[k], best[k]), std::min(w[k], best[k])));
      if (d < nearest) {
        nearest = d;
        result.binding_point = w;
      }
    }
    result.binding_distance = nearest;
  } else {
    result.edge = 0.0;
    result.edge_upper = upper == -kInf ? 0.0 : 2.0 * upper;
  }
  if (record_) {
    LargestCubeEvidence& ev = result.evidence.emplace();
    ev.region = region_;
    ev.bounds = bounds_;
    while (!open.empty()) {
      leaves.push_back({open.top().box, open.top().ub, open.top().proof});
      open.pop();
    }
    ev.proofs = std::move(proofs);
    ev.leaves = std::move(leaves);
    if (h_lower > -kInf) {
      ev.cube = cube_box(best, h_lower, dim_);
      ev.cube_leaves = std::move(best_leaves);
    }
  }
  stats.seconds = seconds_since(t0);
  if (options_.progress) {
    options_.progress({stats.seconds, stats.boxes, open.size(), result.edge, result.edge_upper});
  }
  return result;
}
bool Search::finish_ranges(LargestCubeResult& result) const {
  return cube_ranges({mech_, criteria_, dim_, threads_, arena_, options_.certify_budget, deadline_}, result);
}

}  // namespace

LargestCubeResult largest_cube(const Mechanism& mech, const Criteria& criteria,
                               const LargestCubeOptions& options) {
  Search search(mech, criteria, options);
  return search.run();
}

}  // namespace dexcube
