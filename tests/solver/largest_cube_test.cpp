#include "dexcube/largest_cube.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/verify.hpp"

using namespace dexcube;

namespace {

Criteria psi_between(const char* lo, const char* hi) {
  return {Interval::enclose(lo), Interval::enclose(hi)};
}

// Points of the cube [c - h, c + h]: the 5^dim grid (corners, edge and face
// points) and uniformly random ones.
std::vector<Point> samples(const Point& c, double h, int dim, int random_count) {
  std::vector<Point> out;
  const int per_axis = 5;
  const int total = dim == 3 ? per_axis * per_axis * per_axis : per_axis * per_axis;
  for (int i = 0; i < total; ++i) {
    Point p = c;
    int r = i;
    for (int k = 0; k < dim; ++k) {
      p[k] = c[k] - h + 2.0 * h * (r % per_axis) / (per_axis - 1);
      r /= per_axis;
    }
    out.push_back(p);
  }
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < random_count; ++i) {
    Point p = c;
    for (int k = 0; k < dim; ++k) p[k] = c[k] + h * u(rng);
    out.push_back(p);
  }
  return out;
}

// The lowest margin over a dense grid of the cube's surface, where the
// worst point of a cube about a dextrous centre lies.
double lowest_surface_margin(const Mechanism& mech, const Criteria& criteria, const Point& c,
                             double h) {
  const int dim = mech.dimension();
  const int n = dim == 3 ? 61 : 2001;
  double lowest = 1e300;
  for (int axis = 0; axis < dim; ++axis) {
    for (double side : {-1.0, 1.0}) {
      const int other_count = dim == 3 ? n * n : n;
      for (int i = 0; i < other_count; ++i) {
        Point p = c;
        p[axis] = c[axis] + side * h;
        int r = i;
        for (int k = 0; k < dim; ++k) {
          if (k == axis) continue;
          p[k] = c[k] - h + 2.0 * h * (r % n) / (n - 1);
          r /= n;
        }
        lowest = std::min(lowest, point_margins(mech, p, criteria).margin());
      }
    }
  }
  return lowest;
}

void check_solution(const Mechanism& mech, const Criteria& criteria, const LargestCubeResult& r,
                    double accuracy) {
  const int dim = mech.dimension();
  CHECK(r.termination == Termination::Converged);
  CHECK(r.dimension == dim);
  CHECK(r.edge > 0.0);
  CHECK(r.edge <= r.edge_upper);
  CHECK(r.edge_upper - r.edge <= accuracy);
  // The claimed cube is a proof that can be checked again.
  const Box cube = cube_box(r.center.value(), 0.5 * r.edge, dim);
  CHECK(certify_inside(mech, cube, criteria).verdict == Verdict::Inside);
  for (const Point& p : samples(r.center.value(), 0.5 * r.edge, dim, 2000)) {
    INFO("p = " << p[0] << " " << p[1] << " " << p[2]);
    REQUIRE(point_margins(mech, p, criteria).margin() >= 0.0);
  }
  // A cube a little larger than the upper bound is not in W.
  const double bigger = 0.5 * r.edge_upper + 2e-3;
  CHECK(lowest_surface_margin(mech, criteria, r.center.value(), bigger) < 0.0);
  // Ranges are enclosures consistent with the samples.
  for (const Point& p : samples(r.center.value(), 0.5 * r.edge, dim, 300)) {
    const auto rho = mech.joints(p);
    const PointMargins pm = point_margins(mech, p, criteria);
    for (int i = 0; i < 3; ++i) {
      REQUIRE(contains(r.joint_ranges[i], rho[i]));
      REQUIRE(contains(r.psi_range[i], pm.psi[i]));
    }
  }
  for (int i = 0; i < 3; ++i) {
    CHECK(r.psi_range[i].inf() >= criteria.psi_min.inf());
    CHECK(r.psi_range[i].sup() <= criteria.psi_max.sup());
    const double expected_stroke =
        dim == 2 ? r.edge + width(r.joint_ranges[i]) : width(r.joint_ranges[i]);
    CHECK(r.strokes[i] >= expected_stroke);
    CHECK(r.strokes[i] <= expected_stroke + 1e-12);
  }
}

}  // namespace

TEST_CASE("largest cube of the Orthoglide to 1e-3", "[largest_cube]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Criteria criteria = psi_between("0.5", "2");
  const LargestCubeResult r = largest_cube(*mech, criteria, {.accuracy = 1e-3, .threads = 1});
  check_solution(*mech, criteria, r, 1e-3);
  // The paper's cube (§4.4): centre (0.086, 0.086, 0.086), edge 0.644.
  CHECK(std::fabs(r.edge - 0.644) < 2e-3);
  for (int k = 0; k < 3; ++k) CHECK(std::fabs(r.center.value()[k] - 0.086) < 2e-3);
  CHECK(r.stats.witnesses > 0);
  CHECK(r.stats.proposals_accepted >= 1);
  // The cube holds the isotropic point (psi = 1, 1, 1) and touches psi_min
  // and psi_max: psi_1 spans [0.5, ~1] and psi_3 [~1, ~2], proven tightly.
  CHECK(r.psi_range[0].inf() == Approx(0.5).margin(1e-3));
  CHECK(r.psi_range[0].sup() >= 1.0);
  CHECK(r.psi_range[0].sup() < 1.002);
  CHECK(r.psi_range[2].inf() <= 1.0);
  CHECK(r.psi_range[2].inf() > 0.998);
  CHECK(r.psi_range[2].sup() > 1.99);
}

TEST_CASE("psi_3's least value on a UraneSX square is found away from the grid", "[largest_cube]") {
  // lambda = 0.10 (R' = 7/13 + 1/10): psi_3 has local minima at the
  // square's corners (about 1.334) and its least value near x = 0 (about
  // 1.3304), which a 7 x 7 grid misses; the proven lower end must be at or
  // below the latter and far above the fallback psi_min = 0.5.
  const auto mech = make_mechanism(uranesx_spec("1", "83/130", "3/26"));
  const Criteria criteria = psi_between("0.5", "2");
  const LargestCubeResult r = largest_cube(*mech, criteria, {.accuracy = 1e-3, .threads = 1});
  check_solution(*mech, criteria, r, 1e-3);
  double least = 10.0;
  for (int a = 0; a <= 200; ++a) {
    for (int b = 0; b <= 200; ++b) {
      const Point p{r.center.value()[0] + r.edge * (a / 200.0 - 0.5), r.center.value()[1] + r.edge * (b / 200.0 - 0.5), 0.0};
      least = std::min(least, point_margins(*mech, p, criteria).psi[2]);
    }
  }
  CHECK(r.psi_range[2].inf() <= least);
  CHECK(r.psi_range[2].inf() > least - 2e-3);
}

TEST_CASE("largest square of the UraneSX, lambda = 0, to 1e-3", "[largest_cube]") {
  const auto mech = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
  const Criteria criteria = psi_between("0.5", "2");
  const LargestCubeResult r = largest_cube(*mech, criteria, {.accuracy = 1e-3, .threads = 1});
  REQUIRE(mech->dimension() == 2);
  check_solution(*mech, criteria, r, 1e-3);
  CHECK(r.center.value()[2] == 0.0);
  // The geometry is symmetric in y, and so is the optimum found.
  CHECK(std::fabs(r.center.value()[1]) < 1e-3);
}

TEST_CASE("tight accuracy 1e-5 for the Orthoglide", "[largest_cube]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Criteria criteria = psi_between("0.5", "2");
  const LargestCubeResult r = largest_cube(*mech, criteria, {.accuracy = 1e-5, .threads = 2});
  CHECK(r.termination == Termination::Converged);
  CHECK(r.edge_upper - r.edge <= 1e-5);
  CHECK(certify_inside(*mech, cube_box(r.center.value(), 0.5 * r.edge, 3), criteria).verdict ==
        Verdict::Inside);
  // The paper's edge 0.644 exceeds the proven upper bound.
  CHECK(r.edge_upper < 0.644);
}

TEST_CASE("results do not depend on the thread count", "[largest_cube]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Criteria criteria = psi_between("0.5", "2");
  const LargestCubeResult a = largest_cube(*mech, criteria, {.accuracy = 1e-4, .threads = 1});
  const LargestCubeResult b = largest_cube(*mech, criteria, {.accuracy = 1e-4, .threads = 2});
  CHECK(a.edge == b.edge);
  CHECK(a.edge_upper == b.edge_upper);
  CHECK(a.center == b.center);
  CHECK(a.stats.boxes == b.stats.boxes);
  CHECK(a.stats.witnesses == b.stats.witnesses);
  CHECK(b.stats.threads == 2);
}

TEST_CASE("a region without dextrous points ends Empty", "[largest_cube]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  SECTION("far outside the cylinders") {
    const Box far{Interval(5.0, 6.0), Interval(5.0, 6.0), Interval(-0.5, 0.5)};
    const LargestCubeResult r =
        largest_cube(*mech, psi_between("0.5", "2"), {.accuracy = 1e-3, .region = far});
    CHECK(r.termination == Termination::Empty);
    CHECK(r.edge == 0.0);
    CHECK(!r.center);
  }
  SECTION("a narrow criterion away from the isotropic point") {
    const Box away{Interval(0.3, 0.4), Interval(0.3, 0.4), Interval(0.3, 0.4)};
    const LargestCubeResult r =
        largest_cube(*mech, psi_between("0.99", "1.01"), {.accuracy = 1e-3, .region = away});
    CHECK(r.termination == Termination::Empty);
  }
}

TEST_CASE("a narrow criterion gives a small cube about the isotropic point", "[largest_cube]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Criteria criteria = psi_between("0.9", "1.1");
  const LargestCubeResult r = largest_cube(*mech, criteria, {.accuracy = 1e-3});
  check_solution(*mech, criteria, r, 1e-3);
  CHECK(r.edge < 0.3);
}

TEST_CASE("a thin region fixes the centre (the paper's first step)", "[largest_cube]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Criteria criteria = psi_between("0.5", "2");
  const Box origin = thin_box({0.0, 0.0, 0.0});
  const LargestCubeResult r =
      largest_cube(*mech, criteria, {.accuracy = 1e-4, .region = origin});
  CHECK(r.termination == Termination::Converged);
  CHECK(r.center == Point{0.0, 0.0, 0.0});
  CHECK(r.edge_upper - r.edge <= 1e-4);
  // Off-centre cubes are larger.
  CHECK(r.edge_upper < 0.64);
}

TEST_CASE("limits return valid bounds", "[largest_cube]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Criteria criteria = psi_between("0.5", "2");
  const LargestCubeResult full = largest_cube(*mech, criteria, {.accuracy = 1e-5});
  SECTION("time limit") {
    const LargestCubeResult r =
        largest_cube(*mech, criteria, {.accuracy = 1e-7, .time_limit = 0.05});
    CHECK(r.termination == Termination::TimeLimit);
    CHECK(r.edge <= full.edge_upper);
    CHECK(r.edge_upper >= full.edge);
    CHECK(r.edge <= r.edge_upper);
  }
  SECTION("box limit") {
    const LargestCubeResult r =
        largest_cube(*mech, criteria, {.accuracy = 1e-4, .max_boxes = 50});
    CHECK(r.termination == Termination::BoxLimit);
    CHECK(r.stats.boxes <= 50 + 16);
    CHECK(r.edge <= full.edge_upper);
    CHECK(r.edge_upper >= full.edge);
  }
}

TEST_CASE("progress is reported and ends with the final bounds", "[largest_cube]") {
  const auto mech = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
  std::vector<CubeProgress> seen;
  const LargestCubeResult r =
      largest_cube(*mech, psi_between("0.5", "2"),
                   {.accuracy = 1e-4, .progress = [&](const CubeProgress& p) { seen.push_back(p); }});
  REQUIRE(!seen.empty());
  CHECK(seen.back().edge == r.edge);
  CHECK(seen.back().edge_upper == r.edge_upper);
  CHECK(seen.back().open_boxes == 0);
}

TEST_CASE("the Ipopt local solver gives the same certified answer", "[largest_cube][ipopt]") {
  const auto mech = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
  const Criteria criteria = psi_between("0.5", "2");
  const LargestCubeResult a =
      largest_cube(*mech, criteria, {.accuracy = 1e-3, .local = LocalSolver::Nlopt});
  const LargestCubeResult b =
      largest_cube(*mech, criteria, {.accuracy = 1e-3, .local = LocalSolver::Ipopt});
  CHECK(b.termination == Termination::Converged);
  CHECK(b.edge <= a.edge_upper);
  CHECK(a.edge <= b.edge_upper);
  CHECK(b.edge_upper - b.edge <= 1e-3);
}

TEST_CASE("UraneSX sweep rows of Table 1 to 1e-4", "[largest_cube][.slow]") {
  const char* big_r[] = {"7/13", "153/260", "83/130", "179/260", "48/65"};  // 7/13 + lambda
  const double paper[] = {0.510, 0.470, 0.420, 0.370, 0.320};
  const Criteria criteria = psi_between("0.5", "2");
  for (int row = 0; row < 5; ++row) {
    const auto mech = make_mechanism(uranesx_spec("1", big_r[row], "3/26"));
    const LargestCubeResult r = largest_cube(*mech, criteria, {.accuracy = 1e-4});
    INFO("row " << row);
    check_solution(*mech, criteria, r, 1e-4);
    // The certified squares are larger than the paper's.
    CHECK(r.edge > paper[row]);
  }
}

TEST_CASE("recording the evidence leaves the result bit-identical", "[largest_cube][certificate]") {
  struct Case {
    PkmSpec spec;
    Criteria criteria;
    double accuracy;
  };
  const std::vector<Case> cases{{orthoglide_spec("1"), psi_between("0.5", "2"), 1e-3},
                                {orthoglide_spec("1"), psi_between("0.6", "2"), 1e-3},
                                {uranesx_spec("1", "7/13", "3/26"), psi_between("0.5", "2"), 1e-3}};
  for (const Case& c : cases) {
    const auto mech = make_mechanism(c.spec);
    const LargestCubeResult off = largest_cube(*mech, c.criteria, {.accuracy = c.accuracy, .threads = 2});
    const LargestCubeResult on =
        largest_cube(*mech, c.criteria, {.accuracy = c.accuracy, .threads = 2, .record_evidence = true});
    CHECK_FALSE(off.evidence.has_value());
    REQUIRE(on.evidence.has_value());
    CHECK(on.center == off.center);
    CHECK(on.edge == off.edge);
    CHECK(on.edge_upper == off.edge_upper);
    CHECK(on.termination == off.termination);
    for (int i = 0; i < 3; ++i) {
      CHECK(on.psi_range[i].inf() == off.psi_range[i].inf());
      CHECK(on.psi_range[i].sup() == off.psi_range[i].sup());
      CHECK(on.joint_ranges[i].inf() == off.joint_ranges[i].inf());
      CHECK(on.joint_ranges[i].sup() == off.joint_ranges[i].sup());
      CHECK(on.strokes[i] == off.strokes[i]);
    }
    CHECK(on.stats.boxes == off.stats.boxes);
    CHECK(on.stats.verifications == off.stats.verifications);
    CHECK(on.stats.witnesses == off.stats.witnesses);
    CHECK(on.stats.proposals_accepted == off.stats.proposals_accepted);
    // The evidence: every leaf's bound is at most edge_upper / 2 and has a
    // proof; the certified cube's pieces are each Inside.
    const LargestCubeEvidence& ev = *on.evidence;
    CHECK(ev.cube_leaves.size() > 0);
    CHECK(ev.leaves.size() > 0);
    for (const CenterLeaf& leaf : ev.leaves) {
      REQUIRE(leaf.proof < ev.proofs.size());
      CHECK(ev.proofs[leaf.proof].kind != BoundProof::None);
      CHECK(leaf.bound <= on.edge_upper / 2);
    }
    for (std::size_t i = 0; i < ev.cube_leaves.size(); i += 97) {
      CHECK(verify(*mech, ev.cube_leaves[i], c.criteria) == Verdict::Inside);
    }
  }
}
