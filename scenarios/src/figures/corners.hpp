// The corners of a paving's boxes numbered once each, for the 3D writers
// that share them between neighbours (the .vtu, the legacy VTK file).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh_blocks.hpp"

namespace dexcube::scenarios::figures::detail {

template <class Index>
struct NumberedCorners {
  // x, y, z of each distinct corner, in lexicographic order.
  std::vector<double> points;
  // by_slot[8 i + k]: the point at corner k of cells[i], in VTK_HEXAHEDRON's
  // order (the bottom face counter-clockwise, then the top face).
  std::vector<Index> by_slot;
  // The cells in the order of their first (lowest) corner.
  std::vector<std::size_t> order;
  // Each axis's distinct corner values, ascending.
  std::array<std::vector<double>, 3> axis;
};

// On every core; Index is std::int32_t when 8 * cells.size() fits one, else
// std::int64_t. Throws std::runtime_error when the corners' ranks do not
// fit one 64-bit key with their slots.
template <class Index>
NumberedCorners<Index> number_corners(const std::vector<Block>& cells);

}  // namespace dexcube::scenarios::figures::detail
