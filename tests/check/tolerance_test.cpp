// The checker's tolerances (tolerance.hpp, docs/certificate.md "What a
// valid tolerance certificate proves"): literals with a tolerance read as
// exact intervals, and the entrywise inside test over interval parameters,
// whose verdict must hold at sampled machines and points of the box.
#include <catch2/catch.hpp>

#include <array>
#include <random>
#include <string>

#include "machine.hpp"
#include "tolerance.hpp"

namespace {

using check::Box;
using check::Exact;
using check::I;
using check::Machine;

Exact exact(const char* text) {
  const auto x = Exact::of_literal(text);
  REQUIRE(x.has_value());
  return *x;
}

// The UraneSX (legs along z, offsets (r - R)(cos t_i, sin t_i, 0)) with
// the three parameters in the given intervals, psi in [0.5, 2].
Machine uranesx(const I& L, const I& R, const I& r) {
  Machine m;
  const I z(0.0), one(1.0), half_sqrt3 = sqrt(I(3.0)) / I(2.0);
  const std::array<I, 3> ct{one, I(-0.5), I(-0.5)}, st{z, half_sqrt3, -half_sqrt3};
  for (std::size_t i = 0; i < 3; ++i) m.legs[i] = {{z, z, one}, {(r - R) * ct[i], (r - R) * st[i], z}, L, 1};
  std::string why;
  REQUIRE(check::finish_machine(m, why));
  m.lo = I(1.0) / sqr(I(2.0));
  m.hi = I(1.0) / sqr(I(0.5));
  return m;
}

}  // namespace

TEST_CASE("the checker's tolerance literals are exact intervals", "[check][tolerance]") {
  std::string error;
  const auto t = check::split_tolerance("7/13 ± 0.001", error);
  REQUIRE(t.has_value());
  CHECK(t->value == "7/13");
  CHECK(t->tolerance == "0.001");
  CHECK(compare(t->lower, exact("6987/13000")) == 0);
  CHECK(compare(t->upper, exact("7013/13000")) == 0);
  CHECK(t->upper.literal() == "7013/13000");
  const auto ascii = check::split_tolerance("1+-1e-3", error);
  REQUIRE(ascii.has_value());
  CHECK(compare(ascii->lower, exact("0.999")) == 0);
  CHECK(!check::split_tolerance("1 +- -0.001", error).has_value());
  CHECK(error == "expected a tolerance >= 0");
  CHECK(!check::split_tolerance("1 ± +- 0.001", error).has_value());
  CHECK(error == "more than one tolerance sign");
  CHECK(!check::split_tolerance("1 ± x", error).has_value());
  CHECK(!check::split_tolerance("1", error).has_value());
  CHECK(error.empty());
  // exact comparisons where doubles would not tell: 0.1 + 0.2 vs 0.3
  CHECK(compare(exact("0.1") + exact("0.2"), exact("0.3")) == 0);
  CHECK(compare(exact("0.3"), Exact::of_double(0.3)) != 0);
  CHECK(compare(exact("1e-3/7e2"), exact("1/700000")) == 0);
  CHECK(compare(exact("-2.5E+1"), exact("-25")) == 0);
  CHECK(!Exact::of_literal("1/0").has_value());
  CHECK(!Exact::of_literal("1.2.3").has_value());
  const I e = exact("1/3").enclosure();
  CHECK(e.inf_down() < e.sup_up());
  CHECK(e.inf_down() <= 1.0 / 3.0);
  CHECK(1.0 / 3.0 <= e.sup_up());
}

TEST_CASE("the checker's parameter places are dexcube's names", "[check][tolerance]") {
  const nlohmann::json problem = nlohmann::json::parse(
      R"({"mechanism": {"preset": "custom", "leg_length": "1 ± 0.001",
          "leg": [{"offset": ["0", "0.01 +- 0.001", "0"], "length": "1 ± 0.001", "direction": ["1", "0", "0"]},
                  {"offset": ["0", "0", "0"], "length": "0.9", "direction": ["0", "1", "0"]}]}})");
  const auto params = check::toleranced_parameters(problem);
  REQUIRE(params.size() == 2);
  // the leg that copies mechanism.leg_length's literal is that parameter
  CHECK(params[0].key == "mechanism.leg[0].offset[1]");
  CHECK(params[1].key == "mechanism.leg_length");
  CHECK(params[1].places.size() == 2);
  const auto place = check::parameter_place(problem, "mechanism.leg[1].length");
  REQUIRE(place.has_value());
  CHECK(problem.at(*place) == "0.9");
  CHECK(!check::parameter_place(problem, "mechanism.leg[1]").has_value());
  CHECK(!check::parameter_place(problem, "criteria.psi").has_value());
  CHECK(!check::parameter_place(problem, "mechanism.leg[9].length").has_value());
}

// Verdict soundness: a box judged inside for every machine of a parameter
// box is inside W at sampled (point, machine) pairs, each proven by the
// one machine's own test on the thin point.
TEST_CASE("the entrywise inside test over interval parameters holds at sampled machines", "[check][tolerance]") {
  std::mt19937_64 gen(2113);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int judged = 0, sampled = 0;
  for (int n = 0; n < 400; ++n) {
    const double t = 1e-5 * std::pow(10.0, 2.0 * unit(gen));  // tolerances 1e-5 to 1e-3
    const double L0 = 1.0, R0 = 7.0 / 13, r0 = 3.0 / 26;
    const Machine family = uranesx(I(L0 - t, L0 + t), I(R0 - t, R0 + t), I(r0 - t, r0 + t));
    // boxes near the edge of the UraneSX's square (|x|, |y| about 0.26)
    Box x;
    const double w = 0.02 * unit(gen);
    for (std::size_t k = 0; k < 2; ++k) {
      x.lo[k] = -0.3 + 0.6 * unit(gen);
      x.hi[k] = x.lo[k] + w;
    }
    if (!check::inside_entrywise(family, x)) continue;
    ++judged;
    for (int j = 0; j < 8; ++j) {
      const auto pick = [&](double c) { return c - t + 2 * t * unit(gen); };
      const Machine one = uranesx(I(pick(L0)), I(pick(R0)), I(pick(r0)));
      const std::array<double, 3> p{x.lo[0] + w * unit(gen), x.lo[1] + w * unit(gen), 0.0};
      CHECK(check::inside(one, Box{p, p}));
      ++sampled;
    }
  }
  CHECK(judged > 40);
  CHECK(sampled == 8 * judged);
}
