#include "dexcube/scenarios/parameters.hpp"

#include <functional>
#include <stdexcept>
#include <string_view>

#include "reader.hpp"

namespace dexcube::scenarios {
namespace {

using detail::indexed;  // reader.hpp: "key[i]"

// "L1", "o2y": a leg's parameter by its letter, the leg numbered from 1.
std::string symbol_of(std::string_view letter, std::size_t leg, char axis = '\0') {
  std::string out(letter);
  out.append(std::to_string(leg + 1));
  if (axis != '\0') out.push_back(axis);
  return out;
}

// Calls f(parameter, slot) for every parameter of s, in the table's order;
// S is Scenario or const Scenario. The one place the names are written.
template <class S, class F>
void each_parameter(S& s, F&& f) {
  auto& m = s.mechanism;
  for (const MachineKey& k : machine_keys()) {
    auto& slot = m.*k.slot;
    if (!slot) continue;
    Parameter p;
    p.name = p.key = std::string("mechanism.") + k.key;
    p.symbol = k.symbol;
    p.sign = k.sign;
    p.value = *slot;
    f(p, *slot);
  }
  if (m.azimuths) {
    // the 3-UPU's legs' azimuths (mechanism.azimuths[i], in mechanism.angle_units)
    for (std::size_t i = 0; i < 3; ++i) {
      Parameter p;
      p.name = p.key = indexed("mechanism.azimuths", i);
      p.symbol = symbol_of("phi", i);
      p.quantity = Quantity::Angle;
      p.sign = Sign::Any;
      p.tolerance = false;
      p.value = (*m.azimuths)[i];
      f(p, (*m.azimuths)[i]);
    }
  }
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const std::string leg = indexed("mechanism.leg", i);
    for (std::size_t k = 0; k < 3; ++k) {
      Parameter offset;
      offset.name = offset.key = indexed(leg + ".offset", k);
      offset.symbol = symbol_of("o", i, "xyz"[k]);
      offset.sign = Sign::Any;
      offset.value = m.legs[i].offset[k];
      f(offset, m.legs[i].offset[k]);
    }
    Parameter length;
    length.name = length.key = leg + ".length";
    length.symbol = symbol_of("L", i);
    length.value = m.legs[i].length;
    f(length, m.legs[i].length);
    if (m.legs[i].azimuth) {
      for (const char* name : {"azimuth", "elevation"}) {
        Parameter angle;
        angle.name = angle.key = leg + "." + name;
        angle.symbol = symbol_of(std::string_view(name).substr(0, 2), i);
        angle.quantity = Quantity::Angle;
        angle.sign = Sign::Any;
        auto& slot = std::string_view(name) == "azimuth" ? *m.legs[i].azimuth : *m.legs[i].elevation;
        angle.value = slot;
        f(angle, slot);
      }
    }
  }
  const auto criterion = [&](const char* name, const char* key, const char* symbol, auto& slot,
                             Quantity quantity = Quantity::Psi) {
    Parameter p;
    p.name = name;
    p.key = key;
    p.symbol = symbol;
    p.quantity = quantity;
    p.machine = false;
    p.tolerance = false;
    p.value = slot;
    f(p, slot);
  };
  criterion("criteria.psi_min", parameter_key("criteria.psi_min").c_str(), "psi_min", s.criteria.psi_min);
  criterion("criteria.psi_max", parameter_key("criteria.psi_max").c_str(), "psi_max", s.criteria.psi_max);
  if (s.criteria.kappa) criterion("criteria.kappa", "criteria.kappa", "kappa_max", *s.criteria.kappa, Quantity::Ratio);
  if (s.limits) {
    // limits.rho[i][j], limits.theta[i][j]: actuator i's min (j = 0) or max;
    // --set writes a one-row form as three rows first (apply_override).
    for (const bool theta : {false, true}) {
      auto& rows = theta ? s.limits->theta : s.limits->rho;
      if (!rows) continue;
      const std::string table = theta ? "limits.theta" : "limits.rho";
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 2; ++j) {
          Parameter p;
          p.name = p.key = indexed(indexed(table, i), j);
          p.symbol = symbol_of(theta ? "theta" : "rho", i) + (j == 0 ? "_min" : "_max");
          p.quantity = theta ? Quantity::Angle : Quantity::Length;
          p.sign = Sign::Any;
          p.machine = false;
          p.tolerance = false;
          p.value = (*rows)[i][j];
          f(p, (*rows)[i][j]);
        }
      }
    }
  }
  if (s.limits && s.limits->passive) {
    Parameter p;
    p.name = p.key = "limits.passive";
    p.symbol = "passive";
    p.quantity = Quantity::Angle;
    p.machine = false;
    p.tolerance = false;
    p.value = *s.limits->passive;
    f(p, *s.limits->passive);
  }
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

const std::vector<MachineKey>& machine_keys() {
  static const std::vector<MachineKey> keys = {
      {"leg_length", "the leg length L", "L", Sign::Positive, &MechanismParams::leg_length},
      {"base_radius", "the base radius R", "R", Sign::Positive, &MechanismParams::base_radius},
      {"platform_radius", "the platform radius r", "r", Sign::NonNegative, &MechanismParams::platform_radius},
      {"arm_length", "the arm length a", "a", Sign::Positive, &MechanismParams::arm_length},
      {"forearm_length", "the forearm length f", "f", Sign::Positive, &MechanismParams::forearm_length},
      {"rail_radius", "the rail radius", "R", Sign::Positive, &MechanismParams::rail_radius},
      {"effector_offset", "the effector offset", "r", Sign::NonNegative, &MechanismParams::effector_offset},
      {"rod_length", "the rod length", "L", Sign::Positive, &MechanismParams::rod_length},
  };
  return keys;
}

// docs/scenarios.md, "Machines". A new preset adds its line here, its
// model in build_model, and nothing else of the loader.
const std::vector<PresetKeys>& preset_keys() {
  static const std::vector<PresetKeys> presets = {
      {"orthoglide", {"leg_length"}, {}},
      {"uranesx", {"leg_length", "base_radius", "platform_radius"}, {}},
      {"custom", {}, {"leg_length"}},  // the legs' default length
      {"delta", {"base_radius", "platform_radius", "arm_length", "forearm_length"}, {}},
      // the UraneSX in a printer's terms: three vertical rails at 0, 120, 240 degrees
      {"linear_delta", {"rod_length", "rail_radius", "effector_offset"}, {}},
      // Tsai's translational 3-UPU: legs of variable length (models/tsai_3upu.hpp)
      {"tsai_3upu", {"base_radius", "platform_radius"}, {}},
  };
  return presets;
}

const PresetKeys& keys_of_preset(const std::string& preset) {
  for (const PresetKeys& p : preset_keys()) {
    if (preset == p.preset) return p;
  }
  throw std::invalid_argument("unknown preset " + preset);
}

bool preset_reads(const PresetKeys& preset, const std::string& key) {
  for (const auto* list : {&preset.required, &preset.optional}) {
    for (const char* k : *list) {
      if (key == k) return true;
    }
  }
  return false;
}

std::string parameter_key(const std::string& name) {
  // criteria.psi is one array [psi_min, psi_max] in the file
  if (name == "criteria.psi_min") return "criteria.psi[0]";
  if (name == "criteria.psi_max") return "criteria.psi[1]";
  return name;
}

std::vector<Parameter> parameters(const Scenario& scenario) {
  std::vector<Parameter> out;
  each_parameter(scenario, [&](const Parameter& p, const Real&) { out.push_back(p); });
  return out;
}

std::optional<Parameter> find_parameter(const Scenario& scenario, const std::string& name) {
  std::optional<Parameter> out;
  each_parameter(scenario, [&](const Parameter& p, const Real&) {
    if (!out && p.name == name) out = p;
  });
  return out;
}

Real* parameter_slot(Scenario& scenario, const std::string& name) {
  Real* out = nullptr;
  each_parameter(scenario, [&](const Parameter& p, Real& slot) {
    if (out == nullptr && p.name == name) out = &slot;
  });
  return out;
}

void for_each_parameter(Scenario& scenario, const std::function<void(const Parameter&, Real&)>& f) {
  each_parameter(scenario, f);
}

std::vector<std::string> parameter_names(const Scenario& scenario) {
  std::vector<std::string> out;
  for (const Parameter& p : parameters(scenario)) out.push_back(p.name);
  return out;
}

std::string psi_range_text(const Scenario& scenario, const std::vector<std::string>& varied) {
  const auto shown = [&](const char* name, const Real& x) {
    for (const std::string& v : varied) {
      if (v == name) return std::string("swept");
    }
    return x.literal;
  };
  std::string text = "psi in [" + shown("criteria.psi_min", scenario.criteria.psi_min) + ", " +
                     shown("criteria.psi_max", scenario.criteria.psi_max) + "]";
  if (!scenario.criteria.kappa) return text;
  const std::string kappa = "kappa <= " + shown("criteria.kappa", *scenario.criteria.kappa);
  return scenario.criteria.psi_defaulted ? kappa + " alone (" + text + " kept: the pencils need finite bounds)"
                                         : text + ", " + kappa;
}

std::string why_not_a_parameter(const Scenario& scenario, const std::string& name) {
  if (find_parameter(scenario, name)) return "";
  const std::string& preset = scenario.mechanism.preset;
  if (starts_with(name, "mechanism.leg[") && preset != "custom") {
    return "preset \"" + preset + "\" has no mechanism.leg tables (only preset \"custom\" does)";
  }
  if (starts_with(name, "mechanism.leg[") && name.find(".direction") != std::string::npos) {
    return "a leg's direction is a unit vector, not a number: it cannot be varied one component at a time; "
           "give it as azimuth and elevation (angles), which can";
  }
  if (name == "criteria.psi" || starts_with(name, "criteria.psi[")) {
    return "vary criteria.psi_min or criteria.psi_max, one bound at a time";
  }
  if (starts_with(name, "limits.rho") || starts_with(name, "limits.theta")) {
    const std::string table = starts_with(name, "limits.rho") ? "limits.rho" : "limits.theta";
    if (!scenario.limits || !(table == "limits.rho" ? scenario.limits->rho : scenario.limits->theta)) {
      return "the scenario has no " + table;
    }
    return "vary one bound of one actuator, " + table + "[i][0] (its min) or " + table + "[i][1] (its max)";
  }
  if (name == "limits.passive") return "the scenario has no [limits] passive";
  for (const MachineKey& k : machine_keys()) {
    if (name == std::string("mechanism.") + k.key) return "preset \"" + preset + "\" has no " + name;
  }
  return "";
}

}  // namespace dexcube::scenarios
