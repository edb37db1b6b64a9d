#include "corner_machines.hpp"

#include "../literal.hpp"

namespace dexcube::scenarios {
namespace {

// The corner_scenario() bits of corner `index`.
unsigned long corner_bits(std::size_t parameters, std::size_t index) {
  if (parameters <= kAllCornersUpTo) return index;
  return index == 0 ? 0UL : ~0UL;
}

std::size_t corner_count(std::size_t parameters) {
  return parameters <= kAllCornersUpTo ? (std::size_t{1} << parameters) : 2;
}

}  // namespace

std::vector<Scenario> corner_machines(const Scenario& s) {
  const std::size_t n = toleranced_parameters(s).size();
  std::vector<Scenario> out;
  if (n == 0) return out;
  for (std::size_t i = 0; i < corner_count(n); ++i) out.push_back(corner_scenario(s, corner_bits(n, i)));
  return out;
}

std::vector<std::pair<std::string, std::string>> corner_values(const Scenario& s, std::size_t index) {
  const auto params = toleranced_parameters(s);
  const unsigned long bits = corner_bits(params.size(), index);
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t k = 0; k < params.size(); ++k) {
    const auto parts = split_tolerance(params[k].second.literal);
    out.emplace_back(params[k].first, ((bits >> k) & 1UL) != 0 ? parts->upper : parts->lower);
  }
  return out;
}

std::string corner_text(const std::vector<std::pair<std::string, std::string>>& values) {
  std::string out;
  for (const auto& [key, v] : values) out += (out.empty() ? "" : ", ") + key + " = " + v;
  return out;
}

}  // namespace dexcube::scenarios
