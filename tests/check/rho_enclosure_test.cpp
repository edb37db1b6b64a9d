// The checker's enclosure of the actuator coordinates rho_i (rho limits,
// docs/certificate.md) against rho computed at 256 bits with MPFR at sampled
// points: every value lies in the enclosure of a box holding the point, and
// the limit tests built on it say what they guarantee.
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

// The machine of tests/check/data/custom-skewed.toml plus a leg along a
// direction that is no coordinate axis (3/5, 4/5, 0), which takes the
// checker's general projection.
Machine skewed(bool oblique) {
  Machine m;
  const I z(0.0), one(1.0);
  m.legs[0] = {{-one, z, z}, {lit("0.05"), z, z}, lit("1.1"), -1};
  m.legs[1] = {{z, one, z}, {z, lit("-0.03"), z}, one, 1};
  m.legs[2] = {{z, z, one}, {z, z, z}, lit("0.95"), 1};
  if (oblique) m.legs[1] = {{lit("3/5"), lit("4/5"), z}, {lit("0.1"), z, lit("-0.2")}, lit("1.05"), 1};
  std::string why;
  REQUIRE(check::finish_machine(m, why));
  m.lo = I(1.0) / sqr(I(2.0));
  m.hi = I(1.0) / sqr(I(0.5));
  return m;
}

// The decimal of each literal above, for the MPFR reference.
struct LegText {
  std::array<const char*, 3> e, offset;
  const char* length;
  int branch;
};

// rho = q . e - branch sqrt(L^2 - |q - (q . e) e|^2), q = p + offset, at 256
// bits (round to nearest; errors near 2^-256, far below every width here).
// False when p lies outside the cylinder.
bool reference_rho(const LegText& leg, const std::array<double, 3>& p, double& out) {
  mpfr_t t, q[3], e[3], w, n2, a;
  mpfr_inits2(256, t, w, n2, a, static_cast<mpfr_ptr>(nullptr));
  for (int k = 0; k < 3; ++k) {
    mpfr_inits2(256, q[k], e[k], static_cast<mpfr_ptr>(nullptr));
    // a literal p/q or a decimal
    const std::string s = leg.e[k];
    const auto slash = s.find('/');
    if (slash == std::string::npos) {
      mpfr_set_str(e[k], s.c_str(), 10, MPFR_RNDN);
    } else {
      mpfr_set_str(e[k], s.substr(0, slash).c_str(), 10, MPFR_RNDN);
      mpfr_set_str(a, s.substr(slash + 1).c_str(), 10, MPFR_RNDN);
      mpfr_div(e[k], e[k], a, MPFR_RNDN);
    }
    mpfr_set_str(q[k], leg.offset[k], 10, MPFR_RNDN);
    mpfr_add_d(q[k], q[k], p[static_cast<std::size_t>(k)], MPFR_RNDN);
  }
  mpfr_set_zero(t, 1);
  for (int k = 0; k < 3; ++k) {
    mpfr_mul(a, q[k], e[k], MPFR_RNDN);
    mpfr_add(t, t, a, MPFR_RNDN);
  }
  mpfr_set_str(n2, leg.length, 10, MPFR_RNDN);
  mpfr_sqr(n2, n2, MPFR_RNDN);  // L^2 - sum of (q_k - t e_k)^2
  for (int k = 0; k < 3; ++k) {
    mpfr_mul(w, t, e[k], MPFR_RNDN);
    mpfr_sub(w, q[k], w, MPFR_RNDN);
    mpfr_sqr(w, w, MPFR_RNDN);
    mpfr_sub(n2, n2, w, MPFR_RNDN);
  }
  const bool inside = mpfr_sgn(n2) >= 0;
  if (inside) {
    mpfr_sqrt(n2, n2, MPFR_RNDN);
    if (leg.branch < 0) mpfr_neg(n2, n2, MPFR_RNDN);
    mpfr_sub(t, t, n2, MPFR_RNDN);
    out = mpfr_get_d(t, MPFR_RNDN);
  }
  for (int k = 0; k < 3; ++k) mpfr_clears(q[k], e[k], static_cast<mpfr_ptr>(nullptr));
  mpfr_clears(t, w, n2, a, static_cast<mpfr_ptr>(nullptr));
  return inside;
}

std::array<LegText, 3> skewed_text(bool oblique) {
  std::array<LegText, 3> legs{{{{"-1", "0", "0"}, {"0.05", "0", "0"}, "1.1", -1},
                               {{"0", "1", "0"}, {"0", "-0.03", "0"}, "1", 1},
                               {{"0", "0", "1"}, {"0", "0", "0"}, "0.95", 1}}};
  if (oblique) legs[1] = {{"3/5", "4/5", "0"}, {"0.1", "0", "-0.2"}, "1.05", 1};
  return legs;
}

}  // namespace

TEST_CASE("rho enclosures hold rho at every sampled point of the box", "[check][rho]") {
  for (const bool oblique : {false, true}) {
    const Machine m = skewed(oblique);
    const auto text = skewed_text(oblique);
    std::mt19937_64 rng(oblique ? 11 : 7);
    std::uniform_real_distribution<double> center(-0.9, 0.9), width(1e-6, 0.4), unit(0.0, 1.0);
    int checked = 0, clipped = 0;
    for (int trial = 0; trial < 400; ++trial) {
      Box b;
      for (std::size_t k = 0; k < 3; ++k) {
        const double c = center(rng), w = width(rng);
        b.lo[k] = c - w / 2;
        b.hi[k] = c + w / 2;
      }
      const std::array<I, 3> r = check::rho_enclosure(m, b);
      for (int s = 0; s < 20; ++s) {
        std::array<double, 3> p;
        for (std::size_t k = 0; k < 3; ++k) p[k] = b.lo[k] + unit(rng) * (b.hi[k] - b.lo[k]);
        for (std::size_t i = 0; i < 3; ++i) {
          double rho = 0.0;
          if (!reference_rho(text[i], p, rho)) {
            ++clipped;
            continue;
          }
          // rounding to nearest is monotone and the enclosure's ends are
          // doubles, so the rounded value lies within them too
          INFO("leg " << i << ", rho " << rho << " at (" << p[0] << ", " << p[1] << ", " << p[2] << ")");
          REQUIRE_FALSE(r[i].is_empty());
          CHECK(r[i].inf_down() <= rho);
          CHECK(rho <= r[i].sup_up());
          ++checked;
        }
      }
    }
    // both cases occurred: points inside and outside a cylinder
    CHECK(checked > 10000);
    CHECK(clipped > 100);
  }
}

TEST_CASE("the rho limit tests: inside needs rho within, outside follows from rho beyond", "[check][rho]") {
  Machine m = skewed(false);
  // At the origin rho_3 = 0 - sqrt(0.95^2) = -0.95 (leg 3 along z, no offset).
  const Box small{{-0.01, -0.01, -0.01}, {0.01, 0.01, 0.01}};
  const std::array<I, 3> r = check::rho_enclosure(m, small);
  CHECK(r[2].inf_down() >= -0.97);
  CHECK(r[2].sup_up() <= -0.93);
  REQUIRE(check::inside(m, small));  // dextrous without limits
  check::RhoLimits wide{{I(-5.0), I(-5.0), I(-5.0)}, {I(5.0), I(5.0), I(5.0)}};
  m.rho = wide;
  CHECK(check::inside(m, small));
  CHECK_FALSE(check::outside(m, small));
  // rho_3 in [-0.97, -0.93]: a limit through that range decides nothing
  check::RhoLimits cut = wide;
  cut.hi[2] = lit("-0.95");
  m.rho = cut;
  CHECK_FALSE(check::inside(m, small));
  CHECK_FALSE(check::outside(m, small));
  // a limit below the whole range: every point of the box is beyond it
  check::RhoLimits below = wide;
  below.hi[2] = lit("-0.98");
  m.rho = below;
  CHECK_FALSE(check::inside(m, small));
  CHECK(check::outside(m, small));
  below = wide;
  below.lo[2] = lit("-0.92");
  m.rho = below;
  CHECK(check::outside(m, small));
}
