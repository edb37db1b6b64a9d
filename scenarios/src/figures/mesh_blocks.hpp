// The boxes of a paving as the 3D writers draw them (mesh.cpp, vtu.cpp):
// axis-aligned blocks, a planar paving's squares extruded along z.
#pragma once

#include <array>
#include <optional>

#include "figures.hpp"

namespace dexcube::scenarios::figures::detail {

using Corner = std::array<double, 3>;
// An axis-aligned box as lower and upper corners.
struct Block {
  Corner lo, hi;
};

// The z extent of an extruded planar paving: `height` when > 0, else the
// cube's edge, else a tenth of the paving's larger width.
double extrusion_height(const PaveResult& p, const std::optional<CubeFigure>& cube, double height);
Block block(const Box& b, int dim, double height);
Block cube_block(const CubeFigure& c, int dim);

}  // namespace dexcube::scenarios::figures::detail
