// JSON results: the common header every result carries, the JSON form of
// intervals and bounds, and the text a summary says about its scenario.
//
// Number formatting (fixed, fixed_down, fixed_up, count_of) is in
// format.hpp and the result files and interrupts (OutputFile,
// catch_interrupts) in output_file.hpp; both are included here for the
// code that writes a whole result.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

#include "dexcube/interval.hpp"
#include "dexcube/scenarios/format.hpp"
#include "dexcube/scenarios/output_file.hpp"
#include "dexcube/scenarios/scenario.hpp"

namespace dexcube::scenarios {

// The version compiled into the library (the CMake project version).
const char* version();

// [inf, sup]
nlohmann::json to_json(const Interval& x);

// A bound that may be infinite: a JSON number when finite, else the string
// "inf" or "-inf" (JSON has no infinity; nlohmann would write null), and
// null for NaN. README.md, "Command line", documents it.
nlohmann::json bound_json(double x);

// The double nearest a literal's value, for reports (never for solving):
// correctly rounded for decimals, the enclosure's midpoint for "p/q".
double nearest_double(const Real& x);

// "orthoglide (3D)", or "orthoglide (3D, units: mm)" when the scenario
// gives mechanism.units; a revolute machine adds psi's unit ("delta (3D,
// units: m, psi in m/rad)").
std::string machine_text(const Scenario& scenario);

// " mm", to print after a length: mechanism.units, except "normalized"
// (lengths in units of the legs, said once by machine_text) and none.
std::string length_unit(const Scenario& scenario);

// The scenario as it was run: file, overrides, and every parameter as the
// literal it was written as.
nlohmann::json scenario_json(const Scenario& scenario);

// {"task": task, "dexcube_version", "mechanism": {name, preset, dimension,
// literals}, "criteria": {...}, "scenario": scenario_json(...)}; a task adds
// its own results to this object.
nlohmann::json result_header(const Scenario& scenario, std::string_view task);

}  // namespace dexcube::scenarios
