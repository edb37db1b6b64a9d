#pragma once

namespace dexcube {

// How a search ended (ceres' Summary / IBEX's complete versus incomplete).
enum class Termination {
  Converged,  // the requested accuracy was reached
  TimeLimit,  // stopped by the time limit; results are valid but looser
  BoxLimit,   // stopped by the box budget; results are valid but looser
  Interrupted,  // stopped by the caller's stop flag; results are valid but looser
  MemoryLimit,  // stopped by the memory budget; results are valid but looser
  Empty,      // the search region holds no dextrous point
};

inline const char* to_string(Termination t) {
  switch (t) {
    case Termination::Converged: return "converged";
    case Termination::TimeLimit: return "time_limit";
    case Termination::BoxLimit: return "box_limit";
    case Termination::Interrupted: return "interrupted";
    case Termination::MemoryLimit: return "memory_limit";
    case Termination::Empty: return "empty";
  }
  return "unknown";
}

}  // namespace dexcube
