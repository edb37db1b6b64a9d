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
  std::vector<Box> level{options.region};
  std::vector<Verdict> verdicts;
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
    std::vector<Box> next;
    verdicts.assign(level.size(), Verdict::Unknown);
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
                              verdicts[i] = verify(mech, level[i], criteria);
                            }
                          });
      });
      result.verifications += end - begin;
      done = end;
      if (options.progress && seconds_since(last_report) > 0.2) {
        last_report = Clock::now();
        options.progress({result.verifications, level.size() - end + next.size(), mid(inner_volume),
                          mid(boundary_volume), seconds_since(t0)});
      }
    }
    for (std::size_t i = 0; i < level.size(); ++i) {
      const Box& b = level[i];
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
            result.boundary.push_back(b);
            boundary_volume = boundary_volume + measure_enclosure(b, dim);
          } else {
            const auto halves = bisect(b, widest_coordinate(b, dim));
            next.push_back(halves[0]);
            next.push_back(halves[1]);
          }
          break;
      }
    }
    if (stopped) {
      for (const Box& b : next) {
        result.boundary.push_back(b);
        boundary_volume = boundary_volume + measure_enclosure(b, dim);
      }
      next.clear();
    }
    level = std::move(next);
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
