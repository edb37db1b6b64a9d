// The tasks the dexcube command runs. A task takes a loaded scenario,
// prints a readable summary and returns its JSON result; adding one is a
// function in its own file and a row in find_task() (tasks.cpp).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdio>

#include "dexcube/scenarios/scenario.hpp"

namespace dexcube::scenarios {

// Command-line switches that only some tasks read.
struct TaskFlags {
  bool bisect = false;       // verify: certify_inside() rather than one verify()
  bool write_boxes = false;  // pave: list every box in the JSON result
};

struct TaskContext {
  const Scenario& scenario;
  std::FILE* report = stdout;  // the readable summary (stderr when JSON goes to stdout)
  bool show_progress = false;  // redraw a progress line on stderr
  TaskFlags flags;
};

// Throws ScenarioError for a scenario the task cannot use, and any other
// exception for a failure while solving.
using TaskFunction = nlohmann::json (*)(const TaskContext&);

nlohmann::json run_verify(const TaskContext& ctx);
nlohmann::json run_pave(const TaskContext& ctx);

// The function for a task kind, or nullptr while it is not implemented.
TaskFunction find_task(TaskKind kind);

}  // namespace dexcube::scenarios
