// The 3D paving for other viewers: a VTK unstructured grid of hexahedra
// (ParaView), and the closed surface of the inner boxes (inner_surface.hpp)
// as Wavefront OBJ, with the cube, or binary PLY.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "corners.hpp"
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

// "x y z" as printf's %.<digits>g writes each one (std::to_chars, as the C++
// standard defines it), after `prefix`.
char* point_text(char* p, const char* prefix, const Corner& c, int digits) {
  for (; *prefix != 0; ++prefix) *p++ = *prefix;
  for (std::size_t k = 0; k < 3; ++k) {
    if (k > 0) *p++ = ' ';
    p = std::to_chars(p, p + 32, c[k], std::chars_format::general, digits).ptr;
  }
  *p++ = '\n';
  return p;
}

char* index_text(char* p, std::size_t i) { return std::to_chars(p, p + 24, i).ptr; }

// The lines line(i, buffer) writes for i in [0, n), each at most `longest`
// characters, formatted on every core a round of chunks at a time, and
// each chunk passed on in order: the file is never held whole.
template <class Line>
void append_lines(detail::Parts& out, std::size_t n, std::size_t longest, const Line& line) {
  constexpr std::size_t kChunk = 8192, kRound = 16;
  out.flush();
  std::vector<std::string> text(kRound);
  for (std::size_t round = 0; round * kChunk * kRound < n; ++round) {
    const std::size_t base = round * kChunk * kRound;
    tbb::parallel_for(std::size_t{0}, kRound, [&](std::size_t c) {
      const std::size_t first = std::min(n, base + c * kChunk), last = std::min(n, first + kChunk);
      std::string& t = text[c];
      t.resize((last - first) * longest);
      char* p = t.data();
      for (std::size_t i = first; i < last; ++i) p = line(i, p);
      t.resize(static_cast<std::size_t>(p - t.data()));
    });
    for (const std::string& t : text) {
      if (!t.empty()) out.emit(t);
    }
  }
}

// One line: VTK's header line and OBJ comments must not break.
std::string single_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s.substr(0, 200);
}

}  // namespace

void write_paving_vtk(const Emit& emit, const PaveResult& paving, const std::optional<CubeFigure>& cube,
                      const std::string& title, double height) {
  const int dim = paving.dimension;
  const double h = extrusion_height(paving, cube, height);
  std::vector<Block> cells;
  std::vector<char> kind;
  cells.reserve(paving.inner.size() + paving.boundary.size() + 1);
  for (const Box& b : paving.inner) cells.push_back(block(b, dim, h)), kind.push_back('1');
  for (const Box& b : paving.boundary) cells.push_back(block(b, dim, h)), kind.push_back('2');
  if (cube) cells.push_back(cube_block(*cube, dim)), kind.push_back('3');

  // Corners shared by neighbouring boxes are written once, in lexicographic
  // order (detail::number_corners, the .vtu's numbering).
  const detail::NumberedCorners<std::int64_t> g = detail::number_corners<std::int64_t>(cells);
  const std::size_t points = g.points.size() / 3;

  detail::Parts out(emit);
  out += "# vtk DataFile Version 3.0\n";
  out += single_line(title.empty() ? "dexcube paving" : title) + "\n";
  out += "ASCII\nDATASET UNSTRUCTURED_GRID\n";
  out += "POINTS " + std::to_string(points) + " double\n";
  append_lines(out, points, 3 * 24 + 3, [&](std::size_t i, char* p) {
    return point_text(p, "", {g.points[3 * i], g.points[3 * i + 1], g.points[3 * i + 2]}, 10);
  });
  out += "CELLS " + std::to_string(cells.size()) + " " + std::to_string(cells.size() * 9) + "\n";
  append_lines(out, cells.size(), 8 * 21 + 2, [&](std::size_t i, char* p) {
    *p++ = '8';
    for (std::size_t k = 0; k < 8; ++k) *p++ = ' ', p = index_text(p, static_cast<std::size_t>(g.by_slot[8 * i + k]));
    *p++ = '\n';
    return p;
  });
  out += "CELL_TYPES " + std::to_string(cells.size()) + "\n";
  append_lines(out, cells.size(), 3, [](std::size_t, char* p) { return std::copy_n("12\n", 3, p); });  // VTK_HEXAHEDRON
  out += "CELL_DATA " + std::to_string(cells.size()) + "\n";
  out += "SCALARS kind int 1\nLOOKUP_TABLE default\n";
  append_lines(out, cells.size(), 2, [&](std::size_t i, char* p) {
    *p++ = kind[i];
    *p++ = '\n';
    return p;
  });
  out.flush();
}

namespace {

// %.17g: the exact double back when read (the volume test relies on it).
std::string obj_vertex(const Corner& c) {
  char buf[96];
  return std::string(buf, point_text(buf, "v ", c, 17));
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

void write_paving_obj(const Emit& emit, const PaveResult& paving, const std::optional<CubeFigure>& cube,
                      const std::string& title, double height, std::size_t max_cells) {
  const int dim = paving.dimension;
  const double h = extrusion_height(paving, cube, height);
  const detail::Surface s = detail::inner_union(paving, h, max_cells);
  detail::Parts out(emit);
  out += "# " + single_line(title.empty() ? "dexcube paving" : title) + "\n";
  out += "# inner_union: " + surface_comment(paving, h, s) + "\n";
  std::size_t base = 0;
  if (cube) {
    out += "o cube\n" + cube_obj(cube_block(*cube, dim), base);
    base += 8;
  }
  out += "o inner_union\n";
  append_lines(out, s.vertices.size(), 3 * 25 + 4,
               [&](std::size_t i, char* p) { return point_text(p, "v ", s.vertices[i], 17); });
  std::size_t widest = 0;
  for (std::size_t f = 0; f < s.polygons(); ++f) widest = std::max<std::size_t>(widest, s.starts[f + 1] - s.starts[f]);
  append_lines(out, s.polygons(), 21 * widest + 2, [&](std::size_t f, char* p) {
    *p++ = 'f';
    for (std::uint32_t k = s.starts[f]; k < s.starts[f + 1]; ++k) *p++ = ' ', p = index_text(p, base + s.corners[k] + 1);
    *p++ = '\n';
    return p;
  });
  out.flush();
}

void write_paving_ply(const Emit& emit, const PaveResult& paving, const std::optional<CubeFigure>& cube,
                      const std::string& title, double height, std::size_t max_cells) {
  const double h = extrusion_height(paving, cube, height);
  const detail::Surface s = detail::inner_union(paving, h, max_cells);
  std::size_t widest = 0;
  for (std::size_t f = 0; f < s.polygons(); ++f) widest = std::max<std::size_t>(widest, s.starts[f + 1] - s.starts[f]);
  // A corner count of one byte, as most readers expect, unless a polygon needs more.
  const bool byte_counts = widest <= 255;
  detail::Parts out(emit);
  out += "ply\nformat binary_little_endian 1.0\n";
  out += "comment " + ascii(single_line(title.empty() ? "dexcube paving" : title)) + "\n";
  out += "comment " + ascii(single_line(surface_comment(paving, h, s))) + "\n";
  out += "element vertex " + std::to_string(s.vertices.size()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  out += "element face " + std::to_string(s.polygons()) + "\n";
  out += std::string("property list ") + (byte_counts ? "uchar" : "uint") + " int vertex_indices\nend_header\n";
  static_assert(std::endian::native == std::endian::little, "the PLY writer writes the native byte order");
  append_lines(out, s.vertices.size(), 24, [&](std::size_t i, char* p) {
    std::memcpy(p, s.vertices[i].data(), 24);
    return p + 24;
  });
  append_lines(out, s.polygons(), 4 + 4 * widest, [&](std::size_t f, char* p) {
    const std::uint32_t k = s.starts[f + 1] - s.starts[f];
    if (byte_counts) {
      *p++ = static_cast<char>(static_cast<std::uint8_t>(k));
    } else {
      std::memcpy(p, &k, 4), p += 4;
    }
    std::memcpy(p, s.corners.data() + s.starts[f], 4 * std::size_t{k});
    return p + 4 * std::size_t{k};
  });
  out.flush();
}

std::string paving_vtk(const PaveResult& paving, const std::optional<CubeFigure>& cube, const std::string& title,
                       double height) {
  return detail::whole([&](const Emit& e) { write_paving_vtk(e, paving, cube, title, height); });
}
std::string paving_obj(const PaveResult& paving, const std::optional<CubeFigure>& cube, const std::string& title,
                       double height, std::size_t max_cells) {
  return detail::whole([&](const Emit& e) { write_paving_obj(e, paving, cube, title, height, max_cells); });
}
std::string paving_ply(const PaveResult& paving, const std::optional<CubeFigure>& cube, const std::string& title,
                       double height, std::size_t max_cells) {
  return detail::whole([&](const Emit& e) { write_paving_ply(e, paving, cube, title, height, max_cells); });
}

}  // namespace dexcube::scenarios::figures
