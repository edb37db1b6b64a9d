// The two scenario texts the tolerance and robust-cube tests start from
// (each test edits a literal of them).
#pragma once

#include <string>

namespace dexcube::scenarios::testing {

inline const std::string kUranesx = R"(
[mechanism]
preset = "uranesx"
leg_length = 1
base_radius = "7/13"
platform_radius = "3/26"

[criteria]
psi = [0.5, 2]

[task]
kind = "largest_cube"
accuracy = 0.001
)";

inline const std::string kOrthoglide = R"(
[mechanism]
preset = "orthoglide"
leg_length = 1

[criteria]
psi = [0.5, 2]

[task]
kind = "largest_cube"
accuracy = 0.002
)";

}  // namespace dexcube::scenarios::testing
