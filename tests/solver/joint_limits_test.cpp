// Joint limits beyond the linear actuators' strokes (issue 12): the Delta's
// arm angles, mapped to its joints t = tan(theta / 2) through trig.hpp, and
// the passive joint angles (mechanism.hpp, passive_cosines). Verdicts are
// checked at sampled points; the cube under an arm-angle limit narrower
// than the unlimited cube's range must shrink and be certified.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "dexcube/largest_cube.hpp"
#include "dexcube/models/delta.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/trig.hpp"
#include "dexcube/verify.hpp"

using namespace dexcube;

namespace {

std::unique_ptr<Mechanism> delta() {
  return make_delta({"delta", Interval::enclose("0.2"), Interval::enclose("0.05"), Interval::enclose("0.35"),
                     Interval::enclose("0.8")});
}

// theta_i in [lo, hi] degrees for every arm, as the scenario loader maps it.
Criteria delta_theta_limits(const char* lo, const char* hi) {
  Criteria c{Interval::enclose("0.15"), Interval::enclose("0.6")};
  const Interval t_lo = tan_half_enclosure(radians_from_degrees(Interval::enclose(lo)));
  const Interval t_hi = tan_half_enclosure(radians_from_degrees(Interval::enclose(hi)));
  c.joint_lo = std::array<Interval, 3>{t_lo, t_lo, t_lo};
  c.joint_hi = std::array<Interval, 3>{t_hi, t_hi, t_hi};
  return c;
}

double degrees(double t) { return 2.0 * std::atan(t) * 180.0 / M_PI; }

struct Tally {
  int inside = 0, outside = 0;
};

// Boxes of half width up to `half` about centres in `region`: every sampled
// point of an Inside box satisfies every criterion and limit in double
// precision, and no sampled point of an Outside box does. `limits_held`
// checks the limits alone, in the angles the scenario states.
template <class Check>
Tally sample(const Mechanism& mech, const Criteria& c, const Box& region, double half, unsigned seed, Check limits_held) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  Tally tally;
  for (int b = 0; b < 3000; ++b) {
    Point m;
    for (int k = 0; k < 3; ++k) m[k] = mid(region[k]) + rad(region[k]) * unit(rng);
    const double h = half * fraction(rng);
    const Box box = cube_box(m, h, 3);
    const Verdict v = verify(mech, box, c);
    if (v == Verdict::Unknown) continue;
    (v == Verdict::Inside ? tally.inside : tally.outside) += 1;
    for (int s = 0; s < 20; ++s) {
      const Point p{m[0] + h * unit(rng), m[1] + h * unit(rng), m[2] + h * unit(rng)};
      const PointMargins pm = point_margins(mech, p, c);
      INFO("box about " << m[0] << " " << m[1] << " " << m[2] << " half " << h);
      if (v == Verdict::Inside) {
        REQUIRE(pm.margin() >= 0.0);
        REQUIRE(limits_held(p));
      }
      if (v == Verdict::Outside) REQUIRE(pm.margin() <= 0.0);
    }
  }
  return tally;
}

}  // namespace

TEST_CASE("Delta arm-angle limits: verdicts hold at sampled points", "[verify][limits][delta]") {
  const auto mech = delta();
  const Criteria c = delta_theta_limits("-40", "70");
  const Box region{Interval(-0.4, 0.4), Interval(-0.4, 0.4), Interval(-1.0, -0.4)};
  const Tally t = sample(*mech, c, region, 0.04, 23, [&](const Point& p) {
    // the angles themselves, through atan in double precision
    const Vec3<double> q = mech->joints(p);
    for (int i = 0; i < 3; ++i) {
      if (!(degrees(q[i]) >= -40.0 - 1e-9 && degrees(q[i]) <= 70.0 + 1e-9)) return false;
    }
    return true;
  });
  CHECK(t.inside > 100);
  CHECK(t.outside > 100);
}

TEST_CASE("Delta under an arm-angle limit: a smaller cube, certified, within the limits", "[largest_cube][limits][delta]") {
  // Unlimited, the cube's arms sweep theta_1 in [-52.5, 83.8] degrees and
  // theta_2, theta_3 in [-62.6, 93.2] (scenarios/delta.toml); [-40, 70] cuts both.
  const auto mech = delta();
  const Criteria limited = delta_theta_limits("-40", "70");
  Box region = mech->workspace_bounds();
  region[2] = Interval(region[2].inf(), 0.0);
  LargestCubeOptions options;
  options.accuracy = 1e-3;
  options.region = region;
  options.threads = 2;
  options.time_limit = 60.0;
  const LargestCubeResult r = largest_cube(*mech, limited, options);
  REQUIRE(r.termination == Termination::Converged);
  REQUIRE(r.edge_upper - r.edge <= 1e-3);
  CHECK(r.edge > 0.1);
  CHECK(r.edge < 0.3538 - 0.005);  // 0.3438
  const Box cube = cube_box(r.center.value(), 0.5 * r.edge, 3);
  CHECK(certify_inside(*mech, cube, limited).verdict == Verdict::Inside);
  // The arm angles at sampled points of the cube, in double precision (the
  // search's joint_ranges enclose t over the whole cube at once and are
  // wider than the limits; the proof is the bisection's).
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int s = 0; s < 2000; ++s) {
    const Point p{r.center.value()[0] + 0.5 * r.edge * unit(rng), r.center.value()[1] + 0.5 * r.edge * unit(rng),
                  r.center.value()[2] + 0.5 * r.edge * unit(rng)};
    const Vec3<double> t = mech->joints(p);
    for (int i = 0; i < 3; ++i) {
      REQUIRE(degrees(t[i]) >= -40.0 - 1e-9);
      REQUIRE(degrees(t[i]) <= 70.0 + 1e-9);
    }
  }
  // The unlimited optimum is refuted under the limits.
  CHECK(certify_inside(*mech, cube_box({-0.000858, 0.0, -0.713454}, 0.5 * 0.353825, 3), limited).verdict !=
        Verdict::Inside);
}

TEST_CASE("passive joint limits: verdicts hold at sampled points", "[verify][limits][passive]") {
  SECTION("Orthoglide: every leg within 35 degrees of its actuator axis") {
    const auto mech = make_mechanism(orthoglide_spec("1"));
    Criteria c{Interval::enclose("0.5"), Interval::enclose("2")};
    c.passive_cos_min = cos_enclosure(radians_from_degrees(Interval(35.0)));
    const Box region{Interval(-0.7, 0.7), Interval(-0.7, 0.7), Interval(-0.7, 0.7)};
    const Tally t = sample(*mech, c, region, 0.05, 31, [](const Point& p) {
      // leg i along axis i: |q_i perp| <= L sin(35 degrees)
      for (int i = 0; i < 3; ++i) {
        const double perp = std::hypot(p[(i + 1) % 3], p[(i + 2) % 3]);
        if (!(perp <= std::sin(35.0 * M_PI / 180.0) + 1e-12)) return false;
      }
      return true;
    });
    CHECK(t.inside > 100);
    CHECK(t.outside > 100);
  }
  SECTION("Delta: every forearm within 50 degrees of the platform normal") {
    const auto mech = delta();
    Criteria c{Interval::enclose("0.15"), Interval::enclose("0.6")};
    c.passive_cos_min = cos_enclosure(radians_from_degrees(Interval(50.0)));
    const Box region{Interval(-0.25, 0.25), Interval(-0.25, 0.25), Interval(-1.05, -0.55)};
    const Tally t = sample(*mech, c, region, 0.04, 37, [&](const Point& p) {
      const Vec3<double> cosines = mech->passive_cosines(p);
      for (int i = 0; i < 3; ++i) {
        if (!(std::acos(std::min(cosines[i], 1.0)) <= 50.0 * M_PI / 180.0 + 1e-9)) return false;
      }
      return true;
    });
    CHECK(t.inside > 100);
    CHECK(t.outside > 100);
  }
}

TEST_CASE("a passive limit shrinks the Orthoglide's cube, certified", "[largest_cube][limits][passive]") {
  // Unlimited, the cube (edge 0.6438) tilts legs by up to about 55 degrees.
  const auto mech = make_mechanism(orthoglide_spec("1"));
  Criteria c{Interval::enclose("0.5"), Interval::enclose("2")};
  c.passive_cos_min = cos_enclosure(radians_from_degrees(Interval(30.0)));
  LargestCubeOptions options;
  options.accuracy = 1e-3;
  options.threads = 2;
  options.time_limit = 60.0;
  const LargestCubeResult r = largest_cube(*mech, c, options);
  REQUIRE(r.termination == Termination::Converged);
  CHECK(r.edge > 0.2);
  CHECK(r.edge < 0.6438 - 0.05);
  CHECK(certify_inside(*mech, cube_box(r.center.value(), 0.5 * r.edge, 3), c).verdict == Verdict::Inside);
  // In the cube no point has |q_i perp| > L sin 30 = 1/2: the corner
  // farthest from each axis is within 1/2 of it.
  for (int i = 0; i < 3; ++i) {
    const double far = std::hypot(std::fabs(r.center.value()[(i + 1) % 3]) + 0.5 * r.edge,
                                  std::fabs(r.center.value()[(i + 2) % 3]) + 0.5 * r.edge);
    CHECK(far <= 0.5 + 1e-9);
  }
}
