#include "inner_surface.hpp"

#include "corners.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

namespace dexcube::scenarios::figures::detail {

namespace {

// A merged face: on the plane {p_axis = c}, [u0, u1] x [v0, v1] in the
// axes (axis + 1, axis + 2) mod 3, outward normal sign * e_axis.
struct Rect {
  int axis;
  int sign;
  double c, u0, u1, v0, v1;
};

Corner at(int axis, double c, double u, double v) {
  Corner p{};
  p[static_cast<std::size_t>(axis)] = c;
  p[static_cast<std::size_t>((axis + 1) % 3)] = u;
  p[static_cast<std::size_t>((axis + 2) % 3)] = v;
  return p;
}

// Counter-clockwise seen from outside: (u, v, axis) is right-handed.
std::array<Corner, 4> rect_corners(const Rect& r) {
  if (r.sign > 0) {
    return {at(r.axis, r.c, r.u0, r.v0), at(r.axis, r.c, r.u1, r.v0), at(r.axis, r.c, r.u1, r.v1),
            at(r.axis, r.c, r.u0, r.v1)};
  }
  return {at(r.axis, r.c, r.u0, r.v0), at(r.axis, r.c, r.u0, r.v1), at(r.axis, r.c, r.u1, r.v1),
          at(r.axis, r.c, r.u1, r.v0)};
}

// On the plane {p_axis = c} the union's outward faces are where blocks
// ending at c (normal +axis) do not meet blocks starting at c (normal
// -axis), and the reverse. Each plane is resolved on the grid of its own
// rectangles' endpoints and greedily merged into rectangles.
std::vector<Rect> union_rects(const std::vector<Block>& blocks, std::size_t max_cells) {
  // Every coordinate as its rank among its axis's few distinct values: the
  // faces are sorted, cancelled and gridded on integers, and only the
  // rectangles found get their doubles back.
  std::array<AxisValues, 3> values;
  std::array<std::vector<std::uint32_t>, 3> lo_rank, hi_rank;
  tbb::parallel_for(std::size_t{0}, std::size_t{3}, [&](std::size_t k) {
    for (const Block& b : blocks) values[k].insert(b.lo[k]), values[k].insert(b.hi[k]);
    values[k].merge({&values[k]});
    lo_rank[k].resize(blocks.size()), hi_rank[k].resize(blocks.size());
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      lo_rank[k][i] = static_cast<std::uint32_t>(values[k].find(blocks[i].lo[k]));
      hi_rank[k][i] = static_cast<std::uint32_t>(values[k].find(blocks[i].hi[k]));
    }
  });
  struct Face {
    std::uint32_t u0, v0, u1, v1;  // ranks on the plane's axes
    int sign;                      // +1: a block ends here, -1: a block starts here
  };
  // The three normal directions are independent: one task each.
  std::array<std::vector<std::vector<Rect>>, 3> per_axis;
  tbb::parallel_for(0, 3, [&](int axis) {
    const auto a = static_cast<std::size_t>(axis), ua = static_cast<std::size_t>((axis + 1) % 3),
               va = static_cast<std::size_t>((axis + 2) % 3);
    // The faces grouped by plane, the planes in the order of c: a counting
    // sort on c's rank (the comparison sort it replaced: PLY 0.31 s against
    // 0.29 s in interleaved runs of figure_bench).
    const std::vector<std::uint32_t>&lo = lo_rank[a], &hi = hi_rank[a];
    std::vector<std::size_t> starts(values[a].sorted.size() + 1, 0);
    for (std::size_t i = 0; i < blocks.size(); ++i) ++starts[lo[i] + 1], ++starts[hi[i] + 1];
    for (std::size_t k = 1; k < starts.size(); ++k) starts[k] += starts[k - 1];
    std::vector<Face> faces(2 * blocks.size());
    {
      std::vector<std::size_t> next(starts.begin(), starts.end() - 1);
      for (std::size_t i = 0; i < blocks.size(); ++i) {
        const std::uint32_t u0 = lo_rank[ua][i], u1 = hi_rank[ua][i], v0 = lo_rank[va][i], v1 = hi_rank[va][i];
        faces[next[hi[i]]++] = {u0, v0, u1, v1, +1};
        faces[next[lo[i]]++] = {u0, v0, u1, v1, -1};
      }
    }
    // The planes {p_axis = c} are independent too: each one's rectangles
    // found on any core, then put in the planes' order.
    struct Scratch {
      std::vector<std::uint32_t> us, vs;
      std::vector<signed char> mask;
      std::vector<std::size_t> row_lo, row_hi;
      std::vector<Face> plane;
    };
    tbb::enumerable_thread_specific<Scratch> scratch;
    std::vector<std::vector<Rect>>& per_plane = per_axis[a];
    per_plane.resize(starts.size() - 1);
    tbb::parallel_for(std::size_t{0}, per_plane.size(), [&](std::size_t pi) {
      if (starts[pi] == starts[pi + 1]) return;
      Scratch& w = scratch.local();
      std::vector<std::uint32_t>&us = w.us, &vs = w.vs;
      std::vector<signed char>& mask = w.mask;
      std::vector<std::size_t>&row_lo = w.row_lo, &row_hi = w.row_hi;
      std::vector<Face>& plane = w.plane;
      std::vector<Rect>& out = per_plane[pi];
      const std::size_t first = starts[pi], last = starts[pi + 1];
      const double c = values[a].sorted[pi];
      // Neighbours of one size share whole faces: an ending and a starting
      // face on the same rectangle cancel before the grid is made, which
      // leaves most planes empty and the others' grids small.
      const auto rect = [](const Face& f) { return std::tie(f.u0, f.v0, f.u1, f.v1); };
      std::sort(faces.begin() + static_cast<std::ptrdiff_t>(first), faces.begin() + static_cast<std::ptrdiff_t>(last),
                [&](const Face& x, const Face& y) { return std::pair{rect(x), x.sign} < std::pair{rect(y), y.sign}; });
      plane.clear();
      for (std::size_t i = first; i < last; ++i) {
        if (i + 1 < last && rect(faces[i]) == rect(faces[i + 1]) && faces[i].sign != faces[i + 1].sign) {
          ++i;
          continue;
        }
        plane.push_back(faces[i]);
      }
      if (plane.empty()) return;
      us.clear(), vs.clear();
      for (const Face& f : plane) {
        us.push_back(f.u0), us.push_back(f.u1);
        vs.push_back(f.v0), vs.push_back(f.v1);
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
      // The grid is mostly empty (on the shipped paving its cells are nine
      // times those the faces cover): the mask is all zeros between planes
      // (the merge below clears every cell it emits), so it only grows,
      // and each row is scanned only between the faces on it.
      if (mask.size() < nu * nv) mask.resize(nu * nv, 0);
      row_lo.assign(nv, nu), row_hi.assign(nv, 0);
      const auto index = [](const std::vector<std::uint32_t>& g, std::uint32_t x) {
        return static_cast<std::size_t>(std::lower_bound(g.begin(), g.end(), x) - g.begin());
      };
      // Blocks do not overlap, so a cell is covered by at most one block
      // ending and one starting here: the sum is +1, -1 or 0.
      for (const Face& f : plane) {
        const std::size_t i0 = index(us, f.u0), i1 = index(us, f.u1), j0 = index(vs, f.v0), j1 = index(vs, f.v1);
        for (std::size_t jv = j0; jv < j1; ++jv) {
          row_lo[jv] = std::min(row_lo[jv], i0), row_hi[jv] = std::max(row_hi[jv], i1);
          for (std::size_t iu = i0; iu < i1; ++iu) {
            mask[jv * nu + iu] = static_cast<signed char>(mask[jv * nu + iu] + f.sign);
          }
        }
      }
      const std::vector<double>&u_at = values[ua].sorted, &v_at = values[va].sorted;
      for (std::size_t jv = 0; jv < nv; ++jv) {
        for (std::size_t iu = row_lo[jv]; iu < row_hi[jv];) {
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
          out.push_back({axis, m, c, u_at[us[iu]], u_at[us[iu + wu]], v_at[vs[jv]], v_at[vs[jv + hv]]});
          iu += wu;
        }
      }
    });
  });
  // In the axes' order, then the planes'.
  std::size_t total = 0;
  for (const auto& planes : per_axis) {
    for (const std::vector<Rect>& rects : planes) total += rects.size();
  }
  std::vector<Rect> out;
  out.reserve(total);
  for (auto& planes : per_axis) {
    for (std::vector<Rect>& rects : planes) out.insert(out.end(), rects.begin(), rects.end()), rects = {};
  }
  return out;
}

std::uint32_t narrow(std::size_t n, const char* what) {
  // PLY and VTK read the indices as signed 32-bit integers.
  if (n >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw std::runtime_error(std::string("--obj: the inner surface has too many ") + what + " for one mesh");
  }
  return static_cast<std::uint32_t>(n);
}

// Union-find over polygon corners (the corners meeting at one vertex of
// one sheet of the surface).
class Sets {
 public:
  explicit Sets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::uint32_t{0}); }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace

Surface union_surface(const std::vector<Block>& blocks, std::size_t max_cells) {
  const std::vector<Rect> rects = union_rects(blocks, max_cells);

  // The distinct rectangle corners, in lexicographic order, and the one
  // each rectangle's corner i is (corner_id[4 r + i]): one sort of the
  // corners with their slots.
  std::vector<std::pair<Corner, std::uint32_t>> keyed_corners(4 * rects.size());
  narrow(keyed_corners.size(), "rectangle corners");
  tbb::parallel_for(std::size_t{0}, rects.size(), [&](std::size_t r) {
    const std::array<Corner, 4> q = rect_corners(rects[r]);
    for (std::size_t i = 0; i < 4; ++i) keyed_corners[4 * r + i] = {q[i], static_cast<std::uint32_t>(4 * r + i)};
  });
  tbb::parallel_sort(keyed_corners.begin(), keyed_corners.end());
  std::vector<Corner> points;
  std::vector<std::uint32_t> corner_id(keyed_corners.size());
  for (std::size_t i = 0; i < keyed_corners.size(); ++i) {
    if (i == 0 || keyed_corners[i].first != keyed_corners[i - 1].first) points.push_back(keyed_corners[i].first);
    corner_id[keyed_corners[i].second] = static_cast<std::uint32_t>(points.size() - 1);
  }
  keyed_corners = {};
  narrow(points.size(), "vertices");

  // For each direction k, the vertices ordered along the lines parallel to
  // e_k (by the two other coordinates, then by the k-th), and where each
  // vertex is in that order.
  std::array<std::vector<std::uint32_t>, 3> lines, place;
  tbb::parallel_for(std::size_t{0}, std::size_t{3}, [&](std::size_t k) {
    std::vector<std::uint32_t>& l = lines[k];
    l.resize(points.size());
    std::iota(l.begin(), l.end(), std::uint32_t{0});
    const std::size_t p1 = (k + 1) % 3, p2 = (k + 2) % 3;
    tbb::parallel_sort(l.begin(), l.end(), [&](std::uint32_t a, std::uint32_t b) {
      const Corner &x = points[a], &y = points[b];
      return std::tie(x[p1], x[p2], x[k]) < std::tie(y[p1], y[p2], y[k]);
    });
    place[k].resize(points.size());
    for (std::uint32_t i = 0; i < l.size(); ++i) place[k][l[i]] = i;
  });

  // Each rectangle as a polygon whose edges pass through every vertex
  // lying on them (those between the edge's ends on their line): chunks
  // of rectangles on every core, then joined in order.
  constexpr std::size_t kChunk = 4096;
  const std::size_t chunks = (rects.size() + kChunk - 1) / kChunk;
  std::vector<std::vector<std::uint32_t>> chunk_corners(chunks), chunk_ends(chunks);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    std::vector<std::uint32_t>& corners = chunk_corners[c];
    std::vector<std::uint32_t>& ends = chunk_ends[c];
    for (std::size_t ri = c * kChunk; ri < std::min(rects.size(), (c + 1) * kChunk); ++ri) {
      for (std::size_t i = 0; i < 4; ++i) {
        const std::uint32_t a = corner_id[4 * ri + i], b = corner_id[4 * ri + (i + 1) % 4];
        corners.push_back(a);
        const Corner &p = points[a], &e = points[b];
        const std::size_t k = p[0] != e[0] ? 0 : p[1] != e[1] ? 1 : 2;
        const std::vector<std::uint32_t>& l = lines[k];
        const std::uint32_t from = place[k][a], to = place[k][b];
        if (from < to) {
          for (std::uint32_t t = from + 1; t < to; ++t) corners.push_back(l[t]);
        } else {
          for (std::uint32_t t = from - 1; t > to; --t) corners.push_back(l[t]);
        }
      }
      ends.push_back(static_cast<std::uint32_t>(corners.size()));  // a chunk holds few
    }
  });
  Surface s;
  std::vector<std::uint8_t> axis_of;  // per polygon: its normal's axis, and its sign
  std::vector<std::int8_t> sign_of;
  axis_of.reserve(rects.size()), sign_of.reserve(rects.size());
  for (const Rect& r : rects) {
    axis_of.push_back(static_cast<std::uint8_t>(r.axis));
    sign_of.push_back(static_cast<std::int8_t>(r.sign));
  }
  std::size_t total = 0;
  for (const auto& c : chunk_corners) total += c.size();
  s.corners.reserve(total);
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t base = s.corners.size();
    for (const std::uint32_t e : chunk_ends[c]) s.starts.push_back(narrow(base + e, "polygon corners"));
    s.corners.insert(s.corners.end(), chunk_corners[c].begin(), chunk_corners[c].end());
    chunk_corners[c] = {}, chunk_ends[c] = {};
  }
  const std::size_t n = s.corners.size();
  std::vector<std::uint32_t> polygon_of(n), next(n);
  tbb::parallel_for(std::uint32_t{0}, static_cast<std::uint32_t>(s.polygons()), [&](std::uint32_t f) {
    for (std::uint32_t j = s.starts[f]; j < s.starts[f + 1]; ++j) {
      polygon_of[j] = f;
      next[j] = j + 1 == s.starts[f + 1] ? s.starts[f] : j + 1;
    }
  });

  // Half-edge j runs from corners[j] to corners[next[j]]; its twin is the
  // half-edge running back along the same segment on the same solid side.
  // A segment holds two half-edges, or four where two blocks meet only
  // along it: those are paired by the quadrant around the segment that
  // their polygon bounds (the solid lies against the outward normal, on
  // the side the polygon extends to).
  const auto quadrant = [&](std::uint32_t j) {
    const std::uint32_t f = polygon_of[j];
    const Corner &p = points[s.corners[j]], &e = points[s.corners[next[j]]];
    const std::size_t k = p[0] != e[0] ? 0 : p[1] != e[1] ? 1 : 2;
    const std::size_t a = axis_of[f], m = 3 - a - k;
    // The polygon's extent along m from the segment, seen at any corner off it.
    int along_m = 0;
    for (std::uint32_t i = s.starts[f]; i < s.starts[f + 1] && along_m == 0; ++i) {
      const double x = points[s.corners[i]][m];
      along_m = x > p[m] ? 1 : x < p[m] ? -1 : 0;
    }
    const int along_a = -sign_of[f];
    // Signs along the lower-numbered perpendicular axis, then the higher.
    return a < m ? std::pair{along_a, along_m} : std::pair{along_m, along_a};
  };
  const auto segment = [&](std::uint32_t j) {
    const std::uint32_t a = s.corners[j], b = s.corners[next[j]];
    return std::uint64_t{std::min(a, b)} << 32 | std::max(a, b);
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> by_segment(n);
  tbb::parallel_for(std::uint32_t{0}, static_cast<std::uint32_t>(n), [&](std::uint32_t j) { by_segment[j] = {segment(j), j}; });
  tbb::parallel_sort(by_segment.begin(), by_segment.end());
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = by_segment[i].second;
  std::vector<std::uint32_t> twin(n, std::numeric_limits<std::uint32_t>::max());
  for (std::size_t first = 0; first < n;) {
    std::size_t last = first;
    while (last < n && segment(order[last]) == segment(order[first])) ++last;
    const std::size_t count = last - first;
    bool paired = false;
    if (count == 2) {
      const std::uint32_t x = order[first], y = order[first + 1];
      paired = s.corners[x] == s.corners[next[y]];
      if (paired) twin[x] = y, twin[y] = x;
    } else if (count == 4) {
      paired = true;
      for (std::size_t i = first; i < last; ++i) {
        const std::uint32_t x = order[i];
        if (twin[x] != std::numeric_limits<std::uint32_t>::max()) continue;
        for (std::size_t t = i + 1; t < last; ++t) {
          const std::uint32_t y = order[t];
          if (twin[y] == std::numeric_limits<std::uint32_t>::max() && s.corners[x] == s.corners[next[y]] &&
              quadrant(x) == quadrant(y)) {
            twin[x] = y, twin[y] = x;
            break;
          }
        }
        paired = paired && twin[x] != std::numeric_limits<std::uint32_t>::max();
      }
    }
    if (!paired) {
      // The construction rules this out; a file that is not closed is not written.
      throw std::logic_error("--obj: the inner surface has a segment on " + std::to_string(count) +
                             " polygons that do not pair up");
    }
    first = last;
  }

  // The corners around one vertex of one sheet: from corner j (leaving by
  // half-edge j), the twin of half-edge j arrives at the vertex, and the
  // next corner around leaves by the half-edge after it.
  Sets sheets(n);
  for (std::uint32_t j = 0; j < n; ++j) sheets.join(j, next[twin[j]]);
  // Arrays done with serve again, so fewer are held at once: order as root,
  // by_segment as keyed, polygon_of as by_vertex, twin as renumbered (no
  // change in time was measurable).
  std::vector<std::uint32_t>& root = order;
  for (std::uint32_t j = 0; j < n; ++j) root[j] = sheets.find(j);
  std::vector<std::pair<std::uint64_t, std::uint32_t>>& keyed = by_segment;
  tbb::parallel_for(std::uint32_t{0}, static_cast<std::uint32_t>(n),
                    [&](std::uint32_t j) { keyed[j] = {std::uint64_t{s.corners[j]} << 32 | root[j], j}; });
  tbb::parallel_sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t>& by_vertex = polygon_of;
  for (std::size_t i = 0; i < n; ++i) by_vertex[i] = keyed[i].second;
  keyed = {};
  std::vector<std::uint32_t>& renumbered = twin;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t j = by_vertex[i];
    if (i == 0 || s.corners[j] != s.corners[by_vertex[i - 1]] || root[j] != root[by_vertex[i - 1]]) {
      if (i > 0 && s.corners[j] == s.corners[by_vertex[i - 1]]) ++s.pinched_copies;
      s.vertices.push_back(points[s.corners[j]]);
    }
    renumbered[j] = narrow(s.vertices.size() - 1, "vertices");
  }
  s.corners = std::move(renumbered);
  return s;
}

Surface inner_union(const PaveResult& paving, double height, std::size_t max_cells) {
  std::vector<Block> blocks;
  blocks.reserve(paving.inner.size());
  for (const Box& b : paving.inner) blocks.push_back(block(b, paving.dimension, height));
  return union_surface(blocks, max_cells);
}

}  // namespace dexcube::scenarios::figures::detail
