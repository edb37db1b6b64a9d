// The 3D paving for other viewers: a VTK unstructured grid of hexahedra
// (ParaView) and a Wavefront OBJ surface of the cube and the inner boxes.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "figures.hpp"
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

// Writes quads into OBJ text, numbering vertices from `base` + 1.
class ObjWriter {
 public:
  explicit ObjWriter(std::size_t base) : base_(base) {}

  // Corners in counter-clockwise order seen from outside.
  void quad(const std::array<Corner, 4>& q) {
    std::array<std::size_t, 4> ids{};
    for (std::size_t i = 0; i < 4; ++i) {
      const auto [it, added] = ids_.try_emplace(q[i], base_ + ids_.size() + 1);
      if (added) vertices_ += point_line("v ", q[i]);
      ids[i] = it->second;
    }
    faces_ += "f " + std::to_string(ids[0]) + " " + std::to_string(ids[1]) + " " +
              std::to_string(ids[2]) + " " + std::to_string(ids[3]) + "\n";
  }

  std::size_t vertex_count() const { return ids_.size(); }
  std::string text() const { return vertices_ + faces_; }

 private:
  std::size_t base_;
  std::map<Corner, std::size_t> ids_;
  std::string vertices_, faces_;
};

// The face of the cell grid with normal +axis (sign > 0) or -axis, spanning
// [u0, u1] x [v0, v1] at coordinate c along axis; (u, v, axis) cyclic.
std::array<Corner, 4> face(int axis, int sign, double c, double u0, double u1, double v0, double v1) {
  const auto at = [axis, c](double u, double v) {
    Corner p{};
    p[static_cast<std::size_t>(axis)] = c;
    p[static_cast<std::size_t>((axis + 1) % 3)] = u;
    p[static_cast<std::size_t>((axis + 2) % 3)] = v;
    return p;
  };
  if (sign > 0) return {at(u0, v0), at(u1, v0), at(u1, v1), at(u0, v1)};
  return {at(u0, v0), at(u0, v1), at(u1, v1), at(u1, v0)};
}

void cube_faces(ObjWriter& w, const Block& b) {
  for (int axis = 0; axis < 3; ++axis) {
    const auto u = static_cast<std::size_t>((axis + 1) % 3), v = static_cast<std::size_t>((axis + 2) % 3);
    const auto a = static_cast<std::size_t>(axis);
    w.quad(face(axis, -1, b.lo[a], b.lo[u], b.hi[u], b.lo[v], b.hi[v]));
    w.quad(face(axis, +1, b.hi[a], b.lo[u], b.hi[u], b.lo[v], b.hi[v]));
  }
}

// The boundary of the union of non-overlapping blocks, plane by plane: on
// the plane {p_axis = c} the union's outward faces are where blocks ending
// at c (normal +axis) do not meet blocks starting at c (normal -axis), and
// the reverse. Each plane is resolved on the grid of its own rectangles'
// endpoints and greedily merged into rectangles.
void union_faces(ObjWriter& w, const std::vector<Block>& blocks, std::size_t max_cells) {
  struct Face {
    double c;
    int sign;  // +1: a block ends here, -1: a block starts here
    double u0, u1, v0, v1;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const auto a = static_cast<std::size_t>(axis), ua = static_cast<std::size_t>((axis + 1) % 3),
               va = static_cast<std::size_t>((axis + 2) % 3);
    std::vector<Face> faces;
    faces.reserve(2 * blocks.size());
    for (const Block& b : blocks) {
      faces.push_back({b.hi[a], +1, b.lo[ua], b.hi[ua], b.lo[va], b.hi[va]});
      faces.push_back({b.lo[a], -1, b.lo[ua], b.hi[ua], b.lo[va], b.hi[va]});
    }
    std::sort(faces.begin(), faces.end(), [](const Face& x, const Face& y) { return x.c < y.c; });
    std::vector<double> us, vs;
    std::vector<signed char> mask;
    for (std::size_t first = 0; first < faces.size();) {
      std::size_t last = first;
      while (last < faces.size() && faces[last].c == faces[first].c) ++last;
      us.clear(), vs.clear();
      for (std::size_t i = first; i < last; ++i) {
        us.push_back(faces[i].u0), us.push_back(faces[i].u1);
        vs.push_back(faces[i].v0), vs.push_back(faces[i].v1);
      }
      for (auto* axis_values : {&us, &vs}) {
        std::sort(axis_values->begin(), axis_values->end());
        axis_values->erase(std::unique(axis_values->begin(), axis_values->end()), axis_values->end());
      }
      const std::size_t nu = us.size() - 1, nv = vs.size() - 1;
      if (static_cast<double>(nu) * static_cast<double>(nv) > static_cast<double>(max_cells)) {
        throw std::runtime_error("--obj: one plane of the inner boxes needs a grid of " + std::to_string(nu) +
                                 " x " + std::to_string(nv) + " cells, more than " +
                                 std::to_string(max_cells) + "; pave more coarsely");
      }
      mask.assign(nu * nv, 0);
      const auto at = [](const std::vector<double>& g, double x) {
        return static_cast<std::size_t>(std::lower_bound(g.begin(), g.end(), x) - g.begin());
      };
      // Blocks do not overlap, so a cell is covered by at most one block
      // ending and one starting here: the sum is +1, -1 or 0.
      for (std::size_t i = first; i < last; ++i) {
        const Face& f = faces[i];
        const std::size_t i0 = at(us, f.u0), i1 = at(us, f.u1), j0 = at(vs, f.v0), j1 = at(vs, f.v1);
        for (std::size_t jv = j0; jv < j1; ++jv) {
          for (std::size_t iu = i0; iu < i1; ++iu) {
            mask[jv * nu + iu] = static_cast<signed char>(mask[jv * nu + iu] + f.sign);
          }
        }
      }
      for (std::size_t jv = 0; jv < nv; ++jv) {
        for (std::size_t iu = 0; iu < nu;) {
          const signed char m = mask[jv * nu + iu];
          if (m == 0) {
            ++iu;
            continue;
          }
          std::size_t wu = 1;
          while (iu + wu < nu && mask[jv * nu + iu + wu] == m) ++wu;
          std::size_t hv = 1;
          for (; jv + hv < nv; ++hv) {
            bool row = true;
            for (std::size_t t = 0; t < wu && row; ++t) row = mask[(jv + hv) * nu + iu + t] == m;
            if (!row) break;
          }
          for (std::size_t r = 0; r < hv; ++r) {
            for (std::size_t t = 0; t < wu; ++t) mask[(jv + r) * nu + iu + t] = 0;
          }
          w.quad(face(axis, m, faces[first].c, us[iu], us[iu + wu], vs[jv], vs[jv + hv]));
          iu += wu;
        }
      }
      first = last;
    }
  }
}

}  // namespace

std::string paving_obj(const PaveResult& paving, const std::optional<CubeFigure>& cube,
                       const std::string& title, double height, std::size_t max_cells) {
  const int dim = paving.dimension;
  const double h = extrusion_height(paving, cube, height);
  std::string out = "# " + single_line(title.empty() ? "dexcube paving" : title) + "\n";
  out += "# inner_union: the outer faces of the union of the inner boxes";
  out += dim == 2 ? ", squares extruded to z in [0, " + std::to_string(h) + "]\n" : "\n";
  std::size_t vertices = 0;
  if (cube) {
    ObjWriter w(vertices);
    cube_faces(w, cube_block(*cube, dim));
    out += "o cube\n" + w.text();
    vertices += w.vertex_count();
  }
  std::vector<Block> blocks;
  blocks.reserve(paving.inner.size());
  for (const Box& b : paving.inner) blocks.push_back(block(b, dim, h));
  ObjWriter w(vertices);
  union_faces(w, blocks, max_cells);
  out += "o inner_union\n" + w.text();
  return out;
}

}  // namespace dexcube::scenarios::figures
