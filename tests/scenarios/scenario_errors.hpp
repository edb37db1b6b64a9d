// The error a scenario text is refused with, for the loader's tests
// (scenario_test.cpp, tolerance_test.cpp); a text that loads fails the test.
#pragma once

#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "dexcube/scenarios/scenario.hpp"

namespace dexcube::scenarios::testing {

inline ScenarioError error_of(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    parse_scenario(text, "test.toml", overrides);
  } catch (const ScenarioError& e) {
    return e;
  }
  FAIL("the scenario was accepted:\n" << text);
  throw std::logic_error("unreachable");
}

}  // namespace dexcube::scenarios::testing
