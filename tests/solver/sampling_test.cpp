// The sampling baseline (sampling.hpp): what it sees is what it reports.
// Its cube holds no failing sample, it converges towards the certified
// largest cube as the sampling gets denser, and it is no proof.
#include "dexcube/sampling.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "dexcube/largest_cube.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/verify.hpp"

using namespace dexcube;

namespace {

const Criteria kPaper{Interval::enclose("0.5"), Interval::enclose("2")};

double linf(const Point& a, const Point& b, int dim) {
  double d = 0.0;
  for (int k = 0; k < dim; ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

// Every sample strictly inside the reported cube, and the count of them.
std::size_t check_samples_inside_are_dextrous(const Mechanism& mech, const SamplingOptions& o,
                                              const SamplingResult& r) {
  const int dim = mech.dimension();
  Box region = o.region ? *o.region : mech.workspace_bounds();
  if (dim == 2) region[2] = Interval(0.0);
  std::size_t inside = 0;
  for (const Point& p : sample_points(region, dim, o.samples, o.pattern)) {
    if (linf(p, r.center.value(), dim) < 0.5 * r.edge) {
      ++inside;
      INFO("sample " << p[0] << ", " << p[1] << ", " << p[2]);
      REQUIRE(point_margins(mech, p, kPaper).margin() >= 0.0);
    }
  }
  return inside;
}

}  // namespace

TEST_CASE("sample patterns: counts, order and the region", "[sampling]") {
  const Box region{Interval(-1.0, 1.0), Interval(0.0, 2.0), Interval(-0.5, 0.5)};
  const auto grid = sample_points(region, 3, 1000, SamplePattern::Grid);
  CHECK(grid.size() == 1000);  // 10 per axis
  CHECK(grid.front() == Point{-1.0, 0.0, -0.5});
  CHECK(grid.back() == Point{1.0, 2.0, 0.5});
  const auto sobol = sample_points(region, 3, 4095, SamplePattern::Sobol);
  CHECK(sobol.size() == 4095);
  // The first Sobol points after 0: (1/2, 1/2, 1/2), (3/4, 1/4, 1/4), (1/4, 3/4, 3/4).
  CHECK(sobol[0] == Point{0.0, 1.0, 0.0});
  CHECK(sobol[1] == Point{0.5, 0.5, -0.25});
  CHECK(sobol[2] == Point{-0.5, 1.5, 0.25});
  // The first 4096 points (the skipped origin and these) are a (t, m, 3)-net:
  // each of the 8 octants holds 512 of them.
  int octant[8] = {};
  for (const Point& p : sobol) {
    octant[(p[0] >= 0.0) + 2 * (p[1] >= 1.0) + 4 * (p[2] >= 0.0)]++;
  }
  CHECK(octant[0] == 511);  // the origin's octant
  for (int i = 1; i < 8; ++i) CHECK(octant[i] == 512);
  for (const Point& p : sobol) {
    CHECK(p[0] >= -1.0);
    CHECK(p[0] < 1.0);
  }
  // Planar: z is the region's midpoint.
  const auto planar = sample_points(region, 2, 100, SamplePattern::Grid);
  CHECK(planar.size() == 100);
  CHECK(planar[57][2] == 0.0);
}

TEST_CASE("the sampling estimate of the Orthoglide converges to the certified edge",
          "[sampling]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const LargestCubeResult cert = largest_cube(*mech, kPaper, {.accuracy = 1e-3});
  REQUIRE(cert.termination == Termination::Converged);
  const double truth = 0.5 * (cert.edge + cert.edge_upper);
  for (SamplePattern pattern : {SamplePattern::Sobol, SamplePattern::Grid}) {
    INFO("pattern " << to_string(pattern));
    const SamplingResult coarse = largest_cube_sampling(*mech, kPaper, {.samples = 1000, .pattern = pattern});
    const SamplingResult fine = largest_cube_sampling(*mech, kPaper, {.samples = 100'000, .pattern = pattern});
    CHECK_FALSE(coarse.certified);
    CHECK_FALSE(fine.certified);
    CHECK(coarse.termination == Termination::Converged);
    CHECK(coarse.dimension == 3);
    const double e_coarse = std::abs(coarse.edge - truth);
    const double e_fine = std::abs(fine.edge - truth);
    INFO("coarse " << coarse.edge << " fine " << fine.edge << " certified [" << cert.edge << ", "
                   << cert.edge_upper << "]");
    CHECK(e_fine < e_coarse);
    // A cube can reach between samples: the error is of the order of the
    // spacing (0.043 here), not of the certifier's accuracy.
    CHECK(e_fine < 2.0 * fine.spacing);
    CHECK(e_coarse < 2.0 * coarse.spacing);
    // It sees only its samples: the estimate exceeds what can be proven.
    CHECK(fine.edge > cert.edge);
    CHECK(fine.samples_evaluated >= 97'000);
    CHECK(fine.dextrous_samples > 0);
    CHECK(fine.dextrous_samples < fine.samples_evaluated);
  }
}

TEST_CASE("every sample inside the sampling cube is dextrous", "[sampling]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  for (SamplePattern pattern : {SamplePattern::Grid, SamplePattern::Sobol}) {
    for (std::size_t n : {std::size_t{2000}, std::size_t{30'000}}) {
      INFO(to_string(pattern) << " " << n);
      const SamplingOptions o{.samples = n, .pattern = pattern};
      const SamplingResult r = largest_cube_sampling(*mech, kPaper, o);
      CHECK(r.edge > 0.5);
      CHECK(check_samples_inside_are_dextrous(*mech, o, r) > n / 50);
    }
  }
}

TEST_CASE("the sampling cube is no proof: the certifier refutes or cannot prove it",
          "[sampling]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const SamplingResult r = largest_cube_sampling(*mech, kPaper, {.samples = 5000});
  const CertifyResult c = certify_inside(*mech, cube_box(r.center.value(), 0.5 * r.edge, 3), kPaper);
  CHECK(c.verdict != Verdict::Inside);
}

TEST_CASE("a planar machine: the UraneSX square in x-y", "[sampling]") {
  const auto mech = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
  REQUIRE(mech->dimension() == 2);
  for (SamplePattern pattern : {SamplePattern::Grid, SamplePattern::Sobol}) {
    INFO(to_string(pattern));
    const SamplingOptions o{.samples = 40'000, .pattern = pattern};
    const SamplingResult r = largest_cube_sampling(*mech, kPaper, o);
    CHECK(r.dimension == 2);
    CHECK(r.center.value()[2] == 0.0);
    CHECK(r.samples_evaluated == 40'000);  // 200 x 200 for the grid
    // Table 1, lambda = 0: edge 0.510 about (-0.0178, -0.0045).
    CHECK(std::abs(r.edge - 0.51) < 0.02);
    CHECK(std::abs(r.center.value()[0] + 0.0178) < 0.05);
    check_samples_inside_are_dextrous(*mech, o, r);
  }
}

TEST_CASE("sampling: threads do not change the result; no dextrous sample is Empty",
          "[sampling]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const SamplingResult a = largest_cube_sampling(*mech, kPaper, {.samples = 20'000, .threads = 1});
  const SamplingResult b = largest_cube_sampling(*mech, kPaper, {.samples = 20'000, .threads = 2});
  CHECK(a.edge == b.edge);
  CHECK(a.center == b.center);
  CHECK(a.threads == 1);

  const Box far{Interval(3.0, 4.0), Interval(3.0, 4.0), Interval(3.0, 4.0)};
  const SamplingResult e = largest_cube_sampling(*mech, kPaper, {.samples = 1000, .region = far});
  CHECK(e.termination == Termination::Empty);
  CHECK(e.edge == 0.0);
  CHECK(!e.center);
  CHECK(e.dextrous_samples == 0);
}
