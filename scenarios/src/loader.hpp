// Internal to the scenario loader: the sections of a scenario, each read
// by its own unit (read_*.cpp), the overrides written into the parsed file
// (overrides.cpp), and the model built from [mechanism]. scenario.cpp
// reads a scenario through them in this order.
#pragma once

#include <toml++/toml.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dexcube/scenarios/scenario.hpp"
#include "reader.hpp"

namespace dexcube::scenarios::detail {

// overrides.cpp
void apply_override(Reader& r, toml::table& root, const Override& ov, std::size_t index);

// read_mechanism.cpp
Interval radians(const Real& angle, const std::string& units);
MechanismParams read_mechanism(const Reader& r, const toml::table& root);
void build_model(const Reader& r, Scenario& s, const std::string& key);

// read_criteria.cpp
CriteriaParams read_criteria(const Reader& r, const toml::table& root);
std::optional<LimitsParams> read_limits(const Reader& r, const toml::table& root, const MechanismParams& m);

// read_task.cpp
TaskParams read_task(const Reader& r, const toml::table& root);
void check_dimensions(const Reader& r, const Scenario& s);
void check_accuracy(const Reader& r, const Scenario& s);

// read_sweep.cpp
// In a comparison, `machines` are its machines: a parameter is then the
// comparing scenario's own (criteria.*, limits.*) or one machine's,
// compare.machines[I].mechanism.KEY.
std::optional<SweepParams> read_sweep(const Reader& r, const toml::table& root, const Scenario& scenario,
                                      TaskKind kind, const std::vector<Scenario>* machines = nullptr);
std::optional<OptimizeParams> read_optimize(const Reader& r, const toml::table& root, const Scenario& scenario,
                                            TaskKind kind);

// A sweep point: each swept parameter set to its value through the same
// path as --set (an override, in axis order), the point's paper values as
// its reference.
struct SweepPoint {
  struct Setting {
    std::string parameter;
    Real value;
    std::string origin;  // "sweep.offsets[2]", "sweep.axes[1].values[0]": how errors name it
  };
  std::vector<Setting> settings;
  std::optional<Real> paper;
  std::vector<Real> paper_center;
};

SweepPoint sweep_point(const SweepParams& sweep, std::size_t i);

// read_compare.cpp: [compare], read before [mechanism] (a comparison has
// none of its own; the first machine's stands in for the loader's checks).
std::optional<CompareParams> read_compare(const Reader& r, const toml::table& root);
// The root machine i's scenario is read from: `root` without [compare]
// and [reference], with the machine's [mechanism]; r learns the buffers
// of the machine's file and of its overrides (numbered from
// `first_override`), and names the entry in errors about [mechanism].
toml::table machine_root(Reader& r, const toml::table& root, const CompareParams& compare, std::size_t i,
                         std::size_t first_override);

// scenario.cpp: a scenario file's text (a regular file, at most 1 MiB).
std::string read_scenario_text(const std::string& path);

// read_reference.cpp
std::optional<Reference> read_reference(const Reader& r, const toml::table& root);
std::vector<std::string> problem_differences(const Reader& r, const toml::table& run,
                                             const toml::table& reference);

}  // namespace dexcube::scenarios::detail
