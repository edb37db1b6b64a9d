#include "progress.hpp"

#include <cstdio>

namespace dexcube::scenarios {

void ProgressLine::show(const std::string& text) {
  if (!enabled_) return;
  if (sink_) {
    sink_(text);
    return;
  }
  // \r and "erase to end of line": the line shrinks as well as grows.
  std::fprintf(stderr, "\r%s\033[K", text.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::clear() {
  if (!drawn_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace dexcube::scenarios
