// CriterionVerifier (verify.hpp): each criterion of W judged alone over the
// boundary boxes of a paving, as the figures colour them. Verdict
// soundness at sampled points: a criterion proven Inside alone holds at
// every point of the box in double precision, so a box left undecided by
// one criterion only has every other one met everywhere; and that one
// criterion's margin comes near zero in the box (the box is where its
// own boundary passes); one proven Outside is violated at every point.
// Known answers: the UraneSX's paper section (psi in [0.5, 2]) is bounded
// by psi_min alone, at psi_max = 1.7 by both bounds, and the Delta under
// an arm-angle limit by that limit too.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <random>
#include <string>

#include "dexcube/constraint.hpp"
#include "dexcube/models/delta.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/pave.hpp"
#include "dexcube/trig.hpp"
#include "dexcube/verify.hpp"

using namespace dexcube;

namespace {

// The margin of one criterion at p in double precision, >= 0 iff it holds.
double margin_of(std::string_view name, const Mechanism& mech, const Criteria& c, const Point& p) {
  const PointMargins m = point_margins(mech, p, c);
  if (name == "reach") return *std::min_element(m.clearance.begin(), m.clearance.end());
  if (name == "psi_min") return m.in_cylinders ? m.lower : -1.0;
  if (name == "psi_max") return m.in_cylinders ? m.upper : -1.0;
  for (const Constraint* k : registered_constraints()) {
    if (k->name() == name) return k->margin(mech, c, p);
  }
  FAIL("no criterion " << name);
  return 0.0;
}

struct Tally {
  std::map<std::string, int> alone;  // boxes left undecided by this criterion only
  int near = 0;                      // of those, boxes where its margin comes near zero
  int conjunction = 0;               // every criterion Inside alone
  int outside = 0;                   // verdicts Outside (a criterion proven violated on the whole box)
};

// For every boundary box: 64 points (its corners, centre and random ones).
Tally check_boundary(const Mechanism& mech, const Criteria& c, const PaveResult& r, int dimension, unsigned seed) {
  const CriterionVerifier judge(mech, c);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Tally t;
  for (const Box& box : r.boundary) {
    const std::vector<CriterionVerdict> verdicts = judge(box);
    std::vector<Point> points;
    for (int corner = 0; corner < (1 << dimension); ++corner) {
      Point p = mid(box);
      for (int k = 0; k < dimension; ++k) p[k] = (corner >> k) & 1 ? box[k].sup() : box[k].inf();
      points.push_back(p);
    }
    points.push_back(mid(box));
    while (points.size() < 64) {
      Point p = mid(box);
      for (int k = 0; k < dimension; ++k) p[k] = box[k].inf() + unit(rng) * width(box[k]);
      points.push_back(p);
    }
    std::vector<std::string_view> undecided;
    for (const CriterionVerdict& v : verdicts) {
      INFO(v.name << " over [" << box[0].inf() << ", " << box[0].sup() << "] x [" << box[1].inf() << ", "
                  << box[1].sup() << "] x [" << box[2].inf() << ", " << box[2].sup() << "]");
      if (v.verdict == Verdict::Inside) {
        for (const Point& p : points) REQUIRE(margin_of(v.name, mech, c, p) >= -1e-12);
      } else {
        // Outside alone happens: the paver judged the box with gradients
        // inherited from its parents, this judge afresh over the box.
        if (v.verdict == Verdict::Outside) {
          ++t.outside;
          for (const Point& p : points) REQUIRE(margin_of(v.name, mech, c, p) <= 1e-12);
        }
        undecided.push_back(v.name);
      }
    }
    if (undecided.empty()) {
      // Then the box is inside W, each criterion being proven on it: the
      // paver's test (with gradients inherited from the box's parents)
      // was weaker than this fresh one.
      ++t.conjunction;
      REQUIRE(BoxVerifier(mech, c)(box) == Verdict::Inside);
    }
    if (undecided.size() != 1) continue;
    ++t.alone[std::string(undecided.front())];
    double lo = INFINITY, hi = -INFINITY;
    for (const Point& p : points) {
      const double m = margin_of(undecided.front(), mech, c, p);
      lo = std::min(lo, m), hi = std::max(hi, m);
    }
    // Its zero lies in the box or within a few times the margin's spread
    // over it (the enclosures' overestimation leaves such boxes undecided
    // on the Delta up to 5 spreads from psi_max's boundary).
    if (lo <= 10.0 * (hi - lo)) ++t.near;
  }
  return t;
}

int total(const Tally& t) {
  int n = 0;
  for (const auto& [name, count] : t.alone) n += count;
  return n;
}


// The UraneSX's x-y plane, paved at accuracy 0.01 over its workspace bounds.
Tally uranesx_boundary(const char* psi_max, unsigned seed) {
  const auto urane = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
  const Criteria c{Interval::enclose("0.5"), Interval::enclose(psi_max)};
  PaveOptions opt;
  opt.accuracy = 0.01;
  opt.region = urane->workspace_bounds();
  opt.threads = 2;
  const PaveResult r = pave(*urane, c, opt);
  REQUIRE(r.termination == Termination::Converged);
  REQUIRE(r.boundary.size() > 50);
  Tally t = check_boundary(*urane, c, r, 2, seed);
  INFO("psi_max " << psi_max << ": alone psi_min " << t.alone["psi_min"] << ", psi_max " << t.alone["psi_max"]
                  << ", reach " << t.alone["reach"] << ", near " << t.near << ", conjunction " << t.conjunction
                  << ", outside " << t.outside << " of " << r.boundary.size());
  CHECK(t.near == total(t));
  CHECK(t.alone["reach"] == 0);  // psi -> 0 at the cylinders: psi_min binds before the reach
  return t;
}

}  // namespace

TEST_CASE("UraneSX paving: the paper's section is bounded by psi_min alone, psi_max binds when lowered to 1.7",
          "[verify][criteria]") {
  {
    // psi in [0.5, 2]: psi_max > 2 nowhere near W in this plane (checked
    // on a grid below), so no boundary box is left undecided by it.
    Tally t = uranesx_boundary("2", 5);
    CHECK(t.alone["psi_min"] > 200);
    CHECK(t.alone["psi_max"] == 0);
    const auto urane = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
    const Criteria paper{Interval::enclose("0.5"), Interval::enclose("2")};
    int within = 0;
    for (double x = -1.0; x <= 1.0; x += 0.005) {
      for (double y = -1.0; y <= 1.0; y += 0.005) {
        const PointMargins m = point_margins(*urane, {x, y, 0.0}, paper);
        if (!m.in_cylinders || m.lower < 0.0) continue;
        ++within;
        REQUIRE(m.upper > 0.05);
      }
    }
    CHECK(within > 1000);
  }
  {
    // psi_max = 1.7 cuts W on both sides (230 boxes psi_min's, 414 psi_max's).
    Tally t = uranesx_boundary("1.7", 6);
    CHECK(t.alone["psi_min"] > 100);
    CHECK(t.alone["psi_max"] > 100);
  }
}

TEST_CASE("Delta under an arm-angle limit: boundary boxes undecided by the limit alone", "[verify][criteria][delta]") {
  const auto mech = make_delta({"delta", Interval::enclose("0.2"), Interval::enclose("0.05"),
                                Interval::enclose("0.35"), Interval::enclose("0.8")});
  Criteria c{Interval::enclose("0.15"), Interval::enclose("0.6")};
  const Interval t_lo = tan_half_enclosure(radians_from_degrees(Interval::enclose("-40")));
  const Interval t_hi = tan_half_enclosure(radians_from_degrees(Interval::enclose("70")));
  c.joint_lo = std::array<Interval, 3>{t_lo, t_lo, t_lo};
  c.joint_hi = std::array<Interval, 3>{t_hi, t_hi, t_hi};
  PaveOptions opt;
  opt.accuracy = 0.04;
  opt.region = mech->workspace_bounds();
  opt.region[2] = Interval(opt.region[2].inf(), 0.0);
  opt.threads = 2;
  const PaveResult r = pave(*mech, c, opt);
  REQUIRE(r.termination == Termination::Converged);
  Tally t = check_boundary(*mech, c, r, 3, 7);
  INFO("joint_limit " << t.alone["joint_limit"] << ", psi_min " << t.alone["psi_min"] << ", psi_max "
                      << t.alone["psi_max"] << ", near " << t.near << ", conjunction " << t.conjunction << ", outside "
                      << t.outside << " of " << r.boundary.size());
  CHECK(t.alone["joint_limit"] > 20);
  CHECK(t.near >= total(t) * 95 / 100);
}

TEST_CASE("CriterionVerifier names the criteria in order, the active constraints only", "[verify][criteria]") {
  const auto urane = make_mechanism(uranesx_spec("1", "7/13", "3/26"));
  Criteria c{Interval::enclose("0.5"), Interval::enclose("2")};
  const Box centre{Interval(-0.01, 0.01), Interval(-0.01, 0.01), Interval(0.0)};
  std::vector<std::string_view> names;
  for (const CriterionVerdict& v : CriterionVerifier(*urane, c)(centre)) {
    names.push_back(v.name);
    CHECK(v.verdict == Verdict::Inside);  // the centre is well inside W
  }
  CHECK(names == std::vector<std::string_view>{"psi_min", "psi_max", "reach"});
  c.kappa_max = Interval::enclose("1.0001");  // met only where psi_1 = psi_3
  const auto v = CriterionVerifier(*urane, c)(centre);
  REQUIRE(v.size() == 4);
  CHECK(v[3].name == "kappa");
  CHECK(v[3].verdict != Verdict::Inside);
  // Far outside the cylinders: the reach is Outside, the pencils too.
  const Box far{Interval(5.0, 5.1), Interval(5.0, 5.1), Interval(0.0)};
  const auto o = CriterionVerifier(*urane, c)(far);
  CHECK(o[2].verdict == Verdict::Outside);
  CHECK(o[0].verdict == Verdict::Outside);
  CHECK(o[1].verdict == Verdict::Outside);
}
