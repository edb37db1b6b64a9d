#include "dexcube/scenarios/output.hpp"

#include "dexcube/scenarios/parameters.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "dexcube/literal.hpp"

#ifndef DEXCUBE_VERSION
#define DEXCUBE_VERSION "unknown"
#endif

namespace dexcube::scenarios {

const char* version() { return DEXCUBE_VERSION; }

nlohmann::json to_json(const Interval& x) { return nlohmann::json::array({x.inf(), x.sup()}); }

nlohmann::json bound_json(double x) {
  if (std::isnan(x)) return nullptr;
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

double nearest_double(const Real& x) {
  // A toleranced parameter is reported by its nominal value: a decimal by
  // its own nearest double, read by the one grammar (dexcube/literal.hpp),
  // a quotient by its enclosure's midpoint. + 0.0: "-0" is the real 0,
  // reported as 0 (not -0.0).
  const std::string& literal = x.nominal.empty() ? x.literal : x.nominal;
  try {
    const NumberLiteral n = parse_number(literal);
    if (!n.denominator) {
      const double d = dexcube::nearest_double(n.numerator) + 0.0;
      if (contains(x.value, d)) return d;
    }
  } catch (const LiteralError&) {
    // not a literal (cannot happen for a loaded Real): the midpoint below
  }
  return mid(x.value) + 0.0;
}

std::string length_unit(const Scenario& s) {
  const std::string& u = s.mechanism.units;
  return u.empty() || u == "normalized" ? std::string() : " " + u;
}

std::string machine_text(const Scenario& s) {
  std::string out = s.model->name() + " (" + std::to_string(s.dimension) + "D";
  if (!s.mechanism.units.empty()) out += ", units: " + s.mechanism.units;
  // A revolute actuator's psi is a length per radian (docs/method.md §1),
  // not the ratio of two lengths the paper's machines have: said once here.
  if (s.machine.actuation == Actuation::Revolute) {
    const std::string unit = length_unit(s);
    out += ", psi in " + (unit.empty() ? std::string("lengths") : unit.substr(1)) + "/rad";
  } else if (!length_unit(s).empty()) {
    // linear actuators (and the 3-UPU's legs): psi is a ratio of two
    // velocities in the same length unit, whatever that unit is
    out += ", psi dimensionless";
  }
  return out + ")";
}

namespace {

using nlohmann::json;

json literals(const std::vector<Real>& xs) {
  json out = json::array();
  for (const Real& x : xs) out.push_back(x.literal);
  return out;
}

json literals(const Vec3<Real>& xs) { return json::array({xs[0].literal, xs[1].literal, xs[2].literal}); }

json mechanism_literals(const MechanismParams& m) {
  json out = {{"preset", m.preset}};
  for (const MachineKey& k : machine_keys()) {
    if (const std::optional<Real>& x = m.*k.slot) out[k.key] = x->literal;
  }
  if (!m.name.empty()) out["name"] = m.name;
  if (!m.units.empty()) out["units"] = m.units;
  if (m.azimuths) {
    json phi = json::array();
    for (const Real& a : *m.azimuths) phi.push_back(a.literal);
    out["azimuths"] = phi;
    out["angle_units"] = m.angle_units;
  }
  if (!m.legs.empty()) {
    json legs = json::array();
    for (const LegParams& leg : m.legs) {
      json out_leg = {{"offset", literals(leg.offset)}, {"length", leg.length.literal}, {"branch", leg.branch}};
      if (leg.azimuth) {
        out_leg["azimuth"] = leg.azimuth->literal;
        out_leg["elevation"] = leg.elevation->literal;
        out_leg["angle_units"] = leg.angle_units;
      } else {
        out_leg["direction"] = literals(leg.direction);
      }
      legs.push_back(out_leg);
    }
    out["leg"] = legs;
  }
  return out;
}

json criteria_json(const CriteriaParams& c) {
  json out = {{"psi", json::array({c.psi_min.literal, c.psi_max.literal})}};
  if (c.kappa) out["kappa"] = c.kappa->literal;
  return out;
}

json task_json(const TaskParams& t) {
  json out = {{"kind", to_string(t.kind)}, {"threads", t.threads}, {"time_limit", t.time_limit}};
  if (t.accuracy) out["accuracy"] = t.accuracy->literal;
  if (!t.region.empty()) {
    json rows = json::array();
    for (const auto& row : t.region) rows.push_back({row[0].literal, row[1].literal});
    out["region"] = rows;
  }
  if (t.max_boxes) out["max_boxes"] = *t.max_boxes;
  if (t.max_memory) out["max_memory"] = *t.max_memory;
  if (!t.center.empty()) out["center"] = literals(t.center);
  if (t.edge) out["edge"] = t.edge->literal;
  return out;
}

json sweep_json(const SweepParams& s) {
  json out;
  if (s.is_map()) {
    json axes = json::array();
    for (const SweepAxis& a : s.axes) {
      axes.push_back({{"parameter", a.parameter},
                      {a.offsets ? "offsets" : "values", literals(a.given)},
                      {"points", literals(a.values)}});
    }
    out["axes"] = axes;
  } else {
    out = {{"parameter", s.parameter},
           {s.offsets ? "offsets" : "values", literals(s.given)},
           {"points", literals(s.values)}};
  }
  if (!s.paper.empty()) out["paper"] = literals(s.paper);
  if (!s.paper_centers.empty()) {
    json centers = json::array();
    for (const auto& c : s.paper_centers) centers.push_back(literals(c));
    out["paper_centers"] = centers;
  }
  return out;
}

json optimize_json(const OptimizeParams& o) {
  json out = {{"parameter", o.parameter},
              {o.offsets ? "offsets" : "values", json::array({o.given[0].literal, o.given[1].literal})},
              {"range", json::array({o.range[0].literal, o.range[1].literal})}};
  if (o.min_width) out["min_width"] = o.min_width->literal;
  if (o.max_pieces) out["max_pieces"] = *o.max_pieces;
  return out;
}

// [compare]: each machine's own mechanism is in the compare result's
// "mechanism" list, not here.
json compare_json(const CompareParams& c) {
  json machines = json::array();
  for (const CompareMachine& m : c.machines) {
    json entry = {{"key", m.key}};
    if (!m.scenario.empty()) {
      entry["scenario"] = m.scenario;
      json sets = json::array();
      for (const Override& o : m.sets) sets.push_back(o.key + "=" + o.value);
      entry["set"] = sets;
    }
    machines.push_back(entry);
  }
  return {{"normalise", c.normalise}, {"pave_accuracy", c.pave_accuracy.literal}, {"machines", machines}};
}

json reference_json(const Reference& r) {
  json out = json::object();
  if (r.edge) out["edge"] = r.edge->literal;
  if (!r.center.empty()) out["center"] = literals(r.center);
  return out;
}

// [limits] as its literals: rho or theta rows, passive and (with an angle)
// angle_units.
json limits_json(const LimitsParams& limits) {
  json out = json::object();
  const auto rows = [](const LimitsParams::Rows& r) {
    json a = json::array();
    for (const auto& row : r) a.push_back(json::array({row[0].literal, row[1].literal}));
    return a;
  };
  if (limits.rho) out["rho"] = rows(*limits.rho);
  if (limits.theta) out["theta"] = rows(*limits.theta);
  if (limits.passive) out["passive"] = limits.passive->literal;
  if (limits.theta || limits.passive) out["angle_units"] = limits.angle_units;
  return out;
}

}  // namespace

json scenario_json(const Scenario& s) {
  json overrides = json::array();
  for (const Override& o : s.overrides) overrides.push_back(o.key + "=" + o.value);
  json out = {{"file", s.file},
              {"overrides", overrides},
              {"mechanism", mechanism_literals(s.mechanism)},
              {"criteria", criteria_json(s.criteria)},
              {"task", task_json(s.task)}};
  if (!s.description.empty()) out["description"] = s.description;
  if (s.sweep) out["sweep"] = sweep_json(*s.sweep);
  if (s.optimize) out["optimize"] = optimize_json(*s.optimize);
  if (s.compare) {
    out.erase("mechanism");  // the first machine's, which stands in for the loader's checks
    out["compare"] = compare_json(*s.compare);
  }
  if (s.reference) out["reference"] = reference_json(*s.reference);
  if (s.limits) out["limits"] = limits_json(*s.limits);
  return out;
}

json result_header(const Scenario& s, std::string_view task) {
  json mechanism = mechanism_literals(s.mechanism);
  mechanism["name"] = s.model->name();
  mechanism["dimension"] = s.dimension;
  json criteria = criteria_json(s.criteria);
  criteria["psi_enclosure"] = {to_json(s.criteria.psi_min.value), to_json(s.criteria.psi_max.value)};
  if (s.limits) {
    const json limits = limits_json(*s.limits);
    for (const char* key : {"rho", "theta", "passive"}) {
      if (limits.contains(key)) criteria[std::string(key) + (key[0] == 'p' ? "_limit" : "_limits")] = limits[key];
    }
    if (s.limits->theta || s.limits->passive) criteria["angle_units"] = s.limits->angle_units;
  }
  return {{"task", std::string(task)},
          {"dexcube_version", version()},
          {"mechanism", mechanism},
          {"criteria", criteria},
          {"scenario", scenario_json(s)}};
}

}  // namespace dexcube::scenarios
