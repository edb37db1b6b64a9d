// dexcube-check FILE: replays a dexcube certificate (docs/certificate.md)
// with its own arithmetic and model, and says whether the claims follow.
// Exit status: 0 valid, 1 invalid (the first item that failed is named),
// 2 unreadable (not a certificate this checker reads).
#include <fcntl.h>
#include <mpfr.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <csignal>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "machine.hpp"
#include "read.hpp"
#include "tiling.hpp"
#include "tolerance.hpp"

namespace check {
namespace {

using nlohmann::json;

// The certificate does not prove its claims (exit 1).
struct Invalid : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// How often an undecided box may be bisected by the checker's own method.
// Outside gets deeper: the checker's outside test is weaker than the
// solver's on oblique rails (a moving box of a machine with rails tilted
// 10 degrees needs 7 to 12 bisections), and an undecided box costs the
// depth only where it is undecided.
constexpr int kInsideDepth = 6;
constexpr int kOutsideDepth = 12;
constexpr int kPairDepth = 6;
// A tolerance certificate's pieces (tolerance.hpp): the parameter box may
// be halved 24 times along a path (each parameter's interval in turn) and
// the piece 10 times, whichever widens the pencils' entries more, at most
// Family::kBudget tests a piece. A piece at the Orthoglide's contact with
// leg_length = 1 ± 0.001 needs the length cut to about 1/30 of its
// interval; the machines are built as the tests reach them.
constexpr int kParameterDepth = 24;
constexpr int kFamilyInsideDepth = 10;

// Every number is validated against its meaning before it is used
// (docs/certificate.md, "What the checker refuses"): its type (an integer
// field holds an integer, 1.0 is not one), finiteness (a CBOR file can hold
// NaN and infinities), sign where the proof needs one, and each array's
// length for the dimension.

// A finite number.
double finite(const json& j, const std::string& where) {
  if (!j.is_number()) throw Unreadable(where + ": expected a number");
  const double x = j.get<double>();
  if (!std::isfinite(x)) throw Invalid(where + ": not a finite number");
  return x;
}

// A finite number >= 0.
double non_negative(const json& j, const std::string& where) {
  const double x = finite(j, where);
  if (!(x >= 0.0)) throw Invalid(where + ": expected a number >= 0");
  return x;
}

// An integer written as one (1, not 1.0).
long long integer(const json& j, const std::string& where) {
  if (!j.is_number_integer()) throw Unreadable(where + ": expected an integer");
  if (j.is_number_unsigned()) {
    const auto u = j.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<long long>::max())) throw Unreadable(where + ": too large");
    return static_cast<long long>(u);
  }
  return j.get<long long>();
}

std::size_t index_of(const json& j, const std::string& where) {
  const long long i = integer(j, where);
  if (i < 0) throw Unreadable(where + ": expected an index >= 0");
  return static_cast<std::size_t>(i);
}

const json& array_of(const json& j, std::size_t n, const std::string& where) {
  if (!j.is_array() || j.size() != n) {
    throw Unreadable(where + ": expected an array of " + std::to_string(n) + (n == 1 ? " element" : " elements"));
  }
  return j;
}

const json& field(const json& object, const char* key, const std::string& where) {
  if (!object.is_object()) throw Unreadable(where + ": expected an object");
  const auto it = object.find(key);
  if (it == object.end()) throw Unreadable(where + "." + key + ": missing");
  return *it;
}

std::string text(const json& j, const std::string& where) {
  if (!j.is_string()) throw Unreadable(where + ": expected a string");
  return j.get<std::string>();
}

// Only the keys the checker reads and replays: a key it would ignore (a
// criterion such as criteria.kappa, a leg parameter) would let a
// certificate state a problem other than the one checked.
void only_keys(const json& object, std::initializer_list<const char*> known, const std::string& where) {
  if (!object.is_object()) throw Unreadable(where + ": expected an object");
  for (const auto& [key, value] : object.items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) {
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      throw Unreadable(where + "." + printable(key) + ": not a key this checker replays (it knows " + list + ")");
    }
  }
}

I literal(const json& j, const std::string& where) {
  I x;
  if (!j.is_string() || !I::from_literal(j.get<std::string>(), x)) {
    throw Unreadable(where + ": not a decimal or rational literal");
  }
  if (!x.is_bounded()) throw Invalid(where + ": not a finite number");
  return x;
}

// A mechanism parameter: a literal, or a literal with a tolerance
// ("1 ± 0.001", "1 +- 0.001"), the closed interval [1 - 0.001, 1 + 0.001],
// enclosed from its exact ends (tolerance.hpp).
I parameter_literal(const json& j, const std::string& where) {
  if (!j.is_string() || !has_tolerance_sign(j.get<std::string>())) return literal(j, where);
  std::string error;
  const std::optional<ToleranceText> t = split_tolerance(j.get<std::string>(), error);
  if (!t) throw Unreadable(where + ": " + error);
  const I lo = t->lower.enclosure(), hi = t->upper.enclosure();
  if (!lo.is_bounded() || !hi.is_bounded()) throw Invalid(where + ": not a finite interval");
  return I::from_ends(lo.inf_down(), hi.sup_up());
}

// Three rows [min, max] of literals, min < max (one row an actuator, as
// dexcube echoes a single row too).
std::array<std::array<I, 2>, 3> limit_rows(const json& rows, const std::string& key) {
  if (!rows.is_array() || rows.size() != 3) throw Unreadable(key + ": expected three rows [min, max]");
  std::array<std::array<I, 2>, 3> out;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string where = key + "[" + std::to_string(i) + "]";
    if (!rows[i].is_array() || rows[i].size() != 2) throw Unreadable(where + ": expected [min, max]");
    out[i][0] = literal(rows[i][0], where);
    out[i][1] = literal(rows[i][1], where);
    if (!(out[i][1] - out[i][0]).certainly_positive()) throw Invalid(where + ": expected min < max");
  }
  return out;
}

// tan(angle / 2) for an angle literal in rad or deg, which must lie
// certainly within (-pi, pi), where t = tan(theta / 2) is increasing.
I tan_half(const I& angle, bool degrees, const std::string& where) {
  const I half = (degrees ? angle * I::pi() / I(180.0) : angle) * I(0.5);
  const I quarter_turn = I::pi() * I(0.5);
  if (!(half + quarter_turn).certainly_positive() || !(quarter_turn - half).certainly_positive()) {
    throw Invalid(where + ": expected an angle within a half turn (-pi, pi)");
  }
  return tan(half);
}

// problem.limits (format version 2): rho for the linear machines, theta
// for the Delta, passive for both (with angle_units for theta and
// passive). Version 1 has no limits.
void read_limits(const json& problem, int version, Machine& m) {
  if (!problem.contains("limits")) return;
  if (version < 2) throw Unreadable("problem.limits: a version 1 certificate has no limits");
  const json& limits = problem.at("limits");
  if (!limits.is_object()) throw Unreadable("problem.limits: expected an object");
  for (const auto& [key, value] : limits.items()) {
    if (key != "rho" && key != "theta" && key != "passive" && key != "angle_units") {
      throw Unreadable("problem.limits." + printable(key) + ": this checker knows only rho, theta and passive limits");
    }
  }
  const bool angles = limits.contains("theta") || limits.contains("passive");
  const std::string units =
      limits.contains("angle_units") ? text(limits.at("angle_units"), "problem.limits.angle_units") : "";
  if (angles && units != "rad" && units != "deg") {
    throw Unreadable("problem.limits.angle_units: expected \"rad\" or \"deg\"");
  }
  if (limits.contains("rho")) {
    if (m.delta) throw Unreadable("problem.limits.rho: the Delta's actuators are revolute (limits.theta)");
    const auto rows = limit_rows(limits.at("rho"), "problem.limits.rho");
    RhoLimits out;
    for (std::size_t i = 0; i < 3; ++i) {
      out.lo[i] = rows[i][0];
      out.hi[i] = rows[i][1];
    }
    m.rho = out;
  }
  if (limits.contains("theta")) {
    if (!m.delta) throw Unreadable("problem.limits.theta: only the Delta has revolute actuators");
    const auto rows = limit_rows(limits.at("theta"), "problem.limits.theta");
    ThetaLimits out;
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string where = "problem.limits.theta[" + std::to_string(i) + "]";
      out.lo[i] = tan_half(rows[i][0], units == "deg", where);
      out.hi[i] = tan_half(rows[i][1], units == "deg", where);
    }
    m.theta = out;
  }
  if (limits.contains("passive")) {
    // cos(max) for max in (0, pi/2): cos(angle) >= cos(max) <=> angle <= max
    // for a passive angle in [0, pi]
    const I angle = literal(limits.at("passive"), "problem.limits.passive");
    const I max = units == "deg" ? angle * I::pi() / I(180.0) : angle;
    if (!max.certainly_positive() || !(I::pi() * I(0.5) - max).certainly_positive()) {
      throw Invalid("problem.limits.passive: expected an angle above 0 and below a right angle");
    }
    m.passive_cos = cos(max);
  }
}

// problem.mechanism, problem.criteria and problem.limits, from the literals
// (docs/method.md §1).
Machine machine_of(const json& problem, int version) {
  const json& mech = field(problem, "mechanism", "problem");
  const std::string preset = text(field(mech, "preset", "problem.mechanism"), "problem.mechanism.preset");
  const auto param = [&](const char* key) {
    return parameter_literal(field(mech, key, "problem.mechanism"), std::string("problem.mechanism.") + key);
  };
  Machine m;
  const I zero(0.0), one(1.0);
  if (preset == "orthoglide") {
    // e_i the coordinate axes, o_i - a0_i = 0, branch +1
    only_keys(mech, {"preset", "leg_length", "name", "units"}, "problem.mechanism");
    const I L = param("leg_length");
    for (std::size_t i = 0; i < 3; ++i) {
      Leg& leg = m.legs[i];
      leg.e = {zero, zero, zero};
      leg.e[i] = one;
      leg.offset = {zero, zero, zero};
      leg.length = L;
    }
  } else if (preset == "uranesx" || preset == "linear_delta") {
    // e_i = z; o_i - a0_i = (r - R)(cos t_i, sin t_i, 0), t_i = 0, 120, 240 degrees.
    // The linear Delta printer is this machine in a printer's words
    // (docs/scenarios.md): rod length L, rail radius R, effector offset r.
    // Its offsets hold sqrt(3)/2, so they cannot be written as exact
    // literals of a custom machine: the checker names the preset instead.
    const bool printer = preset == "linear_delta";
    const char* const keys[3] = {printer ? "rod_length" : "leg_length", printer ? "rail_radius" : "base_radius",
                                 printer ? "effector_offset" : "platform_radius"};
    only_keys(mech, {"preset", keys[0], keys[1], keys[2], "name", "units"}, "problem.mechanism");
    const I L = param(keys[0]);
    const I R = param(keys[1]);
    const I r = param(keys[2]);
    const I half_sqrt3 = sqrt(I(3.0)) / I(2.0);
    const std::array<I, 3> cos_t{one, I(-0.5), I(-0.5)};
    const std::array<I, 3> sin_t{zero, half_sqrt3, -half_sqrt3};
    for (std::size_t i = 0; i < 3; ++i) {
      Leg& leg = m.legs[i];
      leg.e = {zero, zero, one};
      leg.offset = {(r - R) * cos_t[i], (r - R) * sin_t[i], zero};
      leg.length = L;
    }
  } else if (preset == "delta") {
    // docs/method.md §1, "Delta robot": legs at 0, 120, 240 degrees.
    only_keys(mech, {"preset", "base_radius", "platform_radius", "arm_length", "forearm_length", "name", "units"},
              "problem.mechanism");
    DeltaGeometry g;
    const I R = param("base_radius");
    const I r = param("platform_radius");
    g.a = param("arm_length");
    g.f = param("forearm_length");
    if (!R.certainly_positive() || !r.certainly_positive()) throw Invalid("problem.mechanism: the radii must be > 0");
    g.rr = r - R;
    const I half_sqrt3 = sqrt(I(3.0)) / I(2.0);
    g.cu = {one, I(-0.5), I(-0.5)};
    g.su = {zero, half_sqrt3, -half_sqrt3};
    m.delta = g;
  } else if (preset == "tsai_3upu") {
    // docs/method.md §1, "Tsai's 3-UPU": legs at 0, 120, 240 degrees, or at
    // the azimuths given.
    only_keys(mech, {"preset", "base_radius", "platform_radius", "name", "units", "azimuths", "angle_units"},
              "problem.mechanism");
    const I R = param("base_radius");
    const I r = param("platform_radius");
    if (!R.certainly_positive() || !r.certainly_at_least(zero)) {
      throw Invalid("problem.mechanism: expected base_radius > 0 and platform_radius >= 0");
    }
    TsaiGeometry g;
    g.rr = r - R;
    const I half_sqrt3 = sqrt(I(3.0)) / I(2.0);
    g.cu = {one, I(-0.5), I(-0.5)};
    g.su = {zero, half_sqrt3, -half_sqrt3};
    if (mech.contains("azimuths")) {
      const json& phi = array_of(mech.at("azimuths"), 3, "problem.mechanism.azimuths");
      const std::string units = text(field(mech, "angle_units", "problem.mechanism"), "problem.mechanism.angle_units");
      if (units != "deg" && units != "rad") throw Unreadable("problem.mechanism.angle_units: expected \"deg\" or \"rad\"");
      for (std::size_t i = 0; i < 3; ++i) {
        const std::string where = "problem.mechanism.azimuths[" + std::to_string(i) + "]";
        I a = literal(phi[i], where);
        if (units == "deg") a = a * I::pi() / I(180.0);
        g.cu[i] = cos(a);
        g.su[i] = sin(a);
      }
    } else if (mech.contains("angle_units")) {
      throw Unreadable("problem.mechanism.angle_units: only with azimuths");
    }
    m.tsai = g;
  } else if (preset == "custom") {
    // leg_length, the legs' default length, is echoed beside each leg's own
    only_keys(mech, {"preset", "leg", "leg_length", "name", "units"}, "problem.mechanism");
    if (mech.contains("leg_length")) param("leg_length");
    const json& legs = array_of(field(mech, "leg", "problem.mechanism"), 3, "problem.mechanism.leg");
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string where = "problem.mechanism.leg[" + std::to_string(i) + "]";
      const json& offset = array_of(field(legs[i], "offset", where), 3, where + ".offset");
      Leg& leg = m.legs[i];
      if (legs[i].contains("azimuth")) {
        // docs/scenarios.md: the direction (cos e cos a, cos e sin a, sin e)
        // of azimuth a and elevation e, in angle_units
        only_keys(legs[i], {"azimuth", "elevation", "angle_units", "offset", "length", "branch"}, where);
        const std::string units = text(field(legs[i], "angle_units", where), where + ".angle_units");
        if (units != "rad" && units != "deg") throw Unreadable(where + ".angle_units: expected \"rad\" or \"deg\"");
        const auto radians = [&](const char* key) {
          const I angle = parameter_literal(field(legs[i], key, where), where + "." + key);
          return units == "deg" ? angle * I::pi() / I(180.0) : angle;
        };
        const I a = radians("azimuth"), e = radians("elevation");
        leg.e = {cos(e) * cos(a), cos(e) * sin(a), sin(e)};
      } else {
        only_keys(legs[i], {"direction", "offset", "length", "branch"}, where);
        const json& direction = array_of(field(legs[i], "direction", where), 3, where + ".direction");
        for (std::size_t k = 0; k < 3; ++k) leg.e[k] = literal(direction[k], where + ".direction");
      }
      for (std::size_t k = 0; k < 3; ++k) leg.offset[k] = parameter_literal(offset[k], where + ".offset");
      leg.length = parameter_literal(field(legs[i], "length", where), where + ".length");
      const long long branch = integer(field(legs[i], "branch", where), where + ".branch");
      if (branch != 1 && branch != -1) throw Invalid(where + ".branch: not +1 or -1");
      leg.branch = static_cast<int>(branch);
    }
  } else {
    throw Unreadable("problem.mechanism.preset: unknown preset '" + printable(preset) + "'");
  }
  std::string why;
  if (!finish_machine(m, why)) throw Invalid("problem.mechanism: " + why);

  const json& criteria = field(problem, "criteria", "problem");
  only_keys(criteria, {"psi", "kappa"}, "problem.criteria");
  const json& psi = array_of(field(criteria, "psi", "problem.criteria"), 2, "problem.criteria.psi");
  const I psi_min = literal(psi[0], "problem.criteria.psi[0]");
  const I psi_max = literal(psi[1], "problem.criteria.psi[1]");
  if (!psi_min.certainly_positive() || !(psi_max - psi_min).certainly_positive()) {
    throw Invalid("problem.criteria.psi: expected 0 < psi_min < psi_max");
  }
  m.lo = I(1.0) / sqr(psi_max);
  m.hi = I(1.0) / sqr(psi_min);
  if (criteria.contains("kappa")) {
    const I kappa = literal(criteria.at("kappa"), "problem.criteria.kappa");
    if (!(kappa - I(1.0)).certainly_positive()) throw Invalid("problem.criteria.kappa: expected kappa > 1");
    m.kappa_sq = sqr(kappa);
  }
  read_limits(problem, version, m);
  if (m.tsai) {
    // the strokes bound the 3-UPU's workspace; a leg of length 0 has no direction
    if (!m.rho) throw Invalid("problem.limits.rho: missing; the 3-UPU's workspace is bounded by its strokes");
    for (const I& lo : m.rho->lo) {
      if (!lo.certainly_positive()) throw Invalid("problem.limits.rho: expected every stroke's min > 0");
    }
  }
  return m;
}

// A box of exactly `dim` [inf, sup] pairs of finite numbers, inf <= sup.
Box box_of(const json& j, int dim, const std::string& where, std::size_t extra = 0) {
  const auto n = static_cast<std::size_t>(2 * dim);
  if (!j.is_array() || j.size() != n + extra) {
    throw Unreadable(where + ": expected " + std::to_string(n) + " numbers [inf, sup] a coordinate" +
                     (extra ? " and a proof index" : ""));
  }
  Box b;
  for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
    b.lo[k] = finite(j[2 * k], where);
    b.hi[k] = finite(j[2 * k + 1], where);
    if (!(b.lo[k] <= b.hi[k])) throw Invalid(where + ": empty box");
  }
  return b;
}

std::array<double, 3> point_of(const json& j, int dim, const std::string& where) {
  if (!j.is_array() || j.size() != static_cast<std::size_t>(dim)) {
    throw Unreadable(where + ": expected a point of " + std::to_string(dim) + " coordinates");
  }
  std::array<double, 3> p{0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) p[k] = finite(j[k], where);
  return p;
}

// A proven bound as the summary prints it: a lower bound rounded down, an
// upper bound rounded up (MPFR's directed conversion of the exact double),
// so that the printed number is a bound too.
std::string bound_text(double x, mpfr_rnd_t way, int digits) {
  mpfr_t v;
  mpfr_init2(v, 53);
  mpfr_set_d(v, x, MPFR_RNDN);  // exact: a double
  char buf[64];
  mpfr_snprintf(buf, sizeof buf, way == MPFR_RNDD ? "%.*RDf" : "%.*RUf", digits, v);
  mpfr_clear(v);
  return buf;
}
std::string lower_text(double x) { return bound_text(x, MPFR_RNDD, 6); }
std::string upper_text(double x) { return bound_text(x, MPFR_RNDU, 6); }

std::string box_text(const Box& b, int dim) {
  std::string out;
  for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s[%.17g, %.17g]", k ? " x " : "", b.lo[k], b.hi[k]);
    out += buf;
  }
  return out;
}

// The region of centres the upper bound is about: task.region's literals,
// or (without one) a box holding W, since a cube in W has its centre in W.
void check_region(const Family& f, const json& task, const Box& root, const std::string& name) {
  const Machine& m = f.whole();
  const int dim = m.dim;
  if (task.contains("region")) {
    const json& rows = array_of(task.at("region"), static_cast<std::size_t>(dim), "problem.task.region");
    for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
      const std::string where = "problem.task.region[" + std::to_string(k) + "]";
      const json& row = array_of(rows[k], 2, where);
      const I lo = literal(row[0], where);
      const I hi = literal(row[1], where);
      if (!(hi - lo).certainly_at_least(I(0.0))) throw Invalid(where + ": expected min <= max");
      if (!(root.lo[k] <= lo.inf_down() && hi.sup_up() <= root.hi[k])) {
        throw Invalid(name + ": does not contain problem.task.region");
      }
    }
    return;
  }
  // W lies in the checker's own box w; where w reaches beyond the root (the
  // solver's box of W is computed in another arithmetic, and may be tighter
  // by a rounding), the slabs of w outside the root must be proven outside
  // W, so that W lies in the root all the same.
  const Box w = workspace_bounds(m);
  bool bounded = true;
  for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
    bounded = bounded && std::isfinite(w.lo[k]) && std::isfinite(w.hi[k]);
  }
  for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
    bool holds = bounded;
    if (holds && w.lo[k] < root.lo[k]) {
      Box slab = w;
      slab.hi[k] = std::min(root.lo[k], w.hi[k]);
      holds = f.outside(slab, kOutsideDepth);
    }
    if (holds && root.hi[k] < w.hi[k]) {
      Box slab = w;
      slab.lo[k] = std::max(root.hi[k], w.lo[k]);
      holds = f.outside(slab, kOutsideDepth);
    }
    if (!holds) {
      throw Invalid(name + ": does not contain the workspace (no task.region given), " + box_text(w, dim));
    }
  }
}

// max over c in [lo, hi] of |w - c|, rounded up.
double farthest(double w, double lo, double hi) {
  return std::max(abs(I(w) - I(lo)).sup_up(), abs(I(w) - I(hi)).sup_up());
}

// max_j |h s_j|_inf rounded up: the farthest the points c + h s_j lie from
// c, as enclosed (h >= 0 and finite, every s_j finite).
double step_length_up(double h, std::initializer_list<std::array<double, 3>> steps, int dim) {
  double n = 0.0;
  for (const auto& s : steps) {
    for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) n = std::max(n, abs(I(h) * I(s[k])).sup_up());
  }
  return n;
}

struct Counts {
  std::map<std::string, std::size_t> proofs;
  std::size_t inside = 0;
  std::size_t leaves = 0;
};

// One entry of evidence.upper.proofs, every field validated against its
// meaning when the table is read, whether or not a leaf uses it: steps h
// and weights finite and >= 0, points and directions finite, one
// coordinate a dimension.
struct Proof {
  enum class Kind { None, Bounds, Witness, MovingBox, Pair, NoDextrousCenter } kind = Kind::None;
  std::string name;
  std::array<double, 3> point{0.0, 0.0, 0.0};                  // witness
  std::array<std::array<double, 3>, 2> s{};                     // moving_box (s[0]), pair
  double h = 0.0;                                               // moving_box, pair
  std::array<int, 2> pencils{0, 0};                             // pair: 0 lo, 1 hi
  std::array<double, 2> weights{0.0, 0.0};                      // pair
};

Proof proof_of(const json& p, int dim, const std::string& where) {
  Proof out;
  out.name = text(field(p, "kind", where), where + ".kind");
  const std::string& kind = out.name;
  if (kind == "none" || kind == "bounds" || kind == "no_dextrous_centre") {
    only_keys(p, {"kind"}, where);
    out.kind = kind == "none" ? Proof::Kind::None : kind == "bounds" ? Proof::Kind::Bounds : Proof::Kind::NoDextrousCenter;
  } else if (kind == "witness") {
    only_keys(p, {"kind", "point"}, where);
    out.kind = Proof::Kind::Witness;
    out.point = point_of(field(p, "point", where), dim, where + ".point");
  } else if (kind == "moving_box") {
    only_keys(p, {"kind", "s", "h"}, where);
    out.kind = Proof::Kind::MovingBox;
    out.s[0] = point_of(field(p, "s", where), dim, where + ".s");
    out.h = non_negative(field(p, "h", where), where + ".h");
  } else if (kind == "pair") {
    only_keys(p, {"kind", "s", "h", "pencils", "weights"}, where);
    out.kind = Proof::Kind::Pair;
    const json& steps = array_of(field(p, "s", where), 2, where + ".s");
    const json& names = array_of(field(p, "pencils", where), 2, where + ".pencils");
    const json& ws = array_of(field(p, "weights", where), 2, where + ".weights");
    for (std::size_t j = 0; j < 2; ++j) {
      out.s[j] = point_of(steps[j], dim, where + ".s[" + std::to_string(j) + "]");
      const std::string name = text(names[j], where + ".pencils");
      if (name != "lo" && name != "hi") throw Unreadable(where + ".pencils: expected lo or hi");
      out.pencils[j] = name == "lo" ? 0 : 1;
      out.weights[j] = non_negative(ws[j], where + ".weights");
    }
    out.h = non_negative(field(p, "h", where), where + ".h");
    if (!(out.weights[0] + out.weights[1] > 0.0)) throw Invalid(where + ": pair weights must be >= 0 and not both 0");
  } else {
    throw Unreadable(where + ": unknown proof kind '" + printable(kind) + "'");
  }
  return out;
}

// The upper bound: every leaf's proof holds, and gives h*(c) <= u for all
// centres c of the leaf with u <= edge_upper / 2.
// `toleranced`: a tolerance certificate's, whose evidence.upper.machine
// check_largest_cube has read (f is that machine, or the whole family).
void check_upper(const Family& f, const json& problem, const json& upper, double edge_upper, Counts& counts,
                 bool toleranced) {
  const Machine& m = f.whole();
  const int dim = m.dim;
  if (toleranced) {
    only_keys(upper, {"machine", "region", "workspace_bounds", "proofs", "leaves"}, "evidence.upper");
  } else {
    only_keys(upper, {"region", "workspace_bounds", "proofs", "leaves"}, "evidence.upper");
  }
  const Box root = box_of(field(upper, "region", "evidence.upper"), dim, "evidence.upper.region");
  check_region(f, problem.at("task"), root, "evidence.upper.region");
  // Informative (the checker uses its own), but a box all the same.
  if (upper.contains("workspace_bounds")) {
    const json& wb = upper.at("workspace_bounds");
    if (!wb.is_array() || wb.size() != static_cast<std::size_t>(2 * dim)) {
      throw Unreadable("evidence.upper.workspace_bounds: expected " + std::to_string(2 * dim) + " numbers");
    }
    for (const json& x : wb) {
      if (!x.is_number()) throw Unreadable("evidence.upper.workspace_bounds: expected numbers");
      if (std::isnan(x.get<double>())) throw Invalid("evidence.upper.workspace_bounds: NaN");
    }
  }
  const json& table = field(upper, "proofs", "evidence.upper");
  const json& rows = field(upper, "leaves", "evidence.upper");
  if (!table.is_array()) throw Unreadable("evidence.upper.proofs: expected an array");
  if (!rows.is_array()) throw Unreadable("evidence.upper.leaves: expected an array");
  std::vector<Proof> proofs;
  proofs.reserve(table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    proofs.push_back(proof_of(table[i], dim, "evidence.upper.proofs[" + std::to_string(i) + "]"));
  }
  std::vector<Box> leaves;
  std::vector<std::size_t> leaf_proof;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string where = "evidence.upper.leaves[" + std::to_string(i) + "]";
    leaves.push_back(box_of(rows[i], dim, where, 1));
    leaf_proof.push_back(index_of(rows[i].back(), where + ": the proof index"));
    if (leaf_proof.back() >= proofs.size()) throw Unreadable(where + ": no such proof");
  }
  const std::string tiling = tiling_error(root, leaves, dim);
  if (!tiling.empty()) throw Invalid("evidence.upper.leaves: do not tile the region: " + tiling);

  const Box bounds = workspace_bounds(m);
  std::map<std::size_t, bool> witness_outside;  // a witness is proven once
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    const Box& c = leaves[i];
    const std::size_t pi = leaf_proof[i];
    const Proof& p = proofs[pi];
    const std::string where = "evidence.upper.leaves[" + std::to_string(i) + "] (proof " + std::to_string(pi) + ")";
    // Each kind proves h*(c) <= bound for every centre c of the leaf, with
    // h*(c) the largest half-edge of a closed cube centred at c inside W.
    // The bound is the checker's own, from what it proved itself;
    // docs/certificate.md ("The theorem behind each proof") gives each
    // kind's argument and the checks that establish its hypotheses.
    double bound = std::numeric_limits<double>::infinity();
    switch (p.kind) {
      case Proof::Kind::None:  // no bound: only an unbounded claim follows
        break;
      case Proof::Kind::Bounds:
        // cube(c, h) in W lies in the bounds: h <= c_k - lo_k and hi_k - c_k
        for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
          bound = std::min(bound, (I(c.hi[k]) - I(bounds.lo[k])).sup_up());
          bound = std::min(bound, (I(bounds.hi[k]) - I(c.lo[k])).sup_up());
        }
        break;
      case Proof::Kind::Witness: {
        // w is not in W, and cube(c, h) holds w once h >= |w - c|_inf
        auto known = witness_outside.find(pi);
        if (known == witness_outside.end()) known = witness_outside.emplace(pi, f.outside(Box{p.point, p.point}, 0)).first;
        if (!known->second) throw Invalid(where + ": the witness is not proven outside W");
        bound = 0.0;
        for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
          bound = std::max(bound, farthest(p.point[k], c.lo[k], c.hi[k]));
        }
        break;
      }
      case Proof::Kind::MovingBox:
        // c + h s is not in W for any c in C, and cube(c, h') holds c + h s
        // once h' >= |h s|_inf: the bound is the length of the step taken
        if (!f.outside(shifted(c, p.h, p.s[0], dim), kOutsideDepth)) {
          throw Invalid(where + ": the moving box is not proven outside W");
        }
        bound = step_length_up(p.h, {p.s[0]}, dim);
        break;
      case Proof::Kind::Pair:
        // a f_1(c) + b f_2(c) < 0 with a, b >= 0 makes some f_j(c) < 0: the
        // point c + h s_j is outside W, and cube(c, h') holds both points
        // once h' >= max_j |h s_j|_inf
        if (!f.pair(c, p.s, p.h, p.pencils, p.weights, kPairDepth)) {
          throw Invalid(where + ": the pair certificate does not hold");
        }
        bound = step_length_up(p.h, {p.s[0], p.s[1]}, dim);
        break;
      case Proof::Kind::NoDextrousCenter:
        // no centre of C is in W, so no cube centred in C is
        if (!f.outside(c, kOutsideDepth)) throw Invalid(where + ": the box is not proven outside W");
        bound = -std::numeric_limits<double>::infinity();
        break;
    }
    // 2 * bound is exact (or +inf), where edge_upper / 2 could round up
    // for a subnormal edge_upper.
    if (!(2.0 * bound <= edge_upper)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, ": its bound %.17g on the half-edge exceeds claims.edge_upper / 2 = %.17g", bound,
                    0.5 * edge_upper);
      throw Invalid(where + buf);
    }
    ++counts.proofs[p.name];
  }
  counts.leaves = leaves.size();
}

void check_all(const Family& f, const std::vector<Box>& boxes, bool want_inside, const std::string& where);
std::vector<Box> boxes_of(const json& rows, int dim, const std::string& where);

// The lower bound: the cube(center, edge / 2) lies in evidence.lower.cube,
// which the leaves tile, each proven inside W.
void check_lower(const Family& f, const json& claims, const json& lower, Counts& counts) {
  const int dim = f.whole().dim;
  const auto c = point_of(claims.at("center"), dim, "claims.center");
  const double edge = finite(claims.at("edge"), "claims.edge");
  if (!(edge > 0.0)) throw Invalid("claims.edge: a certified cube needs an edge > 0");
  const I h = I(edge) * I(0.5);
  const Box root = box_of(lower.at("cube"), dim, "evidence.lower.cube");
  for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
    if (!(root.lo[k] <= (I(c[k]) - h).inf_down() && (I(c[k]) + h).sup_up() <= root.hi[k])) {
      throw Invalid("evidence.lower.cube: does not contain the claimed cube (claims.center, claims.edge)");
    }
  }
  const std::vector<Box> leaves = boxes_of(lower.at("inside"), dim, "evidence.lower.inside");
  const std::string tiling = tiling_error(root, leaves, dim);
  if (!tiling.empty()) throw Invalid("evidence.lower.inside: do not tile the cube: " + tiling);
  check_all(f, leaves, true, "evidence.lower.inside");
  counts.inside = leaves.size();
}

// The dimension the claims are stated in: the machine's (2 for a planar one).
void check_dimension(const Machine& m, const json& claims) {
  if (integer(field(claims, "dimension", "claims"), "claims.dimension") != m.dim) {
    throw Invalid("claims.dimension: the machine of problem.mechanism has dimension " + std::to_string(m.dim));
  }
}

// What the summary says the upper bound is about.
std::string centers_text(const json& problem) {
  const json& task = problem.at("task");
  if (!task.contains("region")) return "every centre";
  std::string out = "centres in problem.task.region";
  for (const json& row : task.at("region")) {
    out += (out.back() == 'n' ? " [" : " x [") + row.at(0).get<std::string>() + ", " + row.at(1).get<std::string>() +
           "]";
  }
  return printable(out, 400);
}

// The parameter of row `i` of a list naming every toleranced parameter
// once, in any order (`seen` marks those named so far).
const Parameter& named_parameter(const std::vector<Parameter>& params, const std::string& key, std::vector<bool>& seen,
                                 const std::string& where) {
  for (std::size_t k = 0; k < params.size(); ++k) {
    if (params[k].key != key) continue;
    if (seen[k]) throw Invalid(where + ": " + params[k].key + " named twice");
    seen[k] = true;
    return params[k];
  }
  std::string list;
  for (const Parameter& p : params) list += (list.empty() ? "" : ", ") + p.key;
  throw Invalid(where + ": '" + printable(key) + "' is not a parameter with a tolerance in problem.mechanism (" + list +
                ")");
}

// claims.tolerances: the parameter box the claims are about, which must be
// the problem's exactly, a row a toleranced parameter: {"key", "lower",
// "upper"}, the interval's ends as literals (compared as rationals with
// value - tolerance and value + tolerance of the problem's literal).
void check_tolerance_claims(const std::vector<Parameter>& params, const json& rows) {
  const std::string where = "claims.tolerances";
  const json& list = array_of(rows, params.size(), where);
  std::vector<bool> seen(params.size(), false);
  for (std::size_t i = 0; i < params.size(); ++i) {
    const std::string at = where + "[" + std::to_string(i) + "]";
    only_keys(list[i], {"key", "lower", "upper"}, at);
    const Parameter& p = named_parameter(params, text(field(list[i], "key", at), at + ".key"), seen, at + ".key");
    for (const char* end : {"lower", "upper"}) {
      const std::string t = text(field(list[i], end, at), at + "." + end);
      const std::optional<Exact> x = Exact::of_literal(t);
      if (!x || has_tolerance_sign(t)) throw Unreadable(at + "." + end + ": not a decimal or rational literal");
      const Exact& own = std::string(end) == "lower" ? p.lower : p.upper;
      if (compare(*x, own) != 0) {
        throw Invalid(at + "." + end + ": " + printable(t) + " is not the " + end + " end of problem." + p.key + " = " +
                      printable(p.literal) + " (" + own.literal() + ")");
      }
    }
  }
}

// A verify or pave certificate's claims: `known`, and with tolerances
// also claims.tolerances, the problem's box exactly.
void check_task_claims(const Family& f, const json& claims, std::initializer_list<const char*> known) {
  if (!f.toleranced()) {
    only_keys(claims, known, "claims");
    return;
  }
  std::vector<const char*> keys(known);
  keys.push_back("tolerances");
  if (!claims.is_object()) throw Unreadable("claims: expected an object");
  for (const auto& [key, value] : claims.items()) {
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) only_keys(claims, known, "claims");
  }
  check_tolerance_claims(f.parameters(), field(claims, "tolerances", "claims"));
}

// What a verify or pave summary adds with tolerances: the machines its
// verdicts hold for.
std::string family_text(const Family& f) {
  if (!f.toleranced()) return "";
  std::string box;
  for (const Parameter& p : f.parameters()) box += (box.empty() ? "" : ", ") + p.key.substr(10) + " = " + printable(p.literal);
  return ", for every machine of the box " + box;
}

// evidence.upper.machine of a tolerance certificate: the machine whose
// upper bound the claim is. {"kind": "member", "parameters": [{"key",
// "value"}, ...]}: one machine, each toleranced parameter set to a literal
// that must lie in its interval exactly (a corner or the nominal machine);
// the upper bound of a machine of the box bounds the cube inside W for
// every machine of it. {"kind": "every"}: the family itself (proven
// outside W for every machine of the box).
Family upper_machine(const json& problem, int version, const Family& family, const json& upper,
                     std::string& which) {
  const std::string where = "evidence.upper.machine";
  const json& machine = field(upper, "machine", "evidence.upper");
  const std::string kind = text(field(machine, "kind", where), where + ".kind");
  if (kind == "every") {
    only_keys(machine, {"kind"}, where);
    which = "every machine of the box";
    return family;
  }
  if (kind != "member") throw Unreadable(where + ".kind: expected \"member\" or \"every\"");
  only_keys(machine, {"kind", "parameters"}, where);
  const auto& params = family.parameters();
  const json& rows = array_of(field(machine, "parameters", where), params.size(), where + ".parameters");
  json member = problem;
  std::vector<bool> seen(params.size(), false);
  for (std::size_t i = 0; i < params.size(); ++i) {
    const std::string at = where + ".parameters[" + std::to_string(i) + "]";
    only_keys(rows[i], {"key", "value"}, at);
    const Parameter& p = named_parameter(params, text(field(rows[i], "key", at), at + ".key"), seen, at + ".key");
    const std::string value = text(field(rows[i], "value", at), at + ".value");
    const std::optional<Exact> x = Exact::of_literal(value);
    if (!x || has_tolerance_sign(value)) throw Unreadable(at + ".value: not a decimal or rational literal");
    if (compare(*x, p.lower) < 0 || compare(*x, p.upper) > 0) {
      throw Invalid(at + ".value: " + printable(value) + " lies outside problem." + p.key + " = " + printable(p.literal) +
                    ": not a machine of the box");
    }
    member = with_literal(std::move(member), p, value);
    which += (which.empty() ? "the machine " : ", ") + p.key.substr(10) + " = " + printable(value);
  }
  which += " of the box";
  return Family(machine_of(member, version));
}

std::string check_largest_cube(const Family& family, const json& cert, int version) {
  const Machine& m = family.whole();
  const json& claims = cert.at("claims");
  const json& evidence = cert.at("evidence");
  if (family.toleranced()) {
    only_keys(claims, {"task", "dimension", "center", "edge", "edge_upper", "termination", "tolerances"}, "claims");
    check_tolerance_claims(family.parameters(), field(claims, "tolerances", "claims"));
  } else {
    only_keys(claims, {"task", "dimension", "center", "edge", "edge_upper", "termination"}, "claims");
  }
  check_dimension(m, claims);
  Counts counts;
  // edge_upper may be +inf (a leaf without a bound), never NaN or < 0.
  const json& upper_field = field(claims, "edge_upper", "claims");
  if (!upper_field.is_number()) throw Unreadable("claims.edge_upper: expected a number");
  const double edge_upper = upper_field.get<double>();
  if (!(edge_upper >= 0.0)) throw Invalid("claims.edge_upper: expected a number >= 0");
  const double edge = non_negative(field(claims, "edge", "claims"), "claims.edge");
  const bool has_cube = !field(claims, "center", "claims").is_null();
  if (has_cube) {
    check_lower(family, claims, evidence.at("lower"), counts);
  } else if (edge != 0.0) {
    throw Invalid("claims.edge: an edge without a centre");
  }
  const json& upper = field(evidence, "upper", "evidence");
  std::string upper_machine_text;
  if (family.toleranced()) {
    const Family bound = upper_machine(cert.at("problem"), version, family, upper, upper_machine_text);
    check_upper(bound, cert.at("problem"), upper, edge_upper, counts, true);
  } else {
    check_upper(family, cert.at("problem"), upper, edge_upper, counts, false);
  }
  if (!(edge <= edge_upper)) throw Invalid("claims: edge exceeds edge_upper");
  std::string box;
  for (const Parameter& p : family.parameters()) box += (box.empty() ? "" : ", ") + p.key.substr(10) + " = " + printable(p.literal);
  std::string out = "largest cube: edge " + lower_text(edge) + " proven inside W" +
                    (family.toleranced() ? " for every machine of the box " + box : "") + " by " +
                    std::to_string(counts.inside) + " pieces; edge_upper " + upper_text(edge_upper) + " for " +
                    centers_text(cert.at("problem")) +
                    (family.toleranced() ? " (the bound of " + upper_machine_text + ")" : "") + " by " +
                    std::to_string(counts.leaves) + " centre boxes (";
  bool first = true;
  for (const auto& [kind, n] : counts.proofs) {
    out += (first ? "" : ", ") + kind + " " + std::to_string(n);
    first = false;
  }
  return out + ")";
}

// optimize: the cube of claims.edge at claims.center lies in the W of the
// machine with problem.optimize's parameter at the literal claims.design
// (within the range), and no machine with the parameter anywhere in the
// range has a cube of edge above claims.edge_upper: evidence.pieces are
// intervals of the parameter covering the range, each with the upper
// evidence of the search over its family of machines (replayed for every
// machine of it, as a tolerance's).
std::string check_optimize(const json& cert, int version) {
  const json& problem = cert.at("problem");
  const json& claims = cert.at("claims");
  const json& evidence = field(cert, "evidence", "the certificate");
  only_keys(claims, {"task", "dimension", "parameter", "range", "design", "center", "edge", "edge_upper", "termination"},
            "claims");
  only_keys(evidence, {"lower", "pieces"}, "evidence");
  const std::string key = text(field(claims, "parameter", "claims"), "claims.parameter");
  const json& optimize = field(problem, "optimize", "problem");
  if (field(optimize, "parameter", "problem.optimize") != claims.at("parameter") ||
      field(optimize, "range", "problem.optimize") != field(claims, "range", "claims")) {
    throw Invalid("claims: the parameter and range are not problem.optimize's");
  }
  const std::optional<json::json_pointer> place = parameter_place(problem, key);
  if (!place) throw Unreadable("claims.parameter: '" + printable(key) + "' is not a literal of problem.mechanism");
  const json& range = array_of(claims.at("range"), 2, "claims.range");
  std::array<Exact, 2> ends;
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string t = text(range[k], "claims.range");
    const std::optional<Exact> x = Exact::of_literal(t);
    if (!x || has_tolerance_sign(t)) throw Unreadable("claims.range: not a decimal or rational literal");
    ends[k] = *x;
  }
  if (compare(ends[0], ends[1]) >= 0) throw Invalid("claims.range: expected min < max");
  Parameter param{key, {*place}, "[" + range[0].get<std::string>() + ", " + range[1].get<std::string>() + "]", ends[0],
                  ends[1]};
  const Machine scenario_machine = machine_of(problem, version);
  check_dimension(scenario_machine, claims);
  const json& upper_field = field(claims, "edge_upper", "claims");
  if (!upper_field.is_number()) throw Unreadable("claims.edge_upper: expected a number");
  const double edge_upper = upper_field.get<double>();
  if (!(edge_upper >= 0.0)) throw Invalid("claims.edge_upper: expected a number >= 0");
  const double edge = non_negative(field(claims, "edge", "claims"), "claims.edge");
  Counts counts;
  std::string design_text = "no cube certified";
  if (!field(claims, "design", "claims").is_null()) {
    const std::string design = text(claims.at("design"), "claims.design");
    const std::optional<Exact> d = Exact::of_literal(design);
    if (!d || has_tolerance_sign(design)) throw Unreadable("claims.design: not a decimal or rational literal");
    if (compare(*d, ends[0]) < 0 || compare(*d, ends[1]) > 0) throw Invalid("claims.design: not within claims.range");
    if (field(claims, "center", "claims").is_null()) throw Invalid("claims.center: a design without a cube");
    const Family machine(machine_of(with_literal(problem, param, design), version));
    check_lower(machine, claims, field(evidence, "lower", "evidence"), counts);
    design_text = "edge " + lower_text(edge) + " proven inside W by " + std::to_string(counts.inside) +
                  " pieces for the machine " + key.substr(10) + " = " + printable(design, 40);
  } else if (edge != 0.0 || !claims.at("center").is_null()) {
    throw Invalid("claims.edge: an edge without a design");
  }
  if (!(edge <= edge_upper)) throw Invalid("claims: edge exceeds edge_upper");
  // The pieces' intervals, each with its family's upper evidence, cover
  // the range (exactly: their ends are doubles, the range's ends literals).
  const json& pieces = field(evidence, "pieces", "evidence");
  if (!pieces.is_array()) throw Unreadable("evidence.pieces: expected an array");
  std::vector<std::pair<double, double>> spans;
  std::size_t leaves = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const std::string where = "evidence.pieces[" + std::to_string(i) + "]";
    only_keys(pieces[i], {"parameter", "upper"}, where);
    const json& span = array_of(field(pieces[i], "parameter", where), 2, where + ".parameter");
    const double a = finite(span[0], where + ".parameter"), b = finite(span[1], where + ".parameter");
    if (!(a <= b)) throw Invalid(where + ".parameter: not an interval");
    Parameter p = param;
    p.lower = Exact::of_double(a);
    p.upper = Exact::of_double(b);
    const Family family(problem, {p}, kParameterDepth, [&](const json& q) { return machine_of(q, version); });
    Counts piece_counts;
    try {
      check_upper(family, problem, field(pieces[i], "upper", where), edge_upper, piece_counts, false);
    } catch (const Invalid& e) {
      throw Invalid(where + ": " + e.what());
    } catch (const Unreadable& e) {
      throw Unreadable(where + ": " + e.what());
    }
    leaves += piece_counts.leaves;
    spans.emplace_back(a, b);
  }
  if (!std::isfinite(edge_upper) && spans.empty()) {
    return "optimize: " + design_text + "; no bound claimed (edge_upper inf)";
  }
  std::sort(spans.begin(), spans.end());
  if (spans.empty() || compare(Exact::of_double(spans.front().first), ends[0]) > 0) {
    throw Invalid("evidence.pieces: do not cover the range's lower end " + range[0].get<std::string>());
  }
  double reach = spans.front().second;
  for (const auto& [a, b] : spans) {
    if (a > reach) {
      char buf[120];
      std::snprintf(buf, sizeof buf, "evidence.pieces: do not cover the range: a gap (%.17g, %.17g)", reach, a);
      throw Invalid(buf);
    }
    reach = std::max(reach, b);
  }
  if (compare(Exact::of_double(reach), ends[1]) < 0) {
    throw Invalid("evidence.pieces: do not cover the range's upper end " + range[1].get<std::string>());
  }
  return "optimize: " + design_text + "; edge_upper " + upper_text(edge_upper) + " for every machine with " +
         key.substr(10) + " in [" + printable(range[0].get<std::string>(), 40) + ", " +
         printable(range[1].get<std::string>(), 40) + "] by " + std::to_string(spans.size()) + " pieces (" +
         std::to_string(leaves) + " centre boxes)";
}

// The first index i < n with !ok(i), or n. `ok` runs on all cores; indices
// are taken in increasing order, so every index below a failure is checked
// and the answer does not depend on the threads.
template <class F>
std::size_t first_failure(std::size_t n, const F& ok) {
  std::atomic<std::size_t> next{0}, failed{n};
  auto work = [&] {
    for (std::size_t i = next++; i < n && i < failed.load(); i = next++) {
      if (ok(i)) continue;
      std::size_t f = failed.load();
      while (i < f && !failed.compare_exchange_weak(f, i)) {
      }
    }
  };
  const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, 16u);
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads && n > 64; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return failed.load();
}

std::vector<Box> boxes_of(const json& rows, int dim, const std::string& where) {
  if (!rows.is_array()) throw Unreadable(where + ": not a list of boxes");
  std::vector<Box> out;
  out.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) out.push_back(box_of(rows[i], dim, where + "[" + std::to_string(i) + "]"));
  return out;
}

// Every box of `boxes` is proven inside W (or, with want_inside false,
// outside), by the checker's own tests, bisecting when undecided.
void check_all(const Family& f, const std::vector<Box>& boxes, bool want_inside, const std::string& where) {
  const Machine& m = f.whole();
  f.allow(boxes.size());
  const std::size_t bad = first_failure(boxes.size(), [&](std::size_t i) {
    return want_inside ? f.inside(boxes[i], f.toleranced() ? kFamilyInsideDepth : kInsideDepth)
                       : f.outside(boxes[i], kOutsideDepth);
  });
  if (bad < boxes.size()) {
    throw Invalid(where + "[" + std::to_string(bad) + "]: not proven " + (want_inside ? "inside" : "outside") +
                  " W, " + box_text(boxes[bad], m.dim));
  }
}

// verify: the real cube of the literals claims.center and claims.edge
// (which must be problem.task's) is inside W, outside W, or holds a point
// outside W; an unknown verdict claims nothing.
// With tolerances (claims.tolerances, the problem's box exactly), each
// verdict is for every machine of the box: the pieces and the witness are
// replayed over the family (Family), so inside is inside every W(theta),
// and outside and the witness miss every W(theta).
std::string check_verify(const Family& f, const json& cert) {
  const Machine& m = f.whole();
  const int dim = m.dim;
  const json& claims = cert.at("claims");
  const json& task = cert.at("problem").at("task");
  const json& evidence = cert.at("evidence");
  check_task_claims(f, claims, {"task", "dimension", "center", "edge", "verdict", "termination"});
  check_dimension(m, claims);
  if (claims.at("center") != task.at("center") || claims.at("edge") != task.at("edge")) {
    throw Invalid("claims: the cube is not problem.task's center and edge");
  }
  const json& center = claims.at("center");
  if (!center.is_array() || center.size() != static_cast<std::size_t>(dim)) {
    throw Unreadable("claims.center: expected one literal a coordinate");
  }
  const I edge = literal(claims.at("edge"), "claims.edge");
  if (!edge.certainly_positive()) throw Invalid("claims.edge: not > 0");
  const I h = edge * I(0.5);
  std::array<I, 3> lo, hi;
  for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
    const I c = literal(center.at(k), "claims.center");
    lo[k] = c - h;
    hi[k] = c + h;
  }
  const std::string verdict = text(field(claims, "verdict", "claims"), "claims.verdict");
  const std::string family = family_text(f);
  if (verdict == "unknown") return "verify: the verdict is unknown; the certificate claims nothing";

  if (verdict == "not_inside") {
    const json& w = evidence.at("witness");
    const auto p = point_of(w.at("point"), dim, "evidence.witness.point");
    for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
      if (!(lo[k].sup_up() <= p[k] && p[k] <= hi[k].inf_down())) {
        throw Invalid("evidence.witness.point: not certainly in the cube of claims.center and claims.edge");
      }
    }
    bool proven = f.outside(Box{p, p}, 0);
    if (!proven && !w.at("piece").is_null()) {
      // The point lies in a piece proven outside as a whole.
      const Box piece = box_of(w.at("piece"), dim, "evidence.witness.piece");
      bool holds = true;
      for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
        holds = holds && piece.lo[k] <= p[k] && p[k] <= piece.hi[k];
      }
      proven = holds && f.outside(piece, kOutsideDepth);
    }
    if (!proven) throw Invalid("evidence.witness: the witness is not proven outside W");
    return "verify: not_inside, the witness is proven outside W" + family;
  }
  if (verdict != "inside" && verdict != "outside") {
    throw Unreadable("claims.verdict: '" + printable(verdict) + "' is not inside, outside, not_inside or unknown");
  }
  const bool in = verdict == "inside";
  const Box root = box_of(evidence.at("cube"), dim, "evidence.cube");
  for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
    if (!(root.lo[k] <= lo[k].inf_down() && hi[k].sup_up() <= root.hi[k])) {
      throw Invalid("evidence.cube: does not contain the claimed cube (claims.center, claims.edge)");
    }
  }
  const std::string key = in ? "inside" : "outside", other = in ? "outside" : "inside";
  const std::string name = "evidence." + key;
  if (!evidence.at(other).is_array() || !evidence.at(other).empty()) throw Invalid("evidence." + other + ": an " + verdict + " verdict has no such leaves");
  const std::vector<Box> leaves = boxes_of(evidence.at(key), dim, name);
  const std::string tiling = tiling_error(root, leaves, dim);
  if (!tiling.empty()) throw Invalid(name + ": do not tile the cube: " + tiling);
  check_all(f, leaves, in, name);
  return "verify: " + verdict + ", " + std::to_string(leaves.size()) + (leaves.size() == 1 ? " piece" : " pieces") +
         " proven " + verdict + " W" + family;
}

// The sum of the boxes' volumes (areas for dim 2), enclosed at 256 bits
// with outward rounding: exact for the dyadic boxes of a bisection of a
// region with short endpoints, and far tighter than the solver's double
// sums otherwise.
struct VolumeSum {
  mpfr_t lo, hi;
  VolumeSum() {
    mpfr_inits2(256, lo, hi, static_cast<mpfr_ptr>(nullptr));
    mpfr_set_zero(lo, 1);
    mpfr_set_zero(hi, 1);
  }
  ~VolumeSum() { mpfr_clears(lo, hi, static_cast<mpfr_ptr>(nullptr)); }
  VolumeSum(const VolumeSum&) = delete;
  VolumeSum& operator=(const VolumeSum&) = delete;

  void add(const Box& b, int dim) {
    mpfr_t w, plo, phi;
    mpfr_inits2(256, w, plo, phi, static_cast<mpfr_ptr>(nullptr));
    mpfr_set_ui(plo, 1, MPFR_RNDN);
    mpfr_set_ui(phi, 1, MPFR_RNDN);
    for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
      // widths are >= 0 (box_of refuses an empty box)
      mpfr_set_d(w, b.hi[k], MPFR_RNDN);
      mpfr_sub_d(w, w, b.lo[k], MPFR_RNDD);
      mpfr_mul(plo, plo, w, MPFR_RNDD);
      mpfr_set_d(w, b.hi[k], MPFR_RNDN);
      mpfr_sub_d(w, w, b.lo[k], MPFR_RNDU);
      mpfr_mul(phi, phi, w, MPFR_RNDU);
    }
    mpfr_add(lo, lo, plo, MPFR_RNDD);
    mpfr_add(hi, hi, phi, MPFR_RNDU);
    mpfr_clears(w, plo, phi, static_cast<mpfr_ptr>(nullptr));
  }
};

// The claim [a, b] encloses the checker's own sum of the boxes' volumes.
void check_volume(const json& claim, const std::vector<Box>& boxes, int dim, const std::string& where) {
  if (!claim.is_array() || claim.size() != 2) throw Unreadable(where + ": expected [inf, sup]");
  const double a = finite(claim[0], where), b = finite(claim[1], where);
  if (!(a <= b)) throw Invalid(where + ": not an interval");
  VolumeSum sum;
  for (const Box& box : boxes) sum.add(box, dim);
  if (!(mpfr_cmp_d(sum.lo, a) >= 0 && mpfr_cmp_d(sum.hi, b) <= 0)) {
    char buf[200];
    std::snprintf(buf, sizeof buf, ": [%.17g, %.17g] does not enclose the boxes' total, in [%.17g, %.17g]", a, b,
                  mpfr_get_d(sum.lo, MPFR_RNDD), mpfr_get_d(sum.hi, MPFR_RNDU));
    throw Invalid(where + buf);
  }
}

// Base64 (RFC 4648, with '=' padding) to bytes; unreadable otherwise.
std::vector<std::uint8_t> base64_bytes(const json& j, const std::string& where) {
  const std::string t = text(j, where);
  if (t.size() % 4 != 0) throw Unreadable(where + ": not base64 (its length is not a multiple of 4)");
  const auto value = [&](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::vector<std::uint8_t> out;
  out.reserve(t.size() / 4 * 3);
  for (std::size_t i = 0; i < t.size(); i += 4) {
    const bool last = i + 4 == t.size();
    const int pad = last ? (t[i + 3] == '=') + (t[i + 2] == '=' && t[i + 3] == '=') : 0;
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const int d = k >= 4 - static_cast<std::size_t>(pad) ? 0 : value(t[i + k]);
      if (d < 0) throw Unreadable(where + ": not base64 (character " + std::to_string(i + k) + ")");
      v = (v << 6) | static_cast<std::uint32_t>(d);
    }
    out.push_back(static_cast<std::uint8_t>(v >> 16));
    if (pad < 2) out.push_back(static_cast<std::uint8_t>(v >> 8));
    if (pad < 1) out.push_back(static_cast<std::uint8_t>(v));
  }
  return out;
}

// Code `i` of four 2-bit codes a byte, the first in the high bits.
unsigned code_at(const std::vector<std::uint8_t>& bytes, std::size_t i) {
  return (bytes[i / 4] >> (6 - 2 * (i % 4))) & 3u;
}

// `n` codes fill exactly the bytes they need, the unused codes of the
// last byte 0.
void require_packed(const std::vector<std::uint8_t>& bytes, std::size_t n, const std::string& what,
                    const std::string& where) {
  if (bytes.size() != (n + 3) / 4) {
    throw Invalid(where + ": " + std::to_string(bytes.size()) + " bytes, where " + std::to_string(n) + " " + what +
                  " take " + std::to_string((n + 3) / 4));
  }
  for (std::size_t i = n; i < 4 * bytes.size(); ++i) {
    if (code_at(bytes, i) != 0) throw Invalid(where + ": the unused codes of the last byte are not 0");
  }
}

// The leaves of the pave certificate's bisection tree (docs/certificate.md,
// "The tree of a pave certificate"), by kind (inner, outer, boundary,
// unfinished) in the tree's preorder. The checker halves each box itself
// by the split rule, so the leaves tile the region by construction; what
// it checks is that the codes describe one complete tree and nothing else.
std::array<std::vector<Box>, 4> tree_leaves(const json& evidence, const Box& root, int dim, std::size_t& nodes) {
  const json& tree = field(evidence, "tree", "evidence");
  only_keys(tree, {"nodes", "codes"}, "evidence.tree");
  const long long count = integer(field(tree, "nodes", "evidence.tree"), "evidence.tree.nodes");
  if (count < 1) throw Invalid("evidence.tree.nodes: expected at least one node");
  nodes = static_cast<std::size_t>(count);
  const std::vector<std::uint8_t> codes = base64_bytes(field(tree, "codes", "evidence.tree"), "evidence.tree.codes");
  require_packed(codes, nodes, "nodes", "evidence.tree.codes");
  const std::vector<std::uint8_t> verdicts = base64_bytes(field(evidence, "verdicts", "evidence"), "evidence.verdicts");

  std::array<std::vector<Box>, 4> out;
  std::vector<Box> stack{root};
  std::size_t next = 0, leaves = 0;
  while (!stack.empty()) {
    if (next == nodes) {
      throw Invalid("evidence.tree: the tree is not complete after its " + std::to_string(nodes) + " nodes");
    }
    const std::size_t at = next++;
    const unsigned code = code_at(codes, at);
    const Box b = stack.back();
    stack.pop_back();
    if (code == 0) {
      if (leaves / 4 >= verdicts.size()) throw Invalid("evidence.verdicts: fewer verdicts than the tree has leaves");
      out[code_at(verdicts, leaves++)].push_back(b);
      continue;
    }
    const int k = static_cast<int>(code) - 1;
    if (k >= dim) {
      throw Invalid("evidence.tree: node " + std::to_string(at) + " splits coordinate " + std::to_string(k) +
                    " of a box of dimension " + std::to_string(dim));
    }
    const auto halves = bisect(b, k);
    const auto kk = static_cast<std::size_t>(k);
    if (!(b.lo[kk] < halves[0].hi[kk] && halves[0].hi[kk] < b.hi[kk])) {
      throw Invalid("evidence.tree: node " + std::to_string(at) + " halves a box too thin to halve, " + box_text(b, dim));
    }
    stack.push_back(halves[1]);
    stack.push_back(halves[0]);  // preorder: the lower half first
  }
  if (next != nodes) {
    throw Invalid("evidence.tree: the tree is complete after " + std::to_string(next) + " of its " +
                  std::to_string(nodes) + " nodes");
  }
  require_packed(verdicts, leaves, "leaves' verdicts", "evidence.verdicts");
  return out;
}

// pave: the inner, outer, boundary and unfinished boxes tile the region,
// which holds problem.task.region (or, without one, the workspace); every
// inner box is inside W, every outer box outside, and the claimed volumes
// enclose the sums of the inner and of the outer boxes. The boxes are the
// leaves of the bisection tree evidence.tree, so they tile the region.
// With tolerances, inner boxes are inside W(theta) and outer boxes miss
// W(theta) for every machine theta of the box (replayed over the family),
// and the region holds every W(theta).
std::string check_pave(const Family& f, const json& cert) {
  const Machine& m = f.whole();
  const int dim = m.dim;
  const json& claims = cert.at("claims");
  const json& evidence = cert.at("evidence");
  check_task_claims(f, claims, {"task", "dimension", "inner_volume", "outer_volume", "termination"});
  check_dimension(m, claims);
  const Box root = box_of(evidence.at("region"), dim, "evidence.region");
  check_region(f, cert.at("problem").at("task"), root, "evidence.region");
  only_keys(evidence, {"region", "tree", "verdicts"}, "evidence");
  std::size_t nodes = 0;
  const std::array<std::vector<Box>, 4> boxes = tree_leaves(evidence, root, dim, nodes);
  const std::string tiling_text = " (a bisection tree of " + std::to_string(nodes) + " nodes)";
  check_all(f, boxes[0], true, "evidence.inner");
  check_all(f, boxes[1], false, "evidence.outer");
  check_volume(claims.at("inner_volume"), boxes[0], dim, "claims.inner_volume");
  check_volume(claims.at("outer_volume"), boxes[1], dim, "claims.outer_volume");
  char buf[240];
  std::snprintf(buf, sizeof buf, "pave: inner volume >= %s (%zu boxes inside W), outer volume >= %s (%zu boxes "
                "outside W), tiling the region with %zu boundary and %zu unfinished boxes",
                bound_text(claims.at("inner_volume").at(0).get<double>(), MPFR_RNDD, 9).c_str(), boxes[0].size(),
                bound_text(claims.at("outer_volume").at(0).get<double>(), MPFR_RNDD, 9).c_str(), boxes[1].size(),
                boxes[2].size(), boxes[3].size());
  return buf + tiling_text + family_text(f);
}

// The wall time of the run that wrote the certificate (informative), when
// it carries one: run.seconds, a finite number >= 0.
std::optional<double> writer_seconds(const json& cert) {
  if (!cert.contains("run")) return std::nullopt;
  const json& run = cert.at("run");
  only_keys(run, {"seconds"}, "run");
  const json& s = field(run, "seconds", "run");
  if (!s.is_number() || !std::isfinite(s.get<double>()) || !(s.get<double>() >= 0.0)) {
    throw Unreadable("run.seconds: expected a finite number >= 0");
  }
  return s.get<double>();
}

std::string check_sweep(const json& cert);

// One certificate: its format, its problem's machine, and the claims of
// its task. A sweep's certificate bundles one largest-cube certificate a
// row (evidence.rows), each checked as a certificate of its own.
std::string check_certificate(const json& cert) {
  if (!cert.is_object()) throw Unreadable("expected a JSON object");
  const json& format = field(cert, "format", "the certificate");
  const long long version = integer(field(format, "version", "format"), "format.version");
  if (text(field(format, "name", "format"), "format.name") != "dexcube-certificate" || (version != 1 && version != 2)) {
    throw Unreadable("format: not a dexcube-certificate of version 1 or 2");
  }
  const std::string task = text(field(field(cert, "claims", "the certificate"), "task", "claims"), "claims.task");
  if (task == "sweep" || task == "compare" || task == "compare_sweep") return check_sweep(cert);
  if (task == "optimize") {
    bool toleranced = true;
    try {
      toleranced = !toleranced_parameters(field(cert, "problem", "the certificate")).empty();
    } catch (const std::invalid_argument& e) {
      throw Unreadable(e.what());
    }
    if (toleranced) throw Unreadable("problem.mechanism: optimize takes no tolerances");
    return check_optimize(cert, static_cast<int>(version));
  }
  const json& problem = field(cert, "problem", "the certificate");
  std::vector<Parameter> params;
  try {
    params = toleranced_parameters(problem);
  } catch (const std::invalid_argument& e) {
    throw Unreadable(e.what());
  }
  const Machine m = machine_of(problem, static_cast<int>(version));
  if (!params.empty() && task != "largest_cube" && task != "verify" && task != "pave") {
    throw Unreadable("problem." + params.front().key +
                     ": a tolerance is replayed in largest-cube, verify and pave certificates only");
  }
  const Family family = params.empty() ? Family(m)
                                       : Family(problem, params, kParameterDepth, [&](const json& p) {
                                           return machine_of(p, static_cast<int>(version));
                                         });
  std::string summary;
  if (task == "largest_cube") {
    summary = check_largest_cube(family, cert, static_cast<int>(version));
  } else if (task == "verify") {
    summary = check_verify(family, cert);
  } else if (task == "pave") {
    summary = check_pave(family, cert);
  } else {
    throw Unreadable("claims.task: '" + printable(task) + "' is not a task this checker knows");
  }
  if (m.rho) summary += " (with the rho limits of problem.limits)";
  if (m.theta) summary += " (with the theta limits of problem.limits)";
  if (m.passive_cos) summary += " (with the passive limit of problem.limits)";
  return summary;
}

// A sweep or a design map (claims.task "sweep"), a comparison of
// machines ("compare", a row a machine), or a comparison over a sweep
// ("compare_sweep", a row a machine at a point, point by point):
// claims.rows rows, each a
// largest-cube certificate of one point of the grid, whose problem is
// that point's scenario (the swept parameters as their literals). The
// bundle proves what each row proves, for its own machine; problem is the
// sweep's scenario as dexcube echoes it, informative.
std::string check_sweep(const json& cert) {
  const json& claims = cert.at("claims");
  only_keys(claims, {"task", "rows", "points"}, "claims");
  const std::size_t n = index_of(field(claims, "rows", "claims"), "claims.rows");
  const std::size_t points = index_of(field(claims, "points", "claims"), "claims.points");
  if (n > points) throw Invalid("claims.rows: more rows than points");
  const json& evidence = field(cert, "evidence", "the certificate");
  only_keys(evidence, {"rows"}, "evidence");
  const json& rows = array_of(field(evidence, "rows", "evidence"), n, "evidence.rows");
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string where = "evidence.rows[" + std::to_string(i) + "]";
    const json& row = rows[i];
    if (text(field(field(row, "claims", where), "task", where + ".claims"), where + ".claims.task") != "largest_cube") {
      throw Unreadable(where + ".claims.task: a sweep's rows are largest-cube certificates");
    }
    try {
      out += "\n  row " + std::to_string(i) + ": " + check_certificate(row);
    } catch (const Invalid& e) {
      throw Invalid(where + ": " + e.what());
    } catch (const Unreadable& e) {
      throw Unreadable(where + ": " + e.what());
    }
  }
  const std::string task = text(field(claims, "task", "claims"), "claims.task");
  if (task == "compare") return "compare: " + std::to_string(n) + " machines, each one's largest cube valid:" + out;
  if (task == "compare_sweep") {
    return "compare over a sweep: " + std::to_string(n) + " of " + std::to_string(points) +
           " machines at their points, each one's largest cube valid:" + out;
  }
  return "sweep: " + std::to_string(n) + " of " + std::to_string(points) + " rows, each valid:" + out;
}

int run(const std::string& path) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string name = printable(path, 4096);
  const auto unreadable = [&](const std::string& why) {
    std::fprintf(stderr, "dexcube-check: %s: unreadable: %s\n", name.c_str(), why.c_str());
    return 2;
  };
  try {
    const json cert = read_certificate(path);
    if (!cert.is_object()) throw Unreadable("expected a JSON object");
    const std::optional<double> writer = writer_seconds(cert);
    try {
      const std::string summary = check_certificate(cert);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::string timing;
      if (writer) {
        char buf[120];
        std::snprintf(buf, sizeof buf, " (the run that wrote it: %.3g s, %.3gx)", *writer,
                      *writer > 0.0 ? seconds / *writer : 0.0);
        timing = buf;
      }
      std::printf("dexcube-check: %s: valid: %s; %.3g s%s\n", name.c_str(), summary.c_str(), seconds, timing.c_str());
      // A verdict nobody received is not given: a lost standard output
      // (a full disk, a closed descriptor) fails.
      if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        std::fprintf(stderr, "dexcube-check: %s: cannot write the verdict to standard output\n", name.c_str());
        return 1;
      }
      return 0;
    } catch (const Invalid& e) {
      std::fprintf(stderr, "dexcube-check: %s: invalid: %s\n", name.c_str(), e.what());
      return 1;
    }
  } catch (const Unreadable& e) {
    return unreadable(e.what());
  } catch (const json::exception& e) {
    return unreadable(e.what());
  } catch (const std::bad_alloc&) {
    return unreadable("the memory ran out while reading or checking it");
  } catch (const std::exception& e) {
    return unreadable(std::string("unexpected error: ") + e.what());
  }
}

}  // namespace
}  // namespace check

int main(int argc, char** argv) {
  // A reader that goes away is a write error (reported), not a signal; and
  // a closed standard descriptor is taken by /dev/null, so that no file
  // the checker opens can become its standard output.
  std::signal(SIGPIPE, SIG_IGN);
  bool stdout_closed = false;
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1) continue;
    stdout_closed = stdout_closed || fd == 1;
    if (::open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY) != fd) return 2;
  }
  if (stdout_closed) {  // the verdict would reach nobody
    std::fprintf(stderr, "dexcube-check: standard output is closed: the verdict would be lost\n");
    return 1;
  }
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::fprintf(stderr, "usage: dexcube-check CERTIFICATE (.json, or its CBOR twin)\n"
                         "Replays a dexcube certificate (docs/certificate.md).\n"
                         "Exit status: 0 valid, 1 invalid, 2 unreadable.\n");
    return 2;
  }
  try {
    return check::run(argv[1]);
  } catch (...) {
    std::fprintf(stderr, "dexcube-check: unexpected error\n");
    return 2;
  }
}
