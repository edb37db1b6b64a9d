// Largest-cube search: time and boxes against the accuracy, thread counts,
// the UraneSX rows of the paper's Table 1, the two local solvers, and the
// evidence for docs/results.md (certified cubes, refuting witnesses).
//
//   largest_cube_bench [--runs N] [--quick] [--only threads|local]
//
// Each timing is the median of N runs (default 5). Prints Markdown tables.
#include <algorithm>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "dexcube/largest_cube.hpp"
#include "dexcube/local/local_search.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/scenarios/output.hpp"
#include "dexcube/verify.hpp"
#include "robustness_problems.hpp"

using namespace dexcube;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Timed {
  LargestCubeResult result;
  double median_seconds = 0.0;
  double median_cpu = 0.0;  // user + system time of all threads
};

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

Timed timed(const Mechanism& mech, const Criteria& criteria, const LargestCubeOptions& options,
            int runs) {
  Timed t;
  std::vector<double> seconds, cpu;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    t.result = largest_cube(mech, criteria, options);
    cpu.push_back(cpu_seconds() - c0);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  t.median_seconds = median(seconds);
  t.median_cpu = median(cpu);
  return t;
}

const Criteria kPsi{Interval::enclose("0.5"), Interval::enclose("2")};

// R' = 7/13 + lambda as exact rationals.
struct Row {
  const char* lambda;
  const char* big_r;
  double paper_edge;
  Point paper_center;
};
const Row kRows[] = {
    {"0.00", "7/13", 0.510, {-0.0178, -0.0045, 0.0}},
    {"0.05", "153/260", 0.470, {-0.0179, -0.0022, 0.0}},
    {"0.10", "83/130", 0.420, {-0.0225, -0.0031, 0.0}},
    {"0.15", "179/260", 0.370, {-0.0245, -0.0018, 0.0}},
    {"0.20", "48/65", 0.320, {-0.0211, -0.0033, 0.0}},
};

// A point of cube(c, h) proven outside W, with its psi values, if the local
// worst-point search finds one.
void print_witness(const Mechanism& mech, const Point& c, double h) {
  const local::WorstPoint wp =
      local::worst_point(mech, kPsi, cube_box(c, h, mech.dimension()), local::Backend::Nlopt, true);
  const Verdict v = verify(mech, thin_box(wp.point), kPsi);
  const PointMargins pm = point_margins(mech, wp.point, kPsi);
  std::printf("  worst point of that cube: (%.6f, %.6f, %.6f), psi = (%.6f, %.6f, %.6f), verify: %s\n",
              wp.point[0], wp.point[1], wp.point[2], pm.psi[0], pm.psi[1], pm.psi[2], to_string(v));
}

void paper_check(const Mechanism& mech, const Point& c, double edge) {
  const CertifyResult r = certify_inside(mech, cube_box(c, 0.5 * edge, mech.dimension()), kPsi);
  std::printf("  paper's cube at the paper's centre: %s (%zu verifications)\n", to_string(r.verdict),
              r.boxes);
  if (r.verdict != Verdict::Inside) print_witness(mech, c, 0.5 * edge);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5;
  bool quick = false;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--quick")) quick = true;
    if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
  }
  // One section alone (accuracy, threads, table1, local, evidence), or all.
  auto want = [&](const char* section) { return only.empty() || only == section; };
  const auto orthoglide = make_mechanism(orthoglide_spec("1"));

  if (want("accuracy")) {
  std::printf("## Orthoglide, psi in [0.5, 2]: accuracy and threads (median of %d runs)\n\n", runs);
  std::printf("| accuracy | threads | wall s | cpu s | boxes | verifications | witnesses | local solves | edge | edge_upper |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  const std::vector<double> accuracies = quick ? std::vector<double>{1e-3, 1e-4}
                                               : std::vector<double>{1e-2, 1e-3, 1e-4, 1e-5};
  for (double acc : accuracies) {
    for (int threads : {1, 2}) {
      const Timed t = timed(*orthoglide, kPsi, {.accuracy = acc, .threads = threads}, runs);
      const LargestCubeResult& r = t.result;
      std::printf("| %.0e | %d | %.3f | %.3f | %zu | %zu | %zu | %zu | %.7f | %.7f |\n", acc, threads,
                  t.median_seconds, t.median_cpu, r.stats.boxes, r.stats.verifications, r.stats.witnesses,
                  r.stats.local_solves, r.edge, r.edge_upper);
    }
  }

  }

  // The problems of bench/robustness_problems.hpp that take the most centre
  // boxes at accuracy 1e-5 (docs/performance.md, "Robustness"): where a
  // second thread has work to share.
  if (want("threads")) {
  std::printf("\n## Hard cases, accuracy 1e-5: one thread against two (median of %d runs)\n\n", runs);
  std::printf("| problem | boxes | s (1 thr) | s (2 thr) | speed-up | edge | edge_upper |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const char* name : {"og-psi0.3-5", "og-psi0.3-4", "rand-34"}) {
    for (const bench::RobustnessProblem& p : bench::robustness_problems()) {
      if (p.name != name) continue;
      const auto mech = make_mechanism(p.spec());
      LargestCubeOptions o{.accuracy = 1e-5, .region = p.region, .threads = 1};
      const Timed t1 = timed(*mech, p.criteria(), o, runs);
      o.threads = 2;
      const Timed t2 = timed(*mech, p.criteria(), o, runs);
      std::printf("| %s | %zu | %.3f | %.3f | %.2f | %.7f | %.7f |\n", name, t2.result.stats.boxes,
                  t1.median_seconds, t2.median_seconds, t1.median_seconds / t2.median_seconds,
                  t2.result.edge, t2.result.edge_upper);
    }
  }

  }

  if (want("table1")) {
  std::printf("\n## UraneSX, Table 1 rows (L = 1, r = 3/26, R' = 7/13 + lambda), accuracy 1e-4\n\n");
  std::printf("| lambda | paper edge | paper centre | dexcube [edge, edge_upper] | dexcube centre | s (1 thr) | s (2 thr) | boxes |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  double total1 = 0.0, total2 = 0.0;
  std::vector<LargestCubeResult> rows;
  for (const Row& row : kRows) {
    const auto mech = make_mechanism(uranesx_spec("1", row.big_r, "3/26"));
    const Timed t1 = timed(*mech, kPsi, {.accuracy = 1e-4, .threads = 1}, runs);
    const Timed t2 = timed(*mech, kPsi, {.accuracy = 1e-4, .threads = 2}, runs);
    total1 += t1.median_seconds;
    total2 += t2.median_seconds;
    const LargestCubeResult& r = t1.result;
    rows.push_back(r);
    // Through the CLI's formats: the bracket outward (its ends stay proven), the centre without
    // the "-0.00000" of a y of about -1e-9.
    std::printf("| %s | %.3f | (%.4f, %.4f) | [%s, %s] | (%s, %s) | %.3f | %.3f | %zu |\n",
                row.lambda, row.paper_edge, row.paper_center[0], row.paper_center[1],
                scenarios::fixed_down(r.edge, 5).c_str(), scenarios::fixed_up(r.edge_upper, 5).c_str(),
                scenarios::fixed(r.center.value()[0], 5).c_str(), scenarios::fixed(r.center.value()[1], 5).c_str(),
                t1.median_seconds, t2.median_seconds, r.stats.boxes);
  }
  std::printf("\nAll five rows: %.3f s with 1 thread, %.3f s with 2 threads.\n", total1, total2);

  }

  if (want("local")) {
  std::printf("\n## Local solver for the proposals (accuracy 1e-3, 1 thread, median of %d runs)\n\n", runs);
  std::printf("| machine | local | seconds | local solves | edge | edge_upper |\n|---|---|---|---|---|---|\n");
  {
    const auto uranesx = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
    for (LocalSolver ls : {LocalSolver::Nlopt, LocalSolver::Ipopt}) {
      const Timed t = timed(*uranesx, kPsi, {.accuracy = 1e-3, .threads = 1, .local = ls}, runs);
      std::printf("| uranesx λ=0 | %s | %.3f | %zu | %.6f | %.6f |\n", to_string(ls), t.median_seconds,
                  t.result.stats.local_solves, t.result.edge, t.result.edge_upper);
    }
    // Local max-min solves alone, from the same 27 starts (a 3^dim grid of
    // width 0.2 about the certified centre) with each backend: the median
    // time of one solve and the median edge it proposes.
    struct Machine {
      const char* name;
      const Mechanism* mech;
      Point center;
    };
    const Machine machines[] = {{"orthoglide", orthoglide.get(), {0.086, 0.086, 0.086}},
                                {"uranesx", uranesx.get(), {-0.013, 0.0, 0.0}}};
    std::printf("\n| machine | local | median ms per solve | median proposed edge | evaluations |\n|---|---|---|---|---|\n");
    for (const Machine& m : machines) {
      const int dim = m.mech->dimension();
      std::vector<Point> starts;
      for (int i = 0; i < (dim == 3 ? 27 : 9); ++i) {
        Point p = m.center;
        int r = i;
        for (int k = 0; k < dim; ++k, r /= 3) p[k] += 0.1 * (r % 3 - 1);
        starts.push_back(p);
      }
      std::array<double, 2> ms_per{};
      for (local::Backend b : {local::Backend::Nlopt, local::Backend::Ipopt}) {
        std::vector<double> times, edges, evals;
        for (const Point& p : starts) {
          std::vector<double> each;
          local::LocalCube lc;
          for (int run = 0; run < std::max(1, runs / 2); ++run) {
            const auto t0 = std::chrono::steady_clock::now();
            lc = local::local_largest_cube(*m.mech, kPsi, p, {b, m.mech->workspace_bounds()});
            each.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
          }
          times.push_back(median(each));
          edges.push_back(2.0 * lc.half_edge);
          evals.push_back(static_cast<double>(lc.evaluations));
        }
        const bool ipopt = b == local::Backend::Ipopt;
        ms_per[ipopt ? 1 : 0] = 1e3 * median(times);
        std::printf("| %s | %s | %.3f | %.6f | %.0f |\n", m.name, ipopt ? "ipopt" : "nlopt", 1e3 * median(times),
                    median(edges), median(evals));
      }
      std::printf("| %s | ipopt / nlopt | %.1f | | |\n", m.name, ms_per[1] / ms_per[0]);
    }
  }
  }

  if (!want("evidence")) return 0;
  std::printf("\n## Evidence for docs/results.md (accuracy 1e-5)\n\n");
  {
    const LargestCubeResult r = largest_cube(*orthoglide, kPsi, {.accuracy = 1e-5});
    std::printf("orthoglide: certified edge %.7f at (%.7f, %.7f, %.7f), edge_upper %.7f, %s, %.3f s\n",
                r.edge, r.center.value()[0], r.center.value()[1], r.center.value()[2], r.edge_upper, to_string(r.termination),
                r.stats.seconds);
    std::printf("  joint ranges: [%.6f, %.6f] [%.6f, %.6f] [%.6f, %.6f]\n", r.joint_ranges[0].inf(),
                r.joint_ranges[0].sup(), r.joint_ranges[1].inf(), r.joint_ranges[1].sup(),
                r.joint_ranges[2].inf(), r.joint_ranges[2].sup());
    std::printf("  psi ranges: [%.6f, %.6f] [%.6f, %.6f] [%.6f, %.6f]\n", r.psi_range[0].inf(),
                r.psi_range[0].sup(), r.psi_range[1].inf(), r.psi_range[1].sup(), r.psi_range[2].inf(),
                r.psi_range[2].sup());
    paper_check(*orthoglide, {0.086, 0.086, 0.086}, 0.644);
    std::printf("  the paper's edge at the certified centre:\n");
    print_witness(*orthoglide, r.center.value(), 0.5 * 0.644);
    // The paper's first step: the cube grown about the origin alone.
    const LargestCubeResult origin =
        largest_cube(*orthoglide, kPsi, {.accuracy = 1e-4, .region = thin_box({0.0, 0.0, 0.0})});
    std::printf("  the largest cube centred at the origin (accuracy 1e-4): [%.6f, %.6f]\n", origin.edge,
                origin.edge_upper);
  }
  for (const Row& row : kRows) {
    const auto mech = make_mechanism(uranesx_spec("1", row.big_r, "3/26"));
    const LargestCubeResult r = largest_cube(*mech, kPsi, {.accuracy = 1e-5});
    std::printf("uranesx lambda %s: certified edge %.6f at (%s, %s), edge_upper %.6f, %s, %.3f s; "
                "strokes %.5f %.5f %.5f\n",
                row.lambda, r.edge, scenarios::fixed(r.center.value()[0], 6).c_str(), scenarios::fixed(r.center.value()[1], 6).c_str(),
                r.edge_upper, to_string(r.termination),
                r.stats.seconds, r.strokes[0], r.strokes[1], r.strokes[2]);
    std::printf("  psi ranges: [%.6f, %.6f] [%.6f, %.6f] [%.6f, %.6f]\n", r.psi_range[0].inf(),
                r.psi_range[0].sup(), r.psi_range[1].inf(), r.psi_range[1].sup(), r.psi_range[2].inf(),
                r.psi_range[2].sup());
    paper_check(*mech, row.paper_center, row.paper_edge);
    // The largest square centred at the paper's centre.
    const LargestCubeResult at = largest_cube(*mech, kPsi, {.accuracy = 1e-5, .region = thin_box(row.paper_center)});
    std::printf("  largest square centred at the paper's centre: [%.6f, %.6f]\n", at.edge, at.edge_upper);
  }
  return 0;
}
