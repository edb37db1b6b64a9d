#include "dexcube/scenarios/format.hpp"

#include <cmath>
#include <cstdio>

namespace dexcube::scenarios {

std::string fixed(double x, int decimals) {
  char buf[64];
  // Beyond 1e15 "%f" would print every digit of the integer part (309 of
  // them for DBL_MAX): %g keeps it short.
  if (!(std::fabs(x) < 1e15)) {
    std::snprintf(buf, sizeof buf, "%.*g", decimals + 1, x);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  std::string out = buf;
  if (out.front() == '-' && out.find_first_not_of("-0.") == std::string::npos) out.erase(0, 1);
  return out;
}

namespace {

// x with `decimals` digits after the point, rounded toward -inf (`up`
// false) or +inf. A double's decimal expansion ends within 1074 digits
// after the point, and glibc's printf writes it exactly, so the digits
// dropped are the true ones and the direction is exact.
std::string fixed_directed(double x, int decimals, bool up) {
  if (!std::isfinite(x) || !(std::fabs(x) < 1e15)) return fixed(x, decimals);
  char buf[1200];
  std::snprintf(buf, sizeof buf, "%.1100f", std::fabs(x));
  std::string out = buf;
  const std::size_t point = out.find('.');
  const std::size_t keep = point + (decimals > 0 ? 1 + static_cast<std::size_t>(decimals) : 0);
  const bool inexact = out.find_first_not_of('0', point + 1 + static_cast<std::size_t>(decimals)) != std::string::npos;
  out.resize(keep);
  // Rounding the magnitude away from zero: up for x > 0, down for x < 0.
  if (inexact && up != std::signbit(x)) {
    std::size_t i = out.size();
    while (i-- > 0) {
      if (out[i] == '.') continue;
      if (out[i] != '9') {
        ++out[i];
        break;
      }
      out[i] = '0';
      if (i == 0) out.insert(out.begin(), '1');
    }
  }
  if (std::signbit(x) && out.find_first_not_of("0.") != std::string::npos) out.insert(out.begin(), '-');
  return out;
}

}  // namespace

std::string count_of(std::size_t n, std::string_view noun) {
  return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
}

std::string fixed_down(double x, int decimals) { return fixed_directed(x, decimals, false); }
std::string fixed_up(double x, int decimals) { return fixed_directed(x, decimals, true); }

}  // namespace dexcube::scenarios
