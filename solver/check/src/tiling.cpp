#include "tiling.hpp"

#include <algorithm>
#include <numeric>

namespace check {
namespace {

bool contains(const Box& outer, const Box& inner, int dim) {
  for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
    if (!(outer.lo[k] <= inner.lo[k] && inner.hi[k] <= outer.hi[k] && inner.lo[k] <= inner.hi[k])) return false;
  }
  return true;
}

bool same(const Box& a, const Box& b, int dim) {
  for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
    if (a.lo[k] != b.lo[k] || a.hi[k] != b.hi[k]) return false;
  }
  return true;
}

std::string tile(const Box& b, std::vector<std::size_t> ids, const std::vector<Box>& leaves, int dim, int depth) {
  if (ids.empty()) return "part of the box is covered by no leaf";
  for (const std::size_t id : ids) {
    if (same(leaves[id], b, dim)) {
      return ids.size() == 1 ? "" : "leaf " + std::to_string(id) + " overlaps another leaf";
    }
  }
  if (depth > 400) return "the bisection is deeper than 400 levels";
  // Coordinates, widest first.
  std::vector<int> axes(static_cast<std::size_t>(dim));
  std::iota(axes.begin(), axes.end(), 0);
  std::stable_sort(axes.begin(), axes.end(), [&](int p, int q) {
    return b.hi[static_cast<std::size_t>(p)] - b.lo[static_cast<std::size_t>(p)] >
           b.hi[static_cast<std::size_t>(q)] - b.lo[static_cast<std::size_t>(q)];
  });
  for (const int k : axes) {
    const auto kk = static_cast<std::size_t>(k);
    const auto halves = bisect(b, k);
    if (!(b.lo[kk] < halves[0].hi[kk] && halves[0].hi[kk] < b.hi[kk])) continue;
    std::vector<std::size_t> low, high;
    bool straddles = false;
    for (const std::size_t id : ids) {
      if (contains(halves[0], leaves[id], dim)) {
        low.push_back(id);
      } else if (contains(halves[1], leaves[id], dim)) {
        high.push_back(id);
      } else {
        straddles = true;
        break;
      }
    }
    if (straddles) continue;
    std::string e = tile(halves[0], std::move(low), leaves, dim, depth + 1);
    if (!e.empty()) return e;
    return tile(halves[1], std::move(high), leaves, dim, depth + 1);
  }
  return "leaf " + std::to_string(ids.front()) + " is not a piece of a bisection of the box";
}

}  // namespace

std::string tiling_error(const Box& root, const std::vector<Box>& leaves, int dim) {
  std::vector<std::size_t> ids;
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    if (!contains(root, leaves[i], dim)) return "leaf " + std::to_string(i) + " is not inside the box";
    ids.push_back(i);
  }
  return tile(root, std::move(ids), leaves, dim, 0);
}

}  // namespace check
