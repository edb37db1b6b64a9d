// Numbers in the summaries (dexcube/scenarios/output.hpp): a proven bound
// printed with six decimals stays a proven bound, and nothing is printed
// as a negative zero.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "dexcube/scenarios/format.hpp"

using dexcube::scenarios::fixed;
using dexcube::scenarios::fixed_down;
using dexcube::scenarios::fixed_up;

TEST_CASE("a certified edge is printed rounded down, an upper bound up", "[output]") {
  // The Orthoglide's certified edge at accuracy 1e-3: round to nearest
  // would print 0.643826, an edge larger than the one certified.
  const double edge = 0.6438255508593795;
  CHECK(fixed(edge, 6) == "0.643826");
  CHECK(fixed_down(edge, 6) == "0.643825");
  CHECK(fixed_up(edge, 6) == "0.643826");
  const double upper = 0.6448255508583796;
  CHECK(fixed_up(upper, 6) == "0.644826");
  CHECK(fixed_down(upper, 6) == "0.644825");
}

TEST_CASE("directed rounding is exact at the last digit", "[output]") {
  // 0.5 and 0.25 are doubles: nothing is dropped, both directions agree.
  CHECK(fixed_down(0.5, 6) == "0.500000");
  CHECK(fixed_up(0.5, 6) == "0.500000");
  CHECK(fixed_up(0.25, 1) == "0.3");
  CHECK(fixed_down(0.25, 1) == "0.2");
  // 0.1 is 0.1000000000000000055511151231257827...: above 0.1.
  CHECK(fixed_down(0.1, 6) == "0.100000");
  CHECK(fixed_up(0.1, 6) == "0.100001");
  // 0.3 is 0.299999999999999988897769753748434...: below 0.3.
  CHECK(fixed_down(0.3, 6) == "0.299999");
  CHECK(fixed_up(0.3, 6) == "0.300000");
  // A carry through every digit.
  CHECK(fixed_up(9.9999999, 6) == "10.000000");
  CHECK(fixed_up(0.9999999, 0) == "1");
  CHECK(fixed_down(0.9999999, 0) == "0");
}

TEST_CASE("directed rounding of negative numbers and zero", "[output]") {
  CHECK(fixed_down(-0.1, 6) == "-0.100001");
  CHECK(fixed_up(-0.1, 6) == "-0.100000");
  // A tiny negative: down is -0.000001, up is 0 without a sign.
  CHECK(fixed_down(-1e-9, 6) == "-0.000001");
  CHECK(fixed_up(-1e-9, 6) == "0.000000");
  CHECK(fixed_up(-0.0, 6) == "0.000000");
  CHECK(fixed_down(-0.0, 6) == "0.000000");
  CHECK(fixed(-1e-9, 6) == "0.000000");
  CHECK(fixed_up(1e-9, 6) == "0.000001");
  CHECK(fixed_down(1e-9, 6) == "0.000000");
}

TEST_CASE("an infinite bound prints as inf", "[output]") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(fixed_up(inf, 6) == "inf");
  CHECK(fixed_down(-inf, 6) == "-inf");
}
