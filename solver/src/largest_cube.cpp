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
#include "cube_lower.hpp"
#include "cube_ranges.hpp"
#include "cube_upper.hpp"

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

using detail::Candidate;
using detail::LowerCertifier;
using detail::MovingBound;
using detail::UpperProver;
using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Centre boxes processed together; fixed so that the search, and so the
// result, is the same for every thread count.
constexpr std::size_t kBatch = 16;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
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

// Distinct contact places kept for pair certificates.
constexpr std::size_t kMaxContacts = 12;
// Partners tried per box, the farthest from its own contact first.
constexpr std::size_t kPairTries = kMaxContacts;

// Largest open list kept: about 100 bytes a node, so under 200 MB.
constexpr std::size_t kMaxOpen = 1'800'000;

// The branch and bound over centre boxes (docs/method.md §6). Each box is
// processed on its own (process: its bound, its midpoint's estimate and a
// proposal), the outcomes merged in batch order (run). The proofs are
// elsewhere: every upper bound in UpperProver (cube_upper.hpp), every
// certified cube in LowerCertifier (cube_lower.hpp), the joint and psi
// ranges of the answer in cube_ranges.hpp.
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
        upper_(mech, criteria, verifier_, bounds_),
        lower_(mech, criteria, model_, options, threads_, arena_, deadline_, upper_),
        record_(options.record_evidence) {}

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
  // `on`: the double-precision model searched (the mechanism's, or the
  // witness model's).
  bool violated(const Mechanism& on, const Criteria& criteria, const Point& m, double h, Point& w) const {
    const local::WorstPoint wp = local::worst_point(on, criteria, cube_box(m, h, dim_), local::Backend::Nlopt,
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
    return estimate_on(mech_, criteria, m, hint_lo, hint_hi, ub, tol, max_tests);
  }
  Estimate estimate_on(const Mechanism& on, const Criteria& criteria, const Point& m, double hint_lo, double hint_hi,
                       double ub, double tol, int max_tests) const {
    Estimate e;
    e.hi = ub;
    int tests = 0;
    auto test = [&](double h) {
      if (!(h > e.lo && h < e.hi)) return;
      ++tests;
      Point w{};
      if (violated(on, criteria, m, h, w)) {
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

  Outcome process(const Node& node, double h_lower, std::size_t witness_count,
                  std::size_t contact_count) const {
    Outcome out;
    const bool have_lower = h_lower > -kInf;
    const double drop_at = have_lower ? h_lower + half_accuracy_ : -kInf;
    double ub = upper_.upper_bound(node.box, node.ub, witness_count, drop_at);
    if (record_ && ub < node.ub) set_proof(out, upper_.explain_bound(node.box, ub, witness_count));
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
    bool proven = e.has_w && upper_.prove_witness(m, e.w, out.verifications);
    if (!proven && estimated && options_.witness_model != nullptr) {
      // The midpoint machine's witness is inside some machine's W: sought
      // again on the witness model, and pushed outward until proven.
      const double tol = std::max(0.5 * r, std::min(options_.accuracy / 16.0, 0.125 * ub));
      Estimate far = estimate_on(*options_.witness_model, criteria_, m, kNaN, kNaN, ub, tol, 12);
      if (far.has_w && prove_pushed(m, far.w, out.verifications)) {
        far.lo = e.lo;  // the proposals' guess stays the midpoint machine's
        e = far;
        proven = true;
      }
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
      if (violated(mech_, model_, m, e.lo, w)) {
        const double tol = std::max(0.5 * r, std::min(options_.accuracy / 16.0, 0.125 * ub));
        guess = estimate(model_, m, kNaN, kNaN, e.lo, tol, 12).lo;
      }
    }
    if (proven) {
      out.witnesses.push_back(e.w);
      const double from_witness = upper_.witness_bound(e.w, node.box);
      if (record_ && from_witness < ub) {
        BoundEvidence why{BoundProof::Witness};
        why.point = e.w;
        set_proof(out, why);
      }
      ub = std::min(ub, from_witness);
      if (estimated && ub > drop_at) {
        const MovingBound moving = upper_.moving_bound(node.box, m, e.w, e.hi, r, out.verifications);
        if (record_ && moving.bound < ub) {
          BoundEvidence why{BoundProof::MovingBox};
          why.s = moving.s;
          why.h = moving.h;
          set_proof(out, why);
        }
        ub = std::min(ub, moving.bound);
      }
      if (estimated && e.hi > 0.0) {
        out.contact = upper_.relative_place(m, e.w);
        out.has_contact = true;
      }
      // The midpoint's cube is below the drop line but the box is not: try
      // to drop it with its own contact and one seen elsewhere.
      if (out.has_contact && ub > drop_at && e.hi < drop_at && have_lower) {
        const double h_t = drop_at;
        const UpperProver::ContactForm own = upper_.contact_form(node.box, m, h_t, out.contact);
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
          const UpperProver::ContactForm other = upper_.contact_form(node.box, m, h_t, contacts_[order[t].second]);
          ++out.verifications;
          const std::optional<double> a = other.ok ? upper_.pair_certificate(node.box, m, own, other) : std::nullopt;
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
  // UpperProver::prove_witness, then w pushed outward along w - m by
  // accuracy / 64, 4 times more each try, up to the accuracy or |w - m| / 16
  // (LargestCubeOptions::witness_model).
  bool prove_pushed(const Point& m, Point& w, std::size_t& verifications) const {
    if (upper_.prove_witness(m, w, verifications)) return true;
    double norm = 0.0;
    for (int k = 0; k < dim_; ++k) norm = std::max(norm, std::fabs(w[k] - m[k]));
    if (!(norm > 0.0)) return false;
    for (double push = options_.accuracy / 64; push <= std::max(options_.accuracy, norm / 16); push *= 4) {
      Point v = w;
      for (int k = 0; k < dim_; ++k) v[k] = w[k] + push * (w[k] - m[k]) / norm;
      ++verifications;
      if (verifier_(thin_box(v)) == Verdict::Outside) {
        w = v;
        return true;
      }
    }
    return false;
  }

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
  // The two provers (cube_upper.hpp, cube_lower.hpp): the witnesses and
  // every proof of a bound, and the certificates of proposed cubes.
  UpperProver upper_;
  LowerCertifier lower_;
  // Distinct relative contact places s (|s|_inf = 1) seen so far.
  std::vector<Point> contacts_;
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

  auto add_witness = [&](const Point& w) { upper_.add_witness(w); };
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
    const std::size_t witness_count = upper_.witnesses().size();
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
          c = lower_.certify_proposal(cube.center, cube.half_edge, h_lower, certify_budget, stats.verifications, found);
          accept(c);
          if (c.tried && c.half_edge == -kInf) failed.push_back({cube.center, cube.half_edge});
        }
        if (c.half_edge == -kInf) {
          c = lower_.certify_proposal(o.guess_center, o.guess_half_edge, h_lower, certify_budget, stats.verifications, found);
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
  stats.witnesses = upper_.witnesses().size();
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
    for (const Point& w : upper_.witnesses()) {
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
