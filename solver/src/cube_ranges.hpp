// The joint and psi ranges over a certified cube (largest_cube.hpp,
// LargestCubeResult::joint_ranges, strokes, psi_range): the last step of
// the largest-cube search, apart from the search itself.
#pragma once

#include <tbb/task_arena.h>

#include <cstddef>

#include "dexcube/criterion.hpp"
#include "dexcube/deadline.hpp"
#include "dexcube/largest_cube.hpp"
#include "dexcube/mechanism.hpp"

namespace dexcube {

struct RangeContext {
  const Mechanism& mech;
  const Criteria& criteria;
  int dim;
  int threads;                // > 1: the four psi proofs side by side in `arena`
  tbb::task_arena& arena;
  std::size_t certify_budget;  // verifications per proof
  Deadline deadline;
};

// Fills result.joint_ranges, strokes and psi_range for the certified cube
// of result.center and result.edge, adding the verifications spent to
// result.stats; false when the deadline cut one of the psi ranges' proofs
// short (the ranges are then still valid, only looser).
bool cube_ranges(const RangeContext& ctx, LargestCubeResult& result);

// Proves every point of `box` non-dextrous for `criteria` by bisection;
// false when it cannot within `budget` verifications or before `deadline`.
bool certify_outside(const Mechanism& mech, const Box& box, const Criteria& criteria, std::size_t budget,
                     const Deadline& deadline, std::size_t& verifications);

}  // namespace dexcube
