// The parameter table: every numeric input of a scenario that a sweep, a
// design map, a tolerance or optimize may vary, named by the key path that
// --set writes (docs/scenarios.md, "Parameters"). Written once here; the
// loader's sweep and optimize tables, the tolerances' corner machines,
// optimize's machine family and the figures' axis labels read it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dexcube/scenarios/scenario.hpp"

namespace dexcube::scenarios {

// What a parameter measures, for its unit: a length in the scenario's
// units, a psi bound (psi's unit), or an angle in limits.angle_units.
enum class Quantity { Length, Psi, Angle, Ratio };

// The values a parameter may take.
enum class Sign { Positive, NonNegative, Any };

struct Parameter {
  std::string name;    // "mechanism.leg_length", "mechanism.leg[0].offset[1]", "criteria.psi_max"
  std::string key;     // where --set writes it: the name, or "criteria.psi[1]" for criteria.psi_max
  std::string symbol;  // in figures and summaries: "L", "R", "r", "L1", "psi_max"
  Quantity quantity = Quantity::Length;
  Sign sign = Sign::Positive;
  bool machine = true;     // of the machine: its model is rebuilt from it (optimize varies only these)
  bool tolerance = true;   // may carry a tolerance ("1 ± 0.001")
  Real value;              // in the scenario
};

// A machine's scalar key ("leg_length") and the presets that read it: the
// loader reads every mechanism scalar through this table (required by
// some presets, optional for others, refused by the rest), the JSON echo
// writes it, and parameters() lists it.
struct MachineKey {
  const char* key;     // in [mechanism]
  const char* what;    // in messages: "the leg length L"
  const char* symbol;  // "L"
  Sign sign;
  std::optional<Real> MechanismParams::*slot;
};
const std::vector<MachineKey>& machine_keys();

// A preset's scalar keys: those it needs and those it may take.
struct PresetKeys {
  const char* preset;
  std::vector<const char*> required;
  std::vector<const char*> optional;
};
const std::vector<PresetKeys>& preset_keys();
const PresetKeys& keys_of_preset(const std::string& preset);  // one of preset_keys()
bool preset_reads(const PresetKeys& preset, const std::string& key);

// Every parameter of the scenario, machine first (per preset: the keys it
// has; per leg of a custom machine its length and offsets), then the
// criteria (psi_min, psi_max) and the limits (passive).
std::vector<Parameter> parameters(const Scenario& scenario);

// The parameter named `name`, or nullopt.
std::optional<Parameter> find_parameter(const Scenario& scenario, const std::string& name);

// Why `name` cannot be varied, when it names an input that is not in the
// table (a direction, a row of limits, a key of another preset), or "".
std::string why_not_a_parameter(const Scenario& scenario, const std::string& name);

// The value of `name` in `scenario`, to change in place; nullptr when the
// scenario has no such parameter.
Real* parameter_slot(Scenario& scenario, const std::string& name);

// Where --set writes the parameter `name`: the TOML key path
// ("criteria.psi[1]" for criteria.psi_max), or `name` itself. --set
// takes either.
std::string parameter_key(const std::string& name);

// Calls f(parameter, its value in the scenario) for every parameter, in
// the order of parameters(), so that a caller may change the values.
void for_each_parameter(Scenario& scenario, const std::function<void(const Parameter&, Real&)>& f);

// The names, for messages: "mechanism.leg_length", "criteria.psi_min", ...
std::vector<std::string> parameter_names(const Scenario& scenario);

// "psi in [0.5, 2.0]" for summaries, a bound that `varied` names (a sweep's
// parameters) shown as "swept": "psi in [0.5, swept]".
std::string psi_range_text(const Scenario& scenario, const std::vector<std::string>& varied);

}  // namespace dexcube::scenarios
