// Whether a list of boxes tiles a box exactly, as the leaves of a
// bisection tree: every split halves a box at the midpoint of one
// coordinate (0.5 * (lo + hi), rounded to nearest). The checker rebuilds the
// tree from the leaves, choosing at each box a coordinate whose midpoint no
// leaf straddles (the widest first); the split order the solver used does
// not matter, and any choice that succeeds proves the tiling.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "machine.hpp"

namespace check {

// Empty when `leaves` tile `root` (each leaf used once, no overlap, no
// gap); else what is wrong, naming a leaf by its index.
std::string tiling_error(const Box& root, const std::vector<Box>& leaves, int dim);

}  // namespace check
