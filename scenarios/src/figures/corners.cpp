#include "corners.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <utility>

namespace dexcube::scenarios::figures::detail {

// Each coordinate is replaced by its rank among that axis's distinct
// values; the corners are then numbered slab by slab along x, each slab's
// (y, z) ranks with the slots they fill (in VTK_HEXAHEDRON's order: the
// bottom face counter-clockwise, then the top face) sorted on their own.
template <class Index>
NumberedCorners<Index> number_corners(const std::vector<Block>& cells) {
  // Each axis's distinct corner values: a table per thread, then merged.
  tbb::enumerable_thread_specific<std::array<AxisValues, 3>> local;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells.size()), [&](const tbb::blocked_range<std::size_t>& r) {
    std::array<AxisValues, 3>& mine = local.local();
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      for (std::size_t k = 0; k < 3; ++k) mine[k].insert(cells[i].lo[k]), mine[k].insert(cells[i].hi[k]);
    }
  });
  std::array<AxisValues, 3> axis;
  for (std::size_t k = 0; k < 3; ++k) {
    std::vector<const AxisValues*> parts;
    for (const std::array<AxisValues, 3>& t : local) parts.push_back(&t[k]);
    axis[k].merge(parts);
  }

  const auto bits = [](std::uint64_t n) { return n <= 1 ? 0 : std::bit_width(n - 1); };
  const int slot_bits = bits(8 * cells.size());
  const int yb = bits(axis[1].sorted.size()), zb = bits(axis[2].sorted.size());
  if (slot_bits + yb + zb > 64) {
    throw std::runtime_error("--vtk: the paving has too many distinct corners for one file");
  }
  // Each cell's ranks, x0 x1 y0 y1 z0 z1.
  const std::size_t n_cells = cells.size(), nx = axis[0].sorted.size();
  std::vector<std::array<std::uint32_t, 6>> rank(n_cells);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n_cells), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Block& b = cells[i];
      for (std::size_t k = 0; k < 3; ++k) {
        rank[i][2 * k] = static_cast<std::uint32_t>(axis[k].find(b.lo[k]));
        rank[i][2 * k + 1] = static_cast<std::uint32_t>(axis[k].find(b.hi[k]));
      }
    }
  });
  // The corners slab by slab, a slab the plane x = axis[0].sorted[s]: the
  // cells that start there and those that end there, each list in cell
  // order (a counting sort), each contributing its four corners on the
  // slab. A slab's corners fit in cache, so each is sorted on its own, on
  // any core, instead of all 8 n at once.
  std::vector<std::size_t> starts(nx + 1, 0), ends(nx + 1, 0);
  for (const auto& r : rank) ++starts[r[0] + 1], ++ends[r[1] + 1];
  for (std::size_t x = 0; x < nx; ++x) starts[x + 1] += starts[x], ends[x + 1] += ends[x];
  std::vector<std::uint32_t> starting(n_cells), ending(n_cells);
  {
    std::vector<std::size_t> a(starts.begin(), starts.end() - 1), e(ends.begin(), ends.end() - 1);
    for (std::size_t i = 0; i < n_cells; ++i) {
      starting[a[rank[i][0]]++] = static_cast<std::uint32_t>(i);
      ending[e[rank[i][1]]++] = static_cast<std::uint32_t>(i);
    }
  }
  // VTK_HEXAHEDRON's corners: which end of x, y and z each one takes.
  static constexpr std::array<int, 8> kX{0, 1, 1, 0, 0, 1, 1, 0}, kY{0, 0, 1, 1, 0, 0, 1, 1}, kZ{0, 0, 0, 0, 1, 1, 1, 1};
  const std::uint64_t slot_mask = slot_bits == 0 ? 0 : (std::uint64_t{1} << slot_bits) - 1;
  // Slab x's corners at entries [4 (starts[x] + ends[x]), ...), each as its
  // (y, z) ranks over its slot, sorted (stably: the slots of one corner in
  // cell order, as one sort of all corners would leave them).
  std::vector<std::uint64_t> entries(8 * n_cells);
  std::vector<std::size_t> slab_points(nx + 1, 0);
  tbb::enumerable_thread_specific<std::vector<std::uint64_t>> scratch;
  tbb::parallel_for(std::size_t{0}, nx, [&](std::size_t x) {
    std::uint64_t* out = entries.data() + 4 * (starts[x] + ends[x]);
    std::uint64_t* p = out;
    // The two lists merged in cell order, each cell's corners on the slab
    // in slot order (both ends when a cell is flat in x).
    std::size_t i = starts[x], j = ends[x];
    while (i < starts[x + 1] || j < ends[x + 1]) {
      std::uint32_t c;
      if (j == ends[x + 1] || (i < starts[x + 1] && starting[i] < ending[j])) {
        c = starting[i++];
      } else {
        c = ending[j++];
        if (i < starts[x + 1] && starting[i] == c) ++i;
      }
      const auto& r = rank[c];
      for (std::size_t k = 0; k < 8; ++k) {
        if (r[static_cast<std::size_t>(kX[k])] != x) continue;
        const std::uint64_t yz = std::uint64_t{r[2 + static_cast<std::size_t>(kY[k])]} << zb | r[4 + static_cast<std::size_t>(kZ[k])];
        *p++ = yz << slot_bits | (8 * std::uint64_t{c} + k);
      }
    }
    const std::size_t m = static_cast<std::size_t>(p - out);
    // LSD radix on the (y, z) bits only.
    std::vector<std::uint64_t>& spare = scratch.local();
    spare.resize(std::max(spare.size(), m));
    constexpr int kDigit = 11;
    std::array<std::uint32_t, (1 << kDigit) + 1> count;
    std::uint64_t* from = out;
    std::uint64_t* to = spare.data();
    for (int shift = slot_bits; shift < slot_bits + yb + zb; shift += kDigit) {
      const std::uint64_t mask = (std::uint64_t{1} << kDigit) - 1;
      count.fill(0);
      for (std::size_t t = 0; t < m; ++t) ++count[((from[t] >> shift) & mask) + 1];
      for (std::size_t d = 1; d < count.size(); ++d) count[d] += count[d - 1];
      for (std::size_t t = 0; t < m; ++t) to[count[(from[t] >> shift) & mask]++] = from[t];
      std::swap(from, to);
    }
    if (from != out) std::copy_n(from, m, out);
    std::size_t distinct = 0;
    for (std::size_t t = 0; t < m; ++t) distinct += t == 0 || out[t] >> slot_bits != out[t - 1] >> slot_bits;
    slab_points[x + 1] = distinct;
  });
  for (std::size_t x = 0; x < nx; ++x) slab_points[x + 1] += slab_points[x];

  // Numbered slab by slab from those counts: the points in lexicographic
  // order, the cells in the order of their first corner (slot 0, which lies
  // on the slab where the cell starts).
  NumberedCorners<Index> out;
  out.points.resize(3 * slab_points[nx]);
  out.order.resize(n_cells);
  out.by_slot.resize(8 * n_cells);
  const std::uint64_t ymask = (std::uint64_t{1} << yb) - 1, zmask = (std::uint64_t{1} << zb) - 1;
  tbb::parallel_for(std::size_t{0}, nx, [&](std::size_t x) {
    const std::uint64_t* e = entries.data() + 4 * (starts[x] + ends[x]);
    const std::size_t m = 4 * (starts[x + 1] - starts[x] + ends[x + 1] - ends[x]);
    std::size_t point = slab_points[x], cell = starts[x];
    for (std::size_t t = 0; t < m; ++t) {
      if (t == 0 || e[t] >> slot_bits != e[t - 1] >> slot_bits) {
        const std::uint64_t yz = e[t] >> slot_bits;
        out.points[3 * point] = axis[0].sorted[x];
        out.points[3 * point + 1] = axis[1].sorted[(yz >> zb) & ymask];
        out.points[3 * point + 2] = axis[2].sorted[yz & zmask];
        ++point;
      }
      const std::uint64_t slot = e[t] & slot_mask;
      out.by_slot[slot] = static_cast<Index>(point - 1);
      if (slot % 8 == 0) out.order[cell++] = slot / 8;
    }
  });
  for (std::size_t k = 0; k < 3; ++k) out.axis[k] = std::move(axis[k].sorted);
  return out;
}


template NumberedCorners<std::int32_t> number_corners(const std::vector<Block>&);
template NumberedCorners<std::int64_t> number_corners(const std::vector<Block>&);

}  // namespace dexcube::scenarios::figures::detail
