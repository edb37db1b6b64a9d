// The largest cube certified for every machine within tolerance, with the
// nominal machine's search beside it (docs/method.md §7).
//
// `machines` is a mechanism whose parameters are intervals (a tolerance
// makes L, R or r an interval [value - t, value + t]); verify() on it says
// Inside only when the box is inside W for every machine of the family, so
// a cube the search certifies on it is robust. `nominal` is the one machine
// with every tolerance set to 0. Since it is one of the machines, the
// robust optimum is at most its optimum, and its edge_upper bounds the
// robust cube too.
#pragma once

#include <functional>

#include "dexcube/criterion.hpp"
#include "dexcube/largest_cube.hpp"
#include "dexcube/mechanism.hpp"

namespace dexcube {

enum class RobustPhase { Nominal, Robust };

const char* to_string(RobustPhase p);  // "nominal", "robust"

struct RobustCubeOptions {
  // Both searches take these (the robust one with a wider accuracy, below);
  // search.progress is ignored in favour of `progress`.
  LargestCubeOptions search{};
  std::function<void(RobustPhase, const CubeProgress&)> progress{};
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
  // min(nominal.edge_upper, robust.edge_upper): no cube centred in the
  // region with a larger edge is inside W for every machine.
  double edge_upper = 0.0;
};

RobustCubeResult robust_largest_cube(const Mechanism& machines, const Mechanism& nominal, const Criteria& criteria,
                                     const RobustCubeOptions& options = {});

}  // namespace dexcube
