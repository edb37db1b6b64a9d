// The nesting of a text, bounded before toml++ reads it (reader.hpp).
#include <algorithm>

#include "reader.hpp"

namespace dexcube::scenarios::detail {

// ---- bounds checked before toml++ reads a text ---------------------------------

std::optional<NestingExcess> excess_nesting(std::string_view text) {
  enum class Open : char { Header, Array, Inline };
  std::vector<Open> open;
  std::size_t line = 1, line_start = 0, dots = 0;
  bool key = true;  // at a key (or a header's name), where dots nest
  const auto at = [&](std::size_t i) {
    std::size_t column = 1;
    for (std::size_t k = line_start; k < i; ++k) column += (static_cast<unsigned char>(text[k]) & 0xC0) != 0x80;
    return NestingExcess{line, column};
  };
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = ++i;
      if (open.empty()) key = true, dots = 0;
      continue;
    }
    if (c == '#') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      const bool basic = c == '"';
      if (text.substr(i, 3) == std::string_view(basic ? "\"\"\"" : "'''")) {
        i += 3;
        while (i < n) {
          if (basic && text[i] == '\\') {
            if (i + 1 < n && text[i + 1] == '\n') ++line, line_start = i + 2;
            i += 2;
            continue;
          }
          if (text[i] == '\n') ++line, line_start = i + 1;
          if (text[i] != c) {
            ++i;
            continue;
          }
          std::size_t run = 0;
          while (i + run < n && text[i + run] == c) ++run;
          // Up to two quotes of the content may touch the closing three.
          i += std::min<std::size_t>(run, 5);
          if (run >= 3) break;
        }
      } else {
        ++i;
        while (i < n && text[i] != c && text[i] != '\n') i += basic && text[i] == '\\' ? 2 : 1;
        if (i < n && text[i] == c) ++i;
      }
      continue;
    }
    if (key && c == '.') {
      ++dots;
    } else if (key && c == '=') {
      key = false, dots = 0;
    } else if (c == '[') {
      const bool header = key && dots == 0 && (open.empty() || open.back() == Open::Header);
      open.push_back(header ? Open::Header : Open::Array);
      if (!header) key = false;
    } else if (c == '{') {
      open.push_back(Open::Inline);
      key = true, dots = 0;
    } else if (c == ']' || c == '}') {
      if (!open.empty()) open.pop_back();
      if (open.empty() || open.back() != Open::Header) key = false, dots = 0;
    } else if (c == ',' && !open.empty() && open.back() == Open::Inline) {
      key = true, dots = 0;
    }
    if (open.size() + dots > kMaxNesting) return at(i);
    ++i;
  }
  return std::nullopt;
}

std::string nesting_message() {
  return "nested more than " + std::to_string(kMaxNesting) +
         " deep (each open [ or {, and each segment of a dotted key, counts one); a scenario needs at most 5";
}

}  // namespace dexcube::scenarios::detail
