// The tasks the dexcube command runs. A task takes a loaded scenario,
// prints a readable summary and returns its JSON result; adding one is a
// function in its own file and a row in find_task() (tasks.cpp). The
// Python module (python/) calls the same functions, so its results are
// the command's JSON.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dexcube/largest_cube.hpp"
#include "dexcube/sampling.hpp"
#include "dexcube/scenarios/scenario.hpp"

namespace dexcube::scenarios {

namespace figures {
class FigureFiles;
}

// Command-line switches that only some tasks read.
struct TaskFlags {
  bool single = false;       // verify: one verify() rather than the bisection prove_cube()
  bool write_boxes = false;  // pave: list every box in the JSON result
  double figure_accuracy = 0.02;  // solve: the accuracy of the paving drawn around the cube
  std::array<std::optional<double>, 3> section{};  // --section AXIS=VALUE: a section plane chosen, per axis
  bool whole_region = false;  // --view region: a paving's figure shows the region paved, not the workspace
  LocalSolver local = LocalSolver::Nlopt;  // solve: --local nlopt|ipopt
  bool sampling = false;                   // solve: --method sampling (not certified)
  std::size_t samples = 100'000;           // solve: --samples N
  SamplePattern pattern = SamplePattern::Sobol;  // solve: --pattern grid|sobol
  std::string csv;                         // sweep: --csv FILE
  bool certificate = false;                // --certificate: record the evidence
  std::vector<std::string> at;             // eval: --at X,Y[,Z], the coordinates as written
};

struct TaskContext {
  const Scenario& scenario;
  std::FILE* report = stdout;  // the readable summary (stderr when JSON goes to stdout)
  bool show_progress = false;  // redraw a progress line on stderr
  TaskFlags flags;
  // Where --svg/--vtk/--obj go (tasks/figures_task.hpp draws them); null
  // when the command asked for none.
  figures::FigureFiles* figures = nullptr;
  // Where the task puts its certificate when flags.certificate is set
  // (tasks/certificate.hpp); written by the command only on success.
  nlohmann::json* certificate = nullptr;
  // Where a sweep puts its --csv table; written by the command only on
  // success (null without --csv).
  std::string* csv = nullptr;
  // When the task started: what task.time_limit counts from for the work
  // after the main search (the figure paving).
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  // With show_progress: where each progress line goes instead of stderr
  // (the Python module's callback). Called from the task's threads.
  std::function<void(const std::string&)> progress_sink = {};
};

// Throws ScenarioError for a scenario the task cannot use, and any other
// exception for a failure while solving.
using TaskFunction = nlohmann::json (*)(const TaskContext&);

nlohmann::json run_verify(const TaskContext& ctx);
nlohmann::json run_eval(const TaskContext& ctx);  // dexcube eval --at: one point
nlohmann::json run_pave(const TaskContext& ctx);
nlohmann::json run_largest_cube(const TaskContext& ctx);
nlohmann::json run_sweep(const TaskContext& ctx);
nlohmann::json run_optimize(const TaskContext& ctx);  // tasks/optimize_task.cpp
nlohmann::json run_compare(const TaskContext& ctx);   // tasks/compare_task.cpp

// The function for a task kind, or nullptr while it is not implemented.
TaskFunction find_task(TaskKind kind);

// What is known before any search about the region a task searches
// (task_region): either the geometric workspace is empty (the leg
// cylinders, or the Delta's reach balls, do not meet: the box the model
// proves to hold their intersection is empty), or task.region does not
// meet that box. `why` says so in plain words; std::nullopt: neither is
// known (the region may still hold no dextrous point).
struct UnreachableRegion {
  bool workspace_empty = false;  // false: task.region misses the workspace bounds
  std::string why;
};
std::optional<UnreachableRegion> unreachable_region(const Scenario& s);

// An empty workspace has no region to certify or draw: --certificate and
// the figures are refused (a ScenarioError naming the option) before the
// task runs, rather than written unreadable.
void refuse_outputs_of_empty_workspace(const TaskContext& ctx, const std::optional<UnreachableRegion>& u);

// The psi_i seen at a grid of points of the region (per_axis points a
// coordinate, those inside every leg cylinder), in double precision: not
// a proof, a diagnosis. When no point is dextrous it shows how far the
// criterion is from the machine: psi in [0.5, 2] against psi_1 in
// [480, 2100] is a length in mm where m was meant.
struct PsiSeen {
  std::size_t points = 0;  // in the cylinders
  std::array<double, 3> lo{}, hi{};
  std::string text(const Scenario& s) const;  // "at 1000 sampled points ... psi_1 in [...], ..."
};
PsiSeen psi_seen(const Scenario& s, int per_axis);

// A certificate file's contents (tasks/certificate.cpp): CBOR when `path`
// ends in ".cbor", else compact JSON with a final newline.
std::string certificate_bytes(const nlohmann::json& certificate, const std::string& path);

// For the tasks whose certificates dexcube-check does not replay over a
// parameter box (all but a largest-cube solve, verify and pave): throws
// ScenarioError naming the first tolerance when `s` has one.
void refuse_certificate_of_tolerances(const Scenario& s);

// The checks a certificate request gets before `task` runs, the same for
// the command and the Python module: refuse_certificate_of_tolerances for
// the tasks that do not replay tolerances (throws ScenarioError), then
// why `task` writes no certificate at all ("" when it writes one: verify,
// pave, a certified largest-cube solve, a sweep, a comparison, optimize).
std::string certificate_refusal(TaskFunction task, const Scenario& s, bool sampling);

// "[-0.5, 0.5] x [0, 1]", each end to 6 significant digits.
std::string box_text(const Box& box, int dim);

}  // namespace dexcube::scenarios
