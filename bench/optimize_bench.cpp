// The optimal base radius of the UraneSX, R' = 7/13 + lambda over lambda in
// [0, 0.2] (scenarios/uranesx-optimize.toml, docs/method.md §8), and the
// robust squares at tolerance 1e-3 on R, r and L (docs/method.md §7):
// median wall time of N runs, with the bracket each gives.
//
//   optimize_bench [--runs N] [--threads T]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/optimize_design.hpp"
#include "dexcube/robust_cube.hpp"
#include "bounds.hpp"
#include "median.hpp"

using namespace dexcube;

int main(int argc, char** argv) {
  int runs = 5, threads = 2;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0) runs = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--threads") == 0) threads = std::atoi(argv[++i]);
  }
  const Criteria criteria{Interval::enclose("0.5"), Interval::enclose("2")};
  const Interval L = Interval::enclose("1"), R = Interval::enclose("7/13"), r = Interval::enclose("3/26");

  // The optimisation, as dexcube solve runs it (accuracy 0.001).
  const DesignFamily family = [&](const Interval& big_r) {
    return std::shared_ptr<const Mechanism>(make_mechanism(uranesx_spec(L, big_r, r)));
  };
  OptimizeDesignOptions options;
  options.search.accuracy = 0.001;
  options.search.threads = threads;
  const Interval range(R.inf(), (R + Interval::enclose("0.2")).sup());
  OptimizeDesignResult best;
  const double t_opt = bench::median_seconds(runs, [&] { best = optimize_design(family, range, criteria, options); });
  bench::PrintedBounds printed;  // lower bounds down, upper bounds up
  std::printf("| problem | median s (%d runs, %d threads) | result |\n|---|---|---|\n", runs, threads);
  // lambda = R' - 7/13, enclosed (outward) before it is printed outward.
  const Interval lambda = best.bracket - R;
  std::printf("| UraneSX, lambda in [0, 0.2] | %.2f | lambda in [%s, %s], edge %s, upper %s, %zu pieces, %s |\n",
              t_opt, printed.lower(lambda.inf()).c_str(), printed.upper(lambda.sup()).c_str(),
              printed.lower(best.edge).c_str(), printed.upper(best.edge_upper).c_str(), best.stats.pieces,
              to_string(best.termination));

  // Robust squares with 1e-3 on every length.
  const Interval t(-1e-3, 1e-3);
  const auto machines = make_mechanism(uranesx_spec(L + t, R + t, r + t));
  const auto nominal = make_mechanism(uranesx_spec(L, R, r));
  RobustCubeOptions robust;
  robust.search.accuracy = 0.001;
  robust.search.threads = threads;
  RobustCubeResult rr;
  const double t_rob =
      bench::median_seconds(runs, [&] { rr = robust_largest_cube(*machines, *nominal, criteria, robust); });
  std::printf("| UraneSX, 1e-3 on R, r, L | %.2f | robust edge %s (nominal %s), bound %s, %s |\n", t_rob,
              printed.lower(rr.robust.edge).c_str(), printed.lower(rr.nominal.edge).c_str(),
              printed.upper(rr.edge_upper).c_str(), to_string(rr.robust.termination));
  printed.print_log();
  return 0;
}
