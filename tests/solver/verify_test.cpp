// Verdict soundness by sampling (STYLE.md kind 3): every point sampled in a
// box judged Inside is dextrous by a double-precision evaluation, every point
// in a box judged Outside is not; and the paving's volume bounds bracket a
// Monte Carlo estimate.
#include <catch2/catch.hpp>
#include <random>

#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/pave.hpp"
#include "dexcube/verify.hpp"

using namespace dexcube;

namespace {

const Criteria kPaper{Interval::enclose("0.5"), Interval::enclose("2")};

// Samples: the corners, the centre and random points of the box.
std::vector<Point> samples(const Box& b, int dim, std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Point> out;
  for (int c = 0; c < (1 << dim); ++c) {
    Point p = mid(b);
    for (int k = 0; k < dim; ++k) p[k] = (c >> k & 1) ? b[k].sup() : b[k].inf();
    out.push_back(p);
  }
  out.push_back(mid(b));
  for (int s = 0; s < n; ++s) {
    Point p = mid(b);
    for (int k = 0; k < dim; ++k) p[k] = b[k].inf() + (b[k].sup() - b[k].inf()) * unit(rng);
    out.push_back(p);
  }
  return out;
}

struct Tally {
  int inside = 0, outside = 0, unknown = 0;
};

// Random boxes of widths from 1e-3 to 0.5 over the region; margins within
// 1e-9 of zero are not held against a verdict (double rounding).
// How a box is verified: from scratch (interval AD), with gradients
// inherited from an enclosing box, or refreshed in ball arithmetic (an
// enclosing box showed it inside the cylinders; narrow boxes only).
enum class Path { Scratch, Inherited, BallRefresh };

Tally check_verdicts(const Mechanism& mech, const Criteria& crit, std::uint64_t seed, int boxes,
                     Path path) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int dim = mech.dimension();
  const Box region = mech.workspace_bounds();
  const BoxVerifier verifier(mech, crit);
  Tally t;
  for (int n = 0; n < boxes; ++n) {
    Box b = region;
    const double w = std::pow(10.0, -3.0 + 2.7 * unit(rng));
    for (int k = 0; k < dim; ++k) {
      const double lo = region[k].inf() + (width(region[k]) - w) * unit(rng);
      b[k] = Interval(lo, lo + w);
    }
    Verdict v;
    if (path != Path::Scratch) {
      // knowledge from an enclosing box, as the paver passes it down
      Box parent = b;
      for (int k = 0; k < dim; ++k) parent[k] = Interval(b[k].inf() - w * unit(rng), b[k].sup() + w * unit(rng));
      BoxKnowledge known;
      (void)verifier(parent, known, 0);
      known.age = 1;
      if (path == Path::BallRefresh) {
        if (!known.in_cylinders || max_width(b, dim) > 0.125) continue;
        known.has_gradient = false;  // a full verification, in balls
        v = verifier(b, known);
        REQUIRE(known.work.gradients);
      } else {
        v = verifier(b, known, 1 << 20);
      }
    } else {
      v = verify(mech, b, crit);
    }
    if (v == Verdict::Unknown) {
      ++t.unknown;
      continue;
    }
    for (const Point& p : samples(b, dim, rng, 40)) {
      const double m = point_margins(mech, p, crit).margin();
      if (v == Verdict::Inside) {
        REQUIRE(m >= -1e-9);
      } else {
        REQUIRE(m <= 1e-9);
      }
    }
    (v == Verdict::Inside ? t.inside : t.outside)++;
  }
  return t;
}

double monte_carlo_measure(const Mechanism& mech, const Criteria& crit, const Box& region, int n,
                           double& sigma) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int dim = mech.dimension();
  int hits = 0;
  for (int s = 0; s < n; ++s) {
    Point p = mid(region);
    for (int k = 0; k < dim; ++k) p[k] = region[k].inf() + width(region[k]) * unit(rng);
    if (point_margins(mech, p, crit).margin() >= 0) ++hits;
  }
  const double f = double(hits) / n, v = measure(region, dim);
  sigma = v * std::sqrt(f * (1 - f) / n);
  return v * f;
}

}  // namespace

TEST_CASE("Inside and Outside verdicts hold at sampled points", "[verify]") {
  const auto ortho = make_mechanism(orthoglide_spec("1"));
  const auto urane = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
  const Criteria tight{Interval::enclose("0.7"), Interval::enclose("1.4")};
  for (Path path : {Path::Scratch, Path::Inherited, Path::BallRefresh}) {
    const int n = path == Path::BallRefresh ? 12000 : 3000;  // most boxes do not qualify
    const Tally a = check_verdicts(*ortho, kPaper, 1, n, path);
    const Tally b = check_verdicts(*urane, kPaper, 2, n, path);
    const Tally c = check_verdicts(*ortho, tight, 3, n, path);
    INFO("path " << static_cast<int>(path) << ": " << a.inside << "/" << a.outside << " " << b.inside << "/"
                 << b.outside << " " << c.inside << "/" << c.outside);
    // the test means something only if verdicts of both kinds were issued
    CHECK(a.inside > 100);
    CHECK(a.outside > 100);
    CHECK(b.inside > 100);
    CHECK(b.outside > 100);
    CHECK(c.inside > 50);
    CHECK(c.outside > 100);
  }
}

// The forecast only skips work: with it, a verdict is the one without it or
// Unknown, never the opposite decision, and it does skip work.
TEST_CASE("the forecast turns decisions into Unknown at most", "[verify]") {
  const auto ortho = make_mechanism(orthoglide_spec("1"));
  BoxVerifier with(*ortho, kPaper), without(*ortho, kPaper);
  without.set_forecasting(false);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int decided_both = 0, skipped = 0;
  for (int n = 0; n < 20000; ++n) {
    const double w = std::pow(10.0, -3.0 + 2.0 * unit(rng));
    Box parent{Interval(0.0), Interval(0.0), Interval(0.0)};
    for (int k = 0; k < 3; ++k) {
      const double lo = -0.9 + (1.8 - 2 * w) * unit(rng);
      parent[k] = Interval(lo, lo + 2 * w);
    }
    BoxKnowledge k0;
    (void)without(parent, k0, 0);
    if (!k0.has_gradient) continue;
    const Box child = bisect(bisect(parent, n % 3)[n & 1], (n + 1) % 3)[0];
    const int age = n % 4;
    const bool final = n % 5 == 0;
    BoxKnowledge a = k0, b = k0;
    a.age = b.age = age;
    const Verdict va = with(child, a, 3, final);
    const Verdict vb = without(child, b, 3, final);
    if (va != Verdict::Unknown) {
      REQUIRE(va == vb);
      ++decided_both;
    }
    if (vb != Verdict::Unknown && va == Verdict::Unknown) ++skipped;
    if (!a.work.center && !a.work.gradients) CHECK(va == Verdict::Unknown);
  }
  CHECK(decided_both > 2000);
  INFO("decisions lost to the forecast: " << skipped);
  CHECK(skipped < decided_both / 50);
}

TEST_CASE("the paper's Orthoglide cube: 0.640 proven inside, 0.644 refuted", "[verify]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Point c{0.086, 0.086, 0.086};
  const CertifyResult ok = certify_inside(*mech, cube_box(c, 0.32, 3), kPaper);
  CHECK(ok.verdict == Verdict::Inside);
  const CertifyResult too_big = certify_inside(*mech, cube_box(c, 0.322, 3), kPaper);
  REQUIRE(too_big.verdict == Verdict::Outside);
  // The refutation is real: a point of that cube violates the criterion.
  // The paper's cube's corner region towards (-,-,-) is where psi_max breaks.
  double worst = 1.0;
  const int n = 40;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      for (int face = 0; face < 6; ++face) {
        Point p;
        const int k = face / 2;
        p[k] = c[k] + (face % 2 ? 0.322 : -0.322);
        p[(k + 1) % 3] = c[(k + 1) % 3] - 0.322 + 0.644 * i / n;
        p[(k + 2) % 3] = c[(k + 2) % 3] - 0.322 + 0.644 * j / n;
        worst = std::min(worst, point_margins(*mech, p, kPaper).margin());
      }
    }
  }
  CHECK(worst < 0.0);
}

TEST_CASE("a box far outside the cylinders is Outside, a tiny box at the origin Inside", "[verify]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  CHECK(verify(*mech, {Interval(0.9, 1.0), Interval(0.9, 1.0), Interval(-0.1, 0.1)}, kPaper) ==
        Verdict::Outside);
  CHECK(verify(*mech, {Interval(-0.01, 0.01), Interval(-0.01, 0.01), Interval(-0.01, 0.01)}, kPaper) ==
        Verdict::Inside);
}

TEST_CASE("paving brackets the Monte Carlo volume and is thread-independent", "[pave]") {
  const auto ortho = make_mechanism(orthoglide_spec("1"));
  PaveOptions opt;
  opt.accuracy = 0.05;
  opt.region = {Interval(-1, 1), Interval(-1, 1), Interval(-1, 1)};
  opt.threads = 1;
  const PaveResult one = pave(*ortho, kPaper, opt);
  opt.threads = 2;
  const PaveResult two = pave(*ortho, kPaper, opt);
  REQUIRE(one.inner.size() == two.inner.size());
  REQUIRE(one.boundary.size() == two.boundary.size());
  REQUIRE(one.outer.size() == two.outer.size());
  for (std::size_t i = 0; i < one.boundary.size(); ++i) {
    REQUIRE(is_equal(one.boundary[i][0], two.boundary[i][0]));
    REQUIRE(is_equal(one.boundary[i][1], two.boundary[i][1]));
    REQUIRE(is_equal(one.boundary[i][2], two.boundary[i][2]));
  }
  double sigma = 0;
  const double mc = monte_carlo_measure(*ortho, kPaper, opt.region, 200000, sigma);
  CHECK(one.inner_volume.sup() <= mc + 4 * sigma);
  CHECK(mc - 4 * sigma <= (one.inner_volume + one.boundary_volume).sup());
  for (const Box& b : one.boundary) CHECK(max_width(b, 3) <= opt.accuracy);
  CHECK(one.termination == Termination::Converged);
  // The cheaper settings bracket it too, with a larger boundary.
  opt.peel = 0;
  opt.refresh_final = false;
  const PaveResult fast = pave(*ortho, kPaper, opt);
  CHECK(fast.inner_volume.sup() <= mc + 4 * sigma);
  CHECK(mc - 4 * sigma <= (fast.inner_volume + fast.boundary_volume).sup());
  CHECK(fast.boundary_volume.inf() > one.boundary_volume.sup());
  // Without the forecast: about the same boxes for more rigorous work.
  opt.peel = 2;
  opt.refresh_final = true;
  opt.forecast = false;
  const PaveResult plain = pave(*ortho, kPaper, opt);
  CHECK(plain.inner_volume.sup() <= mc + 4 * sigma);
  CHECK(mc - 4 * sigma <= (plain.inner_volume + plain.boundary_volume).sup());
  CHECK(plain.center_evaluations > one.center_evaluations + one.center_evaluations / 2);
  CHECK(std::fabs(mid(plain.boundary_volume) - mid(one.boundary_volume)) < 0.1 * mid(plain.boundary_volume));
}

TEST_CASE("planar paving of the UraneSX brackets its dextrous area", "[pave]") {
  const auto urane = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
  PaveOptions opt;
  opt.accuracy = 0.01;
  opt.region = urane->workspace_bounds();
  const PaveResult r = pave(*urane, kPaper, opt);
  CHECK(r.dimension == 2);
  double sigma = 0;
  const double mc = monte_carlo_measure(*urane, kPaper, opt.region, 200000, sigma);
  CHECK(r.inner_volume.sup() <= mc + 4 * sigma);
  CHECK(mc - 4 * sigma <= (r.inner_volume + r.boundary_volume).sup());
  CHECK(r.inner.size() > 100);
}

TEST_CASE("a time limit still returns a sound paving", "[pave]") {
  const auto ortho = make_mechanism(orthoglide_spec("1"));
  PaveOptions opt;
  opt.accuracy = 0.001;
  opt.region = {Interval(-1, 1), Interval(-1, 1), Interval(-1, 1)};
  opt.max_boxes = 20000;
  const PaveResult r = pave(*ortho, kPaper, opt);
  CHECK(r.termination == Termination::BoxLimit);
  double sigma = 0;
  const double mc = monte_carlo_measure(*ortho, kPaper, opt.region, 100000, sigma);
  CHECK(r.inner_volume.sup() <= mc + 4 * sigma);
  CHECK(mc - 4 * sigma <= (r.inner_volume + r.boundary_volume + r.unfinished_volume).sup());
  // Boundary boxes keep their promise, no wider than epsilon; what the
  // limit left unpaved is reported apart (issue 10, item 5).
  double widest_boundary = 0.0;
  for (const Box& b : r.boundary) widest_boundary = std::max(widest_boundary, max_width(b, 3));
  CHECK(widest_boundary <= opt.accuracy);
  CHECK_FALSE(r.unfinished.empty());
  double widest_unfinished = 0.0;
  for (const Box& b : r.unfinished) widest_unfinished = std::max(widest_unfinished, max_width(b, 3));
  CHECK(widest_unfinished > opt.accuracy);
  // inner, boundary, outer and unfinished boxes tile the region.
  Interval total = r.inner_volume + r.boundary_volume + r.unfinished_volume;
  for (const Box& b : r.outer) total = total + measure_enclosure(b, 3);
  CHECK(contains(total, 8.0));
}

namespace {

void require_same_boxes(const std::vector<Box>& a, const std::vector<Box>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) REQUIRE(is_equal(a[i][k], b[i][k]));
  }
}

}  // namespace

// issue 14: a limit used to stop each thread wherever it was, so the boxes
// (and the inner volume) changed with the thread count.
TEST_CASE("a paving stopped by the box or memory limit does not depend on the thread count", "[pave]") {
  const auto ortho = make_mechanism(orthoglide_spec("1"));
  for (const bool by_memory : {false, true}) {
    INFO((by_memory ? "max_memory" : "max_boxes"));
    PaveOptions opt;
    opt.accuracy = 0.002;
    opt.region = {Interval(-1, 1), Interval(-1, 1), Interval(-1, 1)};
    if (by_memory) {
      opt.max_memory = 30000 * kPaveBytesPerBox;
    } else {
      opt.max_boxes = 60000;
    }
    opt.threads = 1;
    const PaveResult one = pave(*ortho, kPaper, opt);
    opt.threads = 2;
    const PaveResult two = pave(*ortho, kPaper, opt);
    CHECK(one.termination == (by_memory ? Termination::MemoryLimit : Termination::BoxLimit));
    CHECK(two.termination == one.termination);
    require_same_boxes(one.inner, two.inner);
    require_same_boxes(one.boundary, two.boundary);
    require_same_boxes(one.outer, two.outer);
    require_same_boxes(one.unfinished, two.unfinished);
    CHECK(is_equal(one.inner_volume, two.inner_volume));
    CHECK(one.verifications == two.verifications);
    // The limit holds for what is kept.
    if (by_memory) {
      CHECK((one.inner.size() + one.boundary.size() + one.outer.size()) * kPaveBytesPerBox <= opt.max_memory);
    } else {
      CHECK(one.verifications <= opt.max_boxes);
    }
    CHECK_FALSE(one.unfinished.empty());
    Interval total = one.inner_volume + one.boundary_volume + one.unfinished_volume;
    for (const Box& b : one.outer) total = total + measure_enclosure(b, 3);
    CHECK(contains(total, 8.0));
  }
}

TEST_CASE("Outside is proven where a determinant changes sign inside the box", "[verify]") {
  // Boxes where, by sampling, neither determinant is negative throughout,
  // one changes sign, and no diagonal entry of P_hi is negative throughout:
  // the sign, inertia and diagonal arguments cannot prove them Outside; only
  // a fixed direction v with v^T P v < 0 over the whole box can. Every
  // sample in them must still be non-dextrous.
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Criteria crit{Interval::enclose("0.8"), Interval::enclose("1.25")};
  const double hi = mid(crit.lambda_hi()), lo = mid(crit.lambda_lo());
  const auto lsq_i = mech->length_squared();
  const std::array<double, 3> lsq{mid(lsq_i[0]), mid(lsq_i[1]), mid(lsq_i[2])};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int only_by_direction = 0;
  for (int n = 0; n < 20000; ++n) {
    const double w = 0.02 + 0.1 * unit(rng);
    Box b;
    for (int k = 0; k < 3; ++k) {
      const double lo_k = -0.6 + 1.2 * unit(rng);
      b[k] = Interval(lo_k, lo_k + w);
    }
    if (verify(*mech, b, crit) != Verdict::Outside) continue;
    bool in_cylinders = true, neg_lo = false, pos_lo = false, neg_hi = false, pos_hi = false;
    std::array<bool, 3> diag_ok{false, false, false};
    for (const Point& p : samples(b, 3, rng, 60)) {
      REQUIRE(point_margins(*mech, p, crit).margin() <= 1e-9);
      const LegGram<double> g = mech->legs(p);
      for (double c : g.clearance) in_cylinders = in_cylinders && c > 1e-9;
      const double dl = det(lower_pencil(g, lsq, lo));
      const double dh = det(upper_pencil(g, lsq, hi));
      (dl < 0 ? neg_lo : pos_lo) = true;
      (dh < 0 ? neg_hi : pos_hi) = true;
      for (int i = 0; i < 3; ++i) diag_ok[i] = diag_ok[i] || hi * g.clearance[i] - lsq[i] >= 0;
    }
    if (in_cylinders && pos_lo && pos_hi && (neg_lo || neg_hi) && diag_ok[0] && diag_ok[1] && diag_ok[2]) {
      ++only_by_direction;
    }
  }
  CHECK(only_by_direction > 10);
}
