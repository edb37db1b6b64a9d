// The checker's double intervals (solver/check/src/interval.hpp) against
// MPFR: on thin operands every end must be the correctly rounded directed
// result at 53 bits (MPFR_RNDD, MPFR_RNDU), except where the error-free
// transformations may be inexact (magnitudes beyond [2^-900, 2^900]),
// where it must be a bound at most one double further out; and interval
// operands must enclose the exact result at sampled points.
#include <catch2/catch.hpp>
#include <mpfr.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "interval.hpp"

namespace {

using check::I;
namespace rounding = check::rounding;

// A random double: mostly moderate magnitudes, some integers and short
// binary fractions (exact cases), some extreme ones.
double random_double(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  switch (kind(rng)) {
    case 0: return std::ldexp(unit(rng), std::uniform_int_distribution<int>(-1074, 1023)(rng));
    case 1: return static_cast<double>(std::uniform_int_distribution<int>(-64, 64)(rng));
    case 2: return std::ldexp(static_cast<double>(std::uniform_int_distribution<int>(-1024, 1024)(rng)), -8);
    default: return std::ldexp(unit(rng), std::uniform_int_distribution<int>(-30, 30)(rng));
  }
}

using MpfrOp = std::function<void(mpfr_t, const mpfr_t, const mpfr_t, mpfr_rnd_t)>;

// MPFR's directed result at 53 bits (with subnormals emulated).
double mpfr_result(const MpfrOp& op, double a, double b, mpfr_rnd_t rnd) {
  mpfr_exp_t emin = mpfr_get_emin(), emax = mpfr_get_emax();
  mpfr_set_emin(-1073);
  mpfr_set_emax(1024);
  mpfr_t x, y, r;
  mpfr_inits2(53, x, y, r, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_d(x, a, MPFR_RNDN);
  mpfr_set_d(y, b, MPFR_RNDN);
  int t = 0;
  op(r, x, y, rnd);
  t = mpfr_check_range(r, 0, rnd);
  mpfr_subnormalize(r, t, rnd);
  const double out = mpfr_get_d(r, rnd);
  mpfr_clears(x, y, r, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_emin(emin);
  mpfr_set_emax(emax);
  return out;
}

// Where interval.hpp promises the correctly rounded ends: operands and
// ends 0 or within [2^-900, 2^900], and no end a zero the result only
// underflowed to.
bool tame_all(double a, double b, double down, double up) {
  const auto ok = [](double x) { return x == 0.0 || rounding::tame(x); };
  return ok(a) && ok(b) && ok(down) && ok(up) && (down == 0.0) == (up == 0.0);
}

void compare(const char* name, const I& got, const MpfrOp& op, double a, double b, std::size_t& exact,
             std::size_t& loose) {
  const double down = mpfr_result(op, a, b, MPFR_RNDD), up = mpfr_result(op, a, b, MPFR_RNDU);
  if (std::isnan(down)) return;
  INFO(name << "(" << a << ", " << b << ") = [" << got.inf_down() << ", " << got.sup_up() << "], MPFR [" << down
            << ", " << up << "]");
  if (tame_all(a, b, down, up)) {
    CHECK(got.inf_down() == down);
    CHECK(got.sup_up() == up);
    ++exact;
  } else {
    CHECK(got.inf_down() <= down);
    CHECK(got.inf_down() >= rounding::pred(down));
    CHECK(got.sup_up() >= up);
    CHECK(got.sup_up() <= rounding::succ(up));
    ++loose;
  }
}

}  // namespace

TEST_CASE("the checker's double intervals round like MPFR at 53 bits", "[check][interval]") {
  std::mt19937_64 rng(20251224);
  std::size_t exact = 0, loose = 0;
  for (int n = 0; n < 40000; ++n) {
    const double a = random_double(rng), b = random_double(rng);
    compare("add", I(a) + I(b), [](mpfr_t r, const mpfr_t x, const mpfr_t y, mpfr_rnd_t d) { mpfr_add(r, x, y, d); }, a, b,
            exact, loose);
    compare("sub", I(a) - I(b), [](mpfr_t r, const mpfr_t x, const mpfr_t y, mpfr_rnd_t d) { mpfr_sub(r, x, y, d); }, a, b,
            exact, loose);
    compare("mul", I(a) * I(b), [](mpfr_t r, const mpfr_t x, const mpfr_t y, mpfr_rnd_t d) { mpfr_mul(r, x, y, d); }, a, b,
            exact, loose);
    if (b != 0.0) {
      compare("div", I(a) / I(b), [](mpfr_t r, const mpfr_t x, const mpfr_t y, mpfr_rnd_t d) { mpfr_div(r, x, y, d); }, a,
              b, exact, loose);
    }
    const double s = std::fabs(a);
    compare("sqrt", sqrt(I(s)), [](mpfr_t r, const mpfr_t x, const mpfr_t, mpfr_rnd_t d) { mpfr_sqrt(r, x, d); }, s, 0.0,
            exact, loose);
    compare("sqr", sqr(I(a)), [](mpfr_t r, const mpfr_t x, const mpfr_t, mpfr_rnd_t d) { mpfr_sqr(r, x, d); }, a, 0.0,
            exact, loose);
  }
  // Both regimes were exercised.
  CHECK(exact > 150000);
  CHECK(loose > 1000);
}

TEST_CASE("the checker's interval operations enclose the exact results at sampled points", "[check][interval]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0), t(0.0, 1.0);
  mpfr_t x, y, r;
  mpfr_inits2(256, x, y, r, static_cast<mpfr_ptr>(nullptr));
  std::size_t checked = 0;
  for (int n = 0; n < 20000; ++n) {
    double a0 = u(rng), a1 = u(rng), b0 = u(rng), b1 = u(rng);
    if (a0 > a1) std::swap(a0, a1);
    if (b0 > b1) std::swap(b0, b1);
    const I a(a0, a1), b(b0, b1);
    const double pa = a0 + t(rng) * (a1 - a0), pb = b0 + t(rng) * (b1 - b0);
    if (!(a0 <= pa && pa <= a1 && b0 <= pb && pb <= b1)) continue;
    mpfr_set_d(x, pa, MPFR_RNDN);
    mpfr_set_d(y, pb, MPFR_RNDN);
    const auto inside = [&](const I& got) {
      return mpfr_cmp_d(r, got.inf_down()) >= 0 && mpfr_cmp_d(r, got.sup_up()) <= 0;
    };
    mpfr_add(r, x, y, MPFR_RNDN);
    CHECK(inside(a + b));
    mpfr_sub(r, x, y, MPFR_RNDN);
    CHECK(inside(a - b));
    mpfr_mul(r, x, y, MPFR_RNDN);
    CHECK(inside(a * b));
    mpfr_sqr(r, x, MPFR_RNDN);
    CHECK(inside(sqr(a)));
    mpfr_abs(r, x, MPFR_RNDN);
    CHECK(inside(abs(a)));
    if (b0 > 0.0 || b1 < 0.0) {
      mpfr_div(r, x, y, MPFR_RNDN);
      CHECK(inside(a / b));
    }
    if (a0 >= 0.0) {
      mpfr_sqrt(r, x, MPFR_RNDN);
      CHECK(inside(sqrt(a)));
    }
    // the gradients' looser operations enclose too, and stay within a
    // few doubles of the tight ones
    mpfr_mul(r, x, y, MPFR_RNDN);
    CHECK(inside(check::mul_loose(a, b)));
    CHECK(check::mul_loose(a, b).inf_down() >= rounding::pred(rounding::pred((a * b).inf_down())));
    mpfr_add(r, x, y, MPFR_RNDN);
    CHECK(inside(check::add_loose(a, b)));
    mpfr_sub(r, x, y, MPFR_RNDN);
    CHECK(inside(check::sub_loose(a, b)));
    mpfr_cos(r, x, MPFR_RNDN);
    CHECK(inside(cos(a)));
    mpfr_sin(r, x, MPFR_RNDN);
    CHECK(inside(sin(a)));
    ++checked;
  }
  mpfr_clears(x, y, r, static_cast<mpfr_ptr>(nullptr));
  CHECK(checked > 19000);
}

TEST_CASE("the gradients' loose operations enclose the exact ends of thin operands", "[check][interval]") {
  std::mt19937_64 rng(99);
  std::size_t n = 0;
  for (int i = 0; i < 40000; ++i) {
    const double a = random_double(rng), b = random_double(rng);
    const double down = mpfr_result([](mpfr_t r, const mpfr_t x, const mpfr_t y, mpfr_rnd_t d) { mpfr_mul(r, x, y, d); },
                                    a, b, MPFR_RNDD);
    const double up = mpfr_result([](mpfr_t r, const mpfr_t x, const mpfr_t y, mpfr_rnd_t d) { mpfr_mul(r, x, y, d); },
                                  a, b, MPFR_RNDU);
    if (std::isnan(down) || std::isinf(down) || std::isinf(up)) continue;
    const I p = check::mul_loose(I(a), I(b));
    CHECK(p.inf_down() <= down);
    CHECK(p.sup_up() >= up);
    const double sd = mpfr_result([](mpfr_t r, const mpfr_t x, const mpfr_t y, mpfr_rnd_t d) { mpfr_add(r, x, y, d); },
                                  a, b, MPFR_RNDD);
    const double su = mpfr_result([](mpfr_t r, const mpfr_t x, const mpfr_t y, mpfr_rnd_t d) { mpfr_add(r, x, y, d); },
                                  a, b, MPFR_RNDU);
    if (std::isinf(sd) || std::isinf(su)) continue;
    const I s = check::add_loose(I(a), I(b));
    CHECK(s.inf_down() <= sd);
    CHECK(s.sup_up() >= su);
    ++n;
  }
  CHECK(n > 35000);
}

TEST_CASE("the checker's intervals: exact cases, literals and NaN", "[check][interval]") {
  // exact results stay thin (a unit direction stays a unit vector)
  CHECK(sqrt(I(1.0)).inf_down() == 1.0);
  CHECK(sqrt(I(1.0)).sup_up() == 1.0);
  CHECK((I(1.0) / I(1.0)).inf_down() == 1.0);
  const I third = I(1.0) / I(3.0);
  CHECK(third.inf_down() == 0.33333333333333331);
  CHECK(third.sup_up() == 0.33333333333333337);
  const I root2 = sqrt(I(2.0));
  CHECK(root2.inf_down() == 1.4142135623730949);
  CHECK(root2.sup_up() == 1.4142135623730951);
  const I tenth_sum = I(0.1) + I(0.2);
  // the doubles 0.1 + 0.2 = 0.300000000000000016..., between two doubles
  CHECK(tenth_sum.inf_down() == 0.29999999999999999);
  CHECK(tenth_sum.sup_up() == 0.30000000000000004);
  I lit;
  REQUIRE(I::from_literal("3/5", lit));
  CHECK(lit.inf_down() == 0.59999999999999998);
  CHECK(lit.sup_up() == 0.60000000000000009);
  REQUIRE(I::from_literal("0.5", lit));
  CHECK(lit.inf_down() == 0.5);
  CHECK(lit.sup_up() == 0.5);
  CHECK_FALSE(I::from_literal("0x10", lit));
  CHECK_FALSE(I::from_literal("1/0", lit));
  REQUIRE(I::from_literal("1e999999999", lit));
  CHECK_FALSE(lit.is_bounded());
  // pi
  CHECK(I::pi().inf_down() == 3.1415926535897931);
  CHECK(I::pi().sup_up() == 3.1415926535897936);
  // NaN proves nothing and reads as the whole line
  const double inf = std::numeric_limits<double>::infinity();
  const I bad = I(inf) - I(inf);
  CHECK_FALSE(bad.certainly_positive());
  CHECK_FALSE(bad.certainly_negative());
  CHECK(bad.inf_down() == -inf);
  CHECK(bad.sup_up() == inf);
  // 0 * inf is NaN: that end reads as unbounded, the other stays a bound
  const I half_bad = I(0.0) * I(0.0, inf);
  CHECK(half_bad.inf_down() == 0.0);
  CHECK(half_bad.sup_up() == inf);
  const I neg_root = sqrt(I(-1.0, 4.0));
  CHECK_FALSE(neg_root.certainly_at_least(I(0.0)));
  CHECK(neg_root.sup_up() == std::numeric_limits<double>::infinity());
  // a divisor that may be 0 gives the whole line
  CHECK((I(1.0) / I(-1.0, 1.0)).sup_up() == std::numeric_limits<double>::infinity());
  // overflow: a finite bound on the inner side
  const I big = I(std::numeric_limits<double>::max()) + I(std::numeric_limits<double>::max());
  CHECK(big.inf_down() == std::numeric_limits<double>::max());
  CHECK(big.sup_up() == std::numeric_limits<double>::infinity());
  // empty intersection
  CHECK(intersect(I(0.0, 1.0), I(2.0, 3.0)).is_empty());
}
