// The largest cube certified for every machine within tolerance, with the
// nominal machine's search beside it (docs/method.md §7).
//
// `machines` is a mechanism whose parameters are intervals (a tolerance
// makes L, R or r an interval [value - t, value + t]); verify() on it says
// Inside only when the box is inside W for every machine of the family, so
// a cube the search certifies on it is robust. `nominal` is the one machine
// with every tolerance set to 0. Since it is one of the machines, the
// robust optimum is at most its optimum, and its edge_upper bounds the
// robust cube too. So does every other machine of the family (`members`:
// the corners of the parameter box, say), whose searches give a bound the
// interval model cannot prove.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "dexcube/criterion.hpp"
#include "dexcube/largest_cube.hpp"
#include "dexcube/mechanism.hpp"

namespace dexcube {

enum class RobustPhase { Nominal, Member, Robust };

const char* to_string(RobustPhase p);  // "nominal", "machine", "robust"

struct RobustCubeOptions {
  // Both searches take these (the robust one with a wider accuracy, below);
  // search.progress is ignored in favour of `progress`.
  LargestCubeOptions search{};
  std::function<void(RobustPhase, const CubeProgress&)> progress{};
  // Machines of the family, each one real machine within tolerance (its
  // parameters enclosed from exact literals inside the tolerance
  // intervals, e.g. the corners of the parameter box). Each searched
  // machine's edge_upper bounds the robust optimum max_c min_theta
  // h*_theta(c), which is at most min over any machines of their optima.
  // At most max_members are searched: those whose double-precision margin
  // at the nominal cube's corners, edge midpoints and face centres is lowest (a ranking
  // only, not a proof), in that order, sharing the time limit.
  std::vector<const Mechanism*> members{};
  std::size_t max_members = 8;
};

// The search on one machine of the family (RobustCubeOptions::members).
struct MemberSearch {
  std::size_t index = 0;  // into RobustCubeOptions::members
  double margin = 0.0;    // the ranking's margin (double precision, not proven)
  LargestCubeResult result;
};

struct RobustCubeResult {
  // The search on the nominal machine: its own certified cube and bound.
  LargestCubeResult nominal;
  // The search on the interval model: its cube is inside W for every
  // machine. Its own edge_upper is proven too, but only from points that
  // are outside W for every machine, so it is near the best machine's
  // optimum, not the robust one's.
  LargestCubeResult robust;
  // The largest edge (to accuracy / 4) certified for every machine at
  // nominal.center by bisection on the edge; 0 when none was.
  double center_edge = 0.0;
  // The robust search stops when its bracket is within this: the accuracy
  // plus twice the loss at the nominal centre (nominal.edge - center_edge),
  // since its bracket cannot close below the spread between the best and
  // the worst machine.
  double search_accuracy = 0.0;
  // False when nothing was certified for every machine at the nominal
  // centre (center_edge 0): the tolerances are too wide for the interval
  // enclosures, the robust search is skipped and `robust` has no cube.
  bool robust_searched = true;
  // The robust search's box budget: 20 times the nominal search's boxes (at
  // least 2000, at most search.max_boxes). It ends with BoxLimit when its
  // bracket did not close within it; its cube is certified either way.
  std::size_t robust_budget = 0;
  // The members searched, in the order searched.
  std::vector<MemberSearch> members;
  // The smallest of nominal.edge_upper, the members' and robust.edge_upper:
  // no cube centred in the region with a larger edge is inside W for every
  // machine.
  double edge_upper = 0.0;
  // Which search proved edge_upper: an index into `members`, or -1 for
  // the nominal machine's or the robust search's own (whichever is
  // smaller, see edge_upper).
  int upper_member = -1;
};

RobustCubeResult robust_largest_cube(const Mechanism& machines, const Mechanism& nominal, const Criteria& criteria,
                                     const RobustCubeOptions& options = {});

}  // namespace dexcube
