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
// values, a corner by its rank triple packed with the slot it fills, in
// VTK_HEXAHEDRON's order (the bottom face counter-clockwise, then the top
// face); one radix sort of those keys then numbers the corners.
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
  const int xb = bits(axis[0].sorted.size()), yb = bits(axis[1].sorted.size()), zb = bits(axis[2].sorted.size());
  if (slot_bits + xb + yb + zb > 64) {
    throw std::runtime_error("--vtk: the paving has too many distinct corners for one file");
  }
  std::vector<std::uint64_t> keys(8 * cells.size()), spare(keys.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells.size()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Block& b = cells[i];
      const std::uint64_t x0 = axis[0].find(b.lo[0]), x1 = axis[0].find(b.hi[0]), y0 = axis[1].find(b.lo[1]),
                          y1 = axis[1].find(b.hi[1]), z0 = axis[2].find(b.lo[2]), z1 = axis[2].find(b.hi[2]);
      const std::array<std::uint64_t, 8> corner{
          ((x0 << yb | y0) << zb | z0), ((x1 << yb | y0) << zb | z0), ((x1 << yb | y1) << zb | z0),
          ((x0 << yb | y1) << zb | z0), ((x0 << yb | y0) << zb | z1), ((x1 << yb | y0) << zb | z1),
          ((x1 << yb | y1) << zb | z1), ((x0 << yb | y1) << zb | z1)};
      for (std::size_t k = 0; k < 8; ++k) keys[8 * i + k] = corner[k] << slot_bits | (8 * i + k);
    }
  });
  // LSD radix sort on the key bits only (the slot bits below need no order),
  // each pass on every core: each part's digits counted, then scattered
  // from the counts' prefix sums in (digit, part) order, which keeps it
  // stable.
  constexpr int kDigit = 11;
  constexpr std::size_t kDigits = std::size_t{1} << kDigit;
  const std::size_t parts = std::min<std::size_t>(64, std::max<std::size_t>(1, keys.size() / 65536));
  const auto part_begin = [&](std::size_t c) { return keys.size() * c / parts; };
  std::vector<std::size_t> count(kDigits * parts);
  for (int shift = slot_bits; shift < slot_bits + xb + yb + zb; shift += kDigit) {
    const std::uint64_t mask = kDigits - 1;
    std::fill(count.begin(), count.end(), 0);
    tbb::parallel_for(std::size_t{0}, parts, [&](std::size_t c) {
      std::size_t* mine = count.data() + c * kDigits;
      for (std::size_t i = part_begin(c); i < part_begin(c + 1); ++i) ++mine[(keys[i] >> shift) & mask];
    });
    std::size_t total = 0;
    for (std::size_t d = 0; d < kDigits; ++d) {
      for (std::size_t c = 0; c < parts; ++c) total += std::exchange(count[c * kDigits + d], total);
    }
    tbb::parallel_for(std::size_t{0}, parts, [&](std::size_t c) {
      std::size_t* mine = count.data() + c * kDigits;
      for (std::size_t i = part_begin(c); i < part_begin(c + 1); ++i) spare[mine[(keys[i] >> shift) & mask]++] = keys[i];
    });
    keys.swap(spare);
  }
  spare = {};

  // The sorted keys in chunks: each chunk's new corners and first slots
  // counted, then numbered from those counts' prefix sums, on every core.
  // The sort is stable, so the slots of one corner stay in cell order.
  const std::size_t n = keys.size();
  const std::size_t chunks = std::min<std::size_t>(256, n == 0 ? 1 : n);
  const auto chunk_begin = [&](std::size_t c) { return n * c / chunks; };
  const std::uint64_t slot_mask = slot_bits == 0 ? 0 : (std::uint64_t{1} << slot_bits) - 1;
  const auto is_new = [&](std::size_t i) { return i == 0 || keys[i] >> slot_bits != keys[i - 1] >> slot_bits; };
  std::vector<std::size_t> new_points(chunks + 1, 0), first_slots(chunks + 1, 0);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    for (std::size_t i = chunk_begin(c); i < chunk_begin(c + 1); ++i) {
      new_points[c + 1] += is_new(i);
      first_slots[c + 1] += (keys[i] & slot_mask) % 8 == 0;
    }
  });
  for (std::size_t c = 0; c < chunks; ++c) new_points[c + 1] += new_points[c], first_slots[c + 1] += first_slots[c];
  NumberedCorners<Index> out;
  out.points.resize(3 * new_points[chunks]);
  out.order.resize(cells.size());
  out.by_slot.resize(n);
  const std::uint64_t ymask = (std::uint64_t{1} << yb) - 1, zmask = (std::uint64_t{1} << zb) - 1;
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    std::size_t point = new_points[c], cell = first_slots[c];
    for (std::size_t i = chunk_begin(c); i < chunk_begin(c + 1); ++i) {
      if (is_new(i)) {
        const std::uint64_t corner = keys[i] >> slot_bits;
        out.points[3 * point] = axis[0].sorted[corner >> (yb + zb)];
        out.points[3 * point + 1] = axis[1].sorted[(corner >> zb) & ymask];
        out.points[3 * point + 2] = axis[2].sorted[corner & zmask];
        ++point;
      }
      const std::uint64_t slot = keys[i] & slot_mask;
      out.by_slot[slot] = static_cast<Index>(point - 1);
      if (slot % 8 == 0) out.order[cell++] = slot / 8;
    }
  });
  keys = {};
  for (std::size_t k = 0; k < 3; ++k) out.axis[k] = std::move(axis[k].sorted);
  return out;
}


template NumberedCorners<std::int32_t> number_corners(const std::vector<Block>&);
template NumberedCorners<std::int64_t> number_corners(const std::vector<Block>&);

}  // namespace dexcube::scenarios::figures::detail
