#include "task.hpp"

namespace dexcube::scenarios {

TaskFunction find_task(TaskKind kind) {
  switch (kind) {
    case TaskKind::Verify: return run_verify;
    case TaskKind::Pave: return run_pave;
    case TaskKind::LargestCube: return nullptr;
    case TaskKind::Sweep: return nullptr;
  }
  return nullptr;
}

}  // namespace dexcube::scenarios
