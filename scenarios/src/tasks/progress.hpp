// A one-line progress display on stderr, redrawn in place; silent unless
// enabled (the command enables it when stderr is a terminal). With a sink
// (TaskContext::progress_sink, the Python module's) each line goes there
// instead and nothing is drawn.
#pragma once

#include <functional>
#include <string>
#include <utility>

namespace dexcube::scenarios {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled, std::function<void(const std::string&)> sink = {})
      : enabled_(enabled), sink_(std::move(sink)) {}
  ~ProgressLine() { clear(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void show(const std::string& text);
  void clear();

 private:
  bool enabled_;
  std::function<void(const std::string&)> sink_;
  bool drawn_ = false;
};

}  // namespace dexcube::scenarios
