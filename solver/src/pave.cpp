#include "dexcube/pave.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <mutex>
#include <utility>

#include "dexcube/verify.hpp"
#include "huge_pages.hpp"

namespace dexcube {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Item {
  Box box;
  BoxKnowledge known;
};

using BoxStore = std::vector<Box, HugePageAllocator<Box>>;

// Where one thread writes the boxes it settles, in the order it settles them.
struct Journal {
  std::array<BoxStore, 4> boxes;  // by Kind
  // Starts at one huge page per kind rather than growing through small ones
  // (huge_pages.hpp).
  Journal() {
    for (BoxStore& b : boxes) b.reserve(kHugePage / sizeof(Box));
  }
};

enum Kind { kInner, kBoundary, kOuter, kUnfinished };

// The boxes one part of the paving produced, in the order it produced them:
// a range of its thread's journal for each kind.
struct Pieces {
  Journal* journal = nullptr;
  std::array<std::size_t, 4> begin{}, end{};
  Interval inner_volume{0.0}, boundary_volume{0.0}, unfinished_volume{0.0};  // filled by finish
  std::size_t verifications = 0;
  std::size_t center_evaluations = 0;
  std::size_t gradient_evaluations = 0;

  explicit Pieces(Journal& j) : journal(&j) {
    for (int k = 0; k < 4; ++k) begin[k] = end[k] = j.boxes[k].size();
  }

  void count(const BoxKnowledge::Work& work) {
    ++verifications;
    center_evaluations += work.center;
    gradient_evaluations += work.gradients;
  }

  void add(Verdict v, const Box& b) { journal->boxes[kind(v)].push_back(b); }
  void add_boundary(const Box& b) { journal->boxes[kBoundary].push_back(b); }
  void add_unfinished(const Box& b) { journal->boxes[kUnfinished].push_back(b); }
  static Kind kind(Verdict v) { return v == Verdict::Inside ? kInner : v == Verdict::Outside ? kOuter : kBoundary; }

  std::size_t size(Kind k) const { return end[k] - begin[k]; }
  // Boxes written so far (the ranges may still be open).
  std::size_t stored() const {
    std::size_t n = 0;
    for (int k = 0; k < 4; ++k) n += journal->boxes[k].size() - begin[k];
    return n;
  }
  // Forgets what this part wrote (it is the last writer of its journal).
  void discard() {
    for (int k = 0; k < 4; ++k) {
      BoxStore& b = journal->boxes[k];
      b.erase(b.begin() + static_cast<std::ptrdiff_t>(begin[k]), b.end());
    }
    *this = Pieces(*journal);
  }
  const Box* data(Kind k) const { return journal->boxes[k].data() + begin[k]; }

  // Closes the ranges and sums the volumes (outward rounded, in the order
  // the boxes were produced).
  void finish(int dim) {
    for (int k = 0; k < 4; ++k) end[k] = journal->boxes[k].size();
    inner_volume = boundary_volume = unfinished_volume = Interval(0.0);
    for (std::size_t i = 0; i < size(kUnfinished); ++i) {
      unfinished_volume = unfinished_volume + measure_enclosure(data(kUnfinished)[i], dim);
    }
    for (std::size_t i = 0; i < size(kInner); ++i) inner_volume = inner_volume + measure_enclosure(data(kInner)[i], dim);
    for (std::size_t i = 0; i < size(kBoundary); ++i) {
      boundary_volume = boundary_volume + measure_enclosure(data(kBoundary)[i], dim);
    }
  }
};

// Halves a final boundary box across the boundary's normal up to `times`
// times, keeping the undecided half, so that the boundary shrinks towards
// the surface; the inherited gradients make each try one point evaluation.
// With `peel_both`, two undecided halves are each peeled the times left
// (while any is left).
void peel(const BoxVerifier& verifier, const Box& box, const BoxKnowledge& known, int dim, int times,
          bool peel_both, Pieces& out) {
  Box rest = box;
  for (int t = 0; t < times; ++t) {
    const int axis = known.normal_axis < dim ? known.normal_axis : widest_coordinate(rest, dim);
    const auto halves = bisect(rest, axis);
    BoxKnowledge k0 = known, k1 = known;
    k0.age = k1.age = t + 1;
    constexpr int kNoRefresh = 1 << 20;
    const Verdict v0 = verifier(halves[0], k0, kNoRefresh, true);
    out.count(k0.work);
    const Verdict v1 = verifier(halves[1], k1, kNoRefresh, true);
    out.count(k1.work);
    const bool d0 = v0 != Verdict::Unknown, d1 = v1 != Verdict::Unknown;
    if (d0) out.add(v0, halves[0]);
    if (d1) out.add(v1, halves[1]);
    if (d0 && d1) return;
    if (!d0 && !d1) {
      // With no step left the halves would be two boundary boxes of the
      // same volume as their parent: it stays whole.
      if (!peel_both || t + 1 == times) break;
      peel(verifier, halves[0], k0, dim, times - t - 1, true, out);
      peel(verifier, halves[1], k1, dim, times - t - 1, true, out);
      return;
    }
    rest = d0 ? halves[1] : halves[0];
  }
  out.add_boundary(rest);
}

// Shared by the workers: the time limit, the stop flag and progress. (The
// box and memory limits are PartLimits', decided per frontier part.)
class Budget {
 public:
  Budget(const PaveOptions& options, Clock::time_point t0) : options_(options), t0_(t0) {}

  // Counts n verifications; false once stopped (then for good).
  bool spend(std::size_t n) {
    spent_.fetch_add(n, std::memory_order_relaxed);
    if (stopped_.load(std::memory_order_relaxed)) return false;
    if (options_.time_limit > 0.0 && seconds_since(t0_) > options_.time_limit) {
      return stop(Termination::TimeLimit);
    }
    if (options_.stop != nullptr && options_.stop->load(std::memory_order_relaxed)) {
      return stop(Termination::Interrupted);
    }
    return true;
  }

  bool stop(Termination why) {
    std::lock_guard lock(stop_mutex_);
    if (!stopped_.load()) {
      reason_ = why;
      stopped_.store(true);
    }
    return false;
  }

  bool stopped() const { return stopped_.load(std::memory_order_relaxed); }
  Termination reason() const { return reason_; }
  std::size_t spent() const { return spent_.load(); }

  // Volumes finished so far, rounded to nearest: for progress only.
  void add_volumes(double inner, double boundary) {
    inner_.fetch_add(inner, std::memory_order_relaxed);
    boundary_.fetch_add(boundary, std::memory_order_relaxed);
  }

  // From any worker, at most one at a time and about every 0.2 s.
  void report(std::size_t subtrees_done, std::size_t subtrees) {
    if (!options_.progress) return;
    const double now = seconds_since(t0_);
    if (now - last_report_.load(std::memory_order_relaxed) < 0.2) return;
    std::unique_lock lock(report_mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    last_report_.store(now, std::memory_order_relaxed);
    options_.progress({spent(), subtrees - subtrees_done, inner_.load(), boundary_.load(), now});
  }

 private:
  const PaveOptions& options_;
  Clock::time_point t0_;
  std::atomic<std::size_t> spent_{0};
  std::atomic<bool> stopped_{false};
  std::mutex stop_mutex_;
  Termination reason_ = Termination::Converged;
  std::atomic<double> last_report_{0.0};
  std::atomic<double> inner_{0.0}, boundary_{0.0};
  std::mutex report_mutex_;
};

// Which limit `verifications` and `stored` boxes exceed: MemoryLimit,
// BoxLimit, or Converged for none.
Termination over_limit(const PaveOptions& options, std::size_t verifications, std::size_t stored) {
  if (options.max_memory > 0 && stored > options.max_memory / kPaveBytesPerBox) return Termination::MemoryLimit;
  if (verifications > options.max_boxes) return Termination::BoxLimit;
  return Termination::Converged;
}

// The box and memory limits after the breadth-first head, decided so that
// the boxes do not depend on the thread count: the frontier parts are kept
// whole, in the frontier's order, while the head and the parts so far fit
// both limits; the first part that does not fit (the cut) and every later
// one are left as one unfinished box each. Which part is the cut depends
// only on each part's own counts, never on which thread ran it when: a
// part stops early when its counts alone (with the head's) exceed a limit,
// checked every kCheckEvery of its verifications, or when it lies past a
// cut already found (its work is thrown away then).
class PartLimits {
 public:
  PartLimits(const PaveOptions& options, std::size_t parts, std::size_t head_verifications,
             std::size_t head_stored)
      : options_(options), head_v_(head_verifications), head_s_(head_stored), v_(parts), s_(parts),
        why_(parts, Termination::Converged), done_(parts, 0), cut_(parts), cut_at_(parts) {}

  // Whether part i may go on with these counts so far; `why` says which
  // limit its own counts exceed.
  bool keep_going(std::size_t i, std::size_t verifications, std::size_t stored, Termination& why) const {
    why = over_limit(options_, head_v_ + verifications, head_s_ + stored);
    return why == Termination::Converged && i < cut_.load(std::memory_order_relaxed);
  }

  // Part i is done: whole (why Converged), or stopped by its own counts.
  void finished(std::size_t i, std::size_t verifications, std::size_t stored, Termination why) {
    std::lock_guard lock(mutex_);
    v_[i] = verifications;
    s_[i] = stored;
    why_[i] = why;
    done_[i] = 1;
    while (prefix_ < cut_at_ && done_[prefix_]) {
      const std::size_t j = prefix_;
      total_v_ += v_[j];
      total_s_ += s_[j];
      Termination over = why_[j];
      if (over == Termination::Converged) over = over_limit(options_, head_v_ + total_v_, head_s_ + total_s_);
      if (over != Termination::Converged) {
        cut_at_ = j;
        reason_ = over;
        cut_.store(j, std::memory_order_relaxed);
        break;
      }
      ++prefix_;
    }
  }

  // The first part not kept (the part count when all are), and why.
  std::size_t cut() const { return cut_at_; }
  Termination reason() const { return reason_; }

 private:
  const PaveOptions& options_;
  std::size_t head_v_, head_s_;
  std::vector<std::size_t> v_, s_;
  std::vector<Termination> why_;
  std::vector<char> done_;
  std::atomic<std::size_t> cut_;
  std::mutex mutex_;
  std::size_t prefix_ = 0, cut_at_;
  std::size_t total_v_ = 0, total_s_ = 0;
  Termination reason_ = Termination::Converged;
};

constexpr std::size_t kCheckEvery = 256;

// The coordinate an undecided box is halved along: the widest, and among
// equally wide ones (a cube of the bisection of a cube) the boundary's
// normal, so that one half may be decided a level earlier: 5% fewer
// verifications of the default Orthoglide paving, the same boundary
// volume to 1e-5 (docs/performance.md). Halving the normal of a box up to
// twice as wide as it is thin gives thinner boundary boxes (0.057 instead
// of 0.074) for a third more verifications; peel_both does better.
int split_axis(const Box& box, const BoxKnowledge& known, int dim) {
  const int widest = widest_coordinate(box, dim);
  const int normal = known.normal_axis;
  if (normal >= 0 && normal < dim && width(box[normal]) >= width(box[widest])) return normal;
  return widest;
}

// Verifies one box and either settles it into `out` or returns its halves.
// Returns the number of children pushed (0 or 2).
int step(const BoxVerifier& verifier, Item& item, int dim, const PaveOptions& options, Pieces& out,
         std::array<Item, 2>& children) {
  // A box that would end as a boundary box gets fresh gradients before it
  // is given up on.
  const bool last = max_width(item.box, dim) <= options.accuracy;
  const Verdict v = verifier(item.box, item.known, last && options.refresh_final ? 0 : 3, last);
  out.count(item.known.work);
  if (v != Verdict::Unknown) {
    out.add(v, item.box);
    return 0;
  }
  if (last) {
    if (options.peel > 0) {
      peel(verifier, item.box, item.known, dim, options.peel, options.peel_both, out);
    } else {
      out.add_boundary(item.box);
    }
    return 0;
  }
  const auto halves = bisect(item.box, split_axis(item.box, item.known, dim));
  BoxKnowledge known = item.known;
  ++known.age;
  children = {Item{halves[0], known}, Item{halves[1], known}};
  return 2;
}

// The whole subtree below `root` (frontier part `index`), depth first, in
// one thread.
Pieces pave_subtree(const BoxVerifier& verifier, const Item& root, std::size_t index, int dim,
                    const PaveOptions& options, Budget& budget, PartLimits& limits, Journal& journal) {
  Pieces out(journal);
  std::vector<Item> stack{root};
  std::array<Item, 2> children;
  std::size_t unspent = 0;
  Termination over = Termination::Converged;
  bool cut = false;
  while (!stack.empty()) {
    if (budget.stopped()) {
      // Not paved yet, so wider than the accuracy in general: not boundary boxes.
      for (const Item& item : stack) out.add_unfinished(item.box);
      break;
    }
    Item item = stack.back();
    stack.pop_back();
    const std::size_t before = out.verifications;
    if (step(verifier, item, dim, options, out, children) == 2) {
      stack.push_back(children[1]);  // the lower half comes out first
      stack.push_back(children[0]);
    }
    unspent += out.verifications - before;
    if (unspent >= kCheckEvery) {
      budget.spend(unspent);
      unspent = 0;
      if (!limits.keep_going(index, out.verifications, out.stored(), over)) {
        cut = true;
        break;
      }
    }
  }
  budget.spend(unspent);
  if (cut) {
    // Past the cut, or the cut itself: left whole as one unfinished box.
    out.discard();
    out.add_unfinished(root.box);
    out.finish(dim);
    limits.finished(index, 0, 0, over);
    return out;
  }
  out.finish(dim);
  limits.finished(index, out.verifications, out.stored(), Termination::Converged);
  if (options.progress) budget.add_volumes(mid(out.inner_volume), mid(out.boundary_volume));
  return out;
}

// The boxes of one kind of all parts, in the parts' order, copied in parallel.
void gather(const std::vector<const Pieces*>& parts, Kind kind, std::vector<Box>& to) {
  std::vector<std::size_t> offset{0};
  for (const Pieces* p : parts) offset.push_back(offset.back() + p->size(kind));
  to.reserve(offset.back());
  // Its page faults taken in parallel, not one by one in the serial resize below.
  prefault(to.data(), offset.back() * sizeof(Box));
  to.resize(offset.back());
  tbb::parallel_for(std::size_t{0}, parts.size(), [&](std::size_t i) {
    const Box* from = parts[i]->data(kind);
    std::copy(from, from + parts[i]->size(kind), to.begin() + static_cast<std::ptrdiff_t>(offset[i]));
  });
}

}  // namespace

PaveResult pave(const Mechanism& mech, const Criteria& criteria, const PaveOptions& options) {
  const auto t0 = Clock::now();
  PaveResult result;
  result.dimension = mech.dimension();
  const int dim = result.dimension;
  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  result.threads = threads;
  BoxVerifier verifier(mech, criteria);
  verifier.set_forecasting(options.forecast);
  Budget budget(options, t0);

  // Breadth first until there are enough undecided boxes to share out; then
  // each one's subtree depth first, in parallel, each into its own pieces,
  // joined in the frontier's order. Neither the frontier (a fixed size) nor
  // the order depends on the number of threads, so neither do the boxes.
  constexpr std::size_t kFrontier = 4096;
  tbb::enumerable_thread_specific<Journal> journals;
  tbb::task_arena arena(threads);
  // The head, level by level: each level's boxes are verified in parallel,
  // each into pieces of its own, then taken in the level's order, so that
  // the boxes and the limits' verdicts are those of a serial head. (Serial,
  // its large boxes were about a tenth of a 2-thread paving's time.)
  Journal head_journal;
  std::vector<Pieces> head;
  std::size_t head_verifications = 0, head_stored = 0;
  std::vector<Item> frontier{{options.region, {}}};
  while (!frontier.empty() && frontier.size() < kFrontier && !budget.stopped()) {
    const std::size_t n = frontier.size();
    std::vector<Pieces> level(n, Pieces(head_journal));
    std::vector<std::array<Item, 2>> children(n);
    std::vector<int> split(n, 0);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        Journal& journal = journals.local();
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          level[i] = Pieces(journal);
          split[i] = step(verifier, frontier[i], dim, options, level[i], children[i]);
          level[i].finish(dim);
          budget.spend(level[i].verifications);
        }
      });
    });
    std::vector<Item> next;
    for (std::size_t i = 0; i < n; ++i) {
      if (split[i] == 2) {
        next.push_back(children[i][0]);
        next.push_back(children[i][1]);
      }
      head_verifications += level[i].verifications;
      for (int k = 0; k < 4; ++k) head_stored += level[i].size(static_cast<Kind>(k));
      // In the level's order, as a serial head would: which limit struck first.
      const Termination over = over_limit(options, head_verifications, head_stored);
      if (over != Termination::Converged) budget.stop(over);
      head.push_back(level[i]);
    }
    frontier = std::move(next);
  }

  PartLimits limits(options, frontier.size(), head_verifications, head_stored);
  std::vector<Pieces> parts(frontier.size(), Pieces(head_journal));
  std::atomic<std::size_t> finished{0};
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, frontier.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) {
                          parts[i] = pave_subtree(verifier, frontier[i], i, dim, options, budget, limits,
                                                  journals.local());
                          budget.report(++finished, frontier.size());
                        }
                      });
  });

  // The parts from the cut on, whatever they did, are one unfinished box
  // each.
  Journal cut_journal;
  for (std::size_t i = limits.cut(); i < parts.size(); ++i) {
    parts[i] = Pieces(cut_journal);
    parts[i].add_unfinished(frontier[i].box);
    parts[i].finish(dim);
  }

  // Each part's volumes were summed in its own thread; the parts are added
  // in a fixed order, so the enclosures do not depend on the thread count.
  std::vector<const Pieces*> all;
  for (const Pieces& p : head) all.push_back(&p);
  for (const Pieces& p : parts) all.push_back(&p);
  Interval inner_volume(0.0), boundary_volume(0.0), unfinished_volume(0.0);
  for (const Pieces* p : all) {
    inner_volume = inner_volume + p->inner_volume;
    boundary_volume = boundary_volume + p->boundary_volume;
    unfinished_volume = unfinished_volume + p->unfinished_volume;
    result.verifications += p->verifications;
    result.center_evaluations += p->center_evaluations;
    result.gradient_evaluations += p->gradient_evaluations;
  }
  arena.execute([&] {
    gather(all, kInner, result.inner);
    gather(all, kBoundary, result.boundary);
    gather(all, kOuter, result.outer);
    gather(all, kUnfinished, result.unfinished);
  });
  result.unfinished_volume = unfinished_volume;
  result.inner_volume = inner_volume;
  result.boundary_volume = boundary_volume;
  result.termination = budget.stopped()                ? budget.reason()
                       : limits.cut() < frontier.size() ? limits.reason()
                                                        : Termination::Converged;
  if (result.termination == Termination::Converged && result.inner.empty() && result.boundary.empty()) {
    result.termination = Termination::Empty;
  }
  result.seconds = seconds_since(t0);
  if (options.progress) {
    options.progress({result.verifications, 0, mid(inner_volume), mid(boundary_volume), result.seconds});
  }
  return result;
}

}  // namespace dexcube
