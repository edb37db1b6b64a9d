// The boundary of a union of axis-aligned blocks as a closed, oriented,
// conforming polygon mesh (--obj, and the surface in a .vtp): what OBJ,
// PLY and VTK viewers, slicers and mesh booleans accept as a solid.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh_blocks.hpp"

namespace dexcube::scenarios::figures::detail {

// Polygons over shared vertices: polygon i is vertices[corners[k]] for k in
// [starts[i], starts[i+1]), counter-clockwise seen from outside the union.
struct Surface {
  std::vector<Corner> vertices;
  std::vector<std::uint32_t> corners;
  std::vector<std::uint32_t> starts{0};
  // Vertices written more than once because the union pinches there (two
  // inner boxes meeting only along an edge or at a corner).
  std::size_t pinched_copies = 0;

  std::size_t polygons() const { return starts.size() - 1; }
};

// The faces of the union of non-overlapping blocks: on each plane holding
// block faces, the parts where a block meets no block on the other side,
// merged into rectangles; each rectangle's edges are then split at every
// vertex lying on them, so that no vertex of one polygon lies inside an
// edge of another (no T-junctions: every edge is shared by exactly two
// polygons, traversed in opposite directions). Where the union pinches,
// the surface is taken as the boundary of each block's own side (the
// faces of one solid wedge are neighbours) and the pinched vertices are
// written once per side, so the mesh is a closed 2-manifold whose
// enclosed volume (divergence theorem) is exactly the blocks' total.
// Coordinates are the blocks' own doubles. Throws std::runtime_error when
// one plane's grid of face endpoints (once the whole faces two blocks
// share have cancelled) would exceed max_cells cells, or the mesh has
// more than 2^31 - 1 vertices or corners.
Surface union_surface(const std::vector<Block>& blocks, std::size_t max_cells);

// The surface of a paving's inner boxes, a planar paving's squares
// extruded to z in [0, height] (block()).
Surface inner_union(const PaveResult& paving, double height, std::size_t max_cells);

}  // namespace dexcube::scenarios::figures::detail
