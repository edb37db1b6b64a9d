// The closed-form symmetric 3x3 eigenvalues (solver/src/eigenvalues.cpp)
// against an MPFR reference: the exact eigenvalues of the double matrix
// (its entries are exact in MPFR) by bisection on the inertia of M - x I,
// counted from the pivots of its LDL^T at 160 bits. The error measure is
// normwise, |lambda_computed - lambda| / (u max |lambda|) with u = 2^-53,
// the kind of bound a backward-stable solver meets. The same matrices are
// given to Eigen's iterative SelfAdjointEigenSolver, which the closed form
// replaces and must be at least as accurate as, and to Eigen's
// computeDirect (every eigenvalue from the trigonometric formula), which
// the near-degenerate set must show to be far less accurate, or it does
// not reach the regime it is there for.
#include <mpfr.h>

#include <catch2/catch.hpp>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "dexcube/constraint.hpp"
#include "dexcube/eigenvalues.hpp"
#include "dexcube/models/linear_pkm.hpp"

using namespace dexcube;

namespace {

constexpr double kU = 0x1p-53;

// The exact eigenvalues of m (ascending), to about 2^-120 of its norm.
class Reference {
 public:
  Reference() {
    mpfr_inits2(kBits, x_, lo_, hi_, d0_, d1_, d2_, t_, w_, a00_, a01_, a02_, a11_, a12_, a22_,
                static_cast<mpfr_ptr>(nullptr));
  }
  ~Reference() {
    mpfr_clears(x_, lo_, hi_, d0_, d1_, d2_, t_, w_, a00_, a01_, a02_, a11_, a12_, a22_, static_cast<mpfr_ptr>(nullptr));
  }
  Reference(const Reference&) = delete;
  Reference& operator=(const Reference&) = delete;

  std::array<double, 3> eigenvalues(const Sym3<double>& m) {
    mpfr_set_d(a00_, m.a00, MPFR_RNDN);
    mpfr_set_d(a01_, m.a01, MPFR_RNDN);
    mpfr_set_d(a02_, m.a02, MPFR_RNDN);
    mpfr_set_d(a11_, m.a11, MPFR_RNDN);
    mpfr_set_d(a12_, m.a12, MPFR_RNDN);
    mpfr_set_d(a22_, m.a22, MPFR_RNDN);
    // Gershgorin: every eigenvalue within the largest absolute row sum.
    const double bound = 2.0 * std::max({std::abs(m.a00) + std::abs(m.a01) + std::abs(m.a02),
                                         std::abs(m.a01) + std::abs(m.a11) + std::abs(m.a12),
                                         std::abs(m.a02) + std::abs(m.a12) + std::abs(m.a22)}) +
                         1e-300;
    std::array<double, 3> out{};
    for (int k = 0; k < 3; ++k) {
      // the k-th (ascending) eigenvalue is the least x with below(x) >= k + 1
      mpfr_set_d(lo_, -bound, MPFR_RNDN);
      mpfr_set_d(hi_, bound, MPFR_RNDN);
      for (int it = 0; it < 130; ++it) {
        mpfr_add(x_, lo_, hi_, MPFR_RNDN);
        mpfr_div_2ui(x_, x_, 1, MPFR_RNDN);
        if (below() >= k + 1) {
          mpfr_set(hi_, x_, MPFR_RNDN);
        } else {
          mpfr_set(lo_, x_, MPFR_RNDN);
        }
      }
      out[static_cast<std::size_t>(k)] = mpfr_get_d(hi_, MPFR_RNDN);
    }
    return out;
  }

 private:
  static constexpr mpfr_prec_t kBits = 160;

  // How many eigenvalues of m are below x_: the negative pivots of
  // LDL^T(m - x I) (Sylvester's law of inertia); a zero pivot is taken as
  // a tiny negative one (x_ moved down by less than the precision).
  int below() {
    int n = 0;
    mpfr_sub(d0_, a00_, x_, MPFR_RNDN);
    fix_zero(d0_);
    n += mpfr_sgn(d0_) < 0;
    // d1 = a11 - x - a01^2 / d0
    mpfr_sqr(t_, a01_, MPFR_RNDN);
    mpfr_div(t_, t_, d0_, MPFR_RNDN);
    mpfr_sub(d1_, a11_, x_, MPFR_RNDN);
    mpfr_sub(d1_, d1_, t_, MPFR_RNDN);
    fix_zero(d1_);
    n += mpfr_sgn(d1_) < 0;
    // w = a12 - a01 a02 / d0; d2 = a22 - x - a02^2 / d0 - w^2 / d1
    mpfr_mul(t_, a01_, a02_, MPFR_RNDN);
    mpfr_div(t_, t_, d0_, MPFR_RNDN);
    mpfr_sub(w_, a12_, t_, MPFR_RNDN);
    mpfr_sqr(t_, a02_, MPFR_RNDN);
    mpfr_div(t_, t_, d0_, MPFR_RNDN);
    mpfr_sub(d2_, a22_, x_, MPFR_RNDN);
    mpfr_sub(d2_, d2_, t_, MPFR_RNDN);
    mpfr_sqr(t_, w_, MPFR_RNDN);
    mpfr_div(t_, t_, d1_, MPFR_RNDN);
    mpfr_sub(d2_, d2_, t_, MPFR_RNDN);
    n += mpfr_sgn(d2_) <= 0;
    return n;
  }
  static void fix_zero(mpfr_t d) {
    if (mpfr_zero_p(d)) mpfr_set_d(d, -1e-280, MPFR_RNDN);
  }

  mpfr_t x_, lo_, hi_, d0_, d1_, d2_, t_, w_, a00_, a01_, a02_, a11_, a12_, a22_;
};

// R diag(lambda) R^T for a random rotation R, formed in long double and
// rounded to double.
Sym3<double> rotated(const std::array<long double, 3>& lambda, std::mt19937_64& rng) {
  std::normal_distribution<long double> n(0.0L, 1.0L);
  long double w = n(rng), x = n(rng), y = n(rng), z = n(rng);
  const long double norm = std::sqrt(w * w + x * x + y * y + z * z);
  w /= norm, x /= norm, y /= norm, z /= norm;
  const long double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                               {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                               {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  const auto entry = [&](int i, int j) {
    long double s = 0.0L;
    for (int k = 0; k < 3; ++k) s += r[i][k] * lambda[static_cast<std::size_t>(k)] * r[j][k];
    return static_cast<double>(s);
  };
  return {entry(0, 0), entry(0, 1), entry(0, 2), entry(1, 1), entry(1, 2), entry(2, 2)};
}

Eigen::Matrix3d dense(const Sym3<double>& m) {
  Eigen::Matrix3d a;
  a << m.a00, m.a01, m.a02, m.a01, m.a11, m.a12, m.a02, m.a12, m.a22;
  return a;
}

// The largest normwise error over the set, in units of u max |lambda|.
struct Errors {
  double closed_form = 0.0;  // dexcube::eigenvalues
  double iterative = 0.0;    // Eigen's SelfAdjointEigenSolver::compute
  double direct = 0.0;       // Eigen's computeDirect
};

double error(const std::array<double, 3>& got, const std::array<double, 3>& exact) {
  const double scale = std::max(std::abs(exact[0]), std::abs(exact[2]));
  double e = 0.0;
  for (std::size_t k = 0; k < 3; ++k) e = std::max(e, std::abs(got[k] - exact[k]) / (kU * scale));
  return e;
}

std::array<double, 3> from_eigen(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

Errors measure(const std::vector<Sym3<double>>& set) {
  Reference ref;
  Errors e;
  for (const Sym3<double>& m : set) {
    const std::array<double, 3> exact = ref.eigenvalues(m);
    e.closed_form = std::max(e.closed_form, error(eigenvalues(m), exact));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> it(dense(m), Eigen::EigenvaluesOnly);
    e.iterative = std::max(e.iterative, error(from_eigen(it.eigenvalues()), exact));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> direct;
    direct.computeDirect(dense(m), Eigen::EigenvaluesOnly);
    e.direct = std::max(e.direct, error(from_eigen(direct.eigenvalues()), exact));
  }
  return e;
}

// Stated in eigenvalues.hpp and docs/performance.md: |error| <= 8 u max|lambda|.
constexpr double kBound = 8.0;

}  // namespace

TEST_CASE("eigenvalues: exact cases", "[eigenvalues]") {
  using A = std::array<double, 3>;
  CHECK(eigenvalues(Sym3<double>{1, 0, 0, 1, 0, 1}) == A{1, 1, 1});
  CHECK(eigenvalues(Sym3<double>{0, 0, 0, 0, 0, 0}) == A{0, 0, 0});
  CHECK(eigenvalues(Sym3<double>{-3, 0, 0, -3, 0, -3}) == A{-3, -3, -3});
  // off-diagonal entries 1e-110 of the diagonal's: p below the cut, the
  // three equal to q
  CHECK(eigenvalues(Sym3<double>{2, 1e-110, 0, 2, 0, 2}) == A{2, 2, 2});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double x : eigenvalues(Sym3<double>{1, nan, 0, 1, 0, 1})) CHECK(std::isnan(x));
  for (double x : eigenvalues(Sym3<double>{INFINITY, 0, 0, 1, 0, 1})) CHECK(std::isnan(x));
  // a scale near the ends of the double range: no overflow or underflow
  const A big = eigenvalues(Sym3<double>{1e300, 0, 0, 2e300, 0, 3e300});
  CHECK(big[0] == Approx(1e300).epsilon(1e-15));
  CHECK(big[2] == Approx(3e300).epsilon(1e-15));
  const A tiny = eigenvalues(Sym3<double>{1e-300, 0, 0, 2e-300, 0, 3e-300});
  CHECK(tiny[0] == Approx(1e-300).epsilon(1e-15));
  CHECK(tiny[1] == Approx(2e-300).epsilon(1e-15));
}

TEST_CASE("eigenvalues: random symmetric matrices, within 8 u max|lambda| of MPFR", "[eigenvalues][mpfr]") {
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> entry(-1.0, 1.0), exponent(-6.0, 0.0);
  std::vector<Sym3<double>> set;
  for (int i = 0; i < 1500; ++i) {
    set.push_back({entry(rng), entry(rng), entry(rng), entry(rng), entry(rng), entry(rng)});
  }
  // positive definite ones of every condition up to 1e6, as M in W
  for (int i = 0; i < 1500; ++i) {
    set.push_back(rotated({std::pow(10.0L, exponent(rng)), std::pow(10.0L, exponent(rng)), 1.0L}, rng));
  }
  const Errors e = measure(set);
  INFO("random: closed form " << e.closed_form << ", iterative " << e.iterative << ", computeDirect " << e.direct
                              << " (u max|lambda|)");
  CHECK(e.closed_form <= kBound);
  CHECK(e.closed_form <= e.iterative);
}

TEST_CASE("eigenvalues: near double and triple eigenvalues, within 8 u max|lambda| of MPFR",
          "[eigenvalues][mpfr]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<long double> scale_exp(-3.0L, 3.0L), unit(0.0L, 1.0L);
  const long double gaps[] = {0.0L, 0x1p-60L, 0x1p-52L, 1e-14L, 1e-12L, 1e-10L, 1e-8L, 1e-6L, 1e-4L, 1e-2L};
  std::vector<Sym3<double>> set;
  for (int rep = 0; rep < 20; ++rep) {
    for (long double g : gaps) {
      const long double s = std::pow(10.0L, scale_exp(rng));
      // the pair at the bottom, at the top, around zero; then three close
      set.push_back(rotated({s, s * (1 + g), 3 * s}, rng));
      set.push_back(rotated({s, 3 * s, 3 * s * (1 + g)}, rng));
      set.push_back(rotated({-2 * s, s, s * (1 + g)}, rng));
      set.push_back(rotated({1e-6L * s, s, s * (1 + g)}, rng));
      set.push_back(rotated({s, s * (1 + g * unit(rng)), s * (1 + g)}, rng));
    }
  }
  const Errors e = measure(set);
  INFO("near-degenerate: closed form " << e.closed_form << ", iterative " << e.iterative << ", computeDirect "
                                       << e.direct << " (u max|lambda|)");
  CHECK(e.closed_form <= kBound);
  CHECK(e.closed_form <= e.iterative);
  // the set reaches the regime where the formula alone fails
  CHECK(e.direct > 1e3);
}

TEST_CASE("eigenvalues: transmission matrices of the Orthoglide near its isotropic point", "[eigenvalues][mpfr]") {
  // M = I at the origin (psi = 1, 1, 1): every point near it has three
  // close eigenvalues, the machine's own near-triple case.
  const auto orthoglide = make_mechanism(orthoglide_spec("1"));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coord(-1.0, 1.0), exponent(-9.0, -1.0);
  std::vector<Sym3<double>> set;
  for (int i = 0; i < 1000; ++i) {
    const double r = std::pow(10.0, exponent(rng));
    const Point p{r * coord(rng), r * coord(rng), r * coord(rng)};
    const TransmissionMatrix t = transmission_matrix(*orthoglide, p);
    REQUIRE(t.in_cylinders);
    set.push_back(t.m);
  }
  const Errors e = measure(set);
  INFO("Orthoglide near the isotropic point: closed form " << e.closed_form << ", iterative " << e.iterative
                                                            << ", computeDirect " << e.direct << " (u max|lambda|)");
  CHECK(e.closed_form <= kBound);
  CHECK(e.closed_form <= e.iterative);
}

namespace {

// Equal to the bit, NaN equal to NaN.
bool same(double a, double b) { return std::isnan(a) ? std::isnan(b) : a == b && std::signbit(a) == std::signbit(b); }

}  // namespace

TEST_CASE("eigenvalues: the batch gives each matrix's eigenvalues to the bit", "[eigenvalues]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  std::vector<Sym3<double>> m;
  for (int i = 0; i < 1000; ++i) {
    const double s = i % 3 == 0 ? 1e-9 : 1.0;  // near multiples of I too
    m.push_back({1 + entry(rng), s * entry(rng), s * entry(rng), 1 + s * entry(rng), s * entry(rng), 1 + s * entry(rng)});
  }
  // the cases the vectorised pass leaves to the scalar path, among the others
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Sym3<double> special[] = {{0, 0, 0, 0, 0, 0}, {1, 0, 0, 1, 0, 1}, {2, 1e-110, 0, 2, 0, 2},
                                  {1e300, 1e299, 0, 2e300, 0, 3e300}, {1e-300, 0, 0, 2e-300, 1e-301, 3e-300},
                                  {1, nan, 0, 1, 0, 1}, {INFINITY, 0, 0, 1, 0, 1}};
  for (std::size_t k = 0; k < std::size(special); ++k) m[100 * k + 7] = special[k];
  std::vector<std::array<double, 3>> batch(m.size());
  eigenvalues(std::span<const Sym3<double>>(m), std::span<std::array<double, 3>>(batch));
  int differ = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const std::array<double, 3> one = eigenvalues(m[i]);
    for (std::size_t k = 0; k < 3; ++k) differ += !same(one[k], batch[i][k]);
  }
  CHECK(differ == 0);
}

TEST_CASE("point_margins: the batch gives each point's margins to the bit, kappa's as its own margin()",
          "[eigenvalues][kappa]") {
  Criteria criteria{Interval::enclose("0.5"), Interval::enclose("2")};
  criteria.kappa_max = Interval::enclose("2");
  criteria.joint_lo = std::array<Interval, 3>{Interval(-1.5), Interval(-1.5), Interval(-1.5)};
  const auto orthoglide = make_mechanism(orthoglide_spec("1"));
  const auto uranesx = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-1.2, 1.2);
  for (const Mechanism* mech : {orthoglide.get(), uranesx.get()}) {
    std::vector<Point> p(3000);
    for (Point& x : p) x = Point{coord(rng), coord(rng), mech->dimension() == 2 ? 0.0 : coord(rng)};
    std::vector<PointMargins> batch(p.size());
    point_margins(*mech, std::span<const Point>(p), criteria, std::span<PointMargins>(batch));
    int differ = 0, kappa_differ = 0, inside = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const PointMargins one = point_margins(*mech, p[i], criteria);
      const PointMargins& b = batch[i];
      differ += one.in_cylinders != b.in_cylinders;
      for (std::size_t k = 0; k < 3; ++k) differ += !same(one.psi[k], b.psi[k]) + !same(one.clearance[k], b.clearance[k]);
      differ += !same(one.lower, b.lower) + !same(one.upper, b.upper) + !same(one.joints, b.joints) +
                !same(one.kappa, b.kappa);
      if (!one.in_cylinders) continue;
      ++inside;
      for_each_constraint(criteria, [&](const Constraint& c) {
        if (c.kind() == ConstraintKind::Kappa) kappa_differ += !same(c.margin(*mech, criteria, p[i]), one.kappa);
      });
    }
    CHECK(inside > 500);
    CHECK(differ == 0);
    CHECK(kappa_differ == 0);
  }
}
