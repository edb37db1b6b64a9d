// Soundness of the midpoint-radius arithmetic (ball.hpp): for random operand
// balls and points sampled in them (the exact endpoints m - r and m + r, the
// midpoints, interior points), the exact result, computed or enclosed in
// MPFR, lies in the result ball [m - r, m + r], compared exactly in MPFR;
// where the result is comfortably finite the ball is valid, and its radius
// is the needed one up to a relative 2^-40, so a wrongly huge radius fails.
// Also chains (the symmetric 3x3 determinant written once in criterion.hpp,
// an expression with a square root), invalid inputs and overflow, and
// consistency with Interval on the same operations.
//
// The test never decides containment in double: a ball passes only when the
// MPFR enclosure of the exact value lies inside the exact ball. Sums and
// products of the sampled points are computed exactly (MPFR with as many bits
// as they need, about 2100 for a double near 2^1000 plus a subnormal one, up
// to 8192); square roots are enclosed at 512 bits, far inside the relative
// margin 2^-48 that ball.hpp keeps beyond its error bound.
#include <catch2/catch.hpp>
#include <mpfr.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "dexcube/ball.hpp"
#include "dexcube/criterion.hpp"
#include "dexcube/interval.hpp"

namespace {

using dexcube::Ball;
using dexcube::Interval;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kDenorm = std::numeric_limits<double>::denorm_min();
constexpr double kU = 0x1p-53;

std::string hex(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

std::string hex(const Ball& b) { return std::string("(") + hex(b.mid()) + " +- " + hex(b.rad()) + ")"; }

// ---- MPFR enclosures ---------------------------------------------------------

// A real number enclosed in [lo, hi]: the reference scalar for single
// operations and chains. Sums, differences and products are exact, each
// endpoint carrying as many bits as it needs (a sum of a double near 2^1000
// and a subnormal one takes about 2100), up to kMaxPrec bits, beyond which
// they are rounded outward; square roots and quotients are rounded outward
// at kRootPrec bits. Both endpoints are NaN where an operation is not
// defined on the whole enclosure (a square root of one reaching zero).
class Encl {
 public:
  static constexpr mpfr_prec_t kMaxPrec = 8192;
  static constexpr mpfr_prec_t kRootPrec = 512;

  Encl() {
    init();
    mpfr_set_zero(lo_, 1);
    mpfr_set_zero(hi_, 1);
  }
  explicit Encl(double x) {
    init();
    mpfr_set_d(lo_, x, MPFR_RNDN);  // exact at 53 bits
    mpfr_set_d(hi_, x, MPFR_RNDN);
  }
  explicit Encl(int n) : Encl(static_cast<double>(n)) {}
  // The exact value of x (any precision).
  explicit Encl(mpfr_srcptr x) {
    init();
    copy(lo_, x);
    copy(hi_, x);
  }
  Encl(const Encl& o) {
    init();
    copy(lo_, o.lo_);
    copy(hi_, o.hi_);
  }
  Encl& operator=(const Encl& o) {
    if (this != &o) {
      copy(lo_, o.lo_);
      copy(hi_, o.hi_);
    }
    return *this;
  }
  ~Encl() { mpfr_clears(lo_, hi_, static_cast<mpfr_ptr>(nullptr)); }

  static Encl nan() {
    Encl e;
    mpfr_set_nan(e.lo_);
    mpfr_set_nan(e.hi_);
    return e;
  }

  bool is_nan() const { return mpfr_nan_p(lo_) || mpfr_nan_p(hi_); }
  bool is_thin() const { return mpfr_equal_p(lo_, hi_) != 0; }
  mpfr_srcptr lo() const { return lo_; }
  mpfr_srcptr hi() const { return hi_; }
  // The thin enclosure of an upper bound of |x|.
  Encl mag() const {
    Encl e(mpfr_cmpabs(lo_, hi_) > 0 ? lo_ : hi_);
    mpfr_abs(e.lo_, e.lo_, MPFR_RNDN);  // exact
    mpfr_abs(e.hi_, e.hi_, MPFR_RNDN);
    return e;
  }

  friend Encl operator+(const Encl& a, const Encl& b) {
    if (a.is_nan() || b.is_nan()) return nan();
    Encl e;
    apply(e.lo_, mpfr_add, a.lo_, b.lo_, sum_prec(a.lo_, b.lo_), MPFR_RNDD);
    apply(e.hi_, mpfr_add, a.hi_, b.hi_, sum_prec(a.hi_, b.hi_), MPFR_RNDU);
    return e;
  }
  friend Encl operator-(const Encl& a, const Encl& b) {
    if (a.is_nan() || b.is_nan()) return nan();
    Encl e;
    apply(e.lo_, mpfr_sub, a.lo_, b.hi_, sum_prec(a.lo_, b.hi_), MPFR_RNDD);
    apply(e.hi_, mpfr_sub, a.hi_, b.lo_, sum_prec(a.hi_, b.lo_), MPFR_RNDU);
    return e;
  }
  friend Encl operator-(const Encl& a) {
    Encl e;
    copy(e.lo_, a.hi_);
    copy(e.hi_, a.lo_);
    mpfr_neg(e.lo_, e.lo_, MPFR_RNDN);  // exact
    mpfr_neg(e.hi_, e.hi_, MPFR_RNDN);
    return e;
  }
  friend Encl operator*(const Encl& a, const Encl& b) {
    if (a.is_nan() || b.is_nan()) return nan();
    Encl e;
    bool first = true;
    mpfr_t t;
    mpfr_init2(t, 53);
    for (mpfr_srcptr x : {a.lo_, a.hi_}) {
      for (mpfr_srcptr y : {b.lo_, b.hi_}) {
        apply(t, mpfr_mul, x, y, mul_prec(x, y), MPFR_RNDD);
        if (first || mpfr_less_p(t, e.lo_)) copy(e.lo_, t);
        apply(t, mpfr_mul, x, y, mul_prec(x, y), MPFR_RNDU);
        if (first || mpfr_greater_p(t, e.hi_)) copy(e.hi_, t);
        first = false;
        if (b.is_thin()) break;
      }
      if (a.is_thin()) break;
    }
    mpfr_clear(t);
    return e;
  }
  // Only for a >= 0, b > 0 (the needed radius of a square root).
  friend Encl operator/(const Encl& a, const Encl& b) {
    if (a.is_nan() || b.is_nan() || mpfr_sgn(a.lo_) < 0 || mpfr_sgn(b.lo_) <= 0) return nan();
    Encl e;
    apply(e.lo_, mpfr_div, a.lo_, b.hi_, kRootPrec, MPFR_RNDD);
    apply(e.hi_, mpfr_div, a.hi_, b.lo_, kRootPrec, MPFR_RNDU);
    return e;
  }
  // Any a, b not containing zero (the exact quotient of points, enclosed).
  friend Encl quotient(const Encl& a, const Encl& b) {
    if (a.is_nan() || b.is_nan() || mpfr_sgn(b.lo_) * mpfr_sgn(b.hi_) <= 0) return nan();
    Encl e;
    bool first = true;
    mpfr_t t;
    mpfr_init2(t, 53);
    for (mpfr_srcptr x : {a.lo_, a.hi_}) {
      for (mpfr_srcptr y : {b.lo_, b.hi_}) {
        apply(t, mpfr_div, x, y, kRootPrec, MPFR_RNDD);
        if (first || mpfr_less_p(t, e.lo_)) copy(e.lo_, t);
        apply(t, mpfr_div, x, y, kRootPrec, MPFR_RNDU);
        if (first || mpfr_greater_p(t, e.hi_)) copy(e.hi_, t);
        first = false;
      }
    }
    mpfr_clear(t);
    return e;
  }
  friend Encl sqr_of(const Encl& a) { return a * a; }
  friend Encl sqrt(const Encl& a) {
    if (a.is_nan() || mpfr_sgn(a.lo_) <= 0) return nan();
    Encl e;
    mpfr_set_prec(e.lo_, kRootPrec);
    mpfr_set_prec(e.hi_, kRootPrec);
    mpfr_sqrt(e.lo_, a.lo_, MPFR_RNDD);
    mpfr_sqrt(e.hi_, a.hi_, MPFR_RNDU);
    return e;
  }

 private:
  using Fn = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);

  void init() { mpfr_inits2(53, lo_, hi_, static_cast<mpfr_ptr>(nullptr)); }

  static mpfr_prec_t bits(mpfr_srcptr x) { return std::max<mpfr_prec_t>(mpfr_min_prec(x), MPFR_PREC_MIN); }
  // dst = src exactly, dst resized to the bits src's value needs.
  static void copy(mpfr_ptr dst, mpfr_srcptr src) {
    if (dst == src) return;
    mpfr_set_prec(dst, bits(src));
    mpfr_set(dst, src, MPFR_RNDN);
  }
  // Bits of an exact x + y: from the higher leading bit (plus a carry) to
  // the lower trailing bit.
  static mpfr_prec_t sum_prec(mpfr_srcptr x, mpfr_srcptr y) {
    if (mpfr_zero_p(x)) return bits(y);
    if (mpfr_zero_p(y)) return bits(x);
    const mpfr_exp_t top = std::max(mpfr_get_exp(x), mpfr_get_exp(y)) + 1;
    const mpfr_exp_t bottom = std::min(mpfr_get_exp(x) - bits(x), mpfr_get_exp(y) - bits(y));
    return static_cast<mpfr_prec_t>(std::min<mpfr_exp_t>(top - bottom, kMaxPrec));
  }
  static mpfr_prec_t mul_prec(mpfr_srcptr x, mpfr_srcptr y) { return std::min(bits(x) + bits(y), kMaxPrec); }
  // dst = f(x, y) at prec bits, rounded in direction rnd (exact when it fits).
  static void apply(mpfr_ptr dst, Fn f, mpfr_srcptr x, mpfr_srcptr y, mpfr_prec_t prec, mpfr_rnd_t rnd) {
    mpfr_t t;
    mpfr_init2(t, std::max<mpfr_prec_t>(prec, MPFR_PREC_MIN));
    f(t, x, y, rnd);
    copy(dst, t);
    mpfr_clear(t);
  }

  mpfr_t lo_, hi_;
};

std::string text(mpfr_srcptr x) {
  char buf[128];
  mpfr_snprintf(buf, sizeof buf, "%.20Rg", x);
  return buf;
}

std::string text(const Encl& e) { return std::string("[") + text(e.lo()) + ", " + text(e.hi()) + "]"; }

// Exact arithmetic on m and r: m, r and m + t r for doubles t, r, m take at
// most 1025 + 1074 + 53 bits.
class Exact {
 public:
  static constexpr mpfr_prec_t kPrec = 2300;
  Exact() { mpfr_inits2(kPrec, lo_, hi_, p_, static_cast<mpfr_ptr>(nullptr)); }
  ~Exact() { mpfr_clears(lo_, hi_, p_, static_cast<mpfr_ptr>(nullptr)); }
  Exact(const Exact&) = delete;
  Exact& operator=(const Exact&) = delete;

  // The exact enclosure lies in the ball [m - r, m + r] (compared exactly).
  bool contains(const Ball& b, const Encl& e) {
    if (e.is_nan()) return false;
    mpfr_set_d(lo_, b.mid(), MPFR_RNDN);
    mpfr_sub_d(lo_, lo_, b.rad(), MPFR_RNDN);  // exact at kPrec bits
    mpfr_set_d(hi_, b.mid(), MPFR_RNDN);
    mpfr_add_d(hi_, hi_, b.rad(), MPFR_RNDN);
    return mpfr_cmp(e.lo(), lo_) >= 0 && mpfr_cmp(e.hi(), hi_) <= 0;
  }

  // The point m + t r of b (|t| <= 1), exact, then enclosed.
  Encl point(const Ball& b, double t) {
    mpfr_set_d(p_, t, MPFR_RNDN);
    mpfr_mul_d(p_, p_, b.rad(), MPFR_RNDN);  // exact
    mpfr_add_d(p_, p_, b.mid(), MPFR_RNDN);  // exact
    return Encl(p_);
  }

 private:
  mpfr_t lo_, hi_, p_;
};

// ---- random balls ------------------------------------------------------------

class Gen {
 public:
  explicit Gen(std::uint64_t seed) : rng_(seed) {}

  std::uint64_t bits() { return rng_(); }
  bool coin() { return (rng_() & 1) != 0; }
  int uniform(int lo, int hi) {
    return lo + static_cast<int>(rng_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  double unit() { return std::ldexp(static_cast<double>(rng_() >> 11), -53); }  // [0, 1)
  double mantissa() { return 1.0 + std::ldexp(static_cast<double>(rng_() >> 12), -52); }  // [1, 2)
  double signed_unit() { return coin() ? unit() : -unit(); }  // (-1, 1)

  // Midpoints: zero, subnormal, every exponent from 2^-1074 to 2^1000, a few
  // beyond.
  double mid() {
    double v = 0.0;
    switch (rng_() % 10) {
      case 0: v = 0.0; break;
      case 1: v = std::bit_cast<double>(rng_() & 0x000f'ffff'ffff'ffffULL); break;
      case 2: case 3: v = std::ldexp(mantissa(), uniform(-1074, 1000)); break;
      case 4: v = std::ldexp(mantissa(), uniform(-1022, -950)); break;
      case 5: v = std::ldexp(mantissa(), uniform(900, 1000)); break;
      case 6: v = static_cast<double>(uniform(1, 1000)); break;
      case 7: v = std::ldexp(mantissa(), uniform(1015, 1023)); break;  // sums may overflow
      default: v = std::ldexp(mantissa(), uniform(-30, 30)); break;
    }
    return coin() ? -v : v;
  }

  // Radii: 0, subnormal, relative 1e-17 .. 1e-1, a few ulps, absolute.
  double rad(double m) { return std::min(rad_of(std::fabs(m)), kMax); }
  double rad_of(double am) {
    switch (rng_() % 9) {
      case 0: case 1: return 0.0;
      case 2: return std::bit_cast<double>(rng_() & 0x000f'ffff'ffff'ffffULL);
      case 3: return am * mantissa() * std::pow(10.0, -uniform(1, 17));
      case 4: return uniform(1, 4) * (std::nextafter(am, kInf) - am);
      case 5: return std::ldexp(mantissa(), uniform(-1074, 1000));
      case 6: return std::ldexp(mantissa(), uniform(-40, 10));
      case 7: return am * (0.5 + unit());  // reaches or crosses zero
      default: return am * mantissa() * 0x1p-52;
    }
  }

  Ball ball() {
    const double m = mid();
    return Ball(m, rad(m));
  }

  // Operand pairs: independent, or related so that the midpoint result is
  // near a cancellation, an overflow or an underflow.
  std::pair<Ball, Ball> operands() {
    const Ball a = ball();
    const double am = a.mid();
    double bm = mid();
    switch (rng_() % 6) {
      case 0: {  // cancellation in a + b, a - b
        bm = coin() ? -am : am;
        if (coin()) bm *= 1.0 + std::ldexp(signed_unit(), -uniform(1, 60));
        if (!std::isfinite(bm)) bm = -am;
        break;
      }
      case 1: {  // a product's exponent near a binary64 boundary
        static constexpr std::array<int, 8> target = {1024, 1023, 1022, -1021, -1022, -1023, -1074, -1075};
        const int t = target[rng_() % target.size()] - uniform(0, 1);
        const int ea = (am != 0.0 && std::isfinite(am)) ? std::ilogb(am) : 0;
        bm = std::ldexp(mantissa(), std::clamp(t - ea, -1074, 1000));
        if (coin()) bm = -bm;
        break;
      }
      case 2: {  // same binade
        const int ea = (am != 0.0) ? std::ilogb(am) : 0;
        bm = std::ldexp(mantissa(), std::clamp(ea + uniform(-2, 2), -1074, 1000));
        if (coin()) bm = -bm;
        break;
      }
      default: break;
    }
    return {a, Ball(bm, rad(bm))};
  }

 private:
  std::mt19937_64 rng_;
};

// The sampled points of a ball: the exact endpoints, the midpoint and two
// interior points.
std::vector<Encl> points(Exact& exact, Gen& gen, const Ball& b) {
  return {exact.point(b, -1.0), exact.point(b, 1.0), exact.point(b, 0.0), exact.point(b, gen.signed_unit()),
          exact.point(b, gen.signed_unit())};
}

// ---- one operation at a time -------------------------------------------------

enum class Op { Add, Sub, Mul, Div, Sqr, Neg, Sqrt };

const char* name(Op op) {
  switch (op) {
    case Op::Add: return "add";
    case Op::Sub: return "sub";
    case Op::Mul: return "mul";
    case Op::Div: return "div";
    case Op::Sqr: return "sqr";
    case Op::Neg: return "neg";
    case Op::Sqrt: return "sqrt";
  }
  return "?";
}

bool unary(Op op) { return op == Op::Sqr || op == Op::Neg || op == Op::Sqrt; }

Ball apply(Op op, const Ball& a, const Ball& b) {
  switch (op) {
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    case Op::Sqr: return sqr(a);
    case Op::Neg: return -a;
    case Op::Sqrt: return sqrt(a);
  }
  return Ball::invalid();
}

Encl apply(Op op, const Encl& a, const Encl& b) {
  switch (op) {
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return quotient(a, b);
    case Op::Sqr: return sqr_of(a);
    case Op::Neg: return -a;
    case Op::Sqrt: return sqrt(a);
  }
  return Encl::nan();
}

Interval apply(Op op, const Interval& a, const Interval& b) {
  switch (op) {
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    case Op::Sqr: return sqr(a);
    case Op::Neg: return -a;
    case Op::Sqrt: return sqrt(a);
  }
  return Interval::entire();
}

// An upper bound of the radius the operation needs: the propagated error of
// the operands (first and second order) plus u |exact midpoint result|.
// ball.hpp may add only a relative 2^-48 and a few 2^-1022 to it.
Encl ideal_radius(Op op, const Ball& a, const Ball& b, const Encl& exact_mid) {
  const Encl am = Encl(std::fabs(a.mid())), ar = Encl(a.rad());
  const Encl bm = Encl(std::fabs(b.mid())), br = Encl(b.rad());
  const Encl rounding = Encl(kU) * exact_mid.mag();
  switch (op) {
    case Op::Add: case Op::Sub: return ar + br + rounding;
    case Op::Mul: return am * br + ar * bm + ar * br + rounding;
    case Op::Div: return (ar + exact_mid.mag() * br) / (bm - br) + rounding;
    case Op::Sqr: return Encl(2) * am * ar + ar * ar + rounding;
    case Op::Neg: return ar;
    case Op::Sqrt: return ar / (sqrt(am - ar) + sqrt(am)) + rounding;
  }
  return Encl::nan();
}

struct OpStats {
  int pairs = 0;
  int valid = 0;
  long points = 0;
};

OpStats check_operation(Op op, int cases, std::uint64_t seed) {
  Exact exact;
  Gen gen(seed);
  OpStats st;
  const Encl slack_rel(1.0 + 0x1p-40), slack_abs(0x1p-1020);
  for (int i = 0; i < cases; ++i) {
    auto [a, b] = gen.operands();
    REQUIRE((is_valid(a) && is_valid(b)));
    if (op == Op::Sqrt && i % 4 != 0) a = Ball(std::fabs(a.mid()), a.rad());
    if (op == Op::Sqrt && i % 7 == 0) a = Ball(std::fabs(a.mid()), std::fabs(a.mid()));  // touches zero
    const Ball res = apply(op, a, b);
    ++st.pairs;
    INFO(name(op) << " " << hex(a) << (unary(op) ? std::string() : std::string(" ") + hex(b)) << " = " << hex(res));

    // The exact result on the midpoints, and the radius it may need.
    const Encl mid_exact = apply(op, Encl(a.mid()), Encl(b.mid()));
    const Encl need = ideal_radius(op, a, b, mid_exact);

    // Validity: required when the result is comfortably finite; for sqrt,
    // exactly when the ball is certainly positive.
    if (op == Op::Sqrt) {
      const bool positive = a.mid() > a.rad();
      if (is_valid(res) != positive) REQUIRE(is_valid(res) == positive);
    } else if (op == Op::Div && !(std::fabs(b.mid()) > b.rad())) {
      if (is_valid(res)) REQUIRE_FALSE(is_valid(res));  // the divisor may be zero
    } else {
      const Encl bound = mid_exact.mag() + need;
      if (mpfr_cmp_d(bound.hi(), 0x1p1020) < 0 && !is_valid(res)) REQUIRE(is_valid(res));
    }
    if (!is_valid(res)) {
      if (!dexcube::is_entire(to_interval(res))) REQUIRE(dexcube::is_entire(to_interval(res)));
      continue;
    }
    ++st.valid;

    // Containment at every sampled pair of points.
    const std::vector<Encl> pa = points(exact, gen, a);
    const std::vector<Encl> pb = unary(op) ? std::vector<Encl>{Encl(0.0)} : points(exact, gen, b);
    for (const Encl& x : pa) {
      for (const Encl& y : pb) {
        const Encl v = apply(op, x, y);
        ++st.points;
        if (!exact.contains(res, v)) {
          INFO("exact value in " << text(v));
          REQUIRE(exact.contains(res, v));
        }
      }
    }

    // Tightness: the radius is the needed one up to 2^-40 relative and a few
    // 2^-1022; a thin operation stays within 8u|m| + 2^-1022.
    const Encl allowed = need * slack_rel + slack_abs;
    if (mpfr_cmp_d(allowed.hi(), res.rad()) < 0) {
      INFO("needed radius " << text(need));
      REQUIRE(mpfr_cmp_d(allowed.hi(), res.rad()) >= 0);
    }
    if (a.rad() == 0.0 && (unary(op) || b.rad() == 0.0)) {
      const double thin = 8.0 * kU * std::fabs(res.mid()) + 0x1p-1022;
      if (!(res.rad() <= thin)) REQUIRE(res.rad() <= thin);
    }
    if (op == Op::Neg && !(res.mid() == -a.mid() && res.rad() == a.rad())) REQUIRE(false);

    // Interval on the same operands also contains the exact results.
    const Interval iv = apply(op, to_interval(a), to_interval(b));
    if (is_empty(dexcube::intersect(iv, to_interval(res)))) {
      INFO("Interval result [" << hex(iv.inf()) << ", " << hex(iv.sup()) << "]");
      REQUIRE_FALSE(is_empty(dexcube::intersect(iv, to_interval(res))));
    }
  }
  return st;
}

}  // namespace

TEST_CASE("Ball operations contain the exact result at sampled points", "[ball][mpfr]") {
  std::ostringstream report;
  std::uint64_t seed = 0x5eed'ba11'0001ULL;
  for (const Op op : {Op::Add, Op::Sub, Op::Mul, Op::Div, Op::Sqr, Op::Neg, Op::Sqrt}) {
    const int cases = unary(op) ? 20'000 : 5'000;
    const OpStats st = check_operation(op, cases, seed++);
    report << name(op) << ": " << st.pairs << " operand pairs, " << st.valid << " valid results, " << st.points
           << " points checked\n";
    INFO(name(op));
    // The generator reaches both valid results and overflow or domain errors.
    CHECK(st.valid > cases / 3);
    if (op == Op::Neg) {
      CHECK(st.valid == cases);
    } else {
      CHECK(st.valid < cases);
    }
  }
  WARN(report.str());
}

TEST_CASE("Ball: a product that rounds to DBL_MAX stays sound, one beyond is invalid", "[ball][mpfr]") {
  // (2^53 - a)(2^53 + a) 2^918 = (2^106 - a^2) 2^918 lies in (DBL_MAX, DBL_MAX
  // + 2^970) for a^2 in (2^52, 2^53): it rounds to DBL_MAX, not to inf.
  const double a = 0x1p26 + 0x1p24;
  const Ball x(std::ldexp(0x1p53 - a, 459)), y(std::ldexp(0x1p53 + a, 459));
  const Ball p = x * y;
  REQUIRE(p.mid() == kMax);
  REQUIRE(is_valid(p));
  Exact exact;
  const Encl v = Encl(x.mid()) * Encl(y.mid());
  CHECK(mpfr_cmp_d(v.lo(), kMax) > 0);  // the exact product is beyond DBL_MAX
  CHECK(exact.contains(p, v));
  CHECK(dexcube::to_interval(p).sup() == kInf);

  CHECK_FALSE(is_valid(Ball(kMax) * Ball(1.0 + 0x1p-52)));
  CHECK_FALSE(is_valid(Ball(1e300) * Ball(1e300)));
  CHECK_FALSE(is_valid(Ball(kMax) + Ball(kMax)));
  CHECK_FALSE(is_valid(Ball(-kMax) - Ball(kMax)));
  CHECK_FALSE(is_valid(sqr(Ball(1e200))));
  CHECK_FALSE(is_valid(sqr(Ball(0x1p1023))));  // 2|m| overflows as well
  // The midpoints are fine; the radius overflows.
  CHECK_FALSE(is_valid(Ball(1.0, 1e300) * Ball(1.0, 1e300)));
  CHECK_FALSE(is_valid(Ball(0.0, kMax) + Ball(0.0, kMax)));
  CHECK_FALSE(is_valid(Ball(0.0, 1e200) * Ball(1e200)));
  CHECK_FALSE(is_valid(sqr(Ball(1.0, 1e160))));
  // Close to the limit but finite.
  CHECK(is_valid(Ball(kMax) * Ball(1.0)));
  CHECK(is_valid(Ball(0x1p1022) + Ball(0x1p1022)));
}

TEST_CASE("Ball: invalid inputs give invalid results whose interval is entire", "[ball]") {
  const std::vector<Ball> invalid = {Ball(kNaN),           Ball(kInf),         Ball(-kInf),
                                     Ball(1.0, -1.0),      Ball(1.0, kNaN),    Ball(1.0, kInf),
                                     Ball(kNaN, 0.0),      Ball(kInf, 1.0),    Ball(0.0, kInf),
                                     Ball::invalid(),      Ball::enclose(Interval::empty()),
                                     Ball::enclose(Interval::entire()),       Ball::enclose(Interval(0.0, kInf)),
                                     Ball::enclose(Interval(-kInf, -1.0)),    Ball::unchecked(kNaN, kNaN),
                                     Ball::unchecked(1.0, kNaN),              Ball::unchecked(-kInf, kInf)};
  const std::vector<Ball> others = {Ball(0.0), Ball(-0.0), Ball(1.0), Ball(-3.0, 1.0), Ball(0.0, 1.0),
                                    Ball(kDenorm), Ball(kMax), Ball(kInf), Ball(kNaN), Ball(-kInf)};
  int n = 0;
  for (const Ball& x : invalid) {
    INFO("invalid " << hex(x));
    REQUIRE_FALSE(is_valid(x));
    CHECK(is_entire(to_interval(x)));
    std::vector<Ball> results = {-x, +x, sqr(x), sqr_of(x), sqrt(x)};
    for (const Ball& y : others) {
      for (const Ball& r : {x + y, y + x, x - y, y - x, x * y, y * x}) results.push_back(r);
    }
    Ball acc = x;
    acc += Ball(1.0);
    acc *= Ball(0.0);
    acc -= Ball(2.0);
    results.push_back(acc);
    for (const Ball& r : results) {
      INFO("result " << hex(r));
      CHECK_FALSE(is_valid(r));
      CHECK(is_entire(to_interval(r)));
      ++n;
    }
  }
  CHECK(n > 500);
}

TEST_CASE("Ball: sqrt is defined only on certainly positive balls", "[ball][mpfr]") {
  for (const Ball& x : {Ball(0.0), Ball(-0.0), Ball(-1.0), Ball(1.0, 1.0), Ball(1.0, 2.0), Ball(0.0, kDenorm),
                        Ball(kDenorm, kDenorm), Ball(-4.0, 1.0), Ball(0x1p-1000, 0x1p-1000)}) {
    INFO(hex(x));
    CHECK_FALSE(is_valid(sqrt(x)));
    CHECK(is_entire(to_interval(sqrt(x))));
  }
  Exact exact;
  for (const Ball& x : {Ball(kDenorm), Ball(1.0), Ball(2.0), Ball(4.0, 1.0), Ball(1.0, 1.0 - 0x1p-53),
                        Ball(kMax), Ball(kMax, 0x1p1000), Ball(0x1p-1022, 0x1p-1023), Ball(3.0 * kDenorm, kDenorm)}) {
    const Ball s = sqrt(x);
    INFO(hex(x) << " -> " << hex(s));
    REQUIRE(is_valid(s));
    for (const double t : {-1.0, 0.0, 1.0, 0.5}) CHECK(exact.contains(s, sqrt(exact.point(x, t))));
  }
  CHECK(sqrt(Ball(4.0)).mid() == 2.0);
  CHECK(sqrt(Ball(4.0)).rad() <= 8.0 * kU * 2.0 + 0x1p-1022);
}

TEST_CASE("Ball: enclose and to_interval round trips contain the original", "[ball][mpfr]") {
  Gen gen(0x5eed'ba11'0002ULL);
  Exact exact;
  for (int i = 0; i < 20'000; ++i) {
    // An interval from two random doubles, thin ones included.
    double lo = gen.mid(), hi = (i % 5 == 0) ? lo : gen.mid();
    if (lo > hi) std::swap(lo, hi);
    const Interval x(lo, hi);
    const Ball b = Ball::enclose(x);
    INFO("[" << hex(lo) << ", " << hex(hi) << "] -> " << hex(b));
    REQUIRE(is_valid(b));
    if (lo == hi) CHECK((b.mid() == lo && b.rad() == 0.0));
    // The exact endpoints lie in the ball.
    REQUIRE(exact.contains(b, Encl(lo)));
    REQUIRE(exact.contains(b, Encl(hi)));
    REQUIRE(dexcube::is_subset(x, to_interval(b)));
    // Interval's own midpoint and radius (both rounded so that the ball holds x).
    CHECK((b.mid() == dexcube::mid(x) && b.rad() == dexcube::rad(x)));

    // A ball's interval holds its exact endpoints, and enclosing that again
    // gives a ball holding the first.
    const Ball c = gen.ball();
    const Interval ci = to_interval(c);
    REQUIRE(is_valid(c));
    REQUIRE(dexcube::contains(ci, c.mid()));
    const Encl lo_c = exact.point(c, -1.0), hi_c = exact.point(c, 1.0);
    CHECK(mpfr_cmp_d(lo_c.lo(), ci.inf()) >= 0);
    CHECK(mpfr_cmp_d(hi_c.hi(), ci.sup()) <= 0);
    const Ball d = Ball::enclose(ci);
    if (!is_bounded(ci)) {  // m + r beyond DBL_MAX: no ball holds [m - r, +inf]
      CHECK_FALSE(is_valid(d));
      continue;
    }
    REQUIRE(is_valid(d));
    CHECK(exact.contains(d, lo_c));
    CHECK(exact.contains(d, hi_c));
  }
  CHECK(Ball::enclose(Interval(-kMax, kMax)).mid() == 0.0);
  CHECK(Ball::enclose(Interval(-kMax, kMax)).rad() == kMax);
  CHECK_FALSE(is_valid(Ball(0.0, kMax) + Ball(1.0)));  // c kMax overflows
  CHECK(is_valid(Ball()));
  CHECK((Ball().mid() == 0.0 && Ball().rad() == 0.0));
  CHECK((Ball(3).mid() == 3.0 && Ball(3).rad() == 0.0));
}

// ---- chains ------------------------------------------------------------------

namespace {

// Random symmetric matrices: general ones and nearly singular ones
// (v v^T + w w^T + tiny, rounded), scaled by 2^-300 .. 2^300.
dexcube::Sym3<double> random_sym3(Gen& gen) {
  std::array<double, 6> e{};
  if (gen.coin()) {
    for (double& x : e) x = std::ldexp(gen.signed_unit(), gen.uniform(-3, 3));
  } else {
    const std::array<double, 3> v = {gen.signed_unit(), gen.signed_unit(), gen.signed_unit()};
    const std::array<double, 3> w = {gen.signed_unit(), gen.signed_unit(), gen.signed_unit()};
    const std::array<std::pair<int, int>, 6> ij = {{{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}}};
    for (std::size_t k = 0; k < 6; ++k) {
      const auto [i, j] = ij[k];
      e[k] = v[i] * v[j] + w[i] * w[j] + (i == j ? std::ldexp(gen.unit(), -gen.uniform(20, 60)) : 0.0);
    }
  }
  const int scale = gen.uniform(0, 3) == 0 ? gen.uniform(-300, 300) : 0;
  for (double& x : e) x = std::ldexp(x, scale);
  return {e[0], e[1], e[2], e[3], e[4], e[5]};
}

// Sum of the magnitudes of the determinant's six products, the scale of its
// rounding error.
double det_scale(const dexcube::Sym3<double>& m) {
  using std::fabs;
  return fabs(m.a00 * m.a11 * m.a22) + fabs(m.a00 * m.a12 * m.a12) + fabs(m.a01 * m.a01 * m.a22) +
         2.0 * fabs(m.a01 * m.a12 * m.a02) + fabs(m.a11 * m.a02 * m.a02);
}

template <class T>
T sqrt_chain(const T& x, const T& y, const T& z) {
  using dexcube::sqr_of;
  using std::sqrt;
  return sqrt(T(1) - sqr_of(x) - sqr_of(y)) * z + x * y;
}

}  // namespace

TEST_CASE("Ball chains: a symmetric determinant contains the exact value", "[ball][mpfr]") {
  Gen gen(0x5eed'ba11'0003ULL);
  Exact exact;
  long checked = 0;
  int thin = 0;
  for (int i = 0; i < 3000; ++i) {
    const dexcube::Sym3<double> md = random_sym3(gen);
    const std::array<double, 6> mid = {md.a00, md.a01, md.a02, md.a11, md.a12, md.a22};
    const bool is_thin = i % 2 == 0;
    std::array<Ball, 6> e;
    for (std::size_t k = 0; k < 6; ++k) {
      double r = 0.0;
      if (!is_thin) {
        switch (gen.uniform(0, 2)) {
          case 0: r = std::fabs(mid[k]) * std::pow(10.0, -gen.uniform(6, 16)); break;
          case 1: r = gen.uniform(1, 4) * (std::nextafter(std::fabs(mid[k]), kInf) - std::fabs(mid[k])); break;
          default: r = std::bit_cast<double>(gen.bits() & 0x000f'ffff'ffff'ffffULL); break;
        }
      }
      e[k] = Ball(mid[k], r);
    }
    const dexcube::Sym3<Ball> mb = {e[0], e[1], e[2], e[3], e[4], e[5]};
    const Ball d = dexcube::det(mb);
    INFO("matrix " << hex(e[0]) << " " << hex(e[1]) << " " << hex(e[2]) << " " << hex(e[3]) << " " << hex(e[4])
                   << " " << hex(e[5]) << ": det " << hex(d));
    REQUIRE(is_valid(d));
    for (int s = 0; s < (is_thin ? 1 : 8); ++s) {
      std::array<Encl, 6> p;
      for (std::size_t k = 0; k < 6; ++k) {
        const double t = is_thin ? 0.0 : std::array<double, 4>{-1.0, 1.0, 0.0, gen.signed_unit()}[gen.uniform(0, 3)];
        p[k] = exact.point(e[k], t);
      }
      const Encl v = dexcube::det(dexcube::Sym3<Encl>{p[0], p[1], p[2], p[3], p[4], p[5]});
      ++checked;
      if (!exact.contains(d, v)) {
        INFO("exact determinant in " << text(v));
        REQUIRE(exact.contains(d, v));
      }
    }
    if (is_thin) {
      ++thin;
      // A few u of the products' magnitudes, as for Interval.
      CHECK(d.rad() <= 32.0 * kU * det_scale(md) + 0x1p-1000);
      const Interval di = dexcube::det(dexcube::Sym3<Interval>{Interval(md.a00), Interval(md.a01), Interval(md.a02),
                                                                Interval(md.a11), Interval(md.a12), Interval(md.a22)});
      CHECK_FALSE(is_empty(dexcube::intersect(di, to_interval(d))));
    }
  }
  CHECK(thin == 1500);
  CHECK(checked > 10'000);
}

TEST_CASE("Ball chains: sqrt(1 - x^2 - y^2) z + x y contains the exact value", "[ball][mpfr]") {
  Gen gen(0x5eed'ba11'0004ULL);
  Exact exact;
  int valid = 0, invalid = 0;
  long checked = 0;
  for (int i = 0; i < 5000; ++i) {
    // Points inside the unit disc, some very near its edge or beyond it.
    const double angle = 6.283185307179586 * gen.unit();
    const double radius = gen.coin() ? gen.unit() : 1.0 - std::ldexp(gen.signed_unit(), -gen.uniform(1, 60));
    const double xm = radius * std::cos(angle), ym = radius * std::sin(angle);
    const double zm = std::ldexp(gen.signed_unit(), gen.uniform(-20, 20));
    const bool is_thin = i % 2 == 0;
    auto r_of = [&](double m) { return is_thin ? 0.0 : std::fabs(m) * std::pow(10.0, -gen.uniform(8, 17)); };
    const Ball x(xm, r_of(xm)), y(ym, r_of(ym)), z(zm, r_of(zm));
    const Ball f = sqrt_chain(x, y, z);
    INFO(hex(x) << " " << hex(y) << " " << hex(z) << " -> " << hex(f));
    const double arg = 1.0 - xm * xm - ym * ym;  // approximate
    if (arg > 1e-6) REQUIRE(is_valid(f));
    if (!is_valid(f)) {
      ++invalid;
      CHECK(is_entire(to_interval(f)));
      continue;
    }
    ++valid;
    for (int s = 0; s < (is_thin ? 1 : 6); ++s) {
      auto pick = [&](const Ball& b) {
        return exact.point(b, is_thin ? 0.0 : std::array<double, 3>{-1.0, 1.0, gen.signed_unit()}[gen.uniform(0, 2)]);
      };
      const Encl px = pick(x), py = pick(y), pz = pick(z);
      const Encl v = sqrt_chain(px, py, pz);
      ++checked;
      // A valid ball claims 1 - x^2 - y^2 > 0 on it, so the exact value exists.
      if (!exact.contains(f, v)) {
        INFO("exact value in " << text(v));
        REQUIRE(exact.contains(f, v));
      }
    }
    if (is_thin && arg > 1e-3) CHECK(f.rad() <= 0x1p-40 * (std::fabs(zm) + 1.0));
    if (is_thin) {
      const Interval fi = sqrt_chain(Interval(xm), Interval(ym), Interval(zm));
      CHECK_FALSE(is_empty(dexcube::intersect(fi, to_interval(f))));
    }
  }
  CHECK(valid > 3000);
  CHECK(invalid > 100);
  CHECK(checked > 10'000);
}
