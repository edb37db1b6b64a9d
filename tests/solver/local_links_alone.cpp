// Links against dexcube::local alone, without dexcube_solver: the library
// dexcube_solver links may use only the solver's header-only vocabulary
// (solver/local/CMakeLists.txt). A call into the solver library from
// solver/local/ fails this target's link, at build time.
#include "dexcube/local/local_search.hpp"

int main() {
  // Their addresses, stored where the compiler cannot drop them, pull in
  // the object files that define them and every symbol those reference.
  static const void* volatile used[] = {
      reinterpret_cast<const void*>(&dexcube::local::model_criteria),
      reinterpret_cast<const void*>(&dexcube::local::smooth_margins),
      reinterpret_cast<const void*>(&dexcube::local::pencil_invariants),
      reinterpret_cast<const void*>(&dexcube::local::constraint_rows),
      reinterpret_cast<const void*>(&dexcube::local::margin_value),
      reinterpret_cast<const void*>(&dexcube::local::worst_point),
      reinterpret_cast<const void*>(&dexcube::local::local_largest_cube)};
  for (const void* p : used) {
    if (p == nullptr) return 1;
  }
  return 0;
}
