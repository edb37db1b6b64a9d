#include "dexcube/models/exact_check.hpp"

#include <mpfr.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "dexcube/box.hpp"
#include "dexcube/models/linear_pkm.hpp"

using namespace dexcube;

namespace {

Box make_box(const Point& lo, const Point& hi) {
  return {Interval(lo[0], hi[0]), Interval(lo[1], hi[1]), Interval(lo[2], hi[2])};
}

// The reference: min over corners and cylinders of L^2 - dist^2 in MPFR at
// 256 bits, for the Orthoglide (centres 0, cylinder i along axis i) and the
// UraneSX (centres (R - r)(cos, sin) of 0, 120, 240 degrees, all along z),
// written from the geometry rather than from PkmSpec::exact.
class Reference {
 public:
  static constexpr mpfr_prec_t kBits = 256;

  Reference() {
    for (mpfr_t* v : {&t_, &s_, &min_, &f_, &sqrt3_}) mpfr_init2(*v, kBits);
  }
  ~Reference() {
    for (mpfr_t* v : {&t_, &s_, &min_, &f_, &sqrt3_}) mpfr_clear(*v);
  }
  Reference(const Reference&) = delete;
  Reference& operator=(const Reference&) = delete;

  double orthoglide(double length, const Box& b) {
    mpfr_set_inf(min_, +1);
    for (int mask = 0; mask < 8; ++mask) {
      const Point p = corner(b, mask, 3);
      for (int axis = 0; axis < 3; ++axis) {
        mpfr_set_d(s_, length, MPFR_RNDN);
        mpfr_sqr(s_, s_, MPFR_RNDN);
        for (int k = 0; k < 3; ++k) {
          if (k == axis) continue;
          mpfr_set_d(t_, p[k], MPFR_RNDN);
          mpfr_sqr(t_, t_, MPFR_RNDN);
          mpfr_sub(s_, s_, t_, MPFR_RNDN);
        }
        mpfr_min(min_, min_, s_, MPFR_RNDN);
      }
    }
    return mpfr_get_d(min_, MPFR_RNDN);
  }

  // L = 1, R - r = 7/13 - 3/26 = 11/26.
  double uranesx(const Box& b) {
    mpfr_set_ui(f_, 11, MPFR_RNDN);
    mpfr_div_ui(f_, f_, 26, MPFR_RNDN);
    mpfr_sqrt_ui(sqrt3_, 3, MPFR_RNDN);
    mpfr_set_inf(min_, +1);
    for (int mask = 0; mask < 4; ++mask) {
      const Point p = corner(b, mask, 2);
      for (int i = 0; i < 3; ++i) {
        mpfr_set_ui(s_, 1, MPFR_RNDN);
        // x - centre_x: centre_x = f, -f/2, -f/2
        mpfr_set_d(t_, p[0], MPFR_RNDN);
        if (i == 0) {
          mpfr_sub(t_, t_, f_, MPFR_RNDN);
        } else {
          mpfr_mul_2si(t_, t_, 1, MPFR_RNDN);
          mpfr_add(t_, t_, f_, MPFR_RNDN);
          mpfr_mul_2si(t_, t_, -1, MPFR_RNDN);
        }
        mpfr_sqr(t_, t_, MPFR_RNDN);
        mpfr_sub(s_, s_, t_, MPFR_RNDN);
        // y - centre_y: centre_y = 0, f sqrt3 / 2, -f sqrt3 / 2
        mpfr_mul(t_, f_, sqrt3_, MPFR_RNDN);
        mpfr_mul_2si(t_, t_, -1, MPFR_RNDN);
        if (i == 0) mpfr_set_ui(t_, 0, MPFR_RNDN);
        if (i == 2) mpfr_neg(t_, t_, MPFR_RNDN);
        mpfr_d_sub(t_, p[1], t_, MPFR_RNDN);
        mpfr_sqr(t_, t_, MPFR_RNDN);
        mpfr_sub(s_, s_, t_, MPFR_RNDN);
        mpfr_min(min_, min_, s_, MPFR_RNDN);
      }
    }
    return mpfr_get_d(min_, MPFR_RNDN);
  }

 private:
  static Point corner(const Box& b, int mask, int dim) {
    Point p{b[0].inf(), b[1].inf(), b[2].inf()};
    for (int k = 0; k < dim; ++k) p[k] = (mask >> k) & 1 ? b[k].sup() : b[k].inf();
    return p;
  }

  mpfr_t t_, s_, min_, f_, sqrt3_;
};

// Sign of (52 x + 11)^2 - 2341, exactly (at 256 bits every step is exact):
// the point (x, 0) lies in the UraneSX cylinders 1 and 2 (centres
// (-d/2, +-d sqrt3 / 2), d = 11/26, L = 1) iff (x + d/2)^2 + 3 d^2 / 4 <= 1,
// that is iff this is <= 0 (for 52 x + 11 > 0).
int vertex_side(double x) {
  mpfr_t t;
  mpfr_init2(t, 256);
  mpfr_set_d(t, x, MPFR_RNDN);
  mpfr_mul_ui(t, t, 52, MPFR_RNDN);
  mpfr_add_ui(t, t, 11, MPFR_RNDN);
  mpfr_sqr(t, t, MPFR_RNDN);
  mpfr_sub_ui(t, t, 2341, MPFR_RNDN);
  const int s = mpfr_sgn(t);
  mpfr_clear(t);
  return s;
}

}  // namespace

TEST_CASE("Orthoglide cube of the paper lies in the cylinders", "[exact]") {
  const PkmSpec spec = orthoglide_spec("1");
  const Box cube = cube_box({0.086, 0.086, 0.086}, 0.644 / 2, 3);
  const ExactCheckResult r = exact_box_in_cylinders(spec, cube, 3);
  CHECK(r.inside);
  CHECK(r.failing_cylinder == -1);
  CHECK(r.corners_checked == 8);
  // Worst corner (0.408, 0.408, .): 1 - 2 * 0.408^2.
  CHECK(r.min_clearance == Approx(1.0 - 2 * 0.408 * 0.408).epsilon(1e-9));
  Reference ref;
  CHECK(r.min_clearance == Approx(ref.orthoglide(1.0, cube)).epsilon(1e-14));
}

TEST_CASE("Orthoglide box [-0.8, 0.8]^3 leaves the cylinders", "[exact]") {
  const PkmSpec spec = orthoglide_spec("1");
  const Box b = make_box({-0.8, -0.8, -0.8}, {0.8, 0.8, 0.8});
  const ExactCheckResult r = exact_box_in_cylinders(spec, b, 3);
  CHECK_FALSE(r.inside);
  // Every corner fails every cylinder equally: the first corner and cylinder.
  CHECK(r.failing_cylinder == 0);
  CHECK(r.failing_corner == std::array<double, 3>{-0.8, -0.8, -0.8});
  CHECK(r.min_clearance == Approx(1.0 - 2 * 0.64).epsilon(1e-12));
  CHECK(r.corners_checked == 8);
}

TEST_CASE("A corner exactly on a cylinder is inside, one ulp further is outside", "[exact]") {
  // L = 1.25: 0.75^2 + 1^2 = 1.5625 = L^2 with every number dyadic.
  const PkmSpec spec = orthoglide_spec("1.25");
  const ExactCheckResult on = exact_box_in_cylinders(spec, make_box({0, 0, 0}, {0.75, 1.0, 0}), 3);
  CHECK(on.inside);
  CHECK(on.min_clearance == 0.0);

  const double x_out = std::nextafter(0.75, 1.0);
  const ExactCheckResult out = exact_box_in_cylinders(spec, make_box({0, 0, 0}, {x_out, 1.0, 0}), 3);
  CHECK_FALSE(out.inside);
  CHECK(out.failing_cylinder == 2);  // x^2 + y^2 about the z axis
  CHECK(out.failing_corner == std::array<double, 3>{x_out, 1.0, 0.0});
  CHECK(out.min_clearance < 0.0);

  const double y_out = std::nextafter(1.0, 2.0);
  CHECK_FALSE(exact_box_in_cylinders(spec, make_box({0, 0, 0}, {0.75, y_out, 0}), 3).inside);
  const double y_in = std::nextafter(1.0, 0.0);
  CHECK(exact_box_in_cylinders(spec, make_box({0, 0, 0}, {0.75, y_in, 0}), 3).inside);
}

TEST_CASE("The exact predicate decides where double arithmetic cannot", "[exact]") {
  // Corner (0, 1.25, 2^-30) against the cylinder y^2 + z^2 <= 1.25^2: the
  // excess 2^-60 is lost when 1.5625 + 2^-60 is rounded to a double.
  const PkmSpec spec = orthoglide_spec("1.25");
  const double y = 1.25, z = 0x1p-30;
  const volatile double yy = y * y, zz = z * z;
  const double double_clearance = 1.5625 - (yy + zz);
  REQUIRE(double_clearance == 0.0);  // double arithmetic says: on the boundary

  const ExactCheckResult r = exact_box_in_cylinders(spec, make_box({0, 0, 0}, {0, y, z}), 3);
  CHECK_FALSE(r.inside);
  CHECK(r.failing_cylinder == 0);
  CHECK(r.failing_corner == std::array<double, 3>{0.0, y, z});
  CHECK(r.min_clearance == -0x1p-60);  // exact, a power of two
}

TEST_CASE("Literals are read exactly", "[exact]") {
  // The double 0.1 exceeds the decimal 0.1, and equals this rational and
  // this decimal expansion: only an exact reading tells them apart.
  const Box b = make_box({0, 0, 0}, {0.1, 0, 0});
  CHECK_FALSE(exact_box_in_cylinders(orthoglide_spec("0.1"), b, 3).inside);
  CHECK_FALSE(exact_box_in_cylinders(orthoglide_spec("1e-1"), b, 3).inside);
  const ExactCheckResult q =
      exact_box_in_cylinders(orthoglide_spec("3602879701896397/36028797018963968"), b, 3);
  CHECK(q.inside);
  CHECK(q.min_clearance == 0.0);
  CHECK(exact_box_in_cylinders(orthoglide_spec("0.1000000000000000055511151231257827021181583404541015625"),
                               b, 3)
            .inside);
  CHECK_FALSE(exact_box_in_cylinders(
                  orthoglide_spec("0.1000000000000000055511151231257827021181583404541015624"), b, 3)
                  .inside);
  // Other spellings of 1/2 against the corner (0.5, 0, 0).
  const Box h = make_box({0, 0, 0}, {0.5, 0, 0});
  for (const char* half : {"0.5", "5e-1", "+.5", "50E-2", "1/2", " 2.5 / 5 ", "0.05e1"}) {
    INFO(half);
    const ExactCheckResult r = exact_box_in_cylinders(orthoglide_spec(half), h, 3);
    CHECK(r.inside);
    CHECK(r.min_clearance == 0.0);
  }
}

TEST_CASE("Malformed literals and unusable input are rejected", "[exact]") {
  const Box b = make_box({0, 0, 0}, {0.1, 0.1, 0.1});
  // Set after the spec is built, so that only the exact check reads them.
  for (const char* bad : {"", "abc", "0.08.6", "1e", "1e+", "1/0", "0/0.0", "1/2/3", "--1", ".", "0x10",
                          "1 2", "1e999999", "0", "-1", "-0.5e0"}) {
    INFO(bad);
    PkmSpec spec = orthoglide_spec("1");
    spec.exact[2].length = bad;
    CHECK_THROWS_AS(exact_box_in_cylinders(spec, b, 3), std::invalid_argument);
  }
  PkmSpec spec = orthoglide_spec("1");
  CHECK_NOTHROW(exact_box_in_cylinders(spec, b, 3));
  spec.exact[1].rational[2] = "1/";
  CHECK_THROWS_AS(exact_box_in_cylinders(spec, b, 3), std::invalid_argument);
  spec = orthoglide_spec("1");
  spec.exact[0].factor = {{+2, "1"}};
  CHECK_THROWS_AS(exact_box_in_cylinders(spec, b, 3), std::invalid_argument);
  spec = orthoglide_spec("1");
  spec.has_exact = false;
  CHECK_THROWS_AS(exact_box_in_cylinders(spec, b, 3), std::invalid_argument);
  // The Orthoglide's cylinders depend on z: not a planar check.
  CHECK_THROWS_AS(exact_box_in_cylinders(orthoglide_spec("1"), b, 2), std::invalid_argument);
  CHECK_THROWS_AS(exact_box_in_cylinders(orthoglide_spec("1"), b, 4), std::invalid_argument);
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(exact_box_in_cylinders(orthoglide_spec("1"), make_box({0, 0, 0}, {inf, 0, 0}), 3),
                  std::invalid_argument);
  Box empty = b;
  empty[1] = Interval::empty();
  CHECK_THROWS_AS(exact_box_in_cylinders(orthoglide_spec("1"), empty, 3), std::invalid_argument);
}

TEST_CASE("UraneSX square of the paper lies in the cylinders", "[exact]") {
  const PkmSpec spec = uranesx_spec("1", "7/13", "3/26");
  const Box square = cube_box({-0.0178, -0.0045, 0.0}, 0.510 / 2, 2);
  const ExactCheckResult r = exact_box_in_cylinders(spec, square, 2);
  CHECK(r.inside);
  CHECK(r.corners_checked == 4);
  Reference ref;
  CHECK(r.min_clearance == Approx(ref.uranesx(square)).epsilon(1e-14));
  CHECK(r.min_clearance > 0.3);
  // z does not enter a planar check.
  Box lifted = square;
  lifted[2] = Interval(5.0, 7.0);
  const ExactCheckResult l = exact_box_in_cylinders(spec, lifted, 2);
  CHECK(l.inside);
  CHECK(l.min_clearance == r.min_clearance);
}

TEST_CASE("UraneSX: a square reaching the meeting point of two cylinders is outside", "[exact]") {
  // Cylinders 1 and 2 meet on the x axis at x_v = (sqrt(2341) - 11) / 52, a
  // vertex of the workspace: x_lo < x_v < x_hi are neighbouring doubles.
  const PkmSpec spec = uranesx_spec("1", "7/13", "3/26");
  double x_lo = (std::sqrt(2341.0L) - 11.0L) / 52.0L;
  while (vertex_side(x_lo) > 0) x_lo = std::nextafter(x_lo, 0.0);
  while (vertex_side(std::nextafter(x_lo, 1.0)) < 0) x_lo = std::nextafter(x_lo, 1.0);
  const double x_hi = std::nextafter(x_lo, 1.0);
  REQUIRE(vertex_side(x_lo) < 0);
  REQUIRE(vertex_side(x_hi) > 0);

  // A square with the vertex in the middle of its right edge.
  const ExactCheckResult sq =
      exact_box_in_cylinders(spec, make_box({x_hi - 0.2, -0.1, 0}, {x_hi, 0.1, 0}), 2);
  CHECK_FALSE(sq.inside);
  CHECK((sq.failing_cylinder == 1 || sq.failing_cylinder == 2));
  CHECK(sq.failing_corner[0] == x_hi);

  // Its right edge shrunk to the segment on the x axis: in, or out, by one
  // ulp at a clearance of about 1e-16 against centres in Q(sqrt 3).
  const ExactCheckResult in = exact_box_in_cylinders(spec, make_box({x_lo - 0.2, 0, 0}, {x_lo, 0, 0}), 2);
  CHECK(in.inside);
  CHECK(in.min_clearance > 0.0);
  CHECK(in.min_clearance < 1e-14);
  const ExactCheckResult out = exact_box_in_cylinders(spec, make_box({x_lo - 0.2, 0, 0}, {x_hi, 0, 0}), 2);
  CHECK_FALSE(out.inside);
  CHECK((out.failing_cylinder == 1 || out.failing_cylinder == 2));
  CHECK(out.failing_corner == std::array<double, 3>{x_hi, 0.0, 0.0});
  CHECK(out.min_clearance < 0.0);
  CHECK(out.min_clearance > -1e-14);
}

TEST_CASE("Random boxes agree with a 256-bit MPFR computation away from the boundary", "[exact]") {
  std::mt19937_64 rng(20240613);
  std::uniform_real_distribution<double> center(-0.8, 0.8), half(0.0, 0.5);
  Reference ref;
  const PkmSpec ortho = orthoglide_spec("1");
  const PkmSpec urane = uranesx_spec("1", "7/13", "3/26");
  int inside = 0, outside = 0;
  for (int n = 0; n < 2000; ++n) {
    const bool planar = n % 2 == 1;
    const int dim = planar ? 2 : 3;
    const Box b = cube_box({center(rng), center(rng), planar ? 0.0 : center(rng)}, half(rng), dim);
    const ExactCheckResult r = exact_box_in_cylinders(planar ? urane : ortho, b, dim);
    const double expected = planar ? ref.uranesx(b) : ref.orthoglide(1.0, b);
    INFO("box " << n << ": " << b[0] << " x " << b[1] << " x " << b[2]);
    REQUIRE(r.min_clearance == Approx(expected).epsilon(1e-14).margin(1e-300));
    if (std::fabs(expected) > 1e-9) {
      REQUIRE(r.inside == (expected > 0.0));
      (r.inside ? inside : outside) += 1;
    }
    REQUIRE((r.inside == (r.failing_cylinder == -1)));
  }
  // Both verdicts were exercised.
  CHECK(inside > 100);
  CHECK(outside > 100);
}
