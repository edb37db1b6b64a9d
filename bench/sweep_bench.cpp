// Sweeps and design maps across cores and MPI processes (docs/performance.md,
// "Design maps"): the wall time of whole `dexcube solve` runs, the median of
// several, on the shipped map (9 x 9 designs) and the 20 x 20 map of
// (R - r, L), one point at a time, two at a time in one process, and under
// mpirun with one and two processes of one thread each. Usage:
//   build/bench/sweep_bench [--runs N] [--goal-runs N]
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "median.hpp"

namespace {

std::string map_command(const std::string& extra) {
  return std::string(DEXCUBE_EXE) + " solve " + DEXCUBE_SCENARIO_DIR + "/uranesx-map.toml --quiet --json /dev/null " +
         extra + " > /dev/null";
}

// The 20 x 20 grid of the goal: lambda from 0 to 0.2 (R - r from
// 11/26 to 11/26 + 0.2) and L from 0.8 to 1.2.
const std::string kGoal =
    "--set 'sweep.axes[0].offsets={from = 0, to = 0.2, steps = 20}' "
    "--set 'sweep.axes[1].values={from = 0.8, to = 1.2, steps = 20}'";

double child_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Timing {
  double wall = 0.0;  // median wall time
  double cpu = 0.0;   // median CPU time of the run's processes (user + system)
};

// The CPU time shows the work done whatever the machine's load: on a
// shared machine the wall time also holds the waits for a core.
Timing median_run(int runs, const std::string& command) {
  bool failed = false;
  std::vector<double> cpu;
  Timing t;
  t.wall = dexcube::bench::median_seconds(runs, [&] {
    const double c0 = child_cpu_seconds();
    const int status = std::system(command.c_str());
    cpu.push_back(child_cpu_seconds() - c0);
    if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) failed = true;
  });
  if (failed) {
    std::fprintf(stderr, "sweep_bench: failed: %s\n", command.c_str());
    std::exit(1);
  }
  std::sort(cpu.begin(), cpu.end());
  t.cpu = cpu[cpu.size() / 2];
  return t;
}

double load_average() {
  double load[1] = {0.0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

struct Row {
  std::string how;
  std::string command;
  std::size_t baseline = 0;  // the row its speed-up is over: one thread, or one MPI process
};

void table(const std::string& title, int runs, const std::string& grid) {
  std::vector<Row> rows = {{"one point at a time, 1 thread (--threads 1)", map_command("--threads 1 " + grid)},
                           {"two points at a time in one process (--threads 2)", map_command("--threads 2 " + grid)}};
#ifdef DEXCUBE_MPIEXEC
  const std::string mpi = std::string(DEXCUBE_MPIEXEC) + " --oversubscribe -np ";
  rows.push_back({"mpirun -np 1, 1 thread", mpi + "1 " + map_command("--threads 1 " + grid), 2});
  rows.push_back({"mpirun -np 2, 1 thread each", mpi + "2 " + map_command("--threads 1 " + grid), 2});
#endif
  std::printf("#### %s (median of %d runs)\n\n"
              "| how | wall time (s) | speed-up over one thread (mpirun: over one process) | CPU time (s) | "
              "load average before |\n|---|---|---|---|---|\n",
              title.c_str(), runs);
  std::vector<double> wall;
  for (const Row& r : rows) {
    const double load = load_average();
    const Timing t = median_run(runs, r.command);
    wall.push_back(t.wall);
    std::printf("| %s | %.2f | %.2f | %.2f | %.1f |\n", r.how.c_str(), t.wall, wall[r.baseline] / t.wall, t.cpu,
                load);
    std::fflush(stdout);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5, goal_runs = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--runs") runs = std::atoi(argv[i + 1]);
    else if (a == "--goal-runs") goal_runs = std::atoi(argv[i + 1]);
  }
  if (runs < 1 || goal_runs < 1) {
    std::fprintf(stderr, "usage: sweep_bench [--runs N] [--goal-runs N]\n");
    return 2;
  }
  // mpirun refuses root unless told; a CI container often is root.
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  table("scenarios/uranesx-map.toml: 9 x 9 designs", runs, "");
  table("the issue's goal: 20 x 20 designs of (R - r, L)", goal_runs, kGoal);
  return 0;
}
