// The fixed problem set of the largest-cube robustness benchmark (issue 9):
// the Orthoglide over a grid of psi ranges and leg lengths, the UraneSX over
// base and platform radii (some multi-lobe or near-empty on purpose), and
// random Orthoglide-like machines with inclined rails and unequal legs.
//
// Header-only so that tests can run the same problems. The set depends on
// nothing but this file: the random machines come from a fixed seed through
// a uniform mapping written here, and every parameter that is not a
// normalised direction is a decimal or rational literal.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "dexcube/box.hpp"
#include "dexcube/criterion.hpp"
#include "dexcube/interval.hpp"
#include "dexcube/models/linear_pkm.hpp"

namespace dexcube::bench {

struct RobustnessProblem {
  std::string name;    // short and unique; what --filter matches
  std::string family;  // the summary groups by this
  std::function<PkmSpec()> spec;
  std::string psi_min;  // literals, as a scenario file would hold them
  std::string psi_max;
  std::optional<Box> region{};  // absent: the machine's workspace bounds
  // The machine as a scenario's [mechanism] table (TOML), every parameter
  // as its literal, so that the same problem can be run through the
  // dexcube command (tests/check/certificate_corpus.cpp).
  std::string mechanism_toml{};

  Criteria criteria() const { return {Interval::enclose(psi_min), Interval::enclose(psi_max)}; }
};

namespace detail {

// std::uniform_real_distribution's output is implementation-defined, so the
// same seed would give other machines with another standard library.
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : gen_(seed) {}
  // [0, 1) from the top 53 bits: every value is exact.
  double unit() { return static_cast<double>(gen_() >> 11) * 0x1p-53; }
  double real(double lo, double hi) { return lo + (hi - lo) * unit(); }
  // [lo, hi]; the modulo bias (below 2^-50) does not matter here.
  int integer(int lo, int hi) {
    return lo + static_cast<int>(gen_() % static_cast<std::uint64_t>(hi - lo + 1));
  }

 private:
  std::mt19937_64 gen_;
};

// k / 10^digits as a decimal literal ("-0.042"), so the value is enclosed
// from its text like a scenario parameter.
inline std::string decimal(int k, int digits) {
  int scale = 1;
  for (int d = 0; d < digits; ++d) scale *= 10;
  const int a = k < 0 ? -k : k;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s%d.%0*d", k < 0 ? "-" : "", a / scale, digits, a % scale);
  return buf;
}

// A random Orthoglide-like machine: rail i tilted from axis i, its own leg
// length and offset.
struct RandomMachine {
  std::array<Vec3<double>, 3> direction;
  std::array<std::array<std::string, 3>, 3> offset;
  std::array<std::string, 3> length;

  // Each direction component as the shortest decimal that reads back to
  // its double (the loader encloses it and normalises the direction).
  std::string toml() const {
    std::string out = "[mechanism]\npreset = \"custom\"\n";
    const auto quoted = [](const std::string& x) { return "\"" + x + "\""; };
    for (int i = 0; i < 3; ++i) {
      char d[3][32];
      for (int k = 0; k < 3; ++k) std::snprintf(d[k], sizeof d[k], "%.17g", direction[i][k]);
      out += "[[mechanism.leg]]\ndirection = [\"" + std::string(d[0]) + "\", \"" + d[1] + "\", \"" + d[2] +
             "\"]\noffset = [" + quoted(offset[i][0]) + ", " + quoted(offset[i][1]) + ", " + quoted(offset[i][2]) +
             "]\nlength = " + quoted(length[i]) + "\n";
    }
    return out;
  }

  PkmSpec spec(const std::string& name) const {
    PkmSpec s;
    s.name = name;
    for (int i = 0; i < 3; ++i) {
      LegSpec& leg = s.legs[i];
      for (int k = 0; k < 3; ++k) {
        // The components are binary numbers already (normalised in double),
        // so the thin interval is exact; make_mechanism accepts |e|^2 within
        // 1e-12 of 1, far above the rounding of the normalisation.
        leg.direction[k] = Interval(direction[i][k]);
        leg.offset[k] = Interval::enclose(offset[i][k]);
      }
      leg.length = Interval::enclose(length[i]);
      leg.branch = +1;
    }
    // Inclined rails have no exact cylinders (has_exact stays false).
    return s;
  }
};

inline RandomMachine draw_machine(Uniform& u) {
  // tan(15 degrees): a tilt of at most 15 degrees puts the rail's component
  // across its axis, relative to the along-axis one, in this disc.
  constexpr double kTanTilt = 0.2679491924311227;
  RandomMachine m;
  for (int i = 0; i < 3; ++i) {
    double a = 0.0, b = 0.0;
    do {  // uniform in the disc, by rejection (no trigonometry: libm may differ)
      a = u.real(-kTanTilt, kTanTilt);
      b = u.real(-kTanTilt, kTanTilt);
    } while (a * a + b * b > kTanTilt * kTanTilt);
    Vec3<double> e{0.0, 0.0, 0.0};
    e[i] = 1.0;
    e[(i + 1) % 3] = a;
    e[(i + 2) % 3] = b;
    const double n = std::sqrt(1.0 + a * a + b * b);
    for (double& c : e) c /= n;
    m.direction[i] = e;
    m.length[i] = decimal(u.integer(800, 1200), 3);
    for (int k = 0; k < 3; ++k) m.offset[i][k] = decimal(u.integer(-100, 100), 3);
  }
  return m;
}

// Some point of the region dextrous, with margin: the midpoint first, then
// a 7^dim grid over the closed region. Otherwise the problem only tests the
// Empty ending, which the psi grid and the UraneSX radii already reach.
inline bool has_dextrous_point(const Mechanism& mech, const Criteria& criteria, const Box& region) {
  if (point_margins(mech, mid(region), criteria).margin() > 0.0) return true;
  constexpr int kSteps = 7;
  const int dim = mech.dimension();
  const auto at = [&](int k, int j) {
    return k < dim ? region[k].inf() + (region[k].sup() - region[k].inf()) * j / (kSteps - 1)
                   : mid(region[k]);
  };
  for (int i = 0; i < kSteps; ++i) {
    for (int j = 0; j < kSteps; ++j) {
      for (int l = 0; l < (dim == 3 ? kSteps : 1); ++l) {
        const Point p{at(0, i), at(1, j), at(2, l)};
        if (point_margins(mech, p, criteria).margin() > 0.0) return true;
      }
    }
  }
  return false;
}

inline std::vector<RobustnessProblem> make_robustness_problems() {
  std::vector<RobustnessProblem> out;

  // The psi grid of issue 9, extended to psi_min 0.95 and psi_max 5.
  for (const char* lo : {"0.3", "0.4", "0.5", "0.6", "2/3", "0.8", "0.9", "0.95"}) {
    for (const char* hi : {"1.1", "1.25", "1.5", "1.75", "2", "2.5", "3", "4", "5"}) {
      out.push_back({std::string("og-psi") + lo + "-" + hi, "orthoglide psi",
                     [] { return orthoglide_spec("1"); }, lo, hi, std::nullopt,
                     "[mechanism]\npreset = \"orthoglide\"\nleg_length = \"1\"\n"});
    }
  }

  // The edge scales exactly with L, so these differ from L = 1 only in
  // what the search does with absolute sizes.
  for (const auto& [lo, hi] : {std::pair{"0.5", "2"}, std::pair{"0.6", "1.5"}}) {
    for (const char* L : {"0.01", "0.1", "0.5", "0.8", "1.5", "2", "3", "10", "100"}) {
      out.push_back({std::string("og-L") + L + "-psi" + lo + "-" + hi, "orthoglide leg",
                     [L = std::string(L)] { return orthoglide_spec(L); }, lo, hi, std::nullopt,
                     "[mechanism]\npreset = \"orthoglide\"\nleg_length = \"" + std::string(L) + "\"\n"});
    }
  }

  // The UraneSX: 7/13 and 3/26 are the paper's. The model depends on R - r
  // alone, so r = 43/260 at R = 7/13 (issue 9's three lobes) is the machine
  // of R = 127/260 at r = 3/26; both stay, as the issue lists them.
  const auto uranesx = [&out](const std::string& L, const std::string& R, const std::string& r) {
    const std::string name = "ux-" + (L == "1" ? "" : "L" + L + "-") + "R" + R + "-r" + r;
    out.push_back({name, "uranesx", [=] { return uranesx_spec(L, R, r); }, "0.5", "2", std::nullopt,
                   "[mechanism]\npreset = \"uranesx\"\nleg_length = \"" + L + "\"\nbase_radius = \"" + R +
                       "\"\nplatform_radius = \"" + r + "\"\n"});
  };
  for (const char* R :
       {"7/13", "127/260", "153/260", "83/130", "179/260", "48/65", "231/260", "244/260"}) {
    uranesx("1", R, "3/26");
  }
  for (const char* r : {"43/260", "1/26", "0"}) uranesx("1", "7/13", r);
  for (const char* L : {"1.2", "0.8"}) uranesx(L, "7/13", "3/26");

  // Random machines. Draws that hold no dextrous point are skipped; whether
  // today's solver converges on a draw plays no part.
  constexpr int kRandom = 60;
  constexpr int kMaxDraws = 2000;
  Uniform u(20030903);  // fixed: the set must not change between runs
  int kept = 0;
  for (int draw = 0; draw < kMaxDraws && kept < kRandom; ++draw) {
    const RandomMachine m = draw_machine(u);
    const std::string lo = decimal(u.integer(40, 60), 2);
    const std::string hi = decimal(u.integer(160, 250), 2);
    char name[16];
    std::snprintf(name, sizeof name, "rand-%02d", kept);
    const PkmSpec spec = m.spec(name);
    const auto mech = make_mechanism(spec);
    const Criteria criteria{Interval::enclose(lo), Interval::enclose(hi)};
    if (!has_dextrous_point(*mech, criteria, mech->workspace_bounds())) continue;
    out.push_back({name, "custom", [m, n = std::string(name)] { return m.spec(n); }, lo, hi, std::nullopt, m.toml()});
    ++kept;
  }
  if (kept < kRandom) throw std::logic_error("robustness problems: too few dextrous random machines");

  std::set<std::string> names;
  for (const RobustnessProblem& p : out) {
    if (!names.insert(p.name).second) {
      throw std::logic_error("robustness problems: duplicate name " + p.name);
    }
  }
  return out;
}

}  // namespace detail

// Built once: the random machines are checked with point evaluations.
inline const std::vector<RobustnessProblem>& robustness_problems() {
  static const std::vector<RobustnessProblem> problems = detail::make_robustness_problems();
  return problems;
}

}  // namespace dexcube::bench
