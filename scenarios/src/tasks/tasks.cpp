#include "task.hpp"

namespace dexcube::scenarios {

TaskFunction find_task(TaskKind kind) {
  switch (kind) {
    case TaskKind::Verify: return run_verify;
    case TaskKind::Pave: return run_pave;
    case TaskKind::LargestCube: return run_largest_cube;
    case TaskKind::Sweep: return run_sweep;
    case TaskKind::Optimize: return run_optimize;
  }
  return nullptr;
}

}  // namespace dexcube::scenarios
