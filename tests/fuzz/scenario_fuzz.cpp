// libFuzzer harness for the scenario loader (issue 14): any text, with and
// without one override, must either load or be refused with a
// ScenarioError; anything else (another exception, a crash, a sanitizer
// report) is a finding. Built by `make fuzz` with clang, not by `make test`.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "dexcube/scenarios/scenario.hpp"

using namespace dexcube::scenarios;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // The last line, when it looks like KEY=VALUE, is also tried as an override.
  std::vector<Override> overrides;
  const std::size_t nl = text.rfind('\n');
  const std::string_view last = nl == std::string_view::npos ? text : text.substr(nl + 1);
  const std::size_t eq = last.find('=');
  if (eq != std::string_view::npos && eq > 0) {
    overrides.push_back({std::string(last.substr(0, eq)), std::string(last.substr(eq + 1)), ""});
  }
  for (const auto& set : {std::vector<Override>{}, overrides}) {
    try {
      (void)parse_scenario(text, "fuzz.toml", set);
    } catch (const ScenarioError&) {
      // a clear refusal: what the loader is for
    }
  }
  return 0;
}
