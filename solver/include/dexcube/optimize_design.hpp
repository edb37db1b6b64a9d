// The design parameter that maximises the certified cube, with a certified
// bracket (docs/method.md §8): a branch and bound over the parameter's
// interval whose pieces are families of machines (the model over an
// interval parameter, as for a tolerance).
//
// For a piece Lambda of the interval,
//   a lower bound: the largest cube certified for the machine at the
//     piece's midpoint, at most the optimum max over lambda of e*(lambda);
//   an upper bound: the edge_upper of a search on the family of the
//     piece's machines (the model over the interval Lambda), proven from
//     points outside W for every machine of the piece, bounds e*(lambda)
//     for every lambda in it.
// A piece whose upper bound is below the best lower bound holds no
// maximiser and is discarded; the others are split. The hull of the pieces
// left brackets every maximiser, and the largest of their upper bounds is
// a proven bound on the optimum over the whole interval. Last, the best
// cube is shrunk until it is certified for every machine of that bracket.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "dexcube/box.hpp"
#include "dexcube/criterion.hpp"
#include "dexcube/interval.hpp"
#include "dexcube/largest_cube.hpp"
#include "dexcube/mechanism.hpp"

namespace dexcube {

// The machines whose design parameter lies in `piece` (a thin interval: one
// machine). Must be callable from the calling thread; may throw.
using DesignFamily = std::function<std::shared_ptr<const Mechanism>(const Interval& piece)>;

// The certified search at one design value (a thin interval), whose edge
// is a lower bound on the optimum: by default largest_cube() on
// family(value). A machine with tolerances gives its robust search here
// (the cube certified for every machine within them, with the smallest
// bound its searches proved); the family's upper bound then holds for the
// robust optimum too, since each robust cube lies in every machine's W.
using DesignPointSearch = std::function<LargestCubeResult(const Interval& value, const LargestCubeOptions& search)>;

struct OptimizeDesignOptions {
  // Each piece's searches take these; search.accuracy is also the edge
  // bracket to reach, and search.time_limit and search.stop hold for the
  // whole run (search.progress is ignored).
  LargestCubeOptions search{};
  // Pieces narrower than this are not split (0: the interval's width / 1024).
  double min_width = 0.0;
  // Pieces searched before giving up.
  std::size_t max_pieces = 4096;
  // Empty: largest_cube() on the one machine (DesignPointSearch).
  DesignPointSearch point_search{};
  // The families whose searches bound each piece, its bound the smallest
  // of theirs; empty: the family itself. With tolerances, the corner
  // machines' families: every robust cube lies in each corner machine's W,
  // so each one's bound holds for the robust optimum, and the smallest is
  // far tighter than the bound of the family over the tolerances too.
  std::vector<DesignFamily> upper_families{};
};

enum class DesignTermination {
  Converged,    // edge_upper - edge <= accuracy
  WidthLimit,   // every piece left is narrower than min_width
  PieceLimit,   // max_pieces searched
  TimeLimit,    // search.time_limit
  Interrupted,  // search.stop
};

const char* to_string(DesignTermination t);  // "converged", "width_limit", ...

// With search.record_evidence: the search whose edge_upper is a piece's
// bound, and the parameter interval it was proven over (the piece itself,
// or an ancestor piece whose bound it inherited; thin for the one machine
// of a thin piece).
struct DesignBound {
  Interval parameter;
  double edge_upper = 0.0;
  LargestCubeEvidence evidence;
};

struct DesignPiece {
  Interval parameter;  // the piece (its ends are doubles)
  // Certified for the one machine at mid(parameter): the cube of this edge
  // at point_center lies in its W (no centre when none was certified).
  double point_edge = 0.0;
  std::optional<Point> point_center;
  // Proven: no machine of the piece has a cube with a larger edge centred
  // in the region (the smaller of its family search's bound and its
  // parent's).
  double upper = 0.0;
  // With search.record_evidence: the proof of `upper`, and the evidence of
  // the point search (the machine at mid(parameter)).
  std::shared_ptr<const DesignBound> bound;
  std::shared_ptr<const LargestCubeEvidence> point_evidence;
};

struct OptimizeDesignStats {
  double seconds = 0.0;
  std::size_t pieces = 0;     // pieces searched
  std::size_t discarded = 0;  // pieces whose upper bound fell below the best lower bound
  std::size_t verifications = 0;
};

struct OptimizeDesignResult {
  int dimension = 3;
  // The hull of the pieces left: every maximiser of the certified cube over
  // the interval lies in it.
  Interval bracket{};
  // The best certified edge, the one machine it holds for (a thin
  // interval: the midpoint of a piece) and its centre (absent when no
  // cube was certified).
  double edge = 0.0;
  Interval edge_piece{};
  std::optional<Point> center;
  // Certified: the cube of this edge at `center` lies in W for every
  // machine of `bracket` (the largest such edge to accuracy / 4; 0 when
  // none was proven, or not tried after a time limit or an interrupt), so
  // it holds whatever the optimal parameter is.
  double bracket_edge = 0.0;
  // Proven: no parameter in the interval has a cube with a larger edge.
  double edge_upper = 0.0;
  DesignTermination termination = DesignTermination::Converged;
  std::vector<DesignPiece> pieces;  // the pieces left, in parameter order
  // With search.record_evidence: the evidence of `edge` (the point search
  // of the machine edge_piece), and the proofs of the bounds of every piece
  // of the final partition, left or discarded (their intervals cover the
  // range; each bound is at most edge_upper), in the order first met.
  std::shared_ptr<const LargestCubeEvidence> edge_evidence;
  std::vector<std::shared_ptr<const DesignBound>> bounds;
  OptimizeDesignStats stats;
};

// `range` is an enclosure of the parameter's interval (both ends doubles).
OptimizeDesignResult optimize_design(const DesignFamily& family, const Interval& range, const Criteria& criteria,
                                     const OptimizeDesignOptions& options = {});

}  // namespace dexcube
