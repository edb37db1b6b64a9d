// passive_cosines() of both model families against the geometry written
// out from the inverse kinematics, and its box enclosures against points.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "dexcube/models/delta.hpp"
#include "dexcube/models/linear_pkm.hpp"

using namespace dexcube;

namespace {

std::unique_ptr<Mechanism> delta() {
  return make_delta({"delta", Interval::enclose("0.2"), Interval::enclose("0.05"), Interval::enclose("0.35"),
                     Interval::enclose("0.8")});
}

Eigen::Vector3d vec(const Point& p) { return {p[0], p[1], p[2]}; }

// Every box enclosure holds the point values at sampled points of the box.
void require_enclosures(const Mechanism& m, const Point& center, double half, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Box box = cube_box(center, half, 3);
  const Vec3<Interval> c = m.passive_cosines(box);
  const Vec3<DualI> d = m.passive_cosines(Vec3<DualI>{DualI::variable(box[0], 0), DualI::variable(box[1], 1),
                                                      DualI::variable(box[2], 2)});
  for (int s = 0; s < 10; ++s) {
    const Point p{center[0] + half * unit(rng), center[1] + half * unit(rng), center[2] + half * unit(rng)};
    const Vec3<double> v = m.passive_cosines(p);
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(v[i])) continue;
      REQUIRE(contains(c[i], v[i]));
      REQUIRE(contains(d[i].v, v[i]));
    }
  }
}

}  // namespace

TEST_CASE("linear machines: the passive cosine is that of the leg and its actuator axis", "[model][passive]") {
  // The Orthoglide: carriage a_i = rho_i e_i, platform point b_i = p.
  const auto m = make_mechanism(orthoglide_spec("1"));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-0.6, 0.6);
  for (int n = 0; n < 500; ++n) {
    const Point p{coord(rng), coord(rng), coord(rng)};
    const Vec3<double> rho = m->joints(p);
    const Vec3<double> c = m->passive_cosines(p);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
      const Eigen::Vector3d leg = vec(p) - rho[i] * e;  // b_i - a_i
      REQUIRE(std::fabs(leg.norm() - 1.0) < 1e-12);
      REQUIRE(c[i] == Approx(leg.dot(e) / leg.norm()).margin(1e-12));
    }
    require_enclosures(*m, p, 0.02, rng);
  }
  // aligned at the isotropic point, where every leg lies along its axis
  const Vec3<double> at_origin = m->passive_cosines(Point{0.0, 0.0, 0.0});
  CHECK(at_origin[0] == 1.0);
  CHECK(at_origin[2] == 1.0);
}

TEST_CASE("Delta: the passive cosine is that of the forearm and the platform normal", "[model][delta][passive]") {
  const auto m = delta();
  const double R = 0.2, r = 0.05, a = 0.35, f = 0.8;
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> xy(-0.4, 0.4), z(-1.0, -0.3);
  int checked = 0;
  while (checked < 500) {
    const Point p{xy(rng), xy(rng), z(rng)};
    const LegGram<double> g = m->legs(p);
    if (!(g.clearance[0] > 1e-4 && g.clearance[1] > 1e-4 && g.clearance[2] > 1e-4)) continue;
    const Vec3<double> t = m->joints(p);
    const Vec3<double> c = m->passive_cosines(p);
    for (int i = 0; i < 3; ++i) {
      const double phi = 2.0 * M_PI * i / 3.0, theta = 2.0 * std::atan(t[i]);
      const Eigen::Vector3d u(std::cos(phi), std::sin(phi), 0.0), zhat(0, 0, 1);
      const Eigen::Vector3d elbow = R * u + a * (std::cos(theta) * u - std::sin(theta) * zhat);
      const Eigen::Vector3d joint = vec(p) + r * u;
      REQUIRE(c[i] == Approx((elbow - joint).dot(zhat) / f).margin(1e-12));
    }
    require_enclosures(*m, p, 0.01, rng);
    ++checked;
  }
}
