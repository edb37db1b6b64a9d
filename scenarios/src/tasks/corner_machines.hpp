// The corners of a tolerances' box as machines of their own: each is a
// real machine within tolerance, whose own largest-cube search bounds the
// robust cube (solver/include/dexcube/robust_cube.hpp, docs/method.md §7).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "dexcube/scenarios/scenario.hpp"

namespace dexcube::scenarios {

// Every corner while there are at most kAllCornersUpTo toleranced
// parameters (64 machines, built in microseconds each; the solver searches
// only the few that seem to shrink the workspace most). Beyond that only
// the two corners with every parameter at the same end.
inline constexpr std::size_t kAllCornersUpTo = 6;

std::vector<Scenario> corner_machines(const Scenario& s);

// The parameters of corner `index` of corner_machines(s), as (key, exact
// literal of the interval's end), in toleranced_parameters() order.
std::vector<std::pair<std::string, std::string>> corner_values(const Scenario& s, std::size_t index);

// "mechanism.leg_length = 0.999, mechanism.base_radius = 6987/13000".
std::string corner_text(const std::vector<std::pair<std::string, std::string>>& values);

}  // namespace dexcube::scenarios
