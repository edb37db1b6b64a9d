// The checker's Delta robot (solver/check/src/delta.hpp) against the robot
// written out a third way, with trigonometry, at 256 bits in MPFR: the arm
// angle solved from the constraint by acos, the elbow-out solution chosen
// by its distance from the vertical axis (docs/method.md §1), the forearm
// w_i = c_i - e_i and B_ii = w_i . de_i/dtheta_i built from the angle. At
// points sampled in random boxes, every value lies in the checker's
// enclosure of the box, and the inside / outside verdicts hold at the points;
// the same for t_i = tan(theta_i / 2) and the theta limits, and for the
// passive limits' margins (of the Delta and of the Orthoglide).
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

// scenarios/delta.toml: R 0.2, r 0.05, a 0.35, f 0.8, psi in [0.15, 0.6].
Machine shipped_delta() {
  Machine m;
  check::DeltaGeometry g;
  g.rr = lit("0.05") - lit("0.2");
  g.a = lit("0.35");
  g.f = lit("0.8");
  const I half_sqrt3 = sqrt(I(3.0)) / I(2.0);
  g.cu = {I(1.0), I(-0.5), I(-0.5)};
  g.su = {I(0.0), half_sqrt3, -half_sqrt3};
  m.delta = g;
  std::string why;
  REQUIRE(check::finish_machine(m, why));
  m.lo = I(1.0) / sqr(lit("0.6"));
  m.hi = I(1.0) / sqr(lit("0.15"));
  return m;
}

// 256-bit scalars with value semantics, enough for the reference below.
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
R acos(const R& a) { R r; mpfr_acos(r.v, a.v, MPFR_RNDN); return r; }
R atan2(const R& y, const R& x) { R r; mpfr_atan2(r.v, y.v, x.v, MPFR_RNDN); return r; }
R sqrt(const R& a) { R r; mpfr_sqrt(r.v, a.v, MPFR_RNDN); return r; }
R tan(const R& a) { R r; mpfr_tan(r.v, a.v, MPFR_RNDN); return r; }
using V = std::array<R, 3>;
R dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

struct Reference {
  bool reachable = true;
  std::array<R, 3> clearance;  // B_ii^2
  std::array<R, 3> theta;
  std::array<R, 3> forearm_z;  // (c_i - e_i) . z
  std::array<std::array<R, 3>, 3> p_lo, p_hi;
};

Reference reference(const std::array<double, 3>& point) {
  const R Rb("0.2"), r("0.05"), a("0.35"), f("0.8"), psi_min("0.15"), psi_max("0.6");
  R pi;
  mpfr_const_pi(pi.v, MPFR_RNDN);
  Reference out;
  std::array<V, 3> w;
  for (std::size_t i = 0; i < 3; ++i) {
    const R phi = pi * R(2.0 * static_cast<double>(i)) / R(3.0);
    const V u{cos(phi), sin(phi), R(0.0)}, zh{R(0.0), R(0.0), R(1.0)};
    V b, c, d;
    for (std::size_t k = 0; k < 3; ++k) {
      b[k] = Rb * u[k];
      c[k] = R(point[k]) + r * u[k];
      d[k] = c[k] - b[k];
    }
    const R x = dot(d, u), z = d[2];
    const R rho = sqrt(x * x + z * z);
    const R Q = (dot(d, d) + a * a - f * f) / R(2.0);
    // x cos(theta) - z sin(theta) = rho cos(theta + alpha) = Q / a
    const R ratio = Q / (a * rho);
    if (mpfr_cmpabs_ui(ratio.v, 1) > 0) {
      out.reachable = false;
      return out;
    }
    const R alpha = atan2(z, x), beta = acos(ratio);
    const R t1 = R(0.0) - alpha + beta, t2 = R(0.0) - alpha - beta;
    // elbow-out: the elbow's radial part a cos(theta) is the larger
    const R theta = mpfr_greater_p(cos(t1).v, cos(t2).v) ? t1 : t2;
    out.theta[i] = theta;
    V e, de;
    for (std::size_t k = 0; k < 3; ++k) {
      e[k] = b[k] + a * (cos(theta) * u[k] - sin(theta) * zh[k]);
      de[k] = a * (R(0.0) - sin(theta) * u[k] - cos(theta) * zh[k]);
      w[i][k] = c[k] - e[k];
    }
    // the solved angle closes the leg: |w_i| = f
    REQUIRE(std::fabs((dot(w[i], w[i]) - f * f).d()) < 1e-60);
    out.forearm_z[i] = w[i][2];
    const R B = dot(w[i], de);
    out.clearance[i] = B * B;
  }
  const R lo = R(1.0) / (psi_max * psi_max), hi = R(1.0) / (psi_min * psi_min);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const R g = dot(w[i], w[j]);
      const R diag = i == j ? out.clearance[i] : R(0.0);
      out.p_lo[i][j] = g - lo * diag;
      out.p_hi[i][j] = hi * diag - g;
    }
  }
  return out;
}

bool within(const I& x, double v) { return x.inf_down() <= v && v <= x.sup_up(); }

double det3(const std::array<std::array<R, 3>, 3>& a) {
  const R d = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
              a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  return d.d();
}

// Every principal minor >= 0 (semidefinite).
bool semidefinite(const std::array<std::array<R, 3>, 3>& a) {
  for (std::size_t i = 0; i < 3; ++i) {
    if (a[i][i].d() < 0) return false;
    for (std::size_t j = i + 1; j < 3; ++j) {
      if ((a[i][i] * a[j][j] - a[i][j] * a[j][i]).d() < 0) return false;
    }
  }
  return det3(a) >= 0;
}

std::array<double, 3> sample(const Box& b, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::array<double, 3> p;
  for (std::size_t k = 0; k < 3; ++k) p[k] = b.lo[k] + unit(rng) * (b.hi[k] - b.lo[k]);
  return p;
}

Box random_box(std::mt19937_64& rng, double max_width) {
  std::uniform_real_distribution<double> xy(-0.5, 0.5), z(-1.1, -0.2), width(1e-6, max_width);
  Box b;
  for (std::size_t k = 0; k < 3; ++k) {
    const double c = k < 2 ? xy(rng) : z(rng), wd = width(rng);
    b.lo[k] = c - wd / 2;
    b.hi[k] = c + wd / 2;
  }
  return b;
}

}  // namespace

TEST_CASE("the checker's Delta encloses B_ii^2 and the pencils at every sampled point", "[check][delta]") {
  const Machine m = shipped_delta();
  std::mt19937_64 rng(12);
  int clear = 0, pencils = 0, unreachable = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Box b = random_box(rng, 0.2);
    const std::array<I, 3> c = check::clearance_enclosure(m, b);
    const bool reaches = c[0].certainly_positive() && c[1].certainly_positive() && c[2].certainly_positive();
    std::array<std::array<std::array<I, 3>, 3>, 2> P;
    std::array<I, 2> det;
    if (reaches) {
      for (int which = 0; which < 2; ++which) {
        P[static_cast<std::size_t>(which)] = check::pencil_enclosure(m, b, which);
        det[static_cast<std::size_t>(which)] = check::det_pencil_enclosure(m, b, which);
      }
    }
    for (int s = 0; s < 10; ++s) {
      const std::array<double, 3> p = sample(b, rng);
      const Reference ref = reference(p);
      if (!ref.reachable) {
        ++unreachable;
        continue;
      }
      INFO("point (" << p[0] << ", " << p[1] << ", " << p[2] << ")");
      for (std::size_t i = 0; i < 3; ++i) CHECK(within(c[i], ref.clearance[i].d()));
      ++clear;
      if (!reaches) continue;
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) {
          CHECK(within(P[0][i][j], ref.p_lo[i][j].d()));
          CHECK(within(P[1][i][j], ref.p_hi[i][j].d()));
        }
      }
      CHECK(within(det[0], det3(ref.p_lo)));
      CHECK(within(det[1], det3(ref.p_hi)));
      ++pencils;
    }
  }
  CHECK(clear > 3000);
  CHECK(pencils > 2000);
  CHECK(unreachable > 50);  // the boxes also meet the boundary of the reach
}

TEST_CASE("the checker's Delta verdicts hold at the points of the box", "[check][delta]") {
  const Machine m = shipped_delta();
  std::mt19937_64 rng(5);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Box b = random_box(rng, 0.05);
    const bool in = check::inside(m, b), out = check::outside(m, b);
    REQUIRE_FALSE((in && out));
    if (!in && !out) continue;
    in ? ++inside : ++outside;
    for (int s = 0; s < 10; ++s) {
      const std::array<double, 3> p = sample(b, rng);
      const Reference ref = reference(p);
      INFO((in ? "inside" : "outside") << " box, point (" << p[0] << ", " << p[1] << ", " << p[2] << ")");
      if (in) {
        REQUIRE(ref.reachable);
        CHECK(semidefinite(ref.p_lo));
        CHECK(semidefinite(ref.p_hi));
      } else {
        CHECK((!ref.reachable || !semidefinite(ref.p_lo) || !semidefinite(ref.p_hi)));
      }
    }
  }
  CHECK(inside > 100);
  CHECK(outside > 100);
}

TEST_CASE("the checker's Delta: the working mode lies below the base", "[check][delta]") {
  const Machine m = shipped_delta();
  // (0, 0, -0.7) is inside W (the shipped cube's centre is near it); its
  // mirror above the base plane is not the working mode.
  const Box below{{-0.01, -0.01, -0.71}, {0.01, 0.01, -0.69}};
  const Box above{{-0.01, -0.01, 0.69}, {0.01, 0.01, 0.71}};
  CHECK(check::inside(m, below));
  CHECK_FALSE(check::inside(m, above));
  CHECK(check::outside(m, above));
  // a box across the base plane is neither
  const Box across{{-0.01, -0.01, -0.01}, {0.01, 0.01, 0.01}};
  CHECK_FALSE(check::inside(m, across));
  // the bounds hold the reach: |d_i| <= a + f = 1.15 about (R - r) u_i
  const Box w = check::workspace_bounds(m);
  CHECK(w.hi[2] == 0.0);
  CHECK(w.lo[2] <= -1.15);
  CHECK(w.lo[2] > -1.1501);
  CHECK(w.lo[0] <= -1.0);
  CHECK(w.lo[0] > -1.0001);
  CHECK(w.hi[0] >= 1.075);
  CHECK(w.hi[0] < 1.0751);
}

TEST_CASE("the checker's t_i = tan(theta_i / 2) holds the arm angles' half tangents", "[check][delta][theta]") {
  const Machine m = shipped_delta();
  std::mt19937_64 rng(21);
  int checked = 0, mean_value = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Box b = random_box(rng, 0.2);
    const std::array<I, 3> t = check::half_angle_enclosure(m, b);
    const std::array<I, 3> c = check::clearance_enclosure(m, b);
    for (std::size_t i = 0; i < 3; ++i) mean_value += c[i].certainly_positive() ? 1 : 0;
    for (int s = 0; s < 10; ++s) {
      const std::array<double, 3> p = sample(b, rng);
      const Reference ref = reference(p);
      if (!ref.reachable) continue;
      INFO("point (" << p[0] << ", " << p[1] << ", " << p[2] << ")");
      for (std::size_t i = 0; i < 3; ++i) {
        REQUIRE_FALSE(t[i].is_empty());
        CHECK(within(t[i], tan(ref.theta[i] * R(0.5)).d()));
      }
      ++checked;
    }
  }
  CHECK(checked > 3000);
  CHECK(mean_value > 500);  // (box, leg) pairs that leg reaches throughout, with the mean-value form
}

TEST_CASE("the theta limit tests: inside needs t within, outside follows from t beyond", "[check][delta][theta]") {
  Machine m = shipped_delta();
  const Box small{{-0.01, -0.01, -0.71}, {0.01, 0.01, -0.69}};
  const std::array<double, 3> center{0.0, 0.0, -0.7};
  const Reference ref = reference(center);
  const double t0 = tan(ref.theta[0] * R(0.5)).d();
  const std::array<I, 3> t = check::half_angle_enclosure(m, small);
  CHECK(within(t[0], t0));
  CHECK(t[0].sup_up() - t[0].inf_down() < 0.1);  // about 6 rad/m at psi ~ 0.15-0.6 m/rad
  REQUIRE(check::inside(m, small));
  const double wide = 10.0;
  m.theta = check::ThetaLimits{{I(-wide), I(-wide), I(-wide)}, {I(wide), I(wide), I(wide)}};
  CHECK(check::inside(m, small));
  CHECK_FALSE(check::outside(m, small));
  // a limit through t_1's range decides nothing
  check::ThetaLimits cut = *m.theta;
  cut.hi[0] = I(t0);
  m.theta = cut;
  CHECK_FALSE(check::inside(m, small));
  CHECK_FALSE(check::outside(m, small));
  // a limit below the whole range: every point of the box is beyond it
  cut.hi[0] = I(t[0].inf_down() - 1e-3);
  cut.lo[0] = I(-wide);
  m.theta = cut;
  CHECK(check::outside(m, small));
  cut.hi[0] = I(wide);
  cut.lo[0] = I(t[0].sup_up() + 1e-3);
  m.theta = cut;
  CHECK(check::outside(m, small));
}

TEST_CASE("the passive limits' margins hold -u_i[2] - f cos(max) and c_i - L^2 cos^2(max)", "[check][passive]") {
  Machine delta = shipped_delta();
  R deg;
  mpfr_const_pi(deg.v, MPFR_RNDN);
  const R cos_max = cos(R(40.0) * deg / R(180.0));
  delta.passive_cos = cos(I(40.0) * I::pi() / I(180.0));
  // The Orthoglide, L = 1: c_i = 1 - |p|^2 + p_i^2.
  Machine ortho;
  for (std::size_t i = 0; i < 3; ++i) {
    ortho.legs[i] = {{I(0.0), I(0.0), I(0.0)}, {I(0.0), I(0.0), I(0.0)}, I(1.0), 1};
    ortho.legs[i].e[i] = I(1.0);
  }
  std::string why;
  REQUIRE(check::finish_machine(ortho, why));
  ortho.lo = I(1.0) / sqr(I(2.0));
  ortho.hi = I(1.0) / sqr(I(0.5));
  ortho.passive_cos = delta.passive_cos;
  std::mt19937_64 rng(40);
  std::uniform_real_distribution<double> center(-0.9, 0.9), width(1e-6, 0.3);
  int checked = 0, beyond = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Box bd = random_box(rng, 0.2);
    const std::array<I, 3> gd = check::passive_margin_enclosure(delta, bd);
    Box bo;
    for (std::size_t k = 0; k < 3; ++k) {
      const double c = center(rng), w = width(rng);
      bo.lo[k] = c - w / 2;
      bo.hi[k] = c + w / 2;
    }
    const std::array<I, 3> go = check::passive_margin_enclosure(ortho, bo);
    for (int s = 0; s < 10; ++s) {
      const std::array<double, 3> p = sample(bd, rng);
      const Reference ref = reference(p);
      if (ref.reachable) {
        INFO("Delta, point (" << p[0] << ", " << p[1] << ", " << p[2] << ")");
        for (std::size_t i = 0; i < 3; ++i) {
          const R margin = R(0.0) - ref.forearm_z[i] - R("0.8") * cos_max;
          CHECK(within(gd[i], margin.d()));
          beyond += margin.d() < 0 ? 1 : 0;
        }
        ++checked;
      }
      const std::array<double, 3> q = sample(bo, rng);
      const R n2 = R(q[0]) * R(q[0]) + R(q[1]) * R(q[1]) + R(q[2]) * R(q[2]);
      for (std::size_t i = 0; i < 3; ++i) {
        const R c = R(1.0) - n2 + R(q[i]) * R(q[i]);
        if (c.d() < 0) continue;  // outside cylinder i: no passive angle
        INFO("Orthoglide, point (" << q[0] << ", " << q[1] << ", " << q[2] << ")");
        CHECK(within(go[i], (c - cos_max * cos_max).d()));
        ++checked;
      }
    }
  }
  CHECK(checked > 8000);
  CHECK(beyond > 100);  // the limit cuts the sampled region
  // At (0, 0, -0.7) every forearm is 38.04 degrees from the vertical
  // (cos 0.7876, python3 with the formulas of docs/method.md §1): within
  // 40, beyond 30.
  const Box small{{-0.005, -0.005, -0.705}, {0.005, 0.005, -0.695}};
  CHECK(check::inside(delta, small));
  delta.passive_cos = cos(I(30.0) * I::pi() / I(180.0));
  CHECK_FALSE(check::inside(delta, small));
  CHECK(check::outside(delta, small));
}
