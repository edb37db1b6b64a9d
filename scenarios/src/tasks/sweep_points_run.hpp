// Solving a sweep's points (a one-parameter sweep or a design map): across
// this process's cores by default, and across processes under mpirun, with
// dynamic load balancing (rank 0 hands out the next point index to whoever
// is free). The results come back in grid order and are the ones a serial
// run gives: each point is its own search, whose result does not depend on
// the number of threads (LargestCubeOptions::threads).
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

#include "dexcube/largest_cube.hpp"
#include "task.hpp"

namespace dexcube::scenarios {

struct SweepRun {
  // Points 0 .. results.size() - 1 in grid order: all of them, unless an
  // interrupt stopped the handing out (every point handed out is finished,
  // so the points run are always the first ones).
  std::vector<LargestCubeResult> results;
  int processes = 1;          // MPI processes that solved points
  int parallel = 1;           // points solved at once in each process
  int threads_per_point = 1;  // each search's threads
  double seconds = 0.0;       // wall clock, the whole sweep
};

// Called from the calling thread, in grid order, as soon as a point and
// every point before it are done.
using SweepRowFunction = std::function<void(std::size_t index, const LargestCubeResult& result)>;

// The threads of one process: task.threads, or its share of the cores
// (hardware threads / the processes mpirun started on this machine).
// Points run `parallel` at a time with `threads_per_point` each.
struct SweepSlots {
  int parallel = 1;
  int threads_per_point = 1;
};
SweepSlots sweep_slots(int process_threads, std::size_t points);

// Rank 0 (or the only process): solves every point, handing points to the
// other MPI processes when there are any.
SweepRun run_sweep_points(const TaskContext& ctx, const std::vector<Scenario>& points, const SweepRowFunction& row);

// The result's "stats": processes, parallel, threads_per_point, points,
// points_run, seconds.
nlohmann::json sweep_stats_json(const SweepRun& run, std::size_t points);

// The sweep's own "termination": "interrupted" when an interrupt stopped
// it (some points may not have run), else "complete" (every point ran,
// each with its own termination).
const char* sweep_termination(const SweepRun& run, std::size_t points);

// A sweep's certificate needs every row's evidence, which the results sent
// back by other MPI processes do not carry (result_codec.hpp): with
// --certificate under mpirun, a ScenarioError before anything runs.
void refuse_certificate_under_mpi(const TaskContext& ctx);

// Points with tolerances: each is solved for every machine within them
// (solve_certified, the robust search), and says so.
// "; each cube certified for every machine within tolerance
// (mechanism.platform_radius ± 0.001)", from the first point with
// tolerances, or "" when no point has one.
std::string robust_points_text(const std::vector<Scenario>& points);
// A sweep's rows with tolerances have no certificate yet: with
// --certificate, a ScenarioError before anything runs.
void refuse_certificate_of_tolerances(const TaskContext& ctx, const std::vector<Scenario>& points);

// An MPI worker (rank > 0): solves the points rank 0 hands out until it
// says there are no more. Prints nothing and writes no file.
void serve_sweep_points(const TaskContext& ctx, const std::vector<Scenario>& points);

}  // namespace dexcube::scenarios
