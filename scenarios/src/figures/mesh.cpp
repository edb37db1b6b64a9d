// The 3D paving for other viewers: a VTK unstructured grid of hexahedra
// (ParaView), and the closed surface of the inner boxes (inner_surface.hpp)
// as Wavefront OBJ, with the cube, or binary PLY.
#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "figures.hpp"
#include "inner_surface.hpp"
#include "mesh_blocks.hpp"

namespace dexcube::scenarios::figures {

namespace detail {

double extrusion_height(const PaveResult& p, const std::optional<CubeFigure>& cube, double height) {
  if (height > 0) return height;
  if (cube && cube->edge > 0) return cube->edge;
  double w = 0;
  for (const auto* boxes : {&p.inner, &p.boundary, &p.outer}) {
    if (boxes->empty()) continue;
    Box h = boxes->front();
    for (const Box& b : *boxes) h = dexcube::hull(h, b);
    w = std::max({w, dexcube::width(h[0]), dexcube::width(h[1])});
  }
  return w > 0 ? w / 10 : 1.0;
}

Block block(const Box& b, int dim, double height) {
  Block out{{b[0].inf(), b[1].inf(), b[2].inf()}, {b[0].sup(), b[1].sup(), b[2].sup()}};
  if (dim == 2) out.lo[2] = 0.0, out.hi[2] = height;
  return out;
}

Block cube_block(const CubeFigure& c, int dim) {
  const double h = c.edge / 2;
  Block out{{c.center[0] - h, c.center[1] - h, c.center[2] - h},
            {c.center[0] + h, c.center[1] + h, c.center[2] + h}};
  if (dim == 2) out.lo[2] = 0.0, out.hi[2] = c.edge;
  return out;
}

}  // namespace detail

namespace {

using detail::Block;
using detail::Corner;
using detail::block;
using detail::cube_block;
using detail::extrusion_height;

// VTK_HEXAHEDRON's corner order: the bottom face counter-clockwise, then
// the top face above it.
std::array<Corner, 8> corners(const Block& b) {
  return {Corner{b.lo[0], b.lo[1], b.lo[2]}, Corner{b.hi[0], b.lo[1], b.lo[2]},
          Corner{b.hi[0], b.hi[1], b.lo[2]}, Corner{b.lo[0], b.hi[1], b.lo[2]},
          Corner{b.lo[0], b.lo[1], b.hi[2]}, Corner{b.hi[0], b.lo[1], b.hi[2]},
          Corner{b.hi[0], b.hi[1], b.hi[2]}, Corner{b.lo[0], b.hi[1], b.hi[2]}};
}

std::string point_line(const char* prefix, const Corner& c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s%.10g %.10g %.10g\n", prefix, c[0], c[1], c[2]);
  return buf;
}

// One line: VTK's header line and OBJ comments must not break.
std::string single_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s.substr(0, 200);
}

}  // namespace

std::string paving_vtk(const PaveResult& paving, const std::optional<CubeFigure>& cube,
                       const std::string& title, double height) {
  const int dim = paving.dimension;
  const double h = extrusion_height(paving, cube, height);
  std::vector<std::pair<Block, int>> cells;
  for (const Box& b : paving.inner) cells.emplace_back(block(b, dim, h), 1);
  for (const Box& b : paving.boundary) cells.emplace_back(block(b, dim, h), 2);
  if (cube) cells.emplace_back(cube_block(*cube, dim), 3);

  // Corners shared by neighbouring boxes are written once.
  std::vector<Corner> points;
  points.reserve(cells.size() * 8);
  for (const auto& [b, kind] : cells) {
    for (const Corner& c : corners(b)) points.push_back(c);
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  const auto index = [&points](const Corner& c) {
    return static_cast<std::size_t>(std::lower_bound(points.begin(), points.end(), c) - points.begin());
  };

  std::string out = "# vtk DataFile Version 3.0\n";
  out += single_line(title.empty() ? "dexcube paving" : title) + "\n";
  out += "ASCII\nDATASET UNSTRUCTURED_GRID\n";
  out += "POINTS " + std::to_string(points.size()) + " double\n";
  for (const Corner& c : points) out += point_line("", c);
  out += "CELLS " + std::to_string(cells.size()) + " " + std::to_string(cells.size() * 9) + "\n";
  for (const auto& [b, kind] : cells) {
    out += "8";
    for (const Corner& c : corners(b)) out.append(" ").append(std::to_string(index(c)));
    out += "\n";
  }
  out += "CELL_TYPES " + std::to_string(cells.size()) + "\n";
  for (std::size_t i = 0; i < cells.size(); ++i) out += "12\n";  // VTK_HEXAHEDRON
  out += "CELL_DATA " + std::to_string(cells.size()) + "\n";
  out += "SCALARS kind int 1\nLOOKUP_TABLE default\n";
  for (const auto& [b, kind] : cells) out += std::to_string(kind) + "\n";
  return out;
}

namespace {

std::string obj_vertex(const Corner& c) {
  // %.17g: the exact double back when read (the volume test relies on it).
  char buf[96];
  std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", c[0], c[1], c[2]);
  return buf;
}

// The cube's six faces, counter-clockwise seen from outside, numbered from
// base + 1.
std::string cube_obj(const Block& b, std::size_t base) {
  std::string out;
  for (int m = 0; m < 8; ++m) {
    out += obj_vertex({m & 1 ? b.hi[0] : b.lo[0], m & 2 ? b.hi[1] : b.lo[1], m & 4 ? b.hi[2] : b.lo[2]});
  }
  // Corner m has bit k set where it lies at the top of axis k.
  static constexpr int kFaces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : kFaces) {
    out += "f";
    for (int k : f) out.append(" ").append(std::to_string(base + static_cast<std::size_t>(k) + 1));
    out += "\n";
  }
  return out;
}

std::string surface_comment(const PaveResult& paving, double h, const detail::Surface& s) {
  std::string out = "the boundary of the union of the " + std::to_string(paving.inner.size()) +
                    " inner boxes, closed and oriented outwards, no T-junctions";
  if (paving.dimension == 2) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", h);
    out += std::string("; squares extruded to z in [0, ") + buf + "]";
  }
  if (s.pinched_copies > 0) {
    out += "; " + std::to_string(s.pinched_copies) + " vertices repeated where inner boxes meet only along an edge or at a corner";
  }
  return out;
}

// PLY's header is ASCII: the title's Greek letters spelled out, other
// non-ASCII characters dropped.
std::string ascii(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 2, "\u03c8") == 0) {
      out += "psi", ++i;
    } else if (s.compare(i, 3, "\u2208") == 0) {
      out += "in", i += 2;
    } else if (static_cast<unsigned char>(s[i]) < 0x80) {
      out += s[i];
    }
  }
  return out;
}

}  // namespace

std::string paving_obj(const PaveResult& paving, const std::optional<CubeFigure>& cube,
                       const std::string& title, double height, std::size_t max_cells) {
  const int dim = paving.dimension;
  const double h = extrusion_height(paving, cube, height);
  const detail::Surface s = detail::inner_union(paving, h, max_cells);
  std::string out = "# " + single_line(title.empty() ? "dexcube paving" : title) + "\n";
  out += "# inner_union: " + surface_comment(paving, h, s) + "\n";
  std::size_t base = 0;
  if (cube) {
    out += "o cube\n" + cube_obj(cube_block(*cube, dim), base);
    base += 8;
  }
  out += "o inner_union\n";
  out.reserve(out.size() + 60 * s.vertices.size() + 10 * s.corners.size());
  for (const Corner& c : s.vertices) out += obj_vertex(c);
  for (std::size_t f = 0; f < s.polygons(); ++f) {
    out += "f";
    for (std::uint32_t k = s.starts[f]; k < s.starts[f + 1]; ++k) {
      out += " ";
      out += std::to_string(base + s.corners[k] + 1);
    }
    out += "\n";
  }
  return out;
}

std::string paving_ply(const PaveResult& paving, const std::optional<CubeFigure>& cube, const std::string& title,
                       double height, std::size_t max_cells) {
  const double h = extrusion_height(paving, cube, height);
  const detail::Surface s = detail::inner_union(paving, h, max_cells);
  std::size_t widest = 0;
  for (std::size_t f = 0; f < s.polygons(); ++f) widest = std::max<std::size_t>(widest, s.starts[f + 1] - s.starts[f]);
  // A corner count of one byte, as most readers expect, unless a polygon needs more.
  const bool byte_counts = widest <= 255;
  std::string out = "ply\nformat binary_little_endian 1.0\n";
  out += "comment " + ascii(single_line(title.empty() ? "dexcube paving" : title)) + "\n";
  out += "comment " + ascii(single_line(surface_comment(paving, h, s))) + "\n";
  out += "element vertex " + std::to_string(s.vertices.size()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  out += "element face " + std::to_string(s.polygons()) + "\n";
  out += std::string("property list ") + (byte_counts ? "uchar" : "uint") + " int vertex_indices\nend_header\n";
  static_assert(std::endian::native == std::endian::little, "the PLY writer writes the native byte order");
  const std::size_t head = out.size();
  out.resize(head + 24 * s.vertices.size() + (byte_counts ? 1 : 4) * s.polygons() + 4 * s.corners.size());
  char* p = out.data() + head;
  for (const Corner& c : s.vertices) std::memcpy(p, c.data(), 24), p += 24;
  for (std::size_t f = 0; f < s.polygons(); ++f) {
    const std::uint32_t k = s.starts[f + 1] - s.starts[f];
    if (byte_counts) {
      *p++ = static_cast<char>(static_cast<std::uint8_t>(k));
    } else {
      std::memcpy(p, &k, 4), p += 4;
    }
    std::memcpy(p, s.corners.data() + s.starts[f], 4 * std::size_t{k}), p += 4 * std::size_t{k};
  }
  return out;
}

}  // namespace dexcube::scenarios::figures
