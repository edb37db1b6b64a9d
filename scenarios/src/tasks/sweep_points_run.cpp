#include "sweep_points_run.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "dexcube/scenarios/output_file.hpp"
#include "mpi_session.hpp"
#include "progress.hpp"
#include "result_codec.hpp"
#include "solve_parts.hpp"

namespace dexcube::scenarios {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int process_threads(const Scenario& s) {
  if (s.task.threads > 0) return s.task.threads;
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::max(1, cores / mpi::local_size());
}

// Without a progress line: several points run at once.
LargestCubeResult solve_point(const TaskContext& ctx, const Scenario& p, int threads) {
  TaskContext quiet = ctx;
  quiet.show_progress = false;
  Scenario point = p;
  point.task.threads = threads;
  return solve_certified(quiet, point, "");
}

// The points handed out and the results come back, shared by the solving
// threads of this process and (on rank 0 under MPI) the other processes.
class Board {
 public:
  explicit Board(std::size_t n) : done_(n) {}

  // The next point to solve, or nullopt once every point is handed out,
  // an interrupt came or a search failed.
  std::optional<std::size_t> claim() {
    std::lock_guard lock(m_);
    if (next_ >= done_.size() || error_ || interrupt_flag().load()) return std::nullopt;
    ++out_;
    return next_++;
  }

  void finish(std::size_t i, LargestCubeResult r) {
    {
      std::lock_guard lock(m_);
      done_[i] = std::move(r);
      --out_;
    }
    cv_.notify_all();
  }

  // A failure outside the solving threads (a row that cannot be written):
  // nothing more is handed out.
  void stop(std::exception_ptr e) {
    std::lock_guard lock(m_);
    if (!error_) error_ = e;
  }

  void fail(std::exception_ptr e) {
    {
      std::lock_guard lock(m_);
      if (!error_) error_ = e;
      --out_;
    }
    cv_.notify_all();
  }

  // Waits up to `wait` for news, then moves the results ready in grid
  // order into `ready`; true while points are out or left to hand out.
  bool collect(std::vector<LargestCubeResult>& ready, std::chrono::milliseconds wait) {
    std::unique_lock lock(m_);
    cv_.wait_for(lock, wait);
    while (ready.size() < done_.size() && done_[ready.size()]) ready.push_back(std::move(*done_[ready.size()]));
    const bool more = next_ < done_.size() && !error_ && !interrupt_flag().load();
    return out_ > 0 || more;
  }

  std::size_t out() {
    std::lock_guard lock(m_);
    return out_;
  }

  void rethrow() {
    std::lock_guard lock(m_);
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::vector<std::optional<LargestCubeResult>> done_;
  std::size_t next_ = 0;
  std::size_t out_ = 0;  // handed out, not yet finished
  std::exception_ptr error_;
};

void solving_thread(const TaskContext& ctx, const std::vector<Scenario>& points, Board& board, int threads) {
  while (const std::optional<std::size_t> i = board.claim()) {
    try {
      board.finish(*i, solve_point(ctx, points[*i], threads));
    } catch (...) {
      board.fail(std::current_exception());
      return;
    }
  }
}

// Rank 0 under MPI: answers every worker's message (a result, or its first
// request) with the next index, or -1 once there is none; true while some
// worker has not been told to stop.
bool serve_workers(Board& board, int& stopped, int workers) {
  while (const std::optional<mpi::Message> m = mpi::poll_result()) {
    if (m->index >= 0) board.finish(static_cast<std::size_t>(m->index), decode_result(m->data));
    const std::optional<std::size_t> next = board.claim();
    mpi::send_index(m->source, next ? static_cast<long>(*next) : -1L);
    if (!next) ++stopped;
  }
  return stopped < workers;
}

}  // namespace

SweepSlots sweep_slots(int process_threads, std::size_t points) {
  SweepSlots s;
  const std::size_t n = std::max<std::size_t>(1, points);
  s.parallel = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(1, process_threads)), n));
  s.threads_per_point = std::max(1, process_threads / s.parallel);
  return s;
}

SweepRun run_sweep_points(const TaskContext& ctx, const std::vector<Scenario>& points, const SweepRowFunction& row) {
  const Clock::time_point start = Clock::now();
  SweepRun run;
  run.processes = mpi::size();
  const SweepSlots slots = sweep_slots(process_threads(ctx.scenario), points.size());
  run.parallel = slots.parallel;
  run.threads_per_point = slots.threads_per_point;

  if (run.processes == 1 && run.parallel == 1) {
    // One at a time, each with its own progress line, as sweeps always ran.
    for (std::size_t n = 0; n < points.size(); ++n) {
      Scenario p = points[n];
      p.task.threads = run.threads_per_point;
      run.results.push_back(solve_certified(ctx, p, fmt::format("sweep {}/{}: ", n + 1, points.size())));
      row(n, run.results.back());
      if (interrupt_flag().load()) break;
    }
    run.seconds = seconds_since(start);
    return run;
  }

  Board board(points.size());
  std::vector<std::thread> threads;
  for (int t = 0; t < run.parallel; ++t) {
    threads.emplace_back(solving_thread, std::cref(ctx), std::cref(points), std::ref(board), run.threads_per_point);
  }
  const int workers = run.processes - 1;
  int stopped = 0;
  ProgressLine progress(ctx.show_progress, ctx.progress_sink);
  Clock::time_point shown = start;
  std::size_t emitted = 0;
  try {
    while (true) {
      // MPI is polled every millisecond, the local threads are waited on
      // otherwise (a blocking MPI receive would spin a core).
      const bool local_more = board.collect(run.results, std::chrono::milliseconds(workers > 0 ? 1 : 200));
      const bool remote_more = workers > 0 && serve_workers(board, stopped, workers);
      for (; emitted < run.results.size(); ++emitted) row(emitted, run.results[emitted]);
      if (ctx.show_progress && seconds_since(shown) >= 0.2) {
        shown = Clock::now();
        progress.show(fmt::format("sweep: {:.1f} s, {}/{} points done, {} running{}", seconds_since(start),
                                  run.results.size(), points.size(), board.out(),
                                  run.processes > 1 ? fmt::format(" on {} processes", run.processes) : ""));
      }
      if (!local_more && !remote_more && board.out() == 0) {
        (void)board.collect(run.results, std::chrono::milliseconds(0));
        for (; emitted < run.results.size(); ++emitted) row(emitted, run.results[emitted]);
        break;
      }
    }
  } catch (...) {
    // The workers would wait for an index forever.
    if (workers > 0) mpi::abort(1);
    board.stop(std::current_exception());
    for (std::thread& t : threads) t.join();
    throw;
  }
  for (std::thread& t : threads) t.join();
  progress.clear();
  board.rethrow();
  run.seconds = seconds_since(start);
  return run;
}

const char* sweep_termination(const SweepRun& run, std::size_t points) {
  return run.results.size() < points || interrupt_flag().load() ? "interrupted" : "complete";
}

nlohmann::json sweep_stats_json(const SweepRun& run, std::size_t points) {
  return {{"processes", run.processes},
          {"parallel", run.parallel},
          {"threads_per_point", run.threads_per_point},
          {"points", points},
          {"points_run", run.results.size()},
          {"seconds", run.seconds}};
}

void refuse_certificate_under_mpi(const TaskContext& ctx) {
  if (ctx.certificate == nullptr || mpi::size() == 1) return;
  throw ScenarioError(ctx.scenario.file, "--certificate",
                      "a sweep under mpirun writes no certificate yet (the rows solved by other processes come "
                      "back without their evidence); run it in one process");
}

std::string robust_points_text(const std::vector<Scenario>& points) {
  for (const Scenario& p : points) {
    const auto params = toleranced_parameters(p);
    if (params.empty()) continue;
    std::string list;
    for (const auto& [key, x] : params) list += fmt::format("{}{} \u00b1 {}", list.empty() ? "" : ", ", key, x.tolerance);
    return fmt::format("; each cube certified for every machine within tolerance ({})", list);
  }
  return "";
}

void refuse_certificate_of_tolerances(const TaskContext& ctx, const std::vector<Scenario>& points) {
  if (ctx.certificate == nullptr) return;
  for (const Scenario& p : points) {
    const auto params = toleranced_parameters(p);
    if (params.empty()) continue;
    throw ScenarioError(ctx.scenario.file, "--certificate",
                        "a sweep's points with tolerances (" + params.front().first + " = " +
                            params.front().second.literal +
                            ") have no certificate yet; the sweep runs without --certificate");
  }
}

void serve_sweep_points(const TaskContext& ctx, const std::vector<Scenario>& points) {
  // One point at a time with all of this process's threads.
  const int threads = process_threads(ctx.scenario);
  try {
    mpi::send_result(-1, {});
    while (true) {
      const long i = mpi::receive_index();
      if (i < 0) return;
      const LargestCubeResult r = solve_point(ctx, points.at(static_cast<std::size_t>(i)), threads);
      mpi::send_result(i, encode_result(r));
    }
  } catch (const std::exception& e) {
    // Rank 0 would wait for this point forever.
    std::fprintf(stderr, "dexcube: error: MPI rank %d: %s\n", mpi::rank(), e.what());
    mpi::abort(1);
  }
}

}  // namespace dexcube::scenarios
