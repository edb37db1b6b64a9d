// [mechanism] and its [[mechanism.leg]] tables, and the model built from
// them (loader.hpp).
#include <toml++/toml.h>

#include <cmath>
#include <cstdint>
#include <sstream>

#include "dexcube/models/delta.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/models/tsai_3upu.hpp"
#include "dexcube/scenarios/parameters.hpp"
#include "dexcube/trig.hpp"
#include "literal.hpp"
#include "loader.hpp"

namespace dexcube::scenarios::detail {

namespace {

// The model refuses directions farther than this from unit length
// (models/src/linear_pkm.cpp); the loader says so first, with the value.
constexpr double kUnitTolerance = 1e-12;

}  // namespace

// An angle literal in radians, enclosed: from degrees through an enclosure
// of pi (trig.hpp).
Interval radians(const Real& angle, const std::string& units) {
  return units == "deg" ? radians_from_degrees(angle.value) : angle.value;
}

namespace {

// The presets, from their table (parameters.cpp).
const std::vector<std::string>& presets() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const PresetKeys& p : preset_keys()) out.push_back(p.preset);
    return out;
  }();
  return names;
}

LegParams read_leg(const Reader& r, const toml::node& n, const std::string& key,
                   const std::optional<Real>& default_length) {
  const toml::table& t = as_table(r, n, key);
  check_keys(r, t, "mechanism.leg", key);
  LegParams leg;
  const std::string vec = "an array of 3 numbers [x, y, z]";
  const bool angles = t.get("azimuth") != nullptr || t.get("elevation") != nullptr;
  if (angles) {
    // The direction as two angles: (cos e cos a, cos e sin a, sin e),
    // enclosed, so it is a unit vector within its enclosure and may carry
    // a tolerance like any angle.
    if (t.get("direction") != nullptr) {
      r.fail(join(key, "direction"), "give the direction or its azimuth and elevation, not both");
    }
    for (const char* name : {"azimuth", "elevation"}) {
      if (t.get(name) == nullptr) {
        r.fail(join(key, name), "missing; a direction given as angles needs azimuth and elevation");
      }
    }
    if (const toml::node* u = t.get("angle_units")) {
      leg.angle_units = choose(r, *u, join(key, "angle_units"), {"rad", "deg"});
    }
    leg.azimuth = read_real(r, *t.get("azimuth"), join(key, "azimuth"), Tolerance::Allowed);
    leg.elevation = read_real(r, *t.get("elevation"), join(key, "elevation"), Tolerance::Allowed);
    const Vec3<Interval> e = leg_direction(leg);
    for (std::size_t k = 0; k < 3; ++k) leg.direction[k].value = e[k];
  } else if (t.get("angle_units") != nullptr) {
    r.fail(join(key, "angle_units"), "only used with azimuth and elevation");
  }
  for (const char* name : {"direction", "offset"}) {
    if (angles && std::string_view(name) == "direction") continue;
    const std::string k = join(key, name);
    const toml::node* v = t.get(name);
    if (v == nullptr) {
      r.fail(k, std::string("missing; every leg needs a ") + name + " " + vec +
                    (std::string_view(name) == "direction" ? " (or azimuth and elevation)" : ""));
    }
    const bool offset = std::string_view(name) == "offset";
    const std::vector<Real> xyz = offset ? read_lengths(r, *v, k, 3, vec, Tolerance::Allowed)
                                         : read_reals(r, *v, k, 3, vec, Tolerance::Refused);
    Vec3<Real>& dst = std::string_view(name) == "direction" ? leg.direction : leg.offset;
    for (int i = 0; i < 3; ++i) dst[static_cast<std::size_t>(i)] = xyz[static_cast<std::size_t>(i)];
  }
  const Interval norm_sq =
      sqr(leg.direction[0].value) + sqr(leg.direction[1].value) + sqr(leg.direction[2].value);
  if (!angles && !contains(norm_sq, 1.0) && !(std::fabs(mid(norm_sq) - 1.0) < kUnitTolerance)) {
    std::ostringstream got;
    got.precision(17);
    got << mid(norm_sq);
    r.fail(join(key, "direction"),
           "expected a unit vector (|e|^2 = 1 within 1e-12), got |e|^2 = " + got.str() +
               "; write the components with at least 13 significant digits, as exact "
               "values such as \"3/5\", or as azimuth and elevation");
  }
  if (const toml::node* v = t.get("length")) {
    leg.length = read_length(r, *v, join(key, "length"), Tolerance::Allowed);
  } else if (default_length) {
    leg.length = *default_length;
  } else {
    r.fail(join(key, "length"), "missing; give the leg a length or set mechanism.leg_length");
  }
  require_positive(r, leg.length, join(key, "length"));
  if (const toml::node* v = t.get("branch")) {
    const std::int64_t b = read_integer(r, *v, join(key, "branch"));
    if (b != 1 && b != -1) r.fail(join(key, "branch"), "expected 1 or -1, got " + std::to_string(b));
    leg.branch = static_cast<int>(b);
  }
  return leg;
}

}  // namespace

MechanismParams read_mechanism(const Reader& r, const toml::table& root) {
  const toml::table& t = required_table(r, root, "", "mechanism");
  check_keys(r, t, "mechanism", "mechanism");
  MechanismParams m;
  const toml::node* preset = t.get("preset");
  if (preset == nullptr) r.fail("mechanism.preset", "missing; expected " + quoted_list(presets()));
  m.preset = choose(r, *preset, "mechanism.preset", presets());
  if (const toml::node* v = t.get("units")) {
    m.units = read_label(r, *v, "mechanism.units");
  }
  if (const toml::node* v = t.get("name")) m.name = read_label(r, *v, "mechanism.name");
  if (const toml::node* a = t.get("azimuths")) {
    if (m.preset != "tsai_3upu") {
      r.fail("mechanism.azimuths", "only preset \"tsai_3upu\" takes the legs' azimuths (a custom machine gives each "
                                   "leg's direction in its [[mechanism.leg]] table)");
    }
    m.azimuths = read_reals(r, *a, "mechanism.azimuths", 3, "three angles [phi_1, phi_2, phi_3]");
    const toml::node* u = t.get("angle_units");
    if (u == nullptr) r.fail("mechanism.angle_units", "missing; mechanism.azimuths needs \"deg\" or \"rad\"");
    m.angle_units = choose(r, *u, "mechanism.angle_units", {"rad", "deg"});
  } else if (t.get("angle_units") != nullptr) {
    r.fail("mechanism.angle_units", "only used with mechanism.azimuths");
  }

  // The scalars, each from the table of machine keys (parameters.cpp):
  // read where the preset reads it, required where it needs it, refused
  // where it does not, with the presets that do.
  const PresetKeys& preset_table = keys_of_preset(m.preset);
  for (const MachineKey& k : machine_keys()) {
    const std::string key = join("mechanism", k.key);
    const toml::node* v = t.get(k.key);
    const bool reads = preset_reads(preset_table, k.key);
    if (v != nullptr && !reads) {
      std::vector<std::string> users, own;
      for (const PresetKeys& p : preset_keys()) {
        if (preset_reads(p, k.key)) users.push_back(p.preset);
      }
      for (const char* own_key : preset_table.required) own.push_back(own_key);
      for (const char* own_key : preset_table.optional) own.push_back(own_key);
      std::string list;
      for (std::size_t i = 0; i < own.size(); ++i) list += (i ? ", " : "") + own[i];
      r.fail(key, std::string("only used by preset") + (users.size() == 1 ? " " : "s ") + quoted_list(users) +
                      "; preset \"" + m.preset + "\" reads " + (list.empty() ? "its legs" : list));
    }
    if (v == nullptr) {
      for (const char* needed : preset_table.required) {
        if (std::string_view(needed) == k.key) r.fail(key, "missing; preset \"" + m.preset + "\" needs " + k.what);
      }
      continue;
    }
    Real x = read_length(r, *v, key, Tolerance::Allowed);
    require_sign(r, k.sign, x, key);
    m.*k.slot = std::move(x);
  }
  const toml::node* legs = t.get("leg");
  if (m.preset == "custom") {
    const std::string what = "three [[mechanism.leg]] tables";
    if (legs == nullptr) r.fail("mechanism.leg", "missing; preset \"custom\" needs " + what);
    const toml::array& a = read_array(r, *legs, "mechanism.leg", what);
    if (a.size() != 3) {
      r.fail("mechanism.leg", "expected " + what + ", got " + std::to_string(a.size()));
    }
    for (std::size_t i = 0; i < 3; ++i) {
      m.legs.push_back(read_leg(r, a[i], indexed("mechanism.leg", i), m.leg_length));
    }
  } else if (legs != nullptr) {
    r.fail("mechanism.leg", "only used by preset \"custom\"");
  }
  return m;
}

// ---- the model ---------------------------------------------------------------

namespace {

// Any of the machine's scalars (the table of machine keys, parameters.cpp)
// or its legs' values.
bool any_tolerance(const MechanismParams& m) {
  for (const MachineKey& k : machine_keys()) {
    const std::optional<Real>& x = m.*k.slot;
    if (x && x->has_tolerance()) return true;
  }
  for (const LegParams& leg : m.legs) {
    if (leg.length.has_tolerance()) return true;
    for (const Real& x : leg.offset) {
      if (x.has_tolerance()) return true;
    }
    for (const std::optional<Real>* angle : {&leg.azimuth, &leg.elevation}) {
      if (*angle && (*angle)->has_tolerance()) return true;
    }
  }
  return false;
}

// The legs from the enclosures (a toleranced parameter is a wide interval),
// the exact cylinders from the nominal literals: with a tolerance they
// describe the nominal machine only (PkmSpec::exact_is_nominal).
PkmSpec build_spec(const MechanismParams& m) {
  const bool nominal_only = any_tolerance(m);
  if (m.preset == "linear_delta") {
    PkmSpec spec = uranesx_spec(m.rod_length->nominal, m.rail_radius->nominal, m.effector_offset->nominal);
    const PkmSpec over = uranesx_spec(m.rod_length->value, m.rail_radius->value, m.effector_offset->value);
    spec.legs = over.legs;
    spec.parameters = over.parameters;
    spec.exact_is_nominal = nominal_only;
    spec.name = "linear_delta";
    return spec;
  }
  if (m.preset == "orthoglide") {
    PkmSpec spec = orthoglide_spec(m.leg_length->nominal);
    const PkmSpec over = orthoglide_spec(m.leg_length->value);
    spec.legs = over.legs;
    spec.parameters = over.parameters;
    spec.exact_is_nominal = nominal_only;
    return spec;
  }
  if (m.preset == "uranesx") {
    PkmSpec spec = uranesx_spec(m.leg_length->nominal, m.base_radius->nominal, m.platform_radius->nominal);
    const PkmSpec over = uranesx_spec(m.leg_length->value, m.base_radius->value, m.platform_radius->value);
    spec.legs = over.legs;
    spec.parameters = over.parameters;  // how the legs depend on L, R, r
    spec.exact_is_nominal = nominal_only;
    return spec;
  }
  PkmSpec spec;
  spec.name = "custom";
  spec.has_exact = true;
  spec.exact_is_nominal = nominal_only;
  for (std::size_t i = 0; i < 3; ++i) {
    const LegParams& leg = m.legs[i];
    LegSpec& out = spec.legs[i];
    out.direction = leg_direction(leg);
    for (std::size_t k = 0; k < 3; ++k) out.offset[k] = leg.offset[k].value;
    out.length = leg.length.value;
    out.branch = leg.branch;
    // Exact cylinders exist when e_i is a signed coordinate axis; the axis
    // passes through p = -offset (clearance = L^2 - |(p + offset) perp|^2).
    int axis = -1;
    for (int k = 0; k < 3; ++k) {
      const Interval& e = out.direction[static_cast<std::size_t>(k)];
      if (is_thin(e) && std::fabs(e.inf()) == 1.0) axis = k;
    }
    if (axis < 0) {
      spec.has_exact = false;
      continue;
    }
    ExactCylinder& cyl = spec.exact[i];
    cyl.axis = axis;
    cyl.length = leg.length.nominal;
    for (std::size_t k = 0; k < 3; ++k) {
      cyl.rational[k] =
          static_cast<int>(k) == axis ? "0" : negate_literal(leg.offset[k].nominal);
      // From a std::string: GCC 12 at -O3 warns (-Wrestrict, a false positive)
      // on operator=(const char*) here once this is a unit of its own.
      cyl.sqrt3[k] = std::string("0");
    }
  }
  return spec;
}

// Tsai's 3-UPU (models/tsai_3upu.hpp): its workspace is bounded by the
// legs' strokes alone, so [limits] rho is required, with rho_min > 0 (a leg
// of length zero has no direction).
TsaiSpec tsai_spec(const Reader& r, const Scenario& s) {
  const MechanismParams& m = s.mechanism;
  if (!s.limits || !s.limits->rho) {
    r.fail("limits.rho", "missing; preset \"tsai_3upu\" needs the legs' strokes [min, max] (or three rows "
                         "[[min, max], ...]): they bound its workspace");
  }
  TsaiSpec spec;
  spec.name = m.name.empty() ? "tsai_3upu" : m.name;
  spec.base_radius = m.base_radius->value;
  spec.platform_radius = m.platform_radius->value;
  for (std::size_t i = 0; i < 3; ++i) {
    const Real& lo = (*s.limits->rho)[i][0];
    if (!certainly_positive(lo.value)) {
      r.fail(indexed(indexed("limits.rho", i), 0),
             "expected a stroke min > 0 for preset \"tsai_3upu\" (a leg of length 0 has no direction), got " +
                 short_text(lo.literal));
    }
    spec.stroke_max[i] = (*s.limits->rho)[i][1].value;
  }
  if (m.azimuths) {
    // Reduced to about [-180, 180] degrees first, where the trig's series
    // hold (trig.hpp: |x| <= 4): by whole turns, exactly in degrees (an
    // integer multiple of 360 below 2^53), or by an enclosure of 2 pi.
    std::array<Interval, 3> phi;
    for (std::size_t i = 0; i < 3; ++i) {
      const Real& a = (*m.azimuths)[i];
      const bool degrees = m.angle_units == "deg";
      const double turn = degrees ? 360.0 : 2.0 * M_PI;
      const double k = std::nearbyint(mid(a.value) / turn);
      if (!(std::fabs(k) < 0x1p40)) {
        r.fail(indexed("mechanism.azimuths", i), "expected an angle of at most 2^40 turns, got " + short_text(a.literal));
      }
      Real reduced = a;
      reduced.value = degrees ? a.value - Interval(360.0 * k) : a.value - Interval(k) * Interval(2.0) * pi_enclosure();
      phi[i] = radians(reduced, m.angle_units);
    }
    spec.azimuth = phi;
  }
  return spec;
}

}  // namespace

void build_model(const Reader& r, Scenario& s, const std::string& key) {
  try {
    Machine machine;
    const MechanismParams& m = s.mechanism;
    if (m.preset == "delta") {
      // Revolute actuators (models/delta.hpp).
      machine = make_machine(DeltaSpec{m.name.empty() ? "delta" : m.name, m.base_radius->value,
                                       m.platform_radius->value, m.arm_length->value, m.forearm_length->value});
    } else if (m.preset == "tsai_3upu") {
      machine = make_machine(tsai_spec(r, s));
    } else {
      PkmSpec spec = build_spec(m);
      if (!m.name.empty()) spec.name = m.name;
      machine = make_machine(spec);
    }
    s.model = std::move(machine.mechanism);
    s.machine = std::move(machine.description);
  } catch (const std::invalid_argument& e) {
    r.fail(key, one_line(e.what()));
  }
  s.dimension = s.model->dimension();
}

}  // namespace dexcube::scenarios::detail
