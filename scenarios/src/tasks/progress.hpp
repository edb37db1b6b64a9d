// A one-line progress display on stderr, redrawn in place; silent unless
// enabled (the command enables it when stderr is a terminal).
#pragma once

#include <string>

namespace dexcube::scenarios {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  ~ProgressLine() { clear(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void show(const std::string& text);
  void clear();

 private:
  bool enabled_;
  bool drawn_ = false;
};

}  // namespace dexcube::scenarios
