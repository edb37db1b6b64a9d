// The timing every benchmark here reports: the median wall time of `runs`
// calls of `work` in this process.
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace dexcube::bench {

inline double median_seconds(int runs, const std::function<void()>& work) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace dexcube::bench
