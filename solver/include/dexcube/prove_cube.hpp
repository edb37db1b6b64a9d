// Proving a whole box inside or outside the dextrous workspace by
// bisection, with a witness when it is neither.
//
// certify_inside() (verify.hpp) answers the cube search's question, "is
// every point dextrous?", and gives up at the first piece proven Outside.
// That piece proves less than Outside for the whole box: only that some
// point is not dextrous. prove_cube() keeps the three answers apart.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "dexcube/box.hpp"
#include "dexcube/criterion.hpp"
#include "dexcube/deadline.hpp"
#include "dexcube/mechanism.hpp"
#include "dexcube/termination.hpp"
#include "dexcube/verify.hpp"

namespace dexcube {

// What a bisection proved about a whole box; not convertible to bool.
enum class BoxVerdict {
  Inside,     // every piece proven Inside: every point of the box is dextrous
  Outside,    // every piece proven Outside: no point of the box is dextrous
  NotInside,  // some piece proven Outside: some point of the box is not dextrous
  Unknown,    // none of these could be proven within the budget
};

const char* to_string(BoxVerdict v);  // "inside", "outside", "not_inside", "unknown"

struct ProveOptions {
  std::size_t max_boxes = 200000;  // verifications before giving up
  double min_width = 1e-9;         // pieces narrower than this are not split
  // Keep the pieces proven Inside and Outside (ProveResult::inside_leaves,
  // outside_leaves) for a certificate; the search and its result are
  // otherwise the same.
  bool record_leaves = false;
  // Checked every few verifications; once passed, the bisection stops as
  // at the budget (termination TimeLimit, or Interrupted for the stop flag).
  Deadline deadline{};
};

struct ProveResult {
  BoxVerdict verdict = BoxVerdict::Unknown;
  // NotInside (and Outside): the center of the first piece proven Outside,
  // a point of the box where the criterion fails.
  std::optional<Point> witness;
  // verify() of the witness's thin box: Outside unless that single
  // verification could not decide (the piece's verdict proves it anyway).
  Verdict witness_verdict = Verdict::Unknown;
  bool center_dextrous = false;    // the thin box at the box's center proven Inside
  std::size_t inside_pieces = 0;   // pieces proven Inside
  std::size_t outside_pieces = 0;  // pieces proven Outside
  std::size_t verifications = 0;  // the center's, the pieces' and the witness's
  // BoxLimit when the budget ran out first, TimeLimit or Interrupted when
  // the deadline passed first, else Converged; never Empty.
  Termination termination = Termination::Converged;
  // The piece proven Outside whose center is the witness (with a witness).
  std::optional<Box> witness_piece;
  // With record_leaves: the pieces proven Inside and Outside, in the order
  // proven. For an Inside or Outside verdict they are the leaves of a
  // bisection of the box (midpoint splits) that tile it.
  std::vector<Box> inside_leaves;
  std::vector<Box> outside_leaves;
};

// Verifies the thin box at the center of `box`, then bisects `box`
// depth-first (memory proportional to the depth) until every piece is
// Inside or Outside, or a piece Outside is found together with a piece
// Inside or a dextrous center, or the budget is spent. Pieces narrower than
// min_width stay undecided (verdict Unknown or NotInside, termination
// Converged).
ProveResult prove_cube(const Mechanism& mech, const Box& box, const Criteria& criteria,
                       const ProveOptions& options = {});

}  // namespace dexcube
