// The angle enclosures of trig.hpp against MPFR at 256 bits: every result
// must contain the exact value and be a few ulps wide.
#include <mpfr.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "dexcube/interval.hpp"
#include "dexcube/trig.hpp"

using dexcube::Interval;

namespace {

enum class Fn { Sin, Cos, TanHalf, TanHalfDegrees };

// f(x) for the exact rational value of a literal (or a double), rounded to
// 256 bits; the enclosures are ~1e-16 wide, so 256 bits decide containment.
class Exact {
 public:
  Exact() { mpfr_inits2(256, x_, r_, static_cast<mpfr_ptr>(nullptr)); }
  ~Exact() { mpfr_clears(x_, r_, static_cast<mpfr_ptr>(nullptr)); }
  Exact(const Exact&) = delete;
  Exact& operator=(const Exact&) = delete;

  void set(double x) { mpfr_set_d(x_, x, MPFR_RNDN); }
  void set(const std::string& decimal) { mpfr_set_str(x_, decimal.c_str(), 10, MPFR_RNDN); }

  void apply(Fn f) {
    switch (f) {
      case Fn::Sin: mpfr_sin(r_, x_, MPFR_RNDN); break;
      case Fn::Cos: mpfr_cos(r_, x_, MPFR_RNDN); break;
      case Fn::TanHalf:
        mpfr_div_2ui(r_, x_, 1, MPFR_RNDN);
        mpfr_tan(r_, r_, MPFR_RNDN);
        break;
      case Fn::TanHalfDegrees: {
        mpfr_t pi;
        mpfr_init2(pi, 256);
        mpfr_const_pi(pi, MPFR_RNDN);
        mpfr_mul(r_, x_, pi, MPFR_RNDN);
        mpfr_div_ui(r_, r_, 360, MPFR_RNDN);
        mpfr_tan(r_, r_, MPFR_RNDN);
        mpfr_clear(pi);
        break;
      }
    }
  }
  bool inside(const Interval& y) const { return mpfr_cmp_d(r_, y.inf()) >= 0 && mpfr_cmp_d(r_, y.sup()) <= 0; }
  double value() const { return mpfr_get_d(r_, MPFR_RNDN); }

 private:
  mpfr_t x_, r_;
};

Interval evaluate(Fn f, const Interval& x) {
  switch (f) {
    case Fn::Sin: return dexcube::sin_enclosure(x);
    case Fn::Cos: return dexcube::cos_enclosure(x);
    case Fn::TanHalf: return dexcube::tan_half_enclosure(x);
    case Fn::TanHalfDegrees: return dexcube::tan_half_enclosure(dexcube::radians_from_degrees(x));
  }
  return Interval::entire();
}

// At most `ulps` ulps of the exact value wide (relative to max(|value|, 1)
// for sin and cos, whose absolute error is what the series bounds).
bool tight(const Interval& y, double exact, double ulps) {
  const double scale = std::max(std::fabs(exact), 1.0);
  return dexcube::width(y) <= ulps * 0x1p-52 * scale;
}

}  // namespace

TEST_CASE("pi_enclosure contains pi and is one ulp wide", "[trig][mpfr]") {
  mpfr_t pi;
  mpfr_init2(pi, 256);
  mpfr_const_pi(pi, MPFR_RNDN);
  const Interval p = dexcube::pi_enclosure();
  CHECK(mpfr_cmp_d(pi, p.inf()) > 0);
  CHECK(mpfr_cmp_d(pi, p.sup()) < 0);
  CHECK(std::nextafter(p.inf(), 4.0) == p.sup());
  mpfr_clear(pi);
}

TEST_CASE("sin, cos and tan(x/2) enclosures contain MPFR's values at random doubles", "[trig][mpfr]") {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> wide(-4.0, 4.0), turn(-3.14159, 3.14159);
  std::uniform_int_distribution<int> exponent(-60, 1);
  Exact exact;
  int checked = 0;
  for (int n = 0; n < 20000; ++n) {
    // uniform values, and small ones where sin x ~ x and tan(x/2) ~ x/2
    const double x = n % 4 == 3 ? std::ldexp(wide(rng) / 4.0, exponent(rng)) : wide(rng);
    const double t = n % 4 == 3 ? x : turn(rng);
    for (const auto& [f, arg] : {std::pair{Fn::Sin, x}, std::pair{Fn::Cos, x}, std::pair{Fn::TanHalf, t}}) {
      const Interval y = evaluate(f, Interval(arg));
      exact.set(arg);
      exact.apply(f);
      INFO("f " << static_cast<int>(f) << " at " << arg << ": [" << y.inf() << ", " << y.sup() << "]");
      REQUIRE(exact.inside(y));
      // tan(x/2) near a half turn has a large relative condition number
      if (f != Fn::TanHalf) REQUIRE(tight(y, exact.value(), 64));
      ++checked;
    }
  }
  CHECK(checked == 60000);
}

TEST_CASE("tan of half a decimal angle in degrees contains MPFR's exact value", "[trig][mpfr]") {
  std::mt19937_64 rng(1788);
  std::uniform_int_distribution<int> millidegrees(-179999, 179999);
  Exact exact;
  for (int n = 0; n < 5000; ++n) {
    const int m = millidegrees(rng);
    // (built by append: GCC 12 warns falsely, -Wrestrict, on "-" + std::string)
    std::string literal = m < 0 ? "-" : "";
    literal.append(std::to_string(std::abs(m) / 1000)).append(".");
    literal.append(std::to_string(1000 + std::abs(m) % 1000).substr(1));
    const Interval y = evaluate(Fn::TanHalfDegrees, Interval::enclose(literal));
    exact.set(literal);
    exact.apply(Fn::TanHalfDegrees);
    INFO(literal << " deg: [" << y.inf() << ", " << y.sup() << "]");
    REQUIRE(exact.inside(y));
    // relative width: tan(x/2) at 179.999 degrees amplifies the argument's
    // relative error about 1e5 times
    REQUIRE(dexcube::width(y) <= 1e-9 * std::max(std::fabs(exact.value()), 1.0));
  }
  // exact values: tan(45 deg) = 1 at 90 degrees, tan(30 deg) = 1/sqrt(3) at 60
  CHECK(contains(evaluate(Fn::TanHalfDegrees, Interval(90.0)), 1.0));
  CHECK(dexcube::width(evaluate(Fn::TanHalfDegrees, Interval(90.0))) < 4e-15);
  CHECK(contains(evaluate(Fn::TanHalfDegrees, Interval(0.0)), 0.0));
}

TEST_CASE("theta_from_tan_half contains 2 atan(t) (MPFR) at random t and is a few ulps wide", "[trig][mpfr]") {
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> moderate(-3.0, 3.0);
  std::uniform_int_distribution<int> exponent(-40, 12);
  mpfr_t x, r;
  mpfr_inits2(256, x, r, static_cast<mpfr_ptr>(nullptr));
  for (int n = 0; n < 20000; ++n) {
    // tan(theta / 2) of the Delta's arms (moderate), tiny ones and large ones near a half turn
    const double t = n % 2 == 0 ? moderate(rng) : std::ldexp(moderate(rng), exponent(rng));
    const Interval y = dexcube::theta_from_tan_half(Interval(t));
    mpfr_set_d(x, t, MPFR_RNDN);
    mpfr_atan(r, x, MPFR_RNDN);
    mpfr_mul_2ui(r, r, 1, MPFR_RNDN);
    INFO("2 atan(" << t << "): [" << y.inf() << ", " << y.sup() << "]");
    REQUIRE(mpfr_cmp_d(r, y.inf()) >= 0);
    REQUIRE(mpfr_cmp_d(r, y.sup()) <= 0);
    REQUIRE(dexcube::width(y) <= 64 * 0x1p-52 * std::max(std::fabs(dexcube::mid(y)), 1.0));
  }
  // an interval argument: both ends, in order; t = 1 is a quarter turn
  const Interval wide = dexcube::theta_from_tan_half(Interval(-1.0, 1.0));
  mpfr_const_pi(r, MPFR_RNDN);
  mpfr_div_2ui(r, r, 1, MPFR_RNDN);
  CHECK(mpfr_cmp_d(r, wide.sup()) <= 0);
  mpfr_neg(r, r, MPFR_RNDN);
  CHECK(mpfr_cmp_d(r, wide.inf()) >= 0);
  CHECK(dexcube::width(wide) < 3.1416);
  CHECK(contains(dexcube::theta_from_tan_half(Interval(0.0)), 0.0));
  // unbounded: the half turns, outward
  const Interval all = dexcube::theta_from_tan_half(Interval::entire());
  CHECK(all.inf() <= -M_PI);
  CHECK(all.sup() >= M_PI);
  mpfr_clears(x, r, static_cast<mpfr_ptr>(nullptr));
}

TEST_CASE("angle enclosures refuse arguments outside their domain", "[trig]") {
  CHECK_THROWS_AS(dexcube::sin_enclosure(Interval(4.5)), std::domain_error);
  CHECK_THROWS_AS(dexcube::cos_enclosure(Interval(-1.0, 5.0)), std::domain_error);
  CHECK_THROWS_AS(dexcube::sin_enclosure(Interval::empty()), std::domain_error);
  CHECK_THROWS_AS(dexcube::tan_half_enclosure(dexcube::pi_enclosure()), std::domain_error);
  CHECK_THROWS_AS(dexcube::tan_half_enclosure(Interval(M_PI)), std::domain_error);  // within rounding of pi
  CHECK_THROWS_AS(dexcube::tan_half_enclosure(Interval(-3.2)), std::domain_error);
  CHECK_NOTHROW(dexcube::tan_half_enclosure(Interval(3.14)));
}
