#include "dexcube/prove_cube.hpp"

#include <utility>
#include <vector>

namespace dexcube {

const char* to_string(BoxVerdict v) {
  switch (v) {
    case BoxVerdict::Inside: return "inside";
    case BoxVerdict::Outside: return "outside";
    case BoxVerdict::NotInside: return "not_inside";
    case BoxVerdict::Unknown: return "unknown";
  }
  return "unknown";
}

ProveResult prove_cube(const Mechanism& mech, const Box& box, const Criteria& criteria,
                       const ProveOptions& options) {
  ProveResult result;
  const int dim = mech.dimension();
  const BoxVerifier verifier(mech, criteria);
  bool undecided = false;  // a piece left Unknown (too narrow, or the budget)
  // A dextrous point proven first (the center's thin box) rules Outside out,
  // so the search can stop at the first piece proven Outside instead of
  // bisecting the rest of a large cube for a verdict that cannot come.
  result.center_dextrous = verify(mech, thin_box(mid(box)), criteria) == Verdict::Inside;
  const bool center_dextrous = result.center_dextrous;
  result.verifications = 1;
  std::vector<std::pair<Box, BoxKnowledge>> stack{{box, BoxKnowledge{}}};
  while (!stack.empty()) {
    if (result.outside_pieces > 0 && (result.inside_pieces > 0 || center_dextrous)) break;  // NotInside for good
    if (result.verifications >= options.max_boxes) {
      undecided = true;
      result.termination = Termination::BoxLimit;
      break;
    }
    // A clock read every 64 verifications (microseconds each) costs nothing.
    if (result.verifications % 64 == 0 && options.deadline.passed()) {
      undecided = true;
      result.termination =
          options.deadline.stop_requested() ? Termination::Interrupted : Termination::TimeLimit;
      break;
    }
    auto [b, known] = stack.back();
    stack.pop_back();
    ++result.verifications;
    const Verdict v = verifier(b, known);
    if (v == Verdict::Inside) {
      ++result.inside_pieces;
      if (options.record_leaves) result.inside_leaves.push_back(b);
      continue;
    }
    if (v == Verdict::Outside) {
      if (options.record_leaves) result.outside_leaves.push_back(b);
      if (result.outside_pieces++ == 0) {
        result.witness_piece = b;
        // The piece is a subset of the box, so its center is a point of
        // the box, and no point of the piece is dextrous.
        result.witness = mid(b);
        result.witness_verdict = verify(mech, thin_box(*result.witness), criteria);
        ++result.verifications;
      }
      continue;
    }
    const int k = widest_coordinate(b, dim);
    if (width(b[k]) < options.min_width) {
      undecided = true;
      continue;
    }
    const auto halves = bisect(b, k);
    ++known.age;
    stack.push_back({halves[1], known});
    stack.push_back({halves[0], known});
  }
  if (result.outside_pieces > 0) {
    result.verdict = result.inside_pieces == 0 && !center_dextrous && !undecided && stack.empty()
                         ? BoxVerdict::Outside
                                                                             : BoxVerdict::NotInside;
  } else if (result.inside_pieces > 0 && !undecided && stack.empty()) {
    result.verdict = BoxVerdict::Inside;
  }
  return result;
}

}  // namespace dexcube
