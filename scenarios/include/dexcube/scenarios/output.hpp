// JSON results: the common header every result carries, and a result file
// that appears only when the run succeeds.
#pragma once

#include <nlohmann/json.hpp>

#include <atomic>
#include <string>
#include <string_view>

#include "dexcube/interval.hpp"
#include "dexcube/scenarios/scenario.hpp"

namespace dexcube::scenarios {

// The version compiled into the library (the CMake project version).
const char* version();

// [inf, sup]
nlohmann::json to_json(const Interval& x);

// The double nearest a literal's value, for reports (never for solving):
// correctly rounded for decimals, the enclosure's midpoint for "p/q".
double nearest_double(const Real& x);

// x with `decimals` digits after the point, for summaries; a value that
// rounds to zero is printed without a sign ("0.000000", never "-0.000000").
std::string fixed(double x, int decimals);

// "orthoglide (3D)", or "orthoglide (3D, units: mm)" when the scenario
// gives mechanism.units.
std::string machine_text(const Scenario& scenario);

// " mm", to print after a length: mechanism.units, except "normalized"
// (lengths in units of the legs, said once by machine_text) and none.
std::string length_unit(const Scenario& scenario);

// The scenario as it was run: file, overrides, and every parameter as the
// literal it was written as.
nlohmann::json scenario_json(const Scenario& scenario);

// {"task": task, "dexcube_version", "mechanism": {name, preset, dimension,
// literals}, "criteria": {...}, "scenario": scenario_json(...)}; a task adds
// its own results to this object.
nlohmann::json result_header(const Scenario& scenario, std::string_view task);

// Ctrl-C for long runs. After catch_interrupts(), the first SIGINT, SIGTERM
// or SIGHUP only sets interrupt_flag(): a solve, sweep or pave stops as at
// a time limit (Termination::Interrupted) and writes what it proved. A
// second one removes the temporary output files, clears the progress line
// (when `progress_line`) and kills the process with that signal, as the
// first does when catch_interrupts() was not called.
void catch_interrupts(bool progress_line);
const std::atomic<bool>& interrupt_flag();

// Where --json writes. The path "-" is standard output; any other path
// gets a temporary file beside it at construction (so an unwritable
// directory fails before a long run), and commit() renames it into place.
// Destroyed without commit(), it removes the temporary file, and a signal
// that kills the process (SIGINT, SIGTERM, SIGHUP; see catch_interrupts)
// removes it too: a failed run leaves no result file behind.
class OutputFile {
 public:
  explicit OutputFile(std::string path);  // throws std::runtime_error
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  bool to_stdout() const { return path_ == "-"; }
  // Writes the JSON (indented, full double precision) and renames the file
  // into place; throws std::runtime_error on any I/O failure.
  void commit(const nlohmann::json& result);
  // The same for any text (the figures), written as it is.
  void commit_text(std::string_view text);

 private:
  std::string path_;
  std::string temp_;
  int fd_ = -1;
  int slot_ = -1;  // which signal-cleanup slot holds temp_
};

}  // namespace dexcube::scenarios
