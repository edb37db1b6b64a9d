// prove_cube(): inside, outside, and not_inside with a witness that is a
// point of the box where the criterion fails (issue 10, item 1).
#include <catch2/catch.hpp>

#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/prove_cube.hpp"

using namespace dexcube;

namespace {

const Criteria kPaper{Interval::enclose("0.5"), Interval::enclose("2")};
const Criteria kNarrow{Interval::enclose("0.5"), Interval::enclose("1.5")};

}  // namespace

TEST_CASE("prove_cube: a cube holding a dextrous point and a non-dextrous one is not_inside",
          "[prove_cube]") {
  // The example: the cube contains the isotropic origin (psi = 1),
  // so it is not outside, and its (+,+,+) corner breaks psi <= 1.5.
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const Box cube = cube_box({0.06965, 0.06965, 0.06965}, 0.4645 / 2, 3);
  const ProveResult r = prove_cube(*mech, cube, kNarrow);
  CHECK(r.verdict == BoxVerdict::NotInside);
  CHECK(r.center_dextrous);  // the origin side: a dextrous point
  CHECK(r.outside_pieces > 0);
  REQUIRE(r.witness);
  const Point& w = *r.witness;
  for (int k = 0; k < 3; ++k) CHECK(contains(cube[k], w[k]));
  CHECK(r.witness_verdict == Verdict::Outside);
  CHECK(point_margins(*mech, w, kNarrow).margin() < 0.0);
  // certify_inside() says Outside here: the cube search's question only.
  CHECK(certify_inside(*mech, cube, kNarrow).verdict == Verdict::Outside);
  CHECK(std::string(to_string(r.verdict)) == "not_inside");
}

TEST_CASE("prove_cube: inside and outside need every piece", "[prove_cube]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const ProveResult in = prove_cube(*mech, cube_box({0.086, 0.086, 0.086}, 0.32, 3), kPaper);
  CHECK(in.verdict == BoxVerdict::Inside);
  CHECK(in.outside_pieces == 0);
  CHECK_FALSE(in.witness);
  CHECK(in.termination == Termination::Converged);

  const ProveResult out = prove_cube(*mech, cube_box({3, 3, 3}, 0.25, 3), kPaper);
  CHECK(out.verdict == BoxVerdict::Outside);
  CHECK(out.inside_pieces == 0);
  REQUIRE(out.witness);

  // The paper's cube slightly enlarged: a corner breaks psi_max.
  const ProveResult big = prove_cube(*mech, cube_box({0.086, 0.086, 0.086}, 0.322, 3), kPaper);
  CHECK(big.verdict == BoxVerdict::NotInside);
  REQUIRE(big.witness);
  CHECK(point_margins(*mech, *big.witness, kPaper).margin() < 0.0);
}

TEST_CASE("prove_cube: a spent budget proves nothing it has not seen", "[prove_cube]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  const ProveResult r = prove_cube(*mech, cube_box({0.086, 0.086, 0.086}, 0.32, 3), kPaper,
                                   {.max_boxes = 3});
  CHECK(r.verdict == BoxVerdict::Unknown);
  CHECK(r.termination == Termination::BoxLimit);
  CHECK(r.verifications == 3);  // the center and two pieces
}

TEST_CASE("prove_cube: record_leaves keeps the pieces and changes nothing else", "[prove_cube][certificate]") {
  const auto mech = make_mechanism(orthoglide_spec("1"));
  struct Case {
    Box cube;
    Criteria criteria;
  };
  const Case cases[] = {{cube_box({0.086, 0.086, 0.086}, 0.32, 3), kPaper},
                        {cube_box({3.0, 3.0, 3.0}, 0.25, 3), kPaper},
                        {cube_box({0.06965, 0.06965, 0.06965}, 0.4645 / 2, 3), kNarrow}};
  for (const Case& c : cases) {
    const ProveResult plain = prove_cube(*mech, c.cube, c.criteria);
    ProveOptions options;
    options.record_leaves = true;
    const ProveResult kept = prove_cube(*mech, c.cube, c.criteria, options);
    CHECK(kept.verdict == plain.verdict);
    CHECK(kept.verifications == plain.verifications);
    CHECK(kept.inside_pieces == plain.inside_pieces);
    CHECK(kept.outside_pieces == plain.outside_pieces);
    CHECK(kept.witness == plain.witness);
    CHECK(plain.inside_leaves.empty());
    CHECK(plain.outside_leaves.empty());
    CHECK(kept.inside_leaves.size() == kept.inside_pieces);
    CHECK(kept.outside_leaves.size() == kept.outside_pieces);
    if (kept.witness) {
      REQUIRE(kept.witness_piece);
      for (int k = 0; k < 3; ++k) CHECK(contains((*kept.witness_piece)[k], (*kept.witness)[k]));
    }
    // Inside and Outside: the pieces' volumes add up to the cube's.
    if (kept.verdict == BoxVerdict::Inside || kept.verdict == BoxVerdict::Outside) {
      double total = 0.0;
      for (const Box& b : kept.verdict == BoxVerdict::Inside ? kept.inside_leaves : kept.outside_leaves) {
        total += measure(b, 3);
      }
      CHECK(total == Approx(measure(c.cube, 3)).epsilon(1e-12));
    }
  }
}
