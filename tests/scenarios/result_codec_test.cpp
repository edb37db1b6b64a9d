// A sweep point's result sent between MPI processes comes back bit for bit
// (tasks/result_codec.hpp), and malformed data is refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "tasks/result_codec.hpp"

using namespace dexcube;
using namespace dexcube::scenarios;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same(const Interval& a, const Interval& b) { return same_bits(a.inf(), b.inf()) && same_bits(a.sup(), b.sup()); }

LargestCubeResult sample() {
  LargestCubeResult r;
  r.dimension = 2;
  r.center = {-0.013288270762553254, 3.3497284870290705e-17, 0.0};
  r.edge = 0.51936290123;
  r.edge_upper = std::nextafter(0.52036290123, 1.0);
  r.termination = Termination::BoxLimit;
  r.joint_ranges = {Interval(-1.2, -1.1), Interval(-0.9, std::nextafter(-0.8, 0.0)), Interval::empty()};
  r.strokes = {0.1, 0.2, 0.30000000000000004};
  r.psi_range = {Interval(0.5, 0.5775), Interval(0.5, 1.7959), Interval(1.6645, 1.7959)};
  r.binding_point = Point{0.498826, -0.025651, 0.0};
  r.binding_distance = 0.026873;
  r.stats.boxes = 5'000'000;
  r.stats.verifications = (std::size_t{1} << 52) + 1;
  r.stats.local_solves = 7;
  r.stats.proposals_tried = 3;
  r.stats.proposals_accepted = 2;
  r.stats.witnesses = 511;
  r.stats.threads = 1;
  r.stats.seconds = 0.0598;
  return r;
}

}  // namespace

TEST_CASE("a result survives encoding bit for bit", "[codec]") {
  const LargestCubeResult r = sample();
  const LargestCubeResult d = decode_result(encode_result(r));
  CHECK(d.dimension == 2);
  REQUIRE(d.center);
  for (std::size_t k = 0; k < 3; ++k) CHECK(same_bits((*d.center)[k], (*r.center)[k]));
  CHECK(same_bits(d.edge, r.edge));
  CHECK(same_bits(d.edge_upper, r.edge_upper));
  CHECK(d.termination == Termination::BoxLimit);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(same(d.joint_ranges[k], r.joint_ranges[k]));
    CHECK(same_bits(d.strokes[k], r.strokes[k]));
    CHECK(same(d.psi_range[k], r.psi_range[k]));
  }
  REQUIRE(d.binding_point);
  CHECK(same_bits((*d.binding_point)[1], -0.025651));
  CHECK(same_bits(d.binding_distance, r.binding_distance));
  CHECK(d.stats.boxes == r.stats.boxes);
  CHECK(d.stats.verifications == r.stats.verifications);
  CHECK(d.stats.witnesses == 511);
  CHECK(d.stats.threads == 1);
  CHECK(same_bits(d.stats.seconds, r.stats.seconds));
}

TEST_CASE("a result without a cube keeps its absent centre, infinite bound and no binding point", "[codec]") {
  LargestCubeResult r;
  r.edge_upper = std::numeric_limits<double>::infinity();
  r.termination = Termination::TimeLimit;
  const LargestCubeResult d = decode_result(encode_result(r));
  CHECK(!d.center);
  CHECK(d.edge_upper == std::numeric_limits<double>::infinity());
  CHECK(d.termination == Termination::TimeLimit);
  CHECK(!d.binding_point);
}

TEST_CASE("malformed result data is refused", "[codec]") {
  std::vector<double> data = encode_result(sample());
  data.pop_back();
  CHECK_THROWS(decode_result(data));
  data = encode_result(sample());
  data[7] = 17.0;  // the termination: no such enumerator
  CHECK_THROWS(decode_result(data));
  data = encode_result(sample());
  data[1] = 2.0;  // the centre's flag: neither absent nor present
  CHECK_THROWS(decode_result(data));
  data = encode_result(sample());
  data[0] = 0.5;  // the dimension: not a count
  CHECK_THROWS(decode_result(data));
}
