// Forward-mode AD: derivatives over double agree with finite differences and
// with a 256-bit MPFR evaluation of the same expressions; over Interval, the
// value and gradient on a box enclose the exact value and gradient at every
// sampled point of the box.
#include <catch2/catch.hpp>
#include <mpfr.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <type_traits>

#include "dexcube/dual.hpp"
#include "dexcube/interval.hpp"

namespace ref {

// A 256-bit MPFR number with the operations Dual needs, as the reference
// scalar: Dual<Mp, 3> gives value and gradient with errors near 2^-250.
class Mp {
 public:
  static constexpr mpfr_prec_t kPrec = 256;
  Mp() {
    mpfr_init2(v_, kPrec);
    mpfr_set_zero(v_, 1);
  }
  Mp(int n) {  // NOLINT: implicit, like the literal constants it stands for
    mpfr_init2(v_, kPrec);
    mpfr_set_si(v_, n, MPFR_RNDN);
  }
  explicit Mp(double x) {
    mpfr_init2(v_, kPrec);
    mpfr_set_d(v_, x, MPFR_RNDN);  // exact
  }
  Mp(const Mp& o) {
    mpfr_init2(v_, kPrec);
    mpfr_set(v_, o.v_, MPFR_RNDN);
  }
  Mp& operator=(const Mp& o) {
    mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  ~Mp() { mpfr_clear(v_); }

  // -1, 0, +1 as this is below, equal to or above x.
  int cmp(double x) const { return mpfr_cmp_d(v_, x); }
  double to_double() const { return mpfr_get_d(v_, MPFR_RNDN); }

  friend Mp operator+(const Mp& a, const Mp& b) { return apply(mpfr_add, a, b); }
  friend Mp operator-(const Mp& a, const Mp& b) { return apply(mpfr_sub, a, b); }
  friend Mp operator*(const Mp& a, const Mp& b) { return apply(mpfr_mul, a, b); }
  friend Mp operator/(const Mp& a, const Mp& b) { return apply(mpfr_div, a, b); }
  friend Mp operator-(const Mp& a) {
    Mp r;
    mpfr_neg(r.v_, a.v_, MPFR_RNDN);
    return r;
  }
  friend Mp sqrt(const Mp& a) {
    Mp r;
    mpfr_sqrt(r.v_, a.v_, MPFR_RNDN);
    return r;
  }
  friend Mp sqr_of(const Mp& a) { return a * a; }

 private:
  template <class F>
  static Mp apply(F f, const Mp& a, const Mp& b) {
    Mp r;
    f(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  mpfr_t v_;
};

}  // namespace ref

namespace {

using dexcube::Dual;
using dexcube::Interval;
using ref::Mp;

// Test expressions, written once for every scalar (double, Interval, Mp and
// Dual over each), the way the kinematics are. Denominators and square-root
// arguments are bounded away from zero on every box used below.
template <class S>
S f_poly(const S& x, const S& y, const S& z) {
  using dexcube::sqr_of;
  return sqr_of(x) * y - S(3) * (y * z) + z * z * z - S(2);
}

template <class S>
S f_sqrt(const S& x, const S& y, const S& z) {
  using dexcube::sqr_of;
  using std::sqrt;
  return sqrt(sqr_of(x) + sqr_of(y) + S(1)) * z - sqrt(sqr_of(x - z) + S(2));
}

template <class S>
S f_div(const S& x, const S& y, const S& z) {
  using dexcube::sqr_of;
  return (x * y + S(2)) / (S(1) + sqr_of(z)) - x / (sqr_of(y) + S(4));
}

template <class S>
S f_mixed(const S& x, const S& y, const S& z) {
  using dexcube::sqr_of;
  using std::sqrt;
  const S r = sqrt(sqr_of(x) + sqr_of(y) + sqr_of(z) + S(1));
  return (x * y - z) / r + sqr_of(x * z) * y - (-(r / (S(3) + sqr_of(x - y))));
}

template <class S, class F>
Dual<S, 3> gradient_of(F f, const S& x, const S& y, const S& z) {
  using D = Dual<S, 3>;
  return f(D::variable(x, 0), D::variable(y, 1), D::variable(z, 2));
}

struct Named {
  const char* name;
  double (*f_double)(const double&, const double&, const double&);
  Dual<double, 3> (*ad_double)(const double&, const double&, const double&);
  Dual<Interval, 3> (*ad_interval)(const Interval&, const Interval&, const Interval&);
  Dual<Mp, 3> (*ad_mp)(const Mp&, const Mp&, const Mp&);
  Mp (*f_mp)(const Mp&, const Mp&, const Mp&);
};

// Function objects, so that one argument carries the expression for every scalar.
struct Poly {
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const { return f_poly(x, y, z); }
};
struct Sqrt {
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const { return f_sqrt(x, y, z); }
};
struct Div {
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const { return f_div(x, y, z); }
};
struct Mixed {
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const { return f_mixed(x, y, z); }
};

template <class F>
Named named(const char* name) {
  return {name, [](const double& x, const double& y, const double& z) { return F{}(x, y, z); },
          [](const double& x, const double& y, const double& z) { return gradient_of(F{}, x, y, z); },
          [](const Interval& x, const Interval& y, const Interval& z) { return gradient_of(F{}, x, y, z); },
          [](const Mp& x, const Mp& y, const Mp& z) { return gradient_of(F{}, x, y, z); },
          [](const Mp& x, const Mp& y, const Mp& z) { return F{}(x, y, z); }};
}

const std::array<Named, 4>& functions() {
  static const std::array<Named, 4> fs = {named<Poly>("poly"), named<Sqrt>("sqrt"), named<Div>("div"),
                                          named<Mixed>("mixed")};
  return fs;
}

std::string hex(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

std::string hex(const Interval& x) { return std::string("[") + hex(x.inf()) + ", " + hex(x.sup()) + "]"; }

// The gradient by central differences in 256-bit arithmetic with h = 2^-60:
// truncation ~2^-120 times the third derivative, rounding ~2^-196 |f|. It
// does not use dual.hpp, so it checks the differentiation rules themselves.
std::array<Mp, 3> reference_gradient(const Named& fn, const std::array<double, 3>& p) {
  const Mp h(0x1p-60);
  std::array<Mp, 3> g;
  for (int k = 0; k < 3; ++k) {
    std::array<Mp, 3> plus = {Mp(p[0]), Mp(p[1]), Mp(p[2])}, minus = plus;
    plus[k] = plus[k] + h;  // exact at 256 bits
    minus[k] = minus[k] - h;
    g[k] = (fn.f_mp(plus[0], plus[1], plus[2]) - fn.f_mp(minus[0], minus[1], minus[2])) / (Mp(2) * h);
  }
  return g;
}

bool contains_mp(const Interval& x, const Mp& v) { return v.cmp(x.inf()) >= 0 && v.cmp(x.sup()) <= 0; }

}  // namespace

TEST_CASE("Dual over double: derivatives match finite differences and MPFR", "[dual]") {
  std::mt19937_64 rng(0x5eed'd0a1'0001ULL);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  for (const Named& fn : functions()) {
    double worst_fd = 0.0, worst_mp = 0.0;
    for (int i = 0; i < 2000; ++i) {
      const std::array<double, 3> p = {coord(rng), coord(rng), coord(rng)};
      const Dual<double, 3> ad = fn.ad_double(p[0], p[1], p[2]);
      INFO(fn.name << " at (" << p[0] << ", " << p[1] << ", " << p[2] << ")");
      REQUIRE(ad.v == fn.f_double(p[0], p[1], p[2]));  // the value part is the plain evaluation
      const Dual<Mp, 3> exact = fn.ad_mp(Mp(p[0]), Mp(p[1]), Mp(p[2]));
      const std::array<Mp, 3> reference = reference_gradient(fn, p);
      for (int k = 0; k < 3; ++k) {
        // Central difference: truncation ~h^2 f''', rounding ~eps f / h.
        const double h = 1e-5 * std::max(1.0, std::fabs(p[k]));
        auto q = p;
        q[k] = p[k] + h;
        const double fp = fn.f_double(q[0], q[1], q[2]);
        q[k] = p[k] - h;
        const double fm = fn.f_double(q[0], q[1], q[2]);
        const double fd = (fp - fm) / (2.0 * h);
        const double scale = 1.0 + std::fabs(ad.d[k]);
        INFO("d/dx" << k << ": AD " << ad.d[k] << ", finite difference " << fd << ", MPFR "
                    << exact.d[k].to_double());
        CHECK(std::fabs(fd - ad.d[k]) <= 1e-6 * scale);
        // The rules are right: Dual over 256-bit numbers equals the 256-bit
        // difference quotient to about 2^-120.
        CHECK(std::fabs((exact.d[k] - reference[k]).to_double()) <= 0x1p-100 * scale);
        // Rounding errors in double stay small for these expressions.
        CHECK(std::fabs(exact.d[k].to_double() - ad.d[k]) <= 1e-12 * scale);
        worst_fd = std::max(worst_fd, std::fabs(fd - ad.d[k]) / scale);
        worst_mp = std::max(worst_mp, std::fabs(exact.d[k].to_double() - ad.d[k]) / scale);
      }
    }
    WARN(fn.name << ": largest relative gradient error vs finite differences " << worst_fd << ", vs MPFR "
                 << worst_mp);
  }
}

TEST_CASE("Dual over Interval encloses value and gradient on a box", "[dual][interval]") {
  std::mt19937_64 rng(0x5eed'd0a1'0002ULL);
  std::uniform_real_distribution<double> center(-3.0, 3.0), unit(0.0, 1.0);
  constexpr std::array<double, 5> radii = {0.0, 1e-9, 1e-4, 0.1, 1.0};
  long points = 0;
  for (const Named& fn : functions()) {
    for (int i = 0; i < 600; ++i) {
      std::array<Interval, 3> box;
      for (auto& b : box) {
        const double c = center(rng), r = radii[rng() % radii.size()] * unit(rng);
        b = Interval(c - r, c + r);
      }
      const Dual<Interval, 3> F = fn.ad_interval(box[0], box[1], box[2]);
      for (int s = 0; s < 10; ++s) {
        std::array<double, 3> p;
        for (int k = 0; k < 3; ++k) {
          const double lo = box[k].inf(), hi = box[k].sup();
          // Corners first, then random points.
          p[k] = s < 2 ? (s == 0 ? lo : hi) : std::clamp(lo + unit(rng) * (hi - lo), lo, hi);
        }
        ++points;
        const Dual<double, 3> g = fn.ad_double(p[0], p[1], p[2]);
        const Dual<Mp, 3> exact = fn.ad_mp(Mp(p[0]), Mp(p[1]), Mp(p[2]));
        auto where = [&] {
          return std::string(fn.name) + " on " + hex(box[0]) + " x " + hex(box[1]) + " x " + hex(box[2]) +
                 " at (" + hex(p[0]) + ", " + hex(p[1]) + ", " + hex(p[2]) + ")";
        };
        // The exact value and gradient at a point of the box: containment.
        if (!contains_mp(F.v, exact.v)) FAIL(where() << ": value " << hex(F.v) << " misses " << exact.v.to_double());
        // The same expression in double is in the enclosure too: every
        // round-to-nearest step stays between the outward-rounded bounds.
        if (!(F.v.inf() <= g.v && g.v <= F.v.sup())) FAIL(where() << ": value " << hex(F.v) << " misses " << g.v);
        for (int k = 0; k < 3; ++k) {
          if (!contains_mp(F.d[k], exact.d[k])) {
            FAIL(where() << ": d/dx" << k << " " << hex(F.d[k]) << " misses " << exact.d[k].to_double());
          }
          if (!(F.d[k].inf() <= g.d[k] && g.d[k] <= F.d[k].sup())) {
            FAIL(where() << ": d/dx" << k << " " << hex(F.d[k]) << " misses the double gradient " << g.d[k]);
          }
        }
      }
    }
  }
  CHECK(points == 4 * 600 * 10);
}

TEST_CASE("Dual arithmetic rules", "[dual]") {
  using D = Dual<double, 2>;
  const D x = D::variable(3.0, 0), y = D::variable(-2.0, 1);
  const D q = x / y;  // d/dx = 1/y, d/dy = -x/y^2
  CHECK(q.v == -1.5);
  CHECK(q.d[0] == -0.5);
  CHECK(q.d[1] == -0.75);
  const D s = dexcube::sqrt(x * x + D(16));  // sqrt(25): d/dx = x / 5
  CHECK(s.v == 5.0);
  CHECK(s.d[0] == 0.6);
  CHECK(s.d[1] == 0.0);
  const D m = 2.0 * (x - y);
  CHECK(m.v == 10.0);
  CHECK(m.d[0] == 2.0);
  CHECK(m.d[1] == -2.0);
  const D n = -sqr(y);
  CHECK(n.v == -4.0);
  CHECK(n.d[1] == 4.0);
  D acc(1);
  acc += x;
  acc *= y;
  acc -= D(1);
  CHECK(acc.v == -9.0);
  CHECK(acc.d[0] == -2.0);
  CHECK(acc.d[1] == 4.0);
  CHECK(dexcube::value_of(acc) == -9.0);

  // Over Interval: the derivative of sqrt at a box touching 0 is unbounded,
  // and the enclosure says so instead of returning a finite guess.
  using DI = Dual<Interval, 1>;
  const DI r = dexcube::sqrt(DI::variable(Interval(0.0, 1.0), 0));
  CHECK(is_equal(r.v, Interval(0.0, 1.0)));
  CHECK(r.d[0].sup() == std::numeric_limits<double>::infinity());
  CHECK(r.d[0].inf() <= 0.5);
}

// A dual over intervals is never built from a double by truncating it to
// an int (Dual(0.7) used to become Dual(0) through the integer
// constructor): it does not compile, and an int or an Interval does.
static_assert(!std::is_constructible_v<dexcube::Dual<dexcube::Interval, 3>, double>);
static_assert(std::is_constructible_v<dexcube::Dual<dexcube::Interval, 3>, int>);
static_assert(std::is_constructible_v<dexcube::Dual<dexcube::Interval, 3>, dexcube::Interval>);
static_assert(std::is_constructible_v<dexcube::Dual<double, 3>, double>);
