// The model against an independent, textbook computation of J = A^{-1} B
// (paper eq. (3)-(4)) with Eigen's SVD, and its interval and dual
// instantiations against the double one.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "dexcube/criterion.hpp"
#include "dexcube/models/linear_pkm.hpp"

using namespace dexcube;

namespace {

const Criteria kPaper{Interval::enclose("0.5"), Interval::enclose("2")};

// u_i = b_i - a_i for the two presets, written from the paper's geometry,
// not from the model's code: Orthoglide legs along x, y, z; UraneSX legs
// vertical with base points at radius R and platform points at radius r.
std::array<Eigen::Vector3d, 3> orthoglide_legs(const Eigen::Vector3d& p) {
  std::array<Eigen::Vector3d, 3> u;
  u[0] = {std::sqrt(1 - p.y() * p.y() - p.z() * p.z()), p.y(), p.z()};
  u[1] = {p.x(), std::sqrt(1 - p.x() * p.x() - p.z() * p.z()), p.z()};
  u[2] = {p.x(), p.y(), std::sqrt(1 - p.x() * p.x() - p.y() * p.y())};
  return u;
}

std::array<Eigen::Vector3d, 3> uranesx_legs(const Eigen::Vector3d& p, double R, double r) {
  std::array<Eigen::Vector3d, 3> u;
  for (int i = 0; i < 3; ++i) {
    const double t = 2 * M_PI * i / 3;
    const double dx = p.x() + (r - R) * std::cos(t), dy = p.y() + (r - R) * std::sin(t);
    u[i] = {dx, dy, std::sqrt(1 - dx * dx - dy * dy)};
  }
  return u;
}

// Singular values of J = A^{-1} B, ascending.
Eigen::Vector3d psi_from_jacobian(const std::array<Eigen::Vector3d, 3>& u,
                                  const std::array<Eigen::Vector3d, 3>& e) {
  Eigen::Matrix3d A, B = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    A.row(i) = u[i].transpose();
    B(i, i) = u[i].dot(e[i]);  // eta_i
  }
  const Eigen::Matrix3d J = A.inverse() * B;
  Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::Matrix3d>(J).singularValues();
  std::sort(s.data(), s.data() + 3);
  return s;
}

}  // namespace

TEST_CASE("Orthoglide is isotropic at the origin", "[model]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const PointMargins m = point_margins(*mech, {0, 0, 0}, kPaper);
  REQUIRE(m.in_cylinders);
  for (double psi : m.psi) CHECK(psi == Approx(1.0).epsilon(1e-14));
  CHECK(mech->dimension() == 3);
  const Box b = mech->workspace_bounds();
  for (int k = 0; k < 3; ++k) {
    CHECK(b[k].inf() == -1.0);
    CHECK(b[k].sup() == 1.0);
  }
}

TEST_CASE("psi from the pencil equals the singular values of A^-1 B", "[model]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-0.6, 0.6);
  const auto ortho = make_mechanism(orthoglide_spec("1"));
  const auto urane = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
  const std::array<Eigen::Vector3d, 3> axes{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                            Eigen::Vector3d::UnitZ()};
  const std::array<Eigen::Vector3d, 3> vertical{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(),
                                                Eigen::Vector3d::UnitZ()};
  int compared = 0;
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Vector3d p(coord(rng), coord(rng), coord(rng));
    const PointMargins mo = point_margins(*ortho, {p.x(), p.y(), p.z()}, kPaper);
    if (mo.in_cylinders && p.squaredNorm() < 0.9) {
      const Eigen::Vector3d s = psi_from_jacobian(orthoglide_legs(p), axes);
      for (int i = 0; i < 3; ++i) CHECK(mo.psi[i] == Approx(s[i]).epsilon(1e-9));
      ++compared;
    }
    const PointMargins mu = point_margins(*urane, {p.x(), p.y(), p.z()}, kPaper);
    if (mu.in_cylinders) {
      const Eigen::Vector3d s = psi_from_jacobian(uranesx_legs(p, 7.0 / 13, 3.0 / 26), vertical);
      for (int i = 0; i < 3; ++i) CHECK(mu.psi[i] == Approx(s[i]).epsilon(1e-9));
      ++compared;
    }
  }
  CHECK(compared > 2000);
}

TEST_CASE("UraneSX is planar: psi does not depend on z", "[model]") {
  const auto mech = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
  CHECK(mech->dimension() == 2);
  CHECK(is_thin(mech->workspace_bounds()[2]));
  const PointMargins a = point_margins(*mech, {0.1, -0.05, 0.0}, kPaper);
  const PointMargins b = point_margins(*mech, {0.1, -0.05, 7.5}, kPaper);
  for (int i = 0; i < 3; ++i) CHECK(a.psi[i] == b.psi[i]);
  // x bounds from the cylinders (x - (R - r))^2 + y^2 <= 1 and
  // (x + (R - r)/2)^2 + (y -+ (R - r) sqrt(3)/2)^2 <= 1 of paper §4.2
  const double d = 7.0 / 13 - 3.0 / 26;
  CHECK(mech->workspace_bounds()[0].inf() == Approx(d - 1));
  CHECK(mech->workspace_bounds()[0].sup() == Approx(1 - d / 2));
  CHECK(contains(mech->workspace_bounds()[0], d - 1));
  CHECK(contains(mech->workspace_bounds()[0], 1 - d / 2));
}

TEST_CASE("inverse kinematics puts every carriage at leg length from the platform", "[model]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(-0.5, 0.5);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d p(coord(rng), coord(rng), coord(rng));
    const Vec3<double> rho = mech->joints({p.x(), p.y(), p.z()});
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d a = Eigen::Vector3d::Zero();
      a[i] = rho[i];  // carriage i on axis i
      CHECK((p - a).norm() == Approx(1.0).epsilon(1e-12));
      CHECK(rho[i] < p[i]);  // branch +1: the carriage is behind the platform
    }
  }
  const Vec3<double> home = mech->joints({0, 0, 0});
  for (double r : home) CHECK(r == Approx(-1.0));
}

TEST_CASE("interval and dual evaluations enclose the double ones", "[model]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto ortho = make_mechanism(orthoglide_spec("1"));
  const auto urane = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
  int checked = 0;
  for (const Mechanism* mech : {ortho.get(), urane.get()}) {
    for (int n = 0; n < 300; ++n) {
      Box box;
      Point lo;
      double w[3];
      for (int k = 0; k < 3; ++k) {
        w[k] = 0.3 * unit(rng);
        lo[k] = -0.5 + 0.7 * unit(rng);
        box[k] = Interval(lo[k], lo[k] + w[k]);
      }
      const Vec3<DualI> pd{DualI::variable(box[0], 0), DualI::variable(box[1], 1),
                           DualI::variable(box[2], 2)};
      const LegGram<DualI> gi = mech->legs(pd);
      const LegGram<Interval> gn = mech->legs(box);
      const Vec3<DualB> pb{DualB::variable(Ball::enclose(box[0]), 0), DualB::variable(Ball::enclose(box[1]), 1),
                           DualB::variable(Ball::enclose(box[2]), 2)};
      const LegGram<DualB> gb = mech->legs(pb);
      bool inside = true;
      for (int i = 0; i < 3; ++i) inside = inside && certainly_positive(gn.clearance[i]);
      if (!inside) continue;
      for (int s = 0; s < 20; ++s) {
        const Point x{lo[0] + w[0] * unit(rng), lo[1] + w[1] * unit(rng), lo[2] + w[2] * unit(rng)};
        const Vec3<DualD> xd{DualD::variable(x[0], 0), DualD::variable(x[1], 1), DualD::variable(x[2], 2)};
        const LegGram<DualD> gd = mech->legs(xd);
        const LegGram<Interval> gx = mech->legs(thin_box(x));
        const LegGram<Ball> gxb = mech->legs(Vec3<Ball>{Ball(x[0]), Ball(x[1]), Ball(x[2])});
        for (int i = 0; i < 3; ++i) {
          REQUIRE(contains(gn.clearance[i], gd.clearance[i].v));
          REQUIRE(contains(gi.clearance[i].v, gd.clearance[i].v));
          REQUIRE(contains(gn.gram[i], gd.gram[i].v));
          REQUIRE(contains(gi.gram[i].v, gd.gram[i].v));
          REQUIRE(contains(to_interval(gb.clearance[i].v), gd.clearance[i].v));
          REQUIRE(contains(to_interval(gb.gram[i].v), gd.gram[i].v));
          // at a point, ball and interval evaluations overlap and are thin
          REQUIRE(!is_empty(intersect(to_interval(gxb.gram[i]), gx.gram[i])));
          REQUIRE(!is_empty(intersect(to_interval(gxb.clearance[i]), gx.clearance[i])));
          REQUIRE(width(to_interval(gxb.gram[i])) <= 1e-14);
          for (int k = 0; k < 3; ++k) {
            // gradient enclosures over the box contain the point gradients
            REQUIRE(contains(gi.clearance[i].d[k], gd.clearance[i].d[k]));
            REQUIRE(contains(gi.gram[i].d[k], gd.gram[i].d[k]));
            REQUIRE(contains(to_interval(gb.clearance[i].d[k]), gd.clearance[i].d[k]));
            REQUIRE(contains(to_interval(gb.gram[i].d[k]), gd.gram[i].d[k]));
          }
        }
        ++checked;
      }
    }
  }
  CHECK(checked > 2000);
}

TEST_CASE("ball gradients over narrow boxes are at most a quarter wider than interval ones", "[model]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto ortho = make_mechanism(orthoglide_spec("1"));
  double worst = 0.0;
  for (int n = 0; n < 500; ++n) {
    Vec3<DualI> pi;
    Vec3<DualB> pb;
    for (int k = 0; k < 3; ++k) {
      const double lo = -0.6 + 1.2 * unit(rng), w = 0.02 * unit(rng) + 1e-6;
      pi[k] = DualI::variable(Interval(lo, lo + w), k);
      pb[k] = DualB::variable(Ball::enclose(Interval(lo, lo + w)), k);
    }
    const LegGram<DualI> gi = ortho->legs(pi);
    const LegGram<DualB> gb = ortho->legs(pb);
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        const double wi = width(gi.gram[i].d[k]), wb = width(to_interval(gb.gram[i].d[k]));
        if (wi > 1e-6) worst = std::max(worst, wb / wi);
      }
    }
  }
  INFO("widest ball/interval ratio " << worst);
  CHECK(worst < 1.25);  // measured 1.16 (seed 5)
}

TEST_CASE("the sparse axis-aligned gradient agrees with dense dual arithmetic", "[model]") {
  // Seeding with 2 e_k takes the generic dual path; halving its gradient
  // must overlap the sparse path's enclosure and contain the point values.
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Box box{Interval(0.1, 0.15), Interval(-0.2, -0.1), Interval(0.05, 0.3)};
  Vec3<DualI> fast, dense;
  for (int k = 0; k < 3; ++k) {
    fast[k] = DualI::variable(box[k], k);
    dense[k] = DualI(box[k]);
    dense[k].d[k] = Interval(2.0);
  }
  const LegGram<DualI> a = mech->legs(fast);
  const LegGram<DualI> b = mech->legs(dense);
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      const Interval half = b.gram[i].d[k] / Interval(2.0);
      CHECK(!is_empty(intersect(a.gram[i].d[k], half)));
      // the sparse form has no worse dependency than the dense one
      CHECK(width(a.gram[i].d[k]) <= width(half) * (1 + 1e-9) + 1e-15);
    }
  }
}

TEST_CASE("bad geometry is rejected with a message", "[model]") {
  CHECK_THROWS_AS(make_mechanism(orthoglide_spec("0")), std::invalid_argument);
  CHECK_THROWS_AS(make_mechanism(orthoglide_spec("-1")), std::invalid_argument);
  PkmSpec spec = orthoglide_spec("1");
  spec.legs[1].direction = {Interval(0.0), Interval(2.0), Interval(0.0)};
  CHECK_THROWS_WITH(make_mechanism(spec), Catch::Contains("leg 2") && Catch::Contains("unit"));
  spec = orthoglide_spec("1");
  spec.legs[0].branch = 0;
  CHECK_THROWS_WITH(make_mechanism(spec), Catch::Contains("branch"));
}

TEST_CASE("the workspace bounds hold every point of the cylinders, whatever the rails' tilt", "[model]") {
  // Rails tilted towards each other: three cylinders of radius L about
  // them meet in a region that reaches past L along the axes, where the
  // old bound (L plus the offsets) cut it off. Every sampled point inside
  // all three cylinders must lie in workspace_bounds(), and the Orthoglide's
  // bounds stay exactly [-L, L]^3.
  const auto orthoglide = make_mechanism(orthoglide_spec("1"));
  for (int k = 0; k < 3; ++k) {
    CHECK(orthoglide->workspace_bounds()[k].inf() == -1.0);
    CHECK(orthoglide->workspace_bounds()[k].sup() == 1.0);
  }
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> tilt(-0.7, 0.7), offset(-0.1, 0.1), u(-2.5, 2.5);
  int beyond_one = 0;
  for (int machine = 0; machine < 20; ++machine) {
    PkmSpec spec = orthoglide_spec("1");
    spec.name = "tilted";
    spec.has_exact = false;
    for (int i = 0; i < 3; ++i) {
      std::array<double, 3> e{0.0, 0.0, 0.0};
      e[i] = 1.0;
      e[(i + 1) % 3] = tilt(rng);
      e[(i + 2) % 3] = tilt(rng);
      const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      for (int k = 0; k < 3; ++k) {
        spec.legs[i].direction[k] = Interval(e[k] / n);
        spec.legs[i].offset[k] = Interval(offset(rng));
      }
    }
    const auto mech = make_mechanism(spec);
    const Box b = mech->workspace_bounds();
    double old_reach = 0.0;  // the former bound: L + |offset|_1 over the legs
    for (int i = 0; i < 3; ++i) {
      old_reach = std::max(old_reach, 1.0 + std::fabs(spec.legs[i].offset[0].inf()) +
                                          std::fabs(spec.legs[i].offset[1].inf()) +
                                          std::fabs(spec.legs[i].offset[2].inf()));
    }
    for (int s = 0; s < 40000; ++s) {
      const Point p{u(rng), u(rng), u(rng)};
      const LegGram<double> g = mech->legs(p);
      if (!(g.clearance[0] >= 0.0 && g.clearance[1] >= 0.0 && g.clearance[2] >= 0.0)) continue;
      bool far = false;
      for (int k = 0; k < 3; ++k) {
        INFO("machine " << machine << " p = " << p[0] << " " << p[1] << " " << p[2]);
        REQUIRE(contains(b[k], p[k]));
        far = far || std::fabs(p[k]) > old_reach;
      }
      beyond_one += far ? 1 : 0;
    }
  }
  // The tilts are large enough that the workspace does reach past L plus
  // the offsets, so the test would catch the old bound.
  CHECK(beyond_one > 0);
}
