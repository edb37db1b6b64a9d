// The second-order form in the parameters at a box centre and the
// mean-value form in the parameters of the gradients over a box
// (docs/method.md §7): the enclosures a model reports hold for sampled
// machines, and the verdicts they allow over a family near the
// Orthoglide's contacts hold for its corner machines and random ones.
#include <catch2/catch.hpp>
#include <random>

#include "dexcube/models/delta.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/verify.hpp"
#include "uranesx_family.hpp"

using namespace dexcube;
using namespace dexcube::test;

namespace {

// The legs' quantity n (clearance 0-2, gram 3-5) of a LegGram.
template <class T>
const T& part(const LegGram<T>& g, int n) {
  return n < 3 ? g.clearance[n] : g.gram[n - 3];
}

}  // namespace

TEST_CASE("the second-order form's parts hold for sampled machines", "[verify][tolerance]") {
  const double t = 1e-3;
  const auto family = uranesx_family(t);
  const std::array<double, 3> center{1.0, kR, kr};  // theta_c, to rounding
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-0.3, 0.3);
  for (int n = 0; n < 100; ++n) {
    const Point p{pos(rng), pos(rng), 0.0};
    const auto s = family->parameter_taylor(Box{Interval(p[0]), Interval(p[1]), Interval(0.0)});
    REQUIRE(s);
    const auto th = draw(rng, t);
    const LegGram<double> g = uranesx_machine(th)->legs(p);
    const LegGram<double> gc = uranesx_machine(center)->legs(p);
    for (int q = 0; q < 6; ++q) {
      CHECK(contains(part(s->over_family, q).v.v, part(g, q)));
      // the centre machine's value, to the rounding of 7/13 and 3/26
      CHECK(std::fabs(part(gc, q) - mid(part(s->at_center, q).v)) < 1e-12);
    }
    // First derivatives at theta_c and second derivatives over the family
    // by central differences in R (j = 1), within their errors.
    const double h = 1e-4;
    auto shifted = [&](const std::array<double, 3>& at, double dr) {
      return uranesx_machine({at[0], at[1] + dr, at[2]})->legs(p);
    };
    const LegGram<double> cp = shifted(center, h), cm = shifted(center, -h);
    const LegGram<double> tp = shifted(th, h), tm = shifted(th, -h), t0 = shifted(th, 0.0);
    for (int q = 0; q < 6; ++q) {
      const double d1 = (part(cp, q) - part(cm, q)) / (2 * h);
      const Interval& e1 = part(s->at_center, q).d[1];
      CHECK(d1 >= e1.inf() - 1e-6);
      CHECK(d1 <= e1.sup() + 1e-6);
      const double d2 = (part(tp, q) - 2 * part(t0, q) + part(tm, q)) / (h * h);
      const Interval& e2 = part(s->over_family, q).d[1].d[1];
      CHECK(d2 >= e2.inf() - 1e-4);
      CHECK(d2 <= e2.sup() + 1e-4);
    }
  }
}

TEST_CASE("the gradient slopes over a box hold for sampled machines and points", "[verify][tolerance]") {
  const double t = 1e-3;
  const auto family = uranesx_family(t);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> pos(-0.3, 0.3), unit(0.0, 1.0);
  for (int n = 0; n < 100; ++n) {
    const double x = pos(rng), y = pos(rng), w = 0.02;
    const Box box{Interval(x, x + w), Interval(y, y + w), Interval(0.0)};
    const auto s = family->parameter_gradient_slopes(box);
    REQUIRE(s);
    const auto th = draw(rng, t);
    const Point p{x + w * unit(rng), y + w * unit(rng), 0.0};
    const auto machine = uranesx_machine(th);
    const LegGram<DualD> g = machine->legs(Vec3<DualD>{DualD::variable(p[0], 0), DualD::variable(p[1], 1), DualD(0.0)});
    for (int q = 0; q < 6; ++q) {
      CHECK(contains(part(s->legs, q).v.v, part(g, q).v));
      for (int k = 0; k < 2; ++k) CHECK(contains(part(s->legs, q).d[k].v, part(g, q).d[k]));
    }
    const auto center = uranesx_machine({1.0, kR, kr});
    const LegGram<double> gc = center->legs(p);
    for (int q = 0; q < 6; ++q) {
      const Interval& e = part(s->center_legs, q).v;
      CHECK(part(gc, q) >= e.inf() - 1e-12);
      CHECK(part(gc, q) <= e.sup() + 1e-12);
    }
  }
  // A box leaving a cylinder for some machine: no slopes (not smooth there).
  CHECK_FALSE(family->parameter_gradient_slopes(Box{Interval(1.3, 1.4), Interval(0.0, 0.1), Interval(0.0)}));
}

TEST_CASE("family verdicts near the Orthoglide's contacts hold for its machines", "[verify][tolerance]") {
  for (const double t : {1e-3, 1e-2}) {
    const auto family = make_mechanism(orthoglide_spec(Interval::enclose("1") + Interval(-t, t)));
    const BoxVerifier verifier(*family, kPaper);
    std::vector<std::unique_ptr<Mechanism>> machines;
    for (const double L : {1.0 - 0.999 * t, 1.0 + 0.999 * t, 1.0}) {
      machines.push_back(make_mechanism(orthoglide_spec(Interval(L))));
    }
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int m = 0; m < 4; ++m) {
      machines.push_back(make_mechanism(orthoglide_spec(Interval(1.0 + (2 * unit(rng) - 1) * 0.999 * t))));
    }
    int inside = 0, outside = 0;
    for (int n = 0; n < 1500; ++n) {
      // Boxes about the diagonal where the largest cube's corners touch
      // W's boundary (psi_max at (0.41, 0.41, 0.41), psi_min at -0.24).
      const double w = std::pow(10.0, -4.0 + 2.5 * unit(rng));
      const double a = (n % 2 == 0 ? 0.38 : -0.27) + 0.06 * unit(rng);
      Box b;
      for (int k = 0; k < 3; ++k) {
        const double lo = a + 0.01 * (unit(rng) - 0.5);
        b[k] = Interval(lo, lo + w);
      }
      const Verdict v = verifier(b);
      if (v == Verdict::Unknown) continue;
      (v == Verdict::Inside ? inside : outside) += 1;
      for (int s = 0; s < 5; ++s) {
        const Point p{b[0].inf() + width(b[0]) * unit(rng), b[1].inf() + width(b[1]) * unit(rng),
                      b[2].inf() + width(b[2]) * unit(rng)};
        for (const auto& m : machines) {
          const double margin = point_margins(*m, p, kPaper).margin();
          if (std::fabs(margin) < 1e-9) continue;
          INFO("tolerance " << t << ", box from " << b[0].inf() << ", " << b[1].inf() << ", " << b[2].inf()
                            << " wide " << w);
          CHECK((margin > 0) == (v == Verdict::Inside));
        }
      }
    }
    INFO("tolerance " << t);
    CHECK(inside > 100);
    CHECK(outside > 100);
  }
}

TEST_CASE("the forms in the parameters certify the Orthoglide's cube almost as on one machine",
          "[verify][tolerance]") {
  // Edge 0.640 about the nominal centre: every machine L in [0.999, 1.001]
  // has it (the shortest one's optimum is 0.6432). With the first-order
  // form at the centre and natural gradients over the family alone,
  // 2 million verifications did not prove it.
  const auto family = make_mechanism(orthoglide_spec(Interval::enclose("1") + Interval(-1e-3, 1e-3)));
  const Box cube = cube_box({0.0862, 0.0862, 0.0862}, 0.320, 3);
  CertifyOptions options;
  options.max_boxes = 50'000;
  const CertifyResult r = certify_inside(*family, cube, kPaper, options);
  CHECK(r.verdict == Verdict::Inside);
  CHECK(r.boxes < 20'000);
}

namespace {

// The Delta of scenarios/delta.toml with tolerance t on every length, and
// one of its machines.
std::unique_ptr<Mechanism> delta_family(double ta, double t_rest) {
  const Interval A(-ta, ta), T(-t_rest, t_rest);
  return make_delta({"delta", Interval::enclose("0.2") + T, Interval::enclose("0.05") + T,
                     Interval::enclose("0.35") + A, Interval::enclose("0.8") + T});
}
std::unique_ptr<Mechanism> delta_machine(const std::array<double, 4>& th) {
  return make_delta({"delta", Interval(th[0]), Interval(th[1]), Interval(th[2]), Interval(th[3])});
}

}  // namespace

TEST_CASE("the Delta's forms in its parameters hold for sampled machines", "[verify][tolerance][delta]") {
  // (arm tolerance, others): the two cases of docs/method.md §7.
  for (const auto& [ta, tr] : {std::pair{1e-3, 0.0}, std::pair{1e-4, 1e-4}}) {
    const auto family = delta_family(ta, tr);
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto drawn = [&](double t) { return (2 * unit(rng) - 1) * 0.999 * t; };
    std::vector<std::unique_ptr<Mechanism>> machines;
    for (int c = 0; c < 16; ++c) {  // corners (those the tolerance allows), then random machines
      const double s0 = (c & 1) ? 0.999 : -0.999, s1 = (c & 2) ? 0.999 : -0.999;
      const double s2 = (c & 4) ? 0.999 : -0.999, s3 = (c & 8) ? 0.999 : -0.999;
      machines.push_back(delta_machine({0.2 + s0 * tr, 0.05 + s1 * tr, 0.35 + s2 * ta, 0.8 + s3 * tr}));
    }
    for (int m = 0; m < 6; ++m) machines.push_back(delta_machine({0.2 + drawn(tr), 0.05 + drawn(tr), 0.35 + drawn(ta), 0.8 + drawn(tr)}));
    // The parts: the family's legs hold every machine's at sampled points.
    for (int n = 0; n < 50; ++n) {
      const Point p{0.3 * (unit(rng) - 0.5), 0.3 * (unit(rng) - 0.5), -0.55 - 0.35 * unit(rng)};
      const auto s = family->parameter_slopes(thin_box(p));
      const auto t = family->parameter_taylor(thin_box(p));
      REQUIRE(s);
      REQUIRE(t);
      for (const auto& m : machines) {
        const LegGram<double> g = m->legs(p);
        for (int q = 0; q < 6; ++q) {
          CHECK(contains(part(s->legs, q).v, part(g, q)));
          CHECK(contains(part(t->over_family, q).v.v, part(g, q)));
        }
      }
    }
    // Verdicts about the faces of the robust cube (centre (0, 0, -0.713),
    // edge about 0.35) hold for every machine at sampled points.
    const BoxVerifier verifier(*family, Criteria{Interval::enclose("0.15"), Interval::enclose("0.6")});
    const Criteria criteria{Interval::enclose("0.15"), Interval::enclose("0.6")};
    int inside = 0, outside = 0;
    for (int n = 0; n < 1200; ++n) {
      const double w = std::pow(10.0, -3.5 + 2.0 * unit(rng));
      Box b;
      const Point c{0.0, 0.0, -0.713};
      for (int k = 0; k < 3; ++k) {
        const double lo = c[k] + (unit(rng) < 0.5 ? -1 : 1) * (0.15 + 0.06 * unit(rng)) * (k == n % 3 ? 1.0 : unit(rng));
        b[k] = Interval(lo, lo + w);
      }
      const Verdict v = verifier(b);
      if (v == Verdict::Unknown) continue;
      (v == Verdict::Inside ? inside : outside) += 1;
      for (int s = 0; s < 4; ++s) {
        const Point p{b[0].inf() + width(b[0]) * unit(rng), b[1].inf() + width(b[1]) * unit(rng),
                      b[2].inf() + width(b[2]) * unit(rng)};
        for (const auto& m : machines) {
          const double margin = point_margins(*m, p, criteria).margin();
          if (std::fabs(margin) < 1e-9) continue;
          INFO("tolerances " << ta << ", " << tr << ": box from " << b[0].inf() << ", " << b[1].inf() << ", "
                             << b[2].inf() << " wide " << w);
          CHECK((margin > 0) == (v == Verdict::Inside));
        }
      }
    }
    INFO("tolerances " << ta << ", " << tr);
    CHECK(inside > 100);
    CHECK(outside > 20);
  }
  // A single machine reports none: its natural enclosure is a few ulps wide.
  CHECK_FALSE(delta_machine({0.2, 0.05, 0.35, 0.8})->parameter_slopes(thin_box({0.0, 0.0, -0.7})));
  CHECK_FALSE(delta_machine({0.2, 0.05, 0.35, 0.8})->parameter_taylor(thin_box({0.0, 0.0, -0.7})));
}
