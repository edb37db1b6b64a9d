// The checker's Tsai 3-UPU (solver/check/src/tsai.hpp: the unscaled
// polynomial pencil) against the machine written the solver's way, at 256
// bits in MPFR: unit leg directions n_i = w_i / |w_i|, B = I, so that
// P_lo = N N^T - lo I and P_hi = hi I - N N^T (docs/method.md §1). At
// points sampled in random boxes below the base, rho_i lies in the
// checker's enclosure, a box the checker proves inside has every sampled
// point dextrous (both scaled pencils semidefinite, rho within the
// strokes), and a box it proves outside has none.
#include <catch2/catch.hpp>
#include <mpfr.h>

#include <array>
#include <random>
#include <string>

#include "machine.hpp"

namespace {

using check::Box;
using check::I;
using check::Machine;

I lit(const char* text) {
  I x;
  REQUIRE(I::from_literal(text, x));
  return x;
}

// scenarios/tsai-3upu.toml: R 0.4, r 0.1, strokes [0.3, 0.45], psi in [0.85, 1.2].
Machine shipped_tsai() {
  Machine m;
  check::TsaiGeometry g;
  g.rr = lit("0.1") - lit("0.4");
  const I half_sqrt3 = sqrt(I(3.0)) / I(2.0);
  g.cu = {I(1.0), I(-0.5), I(-0.5)};
  g.su = {I(0.0), half_sqrt3, -half_sqrt3};
  m.tsai = g;
  std::string why;
  REQUIRE(check::finish_machine(m, why));
  m.lo = I(1.0) / sqr(lit("1.2"));
  m.hi = I(1.0) / sqr(lit("0.85"));
  check::RhoLimits rho;
  rho.lo = {lit("0.3"), lit("0.3"), lit("0.3")};
  rho.hi = {lit("0.45"), lit("0.45"), lit("0.45")};
  m.rho = rho;
  return m;
}

struct R {
  mpfr_t v;
  R() { mpfr_init2(v, 256); mpfr_set_zero(v, 1); }
  R(double d) { mpfr_init2(v, 256); mpfr_set_d(v, d, MPFR_RNDN); }  // NOLINT
  explicit R(const char* s) { mpfr_init2(v, 256); mpfr_set_str(v, s, 10, MPFR_RNDN); }
  R(const R& o) { mpfr_init2(v, 256); mpfr_set(v, o.v, MPFR_RNDN); }
  R& operator=(const R& o) { mpfr_set(v, o.v, MPFR_RNDN); return *this; }
  ~R() { mpfr_clear(v); }
  double d() const { return mpfr_get_d(v, MPFR_RNDN); }
};
R operator+(const R& a, const R& b) { R r; mpfr_add(r.v, a.v, b.v, MPFR_RNDN); return r; }
R operator-(const R& a, const R& b) { R r; mpfr_sub(r.v, a.v, b.v, MPFR_RNDN); return r; }
R operator*(const R& a, const R& b) { R r; mpfr_mul(r.v, a.v, b.v, MPFR_RNDN); return r; }
R operator/(const R& a, const R& b) { R r; mpfr_div(r.v, a.v, b.v, MPFR_RNDN); return r; }
R cos(const R& a) { R r; mpfr_cos(r.v, a.v, MPFR_RNDN); return r; }
R sin(const R& a) { R r; mpfr_sin(r.v, a.v, MPFR_RNDN); return r; }
R sqrt(const R& a) { R r; mpfr_sqrt(r.v, a.v, MPFR_RNDN); return r; }
using V = std::array<R, 3>;
R dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
using M = std::array<std::array<R, 3>, 3>;

struct Reference {
  std::array<R, 3> rho;
  M p_lo, p_hi;  // the scaled pencils
};

Reference reference(const std::array<double, 3>& point) {
  const R Rb("0.4"), r("0.1"), psi_min("0.85"), psi_max("1.2");
  R pi;
  mpfr_const_pi(pi.v, MPFR_RNDN);
  Reference out;
  std::array<V, 3> n;
  for (std::size_t i = 0; i < 3; ++i) {
    const R phi = pi * R(2.0 * static_cast<double>(i)) / R(3.0);
    const V u{cos(phi), sin(phi), R(0.0)};
    V w;
    for (std::size_t k = 0; k < 3; ++k) w[k] = R(point[k]) + r * u[k] - Rb * u[k];
    out.rho[i] = sqrt(dot(w, w));
    for (std::size_t k = 0; k < 3; ++k) n[i][k] = w[k] / out.rho[i];
  }
  const R lo = R(1.0) / (psi_max * psi_max), hi = R(1.0) / (psi_min * psi_min);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const R g = dot(n[i], n[j]);
      const R diag = i == j ? R(1.0) : R(0.0);
      out.p_lo[i][j] = g - lo * diag;
      out.p_hi[i][j] = hi * diag - g;
    }
  }
  return out;
}

bool within(const I& x, double v) { return x.inf_down() <= v && v <= x.sup_up(); }

bool semidefinite(const M& a) {
  for (std::size_t i = 0; i < 3; ++i) {
    if (a[i][i].d() < 0) return false;
    for (std::size_t j = i + 1; j < 3; ++j) {
      if ((a[i][i] * a[j][j] - a[i][j] * a[j][i]).d() < 0) return false;
    }
  }
  const R d = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
              a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  return d.d() >= 0;
}

bool dextrous(const Reference& ref) {
  for (const R& rho : ref.rho) {
    if (rho.d() < 0.3 || rho.d() > 0.45) return false;
  }
  return semidefinite(ref.p_lo) && semidefinite(ref.p_hi);
}

std::array<double, 3> sample(const Box& b, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::array<double, 3> p;
  for (std::size_t k = 0; k < 3; ++k) p[k] = b.lo[k] + unit(rng) * (b.hi[k] - b.lo[k]);
  return p;
}

Box random_box(std::mt19937_64& rng, double max_width) {
  std::uniform_real_distribution<double> xy(-0.2, 0.2), z(-0.4, -0.05), width(1e-6, max_width);
  Box b;
  for (std::size_t k = 0; k < 3; ++k) {
    const double c = k < 2 ? xy(rng) : z(rng), wd = width(rng);
    b.lo[k] = c - wd / 2;
    b.hi[k] = c + wd / 2;
  }
  return b;
}

}  // namespace

TEST_CASE("the checker's 3-UPU: rho enclosed, inside and outside boxes sound", "[check][tsai]") {
  const Machine m = shipped_tsai();
  std::mt19937_64 rng(20);
  int points = 0, inside_boxes = 0, outside_boxes = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const Box b = random_box(rng, trial % 2 ? 0.01 : 0.05);
    const std::array<I, 3> rho = check::rho_enclosure(m, b);
    const bool in = check::inside(m, b), out = check::outside(m, b);
    REQUIRE(!(in && out));
    inside_boxes += in ? 1 : 0;
    outside_boxes += out ? 1 : 0;
    for (int s = 0; s < 8; ++s) {
      const std::array<double, 3> p = sample(b, rng);
      const Reference ref = reference(p);
      INFO("point (" << p[0] << ", " << p[1] << ", " << p[2] << ")");
      for (std::size_t i = 0; i < 3; ++i) REQUIRE(within(rho[i], ref.rho[i].d()));
      if (in) REQUIRE(dextrous(ref));
      if (out) REQUIRE(!dextrous(ref));
      ++points;
    }
  }
  CHECK(points == 12000);
  CHECK(inside_boxes > 10);  // 30 with this seed
  CHECK(outside_boxes > 50);
}

TEST_CASE("the checker's 3-UPU: a box about a leg's zero length is not inside", "[check][tsai]") {
  Machine m = shipped_tsai();
  m.rho.reset();  // only the pencil and the clearance stand between the box and Inside
  m.lo = I(1.0) / sqr(lit("1000"));
  m.hi = I(1.0) / sqr(lit("0.01"));
  // w_0 = 0 at p = (R - r, 0, 0); inside also needs z <= 0 (the working mode)
  for (const double h : {1e-9, 1e-4, 1e-2}) {
    const Box b{{0.3 - h, -h, -2 * h}, {0.3 + h, h, 0.0}};
    CHECK(!check::inside(m, b));
  }
  // and above the base nothing is inside, everything outside
  const Box above{{-0.01, -0.01, 0.1}, {0.01, 0.01, 0.12}};
  CHECK(!check::inside(m, above));
  CHECK(check::outside(m, above));
}
