// Certifier throughput and paving benchmark (docs/performance.md).
//
//   build/bench/pave_bench [--runs N] [--quick]
//   build/bench/pave_bench --only EPS PEEL REFRESH THREADS [--runs N] [--one-half]
//
// Prints markdown tables: box verifications per second on one core, the
// proof of the paper's Orthoglide cube, and pavings of the Orthoglide over
// [-1, 1]^3 and of the UraneSX, at 1 and 2 threads. Each time is the median
// of N runs (default 5) in one process, so ratios are taken in one run.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <vector>

#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/pave.hpp"
#include "dexcube/verify.hpp"
#include "median.hpp"

using namespace dexcube;

namespace {

using bench::median_seconds;

// Boxes of widths 1e-3 .. 0.3 spread over the workspace: the mix a paving
// and a cube certification see.
std::vector<Box> random_boxes(const Mechanism& mech, std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Box region = mech.workspace_bounds();
  std::vector<Box> boxes;
  for (std::size_t i = 0; i < n; ++i) {
    Box b = region;
    const double w = std::pow(10.0, -3.0 + 2.5 * unit(rng));
    for (int k = 0; k < mech.dimension(); ++k) {
      const double lo = region[k].inf() + (width(region[k]) - w) * unit(rng);
      b[k] = Interval(lo, lo + w);
    }
    boxes.push_back(b);
  }
  return boxes;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5;
  bool quick = false;
  // --only: one Orthoglide paving over [-1, 1]^3 (for profiling and A/B runs)
  double only_eps = 0.0;
  int only_peel = 0, only_refresh = 0, only_threads = 1;
  bool only_peel_both = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--quick")) quick = true;
    if (!std::strcmp(argv[i], "--one-half")) only_peel_both = false;  // peel_both off
    if (!std::strcmp(argv[i], "--only") && i + 4 < argc) {
      only_eps = std::atof(argv[++i]);
      only_peel = std::atoi(argv[++i]);
      only_refresh = std::atoi(argv[++i]);
      only_threads = std::atoi(argv[++i]);
    }
  }
  if (quick) runs = 1;
  const Criteria paper{Interval::enclose("0.5"), Interval::enclose("2")};
  const auto ortho = make_mechanism(orthoglide_spec("1"));
  const auto urane = make_mechanism(uranesx_spec("1", "7/13", "3/26"));

  const Box cube{Interval(-1, 1), Interval(-1, 1), Interval(-1, 1)};
  if (only_eps > 0.0) {
    PaveOptions opt;
    opt.accuracy = only_eps;
    opt.region = cube;
    opt.threads = only_threads;
    opt.peel = only_peel;
    opt.refresh_final = only_refresh != 0;
    opt.peel_both = only_peel_both;
    PaveResult r;
    const double t = median_seconds(runs, [&] { r = pave(*ortho, paper, opt); });
    std::printf("orthoglide [-1,1]^3 eps %g peel %d%s refresh %d threads %d: %.3f s  inner %.4f  boundary "
                "%.4f  boxes %zu/%zu/%zu  verifications %zu (centre %zu, gradients %zu)\n",
                only_eps, only_peel, only_peel_both ? "" : " (one half)", only_refresh, only_threads, t, r.inner_volume.inf(),
                r.boundary_volume.sup(), r.inner.size(), r.boundary.size(), r.outer.size(), r.verifications,
                r.center_evaluations, r.gradient_evaluations);
    return 0;
  }

  std::printf("## Box verification throughput (1 thread, median of %d runs)\n\n", runs);
  std::printf("| mechanism | verifier | boxes | verifications/s | rigorous centre / gradient evaluations |\n"
              "|---|---|---:|---:|---|\n");
  for (const Mechanism* mech : {ortho.get(), urane.get()}) {
    const std::vector<Box> boxes = random_boxes(*mech, quick ? 20000 : 100000);
    BoxVerifier verifier(*mech, paper);
    std::size_t inside = 0;
    const double t_full = median_seconds(runs, [&] {
      for (const Box& b : boxes) inside += verifier(b) == Verdict::Inside;
    });
    std::printf("| %s | full: interval AD over the box, no knowledge | %zu | %.0f | all / all |\n",
                mech->name().c_str(), boxes.size(), boxes.size() / t_full);
    // The paver's path: what a verification of a box twice as wide learnt.
    std::vector<BoxKnowledge> known(boxes.size());
    std::vector<std::size_t> in_cylinders;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      Box parent = boxes[i];
      for (int k = 0; k < 3; ++k) {
        if (!is_thin(parent[k])) parent[k] = Interval(parent[k].inf(), parent[k].sup() + width(parent[k]));
      }
      (void)verifier(parent, known[i], 0);
      known[i].age = 1;
      if (known[i].in_cylinders && max_width(boxes[i], 3) <= 0.125) in_cylinders.push_back(i);
    }
    // A refresh: the same full verification in ball arithmetic, for narrow
    // boxes known to lie inside the cylinders.
    const double t_ball = median_seconds(runs, [&] {
      for (std::size_t i : in_cylinders) {
        BoxKnowledge k = known[i];
        k.has_gradient = false;
        inside += verifier(boxes[i], k) == Verdict::Inside;
      }
    });
    std::printf("| %s | full: ball AD, narrow boxes inside the cylinders | %zu | %.0f | all / all |\n",
                mech->name().c_str(), in_cylinders.size(), in_cylinders.size() / t_ball);
    for (bool forecast : {false, true}) {
      verifier.set_forecasting(forecast);
      std::size_t centers = 0, gradients = 0;
      const double t_inherit = median_seconds(runs, [&] {
        centers = gradients = 0;
        for (std::size_t i = 0; i < boxes.size(); ++i) {
          BoxKnowledge k = known[i];
          inside += verifier(boxes[i], k, 1 << 20) == Verdict::Inside;
          centers += k.work.center;
          gradients += k.work.gradients;
        }
      });
      std::printf("| %s | inherited gradients%s | %zu | %.0f | %zu / %zu |\n", mech->name().c_str(),
                  forecast ? ", with the forecast (as the paver)" : ", no forecast", boxes.size(),
                  boxes.size() / t_inherit, centers, gradients);
    }
    if (inside == 0) std::printf("(no box inside?)\n");
  }

  std::printf("\n## Proving the paper's Orthoglide cube (1 thread)\n\n");
  std::printf("| cube | verdict | boxes | time (ms) |\n|---|---|---:|---:|\n");
  for (double edge : {0.640, 0.644}) {
    CertifyResult r;
    const double t = median_seconds(runs, [&] {
      r = certify_inside(*ortho, cube_box({0.086, 0.086, 0.086}, edge / 2, 3), paper);
    });
    std::printf("| edge %.3f at (0.086, 0.086, 0.086) | %s | %zu | %.2f |\n", edge, to_string(r.verdict),
                r.boxes, 1e3 * t);
  }

  std::printf("\n## Paving (median of %d runs)\n\n", runs);
  std::printf("| mechanism | region | epsilon | peel | refresh | forecast | threads | time (s) | inner | boundary | "
              "boxes inner/boundary/outer | verifications | rigorous centre / gradient evaluations |\n");
  std::printf("|---|---|---:|---:|---|---|---:|---:|---:|---:|---|---:|---|\n");
  struct Case {
    const Mechanism* mech;
    const char* region_name;
    Box region;
    double eps;
    int peel;
    bool refresh_final = true;
    bool forecast = true;
  };
  std::vector<Case> cases{{ortho.get(), "[-1,1]^3", cube, 0.02, 2},
                          {ortho.get(), "[-1,1]^3", cube, 0.01, 0, false},
                          {ortho.get(), "[-1,1]^3", cube, 0.01, 0},
                          {ortho.get(), "[-1,1]^3", cube, 0.01, 2},
                          {ortho.get(), "[-1,1]^3", cube, 0.01, 2, true, false},
                          {urane.get(), "workspace bounds", urane->workspace_bounds(), 0.001, 2}};
  if (quick) cases.erase(cases.begin() + 1, cases.begin() + 3);
  for (const Case& c : cases) {
    for (int threads : {1, 2}) {
      PaveResult r;
      PaveOptions opt;
      opt.accuracy = c.eps;
      opt.region = c.region;
      opt.threads = threads;
      opt.peel = c.peel;
      opt.refresh_final = c.refresh_final;
      opt.forecast = c.forecast;
      const double t = median_seconds(runs, [&] { r = pave(*c.mech, paper, opt); });
      std::printf("| %s | %s | %g | %d | %s | %s | %d | %.3f | %.4f | %.4f | %zu/%zu/%zu | %zu | %zu / %zu |\n",
                  c.mech->name().c_str(), c.region_name, c.eps, c.peel, c.refresh_final ? "yes" : "no",
                  c.forecast ? "yes" : "no", threads, t, r.inner_volume.inf(), r.boundary_volume.sup(),
                  r.inner.size(), r.boundary.size(), r.outer.size(), r.verifications, r.center_evaluations,
                  r.gradient_evaluations);
    }
  }
  return 0;
}
