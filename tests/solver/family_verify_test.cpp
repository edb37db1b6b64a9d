// The mean-value form in the design parameters (docs/method.md §7): the
// slopes a model reports enclose the legs of every machine of a family and
// their derivatives, and the verdicts it gives over a family hold for
// machines sampled in it (STYLE.md kind 3), at tolerances where the
// natural enclosure could not decide.
#include <catch2/catch.hpp>
#include <random>

#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/verify.hpp"
#include "uranesx_family.hpp"

using namespace dexcube;
using namespace dexcube::test;

TEST_CASE("parameter slopes enclose the legs of sampled machines and their derivatives", "[verify][tolerance]") {
  const double t = 1e-3;
  const auto family = uranesx_family(t);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-0.3, 0.3);
  int checked = 0;
  for (int n = 0; n < 200; ++n) {
    const Point p{pos(rng), pos(rng), 0.0};
    const auto s = family->parameter_slopes(Box{Interval(p[0]), Interval(p[1]), Interval(0.0)});
    REQUIRE(s);
    const auto th = draw(rng, t);
    const LegGram<double> g = uranesx_machine(th[0], th[1], th[2])->legs(p);
    for (int i = 0; i < 3; ++i) {
      CHECK(contains(s->legs.clearance[i].v, g.clearance[i]));
      CHECK(contains(s->legs.gram[i].v, g.gram[i]));
    }
    // Derivative in R by a central difference: within the slope's
    // enclosure up to the difference's own error (about h^2 and eps/h).
    const double h = 1e-6;
    const LegGram<double> gp = uranesx_machine(th[0], th[1] + h, th[2])->legs(p);
    const LegGram<double> gm = uranesx_machine(th[0], th[1] - h, th[2])->legs(p);
    for (int i = 0; i < 3; ++i) {
      const double fd = (gp.gram[i] - gm.gram[i]) / (2 * h);
      const Interval& d = s->legs.gram[i].d[1];
      CHECK(fd >= d.inf() - 1e-6);
      CHECK(fd <= d.sup() + 1e-6);
    }
    // theta_c is the box's midpoint; deviation holds every machine's offset from it.
    const Interval T(-t, t);
    const std::array<Interval, 3> box{Interval::enclose("1") + T, Interval::enclose("7/13") + T,
                                      Interval::enclose("3/26") + T};
    for (std::size_t j = 0; j < 3; ++j) CHECK(contains(s->deviation[j], th[j] - mid(box[j])));
    ++checked;
  }
  CHECK(checked == 200);
  // Legs edited after the spec was made are not the parameters' any more:
  // no slopes, the natural enclosure.
  PkmSpec edited = uranesx_spec(Interval::enclose("1") + Interval(-t, t), Interval::enclose("7/13") + Interval(-t, t),
                                Interval::enclose("3/26") + Interval(-t, t));
  edited.legs[0].offset[0] += Interval(0.01);
  CHECK_FALSE(make_mechanism(edited)->parameter_slopes(Box{Interval(0.0), Interval(0.0), Interval(0.0)}));
  // A single machine reports none: its natural enclosure is a few ulps wide.
  CHECK_FALSE(uranesx_machine(1.0, kR, kr)->parameter_slopes(Box{Interval(0.0), Interval(0.0), Interval(0.0)}));
}

TEST_CASE("family verdicts with tolerance 1e-3 hold for sampled machines", "[verify][tolerance]") {
  const double t = 1e-3;
  const auto family = uranesx_family(t);
  const BoxVerifier verifier(*family, kPaper);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::unique_ptr<Mechanism>> machines;
  for (int c = 0; c < 8; ++c) {  // the corners of the parameter box
    machines.push_back(uranesx_machine(1.0 + ((c & 1) ? 0.999 : -0.999) * t, kR + ((c & 2) ? 0.999 : -0.999) * t,
                                       kr + ((c & 4) ? 0.999 : -0.999) * t));
  }
  for (int m = 0; m < 8; ++m) {
    const auto th = draw(rng, t);
    machines.push_back(uranesx_machine(th[0], th[1], th[2]));
  }
  int inside = 0, outside = 0;
  for (int n = 0; n < 1500; ++n) {
    const double w = std::pow(10.0, -3.0 + 2.0 * unit(rng));
    const double x = -0.6 + 1.2 * unit(rng), y = -0.6 + 1.2 * unit(rng);
    const Box b{Interval(x, x + w), Interval(y, y + w), Interval(0.0)};
    const Verdict v = verifier(b);
    if (v == Verdict::Unknown) continue;
    (v == Verdict::Inside ? inside : outside) += 1;
    for (int s = 0; s < 5; ++s) {
      const Point p{b[0].inf() + width(b[0]) * unit(rng), b[1].inf() + width(b[1]) * unit(rng), 0.0};
      for (const auto& m : machines) {
        const double margin = point_margins(*m, p, kPaper).margin();
        if (std::fabs(margin) < 1e-9) continue;
        INFO("box [" << b[0].inf() << ", " << b[0].sup() << "] x [" << b[1].inf() << ", " << b[1].sup() << "]");
        CHECK((margin > 0) == (v == Verdict::Inside));
      }
    }
  }
  CHECK(inside > 50);
  CHECK(outside > 50);
}

TEST_CASE("the mean-value form in the parameters decides the UraneSX's centre at tolerance 1e-3",
          "[verify][tolerance]") {
  // The nominal square's centre: with the natural enclosure over the family
  // det P_lo there is [-0.021, 0.039] (the true spread is 0.0018 about
  // 0.009), so the thin box was Unknown.
  const Box center{Interval(-0.013288), Interval(0.0), Interval(0.0)};
  CHECK(verify(*uranesx_family(1e-3), center, kPaper) == Verdict::Inside);
  const Box square{Interval(-0.013288 - 0.25, -0.013288 + 0.25), Interval(-0.25, 0.25), Interval(0.0)};
  CHECK(certify_inside(*uranesx_family(1e-3), square, kPaper).verdict == Verdict::Inside);
}
