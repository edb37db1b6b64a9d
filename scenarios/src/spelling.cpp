#include "spelling.hpp"

#include <algorithm>

namespace dexcube::scenarios {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({up + 1, row[j - 1] + 1, substitute});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string closest(std::string_view word, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& name : names) {
    // A prefix ("sampl" for "sampling") is one edit away, whatever its length.
    const bool prefix = word.size() >= 2 && name.compare(0, word.size(), word) == 0;
    const std::size_t d = prefix ? 1 : edit_distance(word, name);
    if (d < best_d && d <= std::max<std::size_t>(2, name.size() / 3)) {
      best_d = d;
      best = name;
    }
  }
  return best;
}

}  // namespace dexcube::scenarios
