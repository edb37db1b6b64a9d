// The corners of a paving's boxes numbered once each, for the 3D writers
// that share them between neighbours (the .vtu, the legacy VTK file).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <bit>
#include <vector>

#include "mesh_blocks.hpp"

namespace dexcube::scenarios::figures::detail {

// The distinct values of one axis among the corners, and each one's rank:
// an open-addressing table of their bit patterns (a paving has a few
// thousand, so it stays in cache; std::unordered_set for the values and
// binary searches for the ranks took about a sixth of the .vtu's write,
// phase timings under load).
class AxisValues {
 public:
  AxisValues() : slots_(std::size_t{1} << 10, kEmpty) {}

  void insert(double x) {
    const std::uint64_t k = bits(x);
    std::size_t i = home(k);
    while (slots_[i] != k) {
      if (slots_[i] == kEmpty) {
        slots_[i] = k;
        if (2 * ++size_ > slots_.size()) grow();
        return;
      }
      i = (i + 1) & (slots_.size() - 1);
    }
  }

  // The values of every table, sorted, then each one's rank; find() is then
  // the rank of a value that was inserted.
  void merge(const std::vector<const AxisValues*>& parts) {
    for (const AxisValues* part : parts) {
      for (const std::uint64_t k : part->slots_) {
        if (k != kEmpty) sorted.push_back(std::bit_cast<double>(k));
      }
    }
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    slots_.assign(std::bit_ceil(4 * sorted.size() + 4), kEmpty);
    ranks_.assign(slots_.size(), 0);
    for (std::size_t r = 0; r < sorted.size(); ++r) {
      const std::uint64_t k = bits(sorted[r]);
      std::size_t i = home(k);
      while (slots_[i] != kEmpty) i = (i + 1) & (slots_.size() - 1);
      slots_[i] = k, ranks_[i] = static_cast<std::uint32_t>(r);
    }
  }

  std::uint64_t find(double x) const {
    const std::uint64_t k = bits(x);
    std::size_t i = home(k);
    while (slots_[i] != k) i = (i + 1) & (slots_.size() - 1);
    return ranks_[i];
  }

  std::vector<double> sorted;  // after merge()

 private:
  // A NaN's pattern: no corner of a box is one.
  static constexpr std::uint64_t kEmpty = 0x7ff8'dead'beef'0001;
  // -0 and +0 are one value.
  static std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x == 0 ? 0.0 : x); }
  std::size_t home(std::uint64_t k) const {
    return static_cast<std::size_t>((k * 0x9e37'79b9'7f4a'7c15) >> (64 - std::countr_zero(slots_.size())));
  }
  void grow() {
    std::vector<std::uint64_t> old(2 * slots_.size(), kEmpty);
    old.swap(slots_);
    size_ = 0;
    for (const std::uint64_t k : old) {
      if (k != kEmpty) insert(std::bit_cast<double>(k));
    }
  }

  std::vector<std::uint64_t> slots_;
  std::vector<std::uint32_t> ranks_;
  std::size_t size_ = 0;
};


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
