#include "dexcube/models/delta.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "dexcube/criterion.hpp"
#include "dexcube/pave.hpp"
#include "dexcube/verify.hpp"

using namespace dexcube;

namespace {

// A pick-and-place sized Delta (metres): R = 0.2, r = 0.05, arm 0.35,
// forearm 0.8 (the geometry issue 12 suggests).
std::unique_ptr<Mechanism> delta() {
  return make_delta({"delta", Interval::enclose("0.2"), Interval::enclose("0.05"), Interval::enclose("0.35"),
                     Interval::enclose("0.8")});
}

Eigen::Vector3d angles(const Mechanism& m, const Point& p) {
  const Vec3<double> t = m.joints(p);
  return {2.0 * std::atan(t[0]), 2.0 * std::atan(t[1]), 2.0 * std::atan(t[2])};
}

// Reachable points below the base, sampled.
std::vector<Point> reachable(const Mechanism& m, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> xy(-0.5, 0.5), z(-1.1, -0.2);
  std::vector<Point> out;
  while (static_cast<int>(out.size()) < count) {
    const Point p{xy(rng), xy(rng), z(rng)};
    const LegGram<double> g = m.legs(p);
    if (g.clearance[0] > 1e-4 && g.clearance[1] > 1e-4 && g.clearance[2] > 1e-4) out.push_back(p);
  }
  return out;
}

}  // namespace

TEST_CASE("Delta: each forearm has its length at the solved arm angles", "[model][delta]") {
  const auto m = delta();
  const double R = 0.2, r = 0.05, a = 0.35, f = 0.8;
  for (const Point& p : reachable(*m, 500, 1)) {
    const Eigen::Vector3d th = angles(*m, p);
    for (int i = 0; i < 3; ++i) {
      const double phi = 2.0 * M_PI * i / 3.0;
      const Eigen::Vector3d u(std::cos(phi), std::sin(phi), 0.0), zhat(0, 0, 1);
      const Eigen::Vector3d elbow = R * u + a * (std::cos(th[i]) * u - std::sin(th[i]) * zhat);
      const Eigen::Vector3d c = Eigen::Vector3d(p[0], p[1], p[2]) + r * u;
      REQUIRE(std::fabs((c - elbow).norm() - f) < 1e-12);
      // The working mode: of the two solutions theta = -phi +- acos(K / rho)
      // of x cos theta - z sin theta = K (x radial, z vertical parts of
      // c - b), the one whose elbow is farther from the vertical axis.
      const Eigen::Vector3d d = c - R * u;
      const double x = d.dot(u), z = d[2], rho = std::hypot(x, z);
      const double K = (d.squaredNorm() + a * a - f * f) / (2.0 * a);
      const double phi0 = std::atan2(z, x), spread = std::acos(K / rho);
      const double other = std::max(std::cos(-phi0 + spread), std::cos(-phi0 - spread));
      CHECK(std::fabs(std::cos(th[i]) - other) < 1e-9);
    }
  }
}

TEST_CASE("Delta: psi from the pencil equals 1 / singular values of d theta / dp", "[model][delta]") {
  // A p' = B theta' gives d theta / dp = B^-1 A = J^-1, so the transmission
  // factors are the reciprocals of its singular values; here it is
  // differentiated numerically from the inverse kinematics alone.
  const auto m = delta();
  const Criteria criteria{Interval::enclose("0.1"), Interval::enclose("1")};
  for (const Point& p : reachable(*m, 300, 2)) {
    Eigen::Matrix3d D;
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      Point hi = p, lo = p;
      hi[k] += h;
      lo[k] -= h;
      D.col(k) = (angles(*m, hi) - angles(*m, lo)) / (2.0 * h);
    }
    const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(D).singularValues();  // descending
    const PointMargins pm = point_margins(*m, p, criteria);
    REQUIRE(pm.in_cylinders);
    for (int i = 0; i < 3; ++i) {
      INFO("p = " << p[0] << " " << p[1] << " " << p[2] << ", psi_" << i + 1);
      CHECK(std::fabs(pm.psi[i] * sv[i] - 1.0) < 1e-5);
    }
  }
}

TEST_CASE("Delta: enclosures over boxes hold the point values", "[model][delta]") {
  const auto m = delta();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (const Point& c : reachable(*m, 200, 4)) {
    const double w = 0.02 * unit(rng);
    const Box box{Interval(c[0] - w, c[0] + w), Interval(c[1] - w, c[1] + w), Interval(c[2] - w, c[2] + w)};
    const LegGram<Interval> gi = m->legs(box);
    const Vec3<DualI> x{DualI::variable(box[0], 0), DualI::variable(box[1], 1), DualI::variable(box[2], 2)};
    const LegGram<DualI> gd = m->legs(x);
    const Vec3<Ball> xb{Ball::enclose(box[0]), Ball::enclose(box[1]), Ball::enclose(box[2])};
    const LegGram<Ball> gb = m->legs(xb);
    const Vec3<Interval> ti = m->joints(box);
    for (int s = 0; s < 20; ++s) {
      const Point p{box[0].inf() + 2 * w * unit(rng), box[1].inf() + 2 * w * unit(rng),
                    box[2].inf() + 2 * w * unit(rng)};
      const LegGram<double> g = m->legs(p);
      if (!(g.clearance[0] > 0 && g.clearance[1] > 0 && g.clearance[2] > 0)) continue;
      const Vec3<double> t = m->joints(p);
      for (int i = 0; i < 3; ++i) {
        REQUIRE(contains(gi.clearance[i], g.clearance[i]));
        REQUIRE(contains(gi.gram[i], g.gram[i]));
        REQUIRE(contains(gd.gram[i].v, g.gram[i]));
        REQUIRE(contains(to_interval(gb.gram[i]), g.gram[i]));
        REQUIRE(contains(ti[i], t[i]));
      }
      ++checked;
    }
  }
  CHECK(checked > 2000);
}

TEST_CASE("Delta: points no leg can reach are proven outside", "[model][delta]") {
  const auto m = delta();
  const Criteria criteria{Interval::enclose("0.15"), Interval::enclose("0.6")};
  // Too close to the base for the forearm (|d| < f - a) and too far.
  for (const Point& p : {Point{0.0, 0.0, -0.2}, Point{0.0, 0.0, -1.3}, Point{0.9, 0.0, -0.5}}) {
    const LegGram<double> g = m->legs(p);
    CHECK(std::min({g.clearance[0], g.clearance[1], g.clearance[2]}) < 0.0);
    CHECK(verify(*m, thin_box(p), criteria) == Verdict::Outside);
  }
  // And a dextrous point is proven inside.
  CHECK(verify(*m, thin_box({0.0, 0.0, -0.7}), criteria) == Verdict::Inside);
}

TEST_CASE("Delta: the paving brackets a Monte Carlo estimate of the dextrous volume", "[model][delta]") {
  const auto m = delta();
  const Criteria criteria{Interval::enclose("0.15"), Interval::enclose("0.6")};
  Box region = m->workspace_bounds();
  region[2] = Interval(region[2].inf(), 0.0);  // below the base
  PaveOptions options;
  options.accuracy = 0.02;
  options.region = region;
  options.threads = 2;
  const PaveResult r = pave(*m, criteria, options);
  REQUIRE(r.termination == Termination::Converged);
  REQUIRE(!r.inner.empty());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Every sampled point of an inner box is dextrous.
  for (std::size_t i = 0; i < r.inner.size(); i += 1 + r.inner.size() / 2000) {
    const Box& b = r.inner[i];
    const Point p{b[0].inf() + unit(rng) * width(b[0]), b[1].inf() + unit(rng) * width(b[1]),
                  b[2].inf() + unit(rng) * width(b[2])};
    REQUIRE(point_margins(*m, p, criteria).margin() >= 0.0);
  }
  double volume = 1.0;
  for (int k = 0; k < 3; ++k) volume *= width(region[k]);
  const long n = 400000;
  long hits = 0;
  for (long i = 0; i < n; ++i) {
    const Point p{region[0].inf() + unit(rng) * width(region[0]), region[1].inf() + unit(rng) * width(region[1]),
                  region[2].inf() + unit(rng) * width(region[2])};
    if (point_margins(*m, p, criteria).margin() >= 0.0) ++hits;
  }
  const double estimate = volume * static_cast<double>(hits) / n;
  const double sigma = volume * std::sqrt(static_cast<double>(hits) * (n - hits) / n) / n;
  INFO("inner " << r.inner_volume.inf() << ", boundary " << r.boundary_volume.sup() << ", Monte Carlo "
                << estimate << " +- " << sigma);
  CHECK(estimate > r.inner_volume.inf() - 4.0 * sigma);
  CHECK(estimate < r.inner_volume.sup() + r.boundary_volume.sup() + 4.0 * sigma);
  CHECK(r.inner_volume.inf() > 0.15);  // about 0.38 m^3 is dextrous
}
