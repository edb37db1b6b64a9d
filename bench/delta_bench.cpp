// The Delta robot against issue 12's goals: its largest certified cube at
// accuracy 1e-3 in under 2 s, and its paving at epsilon 0.01 over the
// bounding box of its workspace below the base in under 5 s, on two
// threads. The machine and criterion are scenarios/delta.toml's.
//
//   build/bench/delta_bench [--runs N] [--threads T]
//
// Each time is the median wall time of N runs (default 5), beside the
// median CPU time (user + system, all threads), which says what the wall
// time would be on idle cores when the machine is shared. Prints Markdown.
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <vector>

#include "dexcube/largest_cube.hpp"
#include "dexcube/models/delta.hpp"
#include "dexcube/pave.hpp"
#include "bounds.hpp"
#include "median.hpp"

using namespace dexcube;

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Times {
  double wall = 0.0, cpu = 0.0;
};

// Median wall time (bench::median_seconds) and median CPU time of `runs` calls.
Times timed(int runs, const std::function<void()>& work) {
  std::vector<double> cpu;
  Times t;
  t.wall = bench::median_seconds(runs, [&] {
    const double c0 = cpu_seconds();
    work();
    cpu.push_back(cpu_seconds() - c0);
  });
  std::sort(cpu.begin(), cpu.end());
  t.cpu = cpu[cpu.size() / 2];
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5, threads = 2;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) {
      runs = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--runs N] [--threads T]\n", argv[0]);
      return 2;
    }
  }
  if (runs < 1 || threads < 1) {
    std::fprintf(stderr, "%s: --runs and --threads must be at least 1\n", argv[0]);
    return 2;
  }
  const auto mech = make_delta({"delta", Interval::enclose("0.2"), Interval::enclose("0.05"),
                                Interval::enclose("0.35"), Interval::enclose("0.8")});
  const Criteria criteria{Interval::enclose("0.15"), Interval::enclose("0.6")};
  // The working mode lies below the base plane (scenario.cpp, task_region).
  Box region = mech->workspace_bounds();
  region[2] = Interval(region[2].inf(), 0.0);

  LargestCubeOptions cube;
  cube.accuracy = 1e-3;
  cube.region = region;
  cube.threads = threads;
  LargestCubeResult r;
  const Times cube_t = timed(runs, [&] { r = largest_cube(*mech, criteria, cube); });

  PaveOptions paving;
  paving.accuracy = 0.01;
  paving.region = region;
  paving.threads = threads;
  PaveResult p;
  const Times pave_t = timed(runs, [&] { p = pave(*mech, criteria, paving); });

  bench::PrintedBounds printed;  // lower bounds down, upper bounds up
  std::printf("| Delta (scenarios/delta.toml), %d threads, median of %d | wall s | CPU s | goal s | result |\n",
              threads, runs);
  std::printf("|---|---:|---:|---:|---|\n");
  std::printf("| largest cube, accuracy 1e-3 | %.3f | %.3f | 2 | edge %s, upper %s, %s, %zu verifications |\n",
              cube_t.wall, cube_t.cpu, printed.lower(r.edge).c_str(), printed.upper(r.edge_upper).c_str(),
              to_string(r.termination), r.stats.verifications);
  std::printf("| paving, epsilon 0.01 | %.3f | %.3f | 5 | inner %s, boundary %.6f, %zu verifications |\n",
              pave_t.wall, pave_t.cpu, printed.lower(p.inner_volume.inf()).c_str(), p.boundary_volume.inf(),
              p.verifications);
  printed.print_log();
  return 0;
}
