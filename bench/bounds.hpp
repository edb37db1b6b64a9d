// Proven bounds as a bench prints them: a lower bound (a certified edge, an
// inner volume, a bracket's lower end) rounded down, an upper bound rounded
// up, as dexcube's summaries do (scenarios/src/output.cpp), so that the
// number printed is a bound too. Each is also logged with its full double;
// print_log() writes one line "bounds: down=TEXT:DOUBLE up=TEXT:DOUBLE ..."
// that bench/bounds_check.cmake checks against the table.
#pragma once

#include <cstdio>
#include <string>

#include "dexcube/scenarios/format.hpp"

namespace dexcube::bench {

class PrintedBounds {
 public:
  std::string lower(double x) { return logged("down", scenarios::fixed_down(x, 6), x); }
  std::string upper(double x) { return logged("up", scenarios::fixed_up(x, 6), x); }
  void print_log() const { std::printf("bounds:%s\n", log_.c_str()); }

 private:
  std::string logged(const char* way, const std::string& text, double x) {
    char full[32];
    std::snprintf(full, sizeof full, "%.17g", x);
    log_ += std::string(" ") + way + "=" + text + ":" + full;
    return text;
  }
  std::string log_;
};

}  // namespace dexcube::bench
