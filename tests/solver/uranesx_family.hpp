// The UraneSX family with tolerance t on L, R and r, its machines, and
// machines drawn inside it: the fixture of the tests of the forms in the
// design parameters (family_verify_test.cpp, family_taylor_test.cpp).
#pragma once

#include <array>
#include <memory>
#include <random>

#include "dexcube/criterion.hpp"
#include "dexcube/models/linear_pkm.hpp"

namespace dexcube::test {

inline const Criteria kPaper{Interval::enclose("0.5"), Interval::enclose("2")};
inline const double kR = 7.0 / 13, kr = 3.0 / 26;

inline std::unique_ptr<Mechanism> uranesx_family(double t) {
  const Interval T(-t, t);
  return make_mechanism(uranesx_spec(Interval::enclose("1") + T, Interval::enclose("7/13") + T,
                                     Interval::enclose("3/26") + T));
}
// One machine of it, (L, R, r) as thin intervals.
inline std::unique_ptr<Mechanism> uranesx_machine(double L, double R, double r) {
  return make_mechanism(uranesx_spec(Interval(L), Interval(R), Interval(r)));
}
inline std::unique_ptr<Mechanism> uranesx_machine(const std::array<double, 3>& th) {
  return uranesx_machine(th[0], th[1], th[2]);
}

// A machine strictly inside the family's box (the doubles drawn stay
// within [value - t, value + t] of the exact values, with room for rounding).
inline std::array<double, 3> draw(std::mt19937_64& rng, double t) {
  std::uniform_real_distribution<double> u(-0.999 * t, 0.999 * t);
  return {1.0 + u(rng), kR + u(rng), kr + u(rng)};
}

}  // namespace dexcube::test
