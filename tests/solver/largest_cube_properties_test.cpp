// Properties every largest-cube answer must have, whatever the problem:
// monotone in the criterion, homogeneous in the lengths, invariant under a
// relabelling of the axes. Each compares two certified brackets, so each
// can fail when the search stops short of the accuracy on one of them.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "dexcube/largest_cube.hpp"
#include "dexcube/local/local_search.hpp"
#include "dexcube/models/delta.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/verify.hpp"

using namespace dexcube;

namespace {

Criteria psi_between(const char* lo, const char* hi) {
  return {Interval::enclose(lo), Interval::enclose(hi)};
}

LargestCubeResult solve(const Mechanism& mech, const Criteria& criteria, double accuracy) {
  LargestCubeOptions options;
  options.accuracy = accuracy;
  options.threads = 2;
  options.time_limit = 60.0;  // a safety net only: every case here converges in well under 2 s
  return largest_cube(mech, criteria, options);
}

void require_converged(const LargestCubeResult& r, double accuracy) {
  REQUIRE(r.termination == Termination::Converged);
  REQUIRE(r.edge > 0.0);
  REQUIRE(r.edge_upper - r.edge <= accuracy);
}

}  // namespace

TEST_CASE("widening the psi range never shrinks the cube", "[largest_cube][properties]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  constexpr double kAccuracy = 1e-3;
  // Each pair: a range and a wider one; the wider workspace contains the
  // narrower, so its largest cube is at least as large. Among them the
  // cases the search used to end at a limit on ([0.4, 2], [0.8, 2.5]).
  struct Pair {
    const char *lo, *hi, *wide_lo, *wide_hi;
  };
  const Pair pairs[] = {
      {"0.5", "2", "0.4", "2"},     {"0.8", "2", "0.8", "2.5"}, {"0.8", "3", "0.8", "4"},
      {"0.5", "1.5", "0.3", "1.5"}, {"0.6", "1.1", "0.5", "1.1"}, {"2/3", "4", "2/3", "5"},
  };
  for (const Pair& p : pairs) {
    INFO("psi [" << p.lo << ", " << p.hi << "] inside [" << p.wide_lo << ", " << p.wide_hi << "]");
    const LargestCubeResult narrow = solve(*mech, psi_between(p.lo, p.hi), kAccuracy);
    const LargestCubeResult wide = solve(*mech, psi_between(p.wide_lo, p.wide_hi), kAccuracy);
    require_converged(narrow, kAccuracy);
    require_converged(wide, kAccuracy);
    // The wider problem's upper bound covers the narrower's certified cube.
    CHECK(wide.edge_upper >= narrow.edge);
    CHECK(wide.edge >= narrow.edge - kAccuracy);
  }
}

TEST_CASE("scaling every length by k scales the cube by k", "[largest_cube][properties]") {
  const Criteria criteria = psi_between("0.6", "1.5");
  const auto unit = make_mechanism(orthoglide_spec("1"));
  constexpr double kAccuracy = 1e-4;
  const LargestCubeResult base = solve(*unit, criteria, kAccuracy);
  require_converged(base, kAccuracy);
  // The accuracy is absolute: scaled with k so that each run asks for the
  // same relative precision, and the brackets are compared after scaling.
  for (const char* k : {"0.01", "0.5", "3", "100"}) {
    INFO("leg length " << k);
    const double kd = std::stod(k);
    const auto mech = make_mechanism(orthoglide_spec(k));
    const LargestCubeResult r = solve(*mech, criteria, kAccuracy * kd);
    require_converged(r, kAccuracy * kd);
    // Both brackets hold the same true value k * H.
    CHECK(r.edge <= kd * base.edge_upper * (1 + 1e-12));
    CHECK(r.edge_upper >= kd * base.edge * (1 - 1e-12));
  }
}

TEST_CASE("relabelling the axes keeps the cube", "[largest_cube][properties]") {
  // An Orthoglide with unequal legs has no symmetry of its own; relabelling
  // the axes (x, y, z) -> (y, z, x) gives a congruent machine whose cube is
  // the same, centred at the relabelled point.
  const char* lengths[3] = {"1", "0.9", "1.15"};
  PkmSpec spec = orthoglide_spec("1");
  spec.name = "unequal";
  spec.has_exact = false;
  for (int i = 0; i < 3; ++i) spec.legs[i].length = Interval::enclose(lengths[i]);
  PkmSpec moved = spec;
  moved.name = "relabelled";
  for (int i = 0; i < 3; ++i) {
    // coordinate k of the original is coordinate (k + 1) % 3 of the new one
    for (int k = 0; k < 3; ++k) {
      moved.legs[i].direction[(k + 1) % 3] = spec.legs[i].direction[k];
      moved.legs[i].offset[(k + 1) % 3] = spec.legs[i].offset[k];
    }
  }
  const auto a = make_mechanism(spec);
  const auto b = make_mechanism(moved);
  const Criteria criteria = psi_between("0.5", "2");
  constexpr double kAccuracy = 1e-4;
  const LargestCubeResult ra = solve(*a, criteria, kAccuracy);
  const LargestCubeResult rb = solve(*b, criteria, kAccuracy);
  require_converged(ra, kAccuracy);
  require_converged(rb, kAccuracy);
  CHECK(rb.edge <= ra.edge_upper);
  CHECK(ra.edge <= rb.edge_upper);
  // The relabelled centre's cube is certified for the relabelled machine.
  const Point moved_center{ra.center.value()[2], ra.center.value()[0], ra.center.value()[1]};
  CHECK(certify_inside(*b, cube_box(moved_center, 0.5 * ra.edge, 3), criteria).verdict == Verdict::Inside);
}

TEST_CASE("a search that starts outside W still finds the square", "[largest_cube][properties]") {
  // UraneSX variants whose region midpoint is not dextrous, where the
  // search used to end without any certified square.
  const Criteria criteria = psi_between("0.5", "2");
  for (const char* big_r : {"231/260", "244/260"}) {
    INFO("R = " << big_r);
    const auto mech = make_mechanism(uranesx_spec("1", big_r, "3/26"));
    const LargestCubeResult r = solve(*mech, criteria, 1e-3);
    require_converged(r, 1e-3);
    CHECK(r.edge > 0.05);
    CHECK(certify_inside(*mech, cube_box(r.center.value(), 0.5 * r.edge, 2), criteria).verdict == Verdict::Inside);
  }
}

TEST_CASE("the local max-min solve leaves a non-smooth start", "[largest_cube][local]") {
  // From the origin of the Orthoglide every corner of the cube lies on a
  // symmetry axis, where two singular values are equal: the eigenvalue
  // margins are not differentiable there, and SLSQP on them used to stop
  // where it started (edges 0.324 and 0.246). The pencil invariants are
  // polynomials and carry it to the optimum's neighbourhood.
  const auto mech = make_mechanism(orthoglide_spec("1"));
  struct Case {
    const char *lo, *hi;
    double at_least;  // below the certified optimum, above the old stall
  };
  for (const Case& c : {Case{"0.5", "1.5", 0.45}, Case{"0.8", "2.5", 0.35}}) {
    INFO("psi [" << c.lo << ", " << c.hi << "]");
    const local::LocalCube lc = local::local_largest_cube(*mech, psi_between(c.lo, c.hi), {0.0, 0.0, 0.0},
                                                          {local::Backend::Nlopt, mech->workspace_bounds()});
    CHECK(2.0 * lc.half_edge > c.at_least);
  }
}

TEST_CASE("the largest cube of a Delta robot is certified", "[largest_cube][delta]") {
  // Revolute actuators (models/delta.hpp): the same pencil criterion, psi in
  // metres per radian. Region: below the base plane.
  const auto mech = make_delta({"delta", Interval::enclose("0.2"), Interval::enclose("0.05"),
                                Interval::enclose("0.35"), Interval::enclose("0.8")});
  const Criteria criteria = psi_between("0.15", "0.6");
  Box region = mech->workspace_bounds();
  region[2] = Interval(region[2].inf(), 0.0);
  LargestCubeOptions options;
  options.accuracy = 1e-4;
  options.region = region;
  options.threads = 2;
  options.time_limit = 60.0;
  const LargestCubeResult r = largest_cube(*mech, criteria, options);
  require_converged(r, 1e-4);
  CHECK(r.edge > 0.3);  // 0.3539 m, centred on the axis at z = -0.713 m
  CHECK(certify_inside(*mech, cube_box(r.center.value(), 0.5 * r.edge, 3), criteria).verdict == Verdict::Inside);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int s = 0; s < 2000; ++s) {
    const Point p{r.center.value()[0] + 0.5 * r.edge * unit(rng), r.center.value()[1] + 0.5 * r.edge * unit(rng),
                  r.center.value()[2] + 0.5 * r.edge * unit(rng)};
    REQUIRE(point_margins(*mech, p, criteria).margin() >= 0.0);
  }
  // A cube a little larger about the same centre holds a non-dextrous point.
  CHECK(local::worst_point(*mech, criteria, cube_box(r.center.value(), 0.5 * r.edge_upper + 2e-3, 3),
                           local::Backend::Nlopt, true)
            .margin < 0.0);
}

TEST_CASE("actuator limits: the cube under a stroke limit is smaller and certified", "[largest_cube][limits]") {
  // Today's Orthoglide cube needs rho_i in [-1.2356, -0.4084] (stroke
  // 0.827); with every rho_i in [-1.1, -0.45] it must shrink.
  const auto mech = make_mechanism(orthoglide_spec("1"));
  Criteria limited = psi_between("0.5", "2");
  limited.joint_lo = std::array<Interval, 3>{Interval::enclose("-1.1"), Interval::enclose("-1.1"), Interval::enclose("-1.1")};
  limited.joint_hi =
      std::array<Interval, 3>{Interval::enclose("-0.45"), Interval::enclose("-0.45"), Interval::enclose("-0.45")};
  const LargestCubeResult r = solve(*mech, limited, 1e-3);
  require_converged(r, 1e-3);
  CHECK(r.edge < 0.6438 - 0.1);
  CHECK(r.edge > 0.45);
  const Box cube = cube_box(r.center.value(), 0.5 * r.edge, 3);
  CHECK(certify_inside(*mech, cube, limited).verdict == Verdict::Inside);
  for (int i = 0; i < 3; ++i) {
    CHECK(r.joint_ranges[i].inf() >= -1.1);
    CHECK(r.joint_ranges[i].sup() <= -0.45);
  }
  // The unlimited optimum's cube is refuted under the limits.
  CHECK(certify_inside(*mech, cube_box({0.086273, 0.086273, 0.086273}, 0.3219, 3), limited).verdict != Verdict::Inside);
}

TEST_CASE("actuator limits: verdicts hold at sampled points", "[verify][limits]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  Criteria c = psi_between("0.5", "2");
  c.joint_lo = std::array<Interval, 3>{Interval::enclose("-1.1"), Interval::enclose("-1.05"), Interval::enclose("-1.2")};
  c.joint_hi = std::array<Interval, 3>{Interval::enclose("-0.45"), Interval::enclose("-0.5"), Interval::enclose("-0.4")};
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> center(-0.6, 0.6), half(0.0, 0.05), unit(-1.0, 1.0);
  int inside = 0, outside = 0;
  for (int b = 0; b < 4000; ++b) {
    const Point m{center(rng), center(rng), center(rng)};
    const double h = half(rng);
    const Box box = cube_box(m, h, 3);
    const Verdict v = verify(*mech, box, c);
    if (v == Verdict::Unknown) continue;
    (v == Verdict::Inside ? inside : outside) += 1;
    for (int s = 0; s < 20; ++s) {
      const Point p{m[0] + h * unit(rng), m[1] + h * unit(rng), m[2] + h * unit(rng)};
      const double margin = point_margins(*mech, p, c).margin();
      INFO("box about " << m[0] << " " << m[1] << " " << m[2] << " half " << h);
      if (v == Verdict::Inside) REQUIRE(margin >= 0.0);
      if (v == Verdict::Outside) REQUIRE(margin <= 0.0);
    }
  }
  CHECK(inside > 100);
  CHECK(outside > 100);
}

TEST_CASE("a huge psi_max: the proposal model keeps off the parallel singularity", "[largest_cube][local]") {
  // The Orthoglide's legs are coplanar (det A = 0, psi_3 unbounded) at
  // (t, t, t) with t = -1/sqrt(6) = -0.408248; beyond it psi is in range
  // again, so a cube across it is dextrous at every grid point but not in
  // W for any finite psi_max (docs/method.md §6, "Huge psi_max").
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Criteria huge = psi_between("0.5", "1e300");
  const Criteria model = local::model_criteria(huge);
  CHECK(mid(model.psi_max) == local::kModelPsiMax);
  CHECK(mid(model.psi_min) == 0.5);
  // An ordinary range is left as it is; a psi_min near the cap keeps the
  // model's range open.
  CHECK(mid(local::model_criteria(psi_between("0.5", "2")).psi_max) == 2.0);
  CHECK(mid(local::model_criteria(psi_between("100", "1e300")).psi_max) == 1600.0);
  // From the centre (-0.25)^3 with half-edge 0.238 the cube's lower corner
  // (-0.488)^3 lies beyond the singularity: the model's worst point finds
  // the wall between; with psi_max = 1e300 itself the log-margin is
  // positive at every point double can tell from the singularity.
  const Box across = cube_box({-0.25, -0.25, -0.25}, 0.238, 3);
  CHECK(local::worst_point(*mech, model, across, local::Backend::Nlopt, true, 0.0, 4).margin < 0.0);
  CHECK(local::worst_point(*mech, huge, across, local::Backend::Nlopt, true, 0.0, 4).margin > 0.0);
  // The local solve from there proposes a cube on the near side, which the
  // scenario's criterion certifies a little smaller.
  local::LocalCubeOptions options;
  options.region = mech->workspace_bounds();
  const local::LocalCube cube = local::local_largest_cube(*mech, model, {-0.25, -0.25, 0.25}, options);
  REQUIRE(cube.converged);
  CHECK(cube.half_edge > 0.4);  // 0.4081 about (0.0001)^3
  for (int k = 0; k < 3; ++k) CHECK(cube.center[k] - cube.half_edge > -1.0 / std::sqrt(6.0));
  CHECK(certify_inside(*mech, cube_box(cube.center, cube.half_edge - 1e-3, 3), huge).verdict == Verdict::Inside);
}

TEST_CASE("a huge psi_max certifies a cube at least as large as psi_max = 100", "[largest_cube]") {
  // Before: no cube at psi_max >= 1e4 within 5 s (issue 18). psi_max = 100
  // gives 0.813636, the first proposal here 0.816099 (the singularity and
  // psi_min hold it). Near the singularity no point can be proven outside
  // at 1e8, so only the lower bound and the bracket are checked (1e4,
  // 1e300 and DBL_MAX: tests/scenarios/huge_psi.cmake).
  const auto mech = make_mechanism(orthoglide_spec("1"));
  LargestCubeOptions options;
  options.accuracy = 1e-3;
  // A box budget on one thread, not a time limit: the same stop on any
  // machine, so the case checks the search rather than the machine's speed.
  options.threads = 1;
  options.max_boxes = 1000;
  options.time_limit = 60.0;  // a safety net only
  const LargestCubeResult r = largest_cube(*mech, psi_between("0.5", "1e8"), options);
  CHECK(r.edge > 0.8136);
  CHECK(r.edge_upper > 0.816099);
  CHECK(certify_inside(*mech, cube_box(r.center.value(), 0.5 * r.edge, 3), psi_between("0.5", "1e8")).verdict ==
        Verdict::Inside);
}
