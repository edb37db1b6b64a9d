#include "dexcube/pave.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>

#include "dexcube/verify.hpp"

namespace dexcube {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Halves a final boundary box along its widest side up to `times` times,
// keeping the undecided half, so that the boundary shrinks towards the
// surface; the inherited gradients make each try one point evaluation.
template <class Peeled>
Peeled peel(const BoxVerifier& verifier, const Box& box, const BoxKnowledge& known, int dim, int times) {
  Peeled out;
  Box rest = box;
  for (int t = 0; t < times; ++t) {
    // Across the boundary surface, so that one half can clear it.
    const int axis = known.normal_axis < dim ? known.normal_axis : widest_coordinate(rest, dim);
    const auto halves = bisect(rest, axis);
    BoxKnowledge k0 = known, k1 = known;
    k0.age = k1.age = t + 1;
    constexpr int kNoRefresh = 1 << 20;
    const Verdict v0 = verifier(halves[0], k0, kNoRefresh);
    const Verdict v1 = verifier(halves[1], k1, kNoRefresh);
    out.verifications += 2;
    const bool d0 = v0 != Verdict::Unknown, d1 = v1 != Verdict::Unknown;
    if (!d0 && !d1) break;
    if (d0) {
      out.pieces[out.count] = halves[0];
      out.verdicts[out.count++] = v0;
    }
    if (d1) {
      out.pieces[out.count] = halves[1];
      out.verdicts[out.count++] = v1;
    }
    if (d0 && d1) {
      out.rest_empty = true;
      break;
    }
    rest = d0 ? halves[1] : halves[0];
  }
  out.rest = rest;
  return out;
}

}  // namespace

PaveResult pave(const Mechanism& mech, const Criteria& criteria, const PaveOptions& options) {
  const auto t0 = Clock::now();
  PaveResult result;
  result.dimension = mech.dimension();
  const int dim = result.dimension;
  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  result.threads = threads;
  tbb::task_arena arena(threads);

  // Breadth first, one generation of boxes at a time. Each generation is
  // verified in parallel into a verdict array, then sorted into the results
  // in its original order, so the output does not depend on the threads.
  const BoxVerifier verifier(mech, criteria);
  struct Item {
    Box box;
    BoxKnowledge known;
  };
  std::vector<Item> level{{options.region, {}}};
  std::vector<Item> next;  // reused, so each generation does not fault in fresh pages
  std::vector<Verdict> verdicts;
  // Pieces cut off a final boundary box (see PaveOptions::peel).
  struct Peeled {
    std::array<Box, 4> pieces;
    std::array<Verdict, 4> verdicts;
    int count = 0;
    Box rest;
    bool rest_empty = false;
    int verifications = 0;
  };
  std::vector<Peeled> peeled;
  constexpr std::size_t kChunk = 1 << 14;
  auto last_report = t0;
  Interval inner_volume(0.0), boundary_volume(0.0);

  auto stop_reason = [&]() -> bool {
    if (options.time_limit > 0.0 && seconds_since(t0) > options.time_limit) {
      result.termination = Termination::TimeLimit;
      return true;
    }
    if (result.verifications >= options.max_boxes) {
      result.termination = Termination::BoxLimit;
      return true;
    }
    return false;
  };

  while (!level.empty()) {
    next.clear();
    verdicts.assign(level.size(), Verdict::Unknown);
    peeled.assign(level.size(), Peeled{});
    std::size_t done = 0;
    bool stopped = false;
    for (std::size_t begin = 0; begin < level.size(); begin += kChunk) {
      if (stop_reason()) {
        stopped = true;
        break;
      }
      const std::size_t end = std::min(level.size(), begin + kChunk);
      arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 64),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                              // A box that would end as a boundary box gets
                              // fresh gradients before it is given up on.
                              Item& item = level[i];
                              const bool last = max_width(item.box, dim) <= options.epsilon;
                              verdicts[i] = verifier(item.box, item.known, last ? 0 : 3);
                              if (last && verdicts[i] == Verdict::Unknown && options.peel > 0) {
                                peeled[i] = peel<Peeled>(verifier, item.box, item.known, dim, options.peel);
                              }
                            }
                          });
      });
      result.verifications += end - begin;
      for (std::size_t i = begin; i < end; ++i) result.verifications += peeled[i].verifications;
      done = end;
      if (options.progress && seconds_since(last_report) > 0.2) {
        last_report = Clock::now();
        options.progress({result.verifications, level.size() - end + next.size(), mid(inner_volume),
                          mid(boundary_volume), seconds_since(t0)});
      }
    }
    for (std::size_t i = 0; i < level.size(); ++i) {
      const Box& b = level[i].box;
      if (i >= done) {  // not verified before a limit: undecided
        result.boundary.push_back(b);
        boundary_volume = boundary_volume + measure_enclosure(b, dim);
        continue;
      }
      switch (verdicts[i]) {
        case Verdict::Inside:
          result.inner.push_back(b);
          inner_volume = inner_volume + measure_enclosure(b, dim);
          break;
        case Verdict::Outside:
          result.outer.push_back(b);
          break;
        case Verdict::Unknown:
          if (stopped || max_width(b, dim) <= options.epsilon) {
            const Peeled& pl = peeled[i];
            for (int n = 0; n < pl.count; ++n) {
              if (pl.verdicts[n] == Verdict::Inside) {
                result.inner.push_back(pl.pieces[n]);
                inner_volume = inner_volume + measure_enclosure(pl.pieces[n], dim);
              } else {
                result.outer.push_back(pl.pieces[n]);
              }
            }
            const Box& rest = pl.count > 0 ? pl.rest : b;
            if (!pl.rest_empty) {
              result.boundary.push_back(rest);
              boundary_volume = boundary_volume + measure_enclosure(rest, dim);
            }
          } else {
            const auto halves = bisect(b, widest_coordinate(b, dim));
            BoxKnowledge known = level[i].known;
            ++known.age;
            next.push_back({halves[0], known});
            next.push_back({halves[1], known});
          }
          break;
      }
    }
    if (stopped) {
      for (const Item& item : next) {
        result.boundary.push_back(item.box);
        boundary_volume = boundary_volume + measure_enclosure(item.box, dim);
      }
      next.clear();
    }
    std::swap(level, next);
  }
  result.inner_volume = inner_volume;
  result.boundary_volume = boundary_volume;
  if (result.termination == Termination::Converged && result.inner.empty() &&
      result.boundary.empty()) {
    result.termination = Termination::Empty;
  }
  result.seconds = seconds_since(t0);
  if (options.progress) {
    options.progress({result.verifications, 0, mid(inner_volume), mid(boundary_volume), result.seconds});
  }
  return result;
}

}  // namespace dexcube
