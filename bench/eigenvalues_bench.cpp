// The point evaluation's eigenvalues (solver/src/eigenvalues.cpp) against
// Eigen's iterative solver they replace, and point_margins one point at a
// time against its batch form (docs/performance.md, "Point evaluation"):
// median wall time of --runs passes over the transmission matrices of
// 10^6 random points of the Orthoglide's workspace, ns per matrix.
// Run: build/bench/eigenvalues_bench [--runs N]
#include <Eigen/Eigenvalues>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <span>
#include <vector>

#include "dexcube/eigenvalues.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "median.hpp"

using namespace dexcube;

int main(int argc, char** argv) {
  int runs = 5;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0) runs = std::atoi(argv[i + 1]);
  }
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Criteria criteria{Interval::enclose("0.5"), Interval::enclose("2")};
  std::mt19937_64 rng(0);
  std::uniform_real_distribution<double> coord(-0.9, 0.9);
  std::vector<Point> points;
  std::vector<Sym3<double>> m;
  while (m.size() < 1000000) {
    const Point p{coord(rng), coord(rng), coord(rng)};
    const TransmissionMatrix t = transmission_matrix(*mech, p);
    points.push_back(p);
    if (t.in_cylinders) m.push_back(t.m);
  }
  const double n = static_cast<double>(m.size());
  std::vector<std::array<double, 3>> out(m.size());
  double sink = 0.0;
  const double iterative = bench::median_seconds(runs, [&] {
    for (std::size_t i = 0; i < m.size(); ++i) {
      Eigen::Matrix3d a;
      a << m[i].a00, m[i].a01, m[i].a02, m[i].a01, m[i].a11, m[i].a12, m[i].a02, m[i].a12, m[i].a22;
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> e(a, Eigen::EigenvaluesOnly);
      out[i] = {e.eigenvalues()[0], e.eigenvalues()[1], e.eigenvalues()[2]};
    }
    sink += out[0][0];
  });
  const double closed = bench::median_seconds(runs, [&] {
    for (std::size_t i = 0; i < m.size(); ++i) out[i] = eigenvalues(m[i]);
    sink += out[0][0];
  });
  const double batch = bench::median_seconds(runs, [&] {
    eigenvalues(std::span<const Sym3<double>>(m), std::span<std::array<double, 3>>(out));
    sink += out[0][0];
  });
  std::printf("eigenvalues of %zu transmission matrices (Orthoglide), median of %d runs, ns per matrix:\n",
              m.size(), runs);
  std::printf("  Eigen SelfAdjointEigenSolver (iterative) %.1f\n", 1e9 * iterative / n);
  std::printf("  eigenvalues(), one matrix at a time      %.1f\n", 1e9 * closed / n);
  std::printf("  eigenvalues(span), batch                 %.1f\n", 1e9 * batch / n);

  std::vector<PointMargins> margins(points.size());
  const double np = static_cast<double>(points.size());
  const double single = bench::median_seconds(runs, [&] {
    for (std::size_t i = 0; i < points.size(); ++i) margins[i] = point_margins(*mech, points[i], criteria);
    sink += margins[0].lower;
  });
  const double many = bench::median_seconds(runs, [&] {
    point_margins(*mech, std::span<const Point>(points), criteria, std::span<PointMargins>(margins));
    sink += margins[0].lower;
  });
  std::printf("point_margins at %zu points, ns per point: one at a time %.1f, batch %.1f\n", points.size(),
              1e9 * single / np, 1e9 * many / np);
  return sink == 12345.0;  // keeps the work
}
