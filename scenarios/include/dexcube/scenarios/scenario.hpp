// Scenario files: which machine, which criterion and which task a run is
// about, read from TOML and checked completely before anything is solved.
// The format is documented in docs/scenarios.md.
//
// Every real parameter keeps the literal it was written as ("0.086",
// "3/26") next to an enclosure of its exact value, so that the certifier
// works with the number the user meant and exact checks can use the text.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dexcube/box.hpp"
#include "dexcube/criterion.hpp"
#include "dexcube/interval.hpp"
#include "dexcube/mechanism.hpp"
#include "dexcube/models/machine.hpp"

namespace dexcube::scenarios {

// User text (a key, a value, a file name) as a message may show it on a
// terminal: every control character escaped (newline as \n, ESC as \x1b,
// DEL and the C1 controls too), a byte that is not UTF-8 as \xNN, and
// when it has more than `max` characters (code points) only its first and
// last ones, "abc...xyz (1048576 characters)". shown(text, npos) only
// escapes. Idempotent on its own output when nothing is cut.
std::string shown(std::string_view text, std::size_t max = 80);

// A scenario that cannot be used. `file` is the scenario path, `key` the
// dotted key at fault (or `--set KEY` when an override put it there), and
// what() is the single line "FILE: KEY: message". All three are stored
// through shown(): the file cut beyond 4096 characters (PATH_MAX), the key
// beyond 160, the message beyond 2048 (each echo site cuts its value to
// fewer already), so no input can spread over lines or spoof one.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, std::string key, std::string message);

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::string key_;
  std::string message_;
};

// A real parameter: the literal as written (decimal or "p/q"; integers and
// TOML floats are turned back into their decimal text) and its enclosure.
// A mechanism length, radius or offset may carry a tolerance,
// "7/13 ± 0.001" (or "7/13 +- 0.001"): then `value` encloses the whole
// interval [7/13 - 0.001, 7/13 + 0.001], from its exact ends, `nominal` is
// "7/13" and `tolerance` is "0.001".
struct Real {
  std::string literal;    // as written, tolerance included
  Interval value;         // encloses every value the literal stands for
  std::string nominal;    // the value without its tolerance; == literal when there is none
  std::string tolerance;  // empty: an exact parameter

  bool has_tolerance() const { return !tolerance.empty(); }
};

// Encloses a literal the way the loader does; throws ScenarioError naming
// `key` when it is not a finite decimal or rational literal.
Real parse_real(std::string_view literal, const std::string& key);

enum class TaskKind { Verify, Pave, LargestCube, Sweep, Optimize, Compare };

const char* to_string(TaskKind kind);  // "verify", "pave", "largest_cube", "sweep", "optimize", "compare"

struct LegParams {
  Vec3<Real> direction;  // as written, or (with azimuth) the enclosure of the angles' unit vector, no literal
  Vec3<Real> offset;
  Real length;
  int branch = +1;
  // The direction given as angles instead (docs/scenarios.md, "Machines"):
  // (cos e cos a, cos e sin a, sin e) for azimuth a and elevation e.
  std::optional<Real> azimuth;
  std::optional<Real> elevation;
  std::string angle_units = "rad";  // of azimuth and elevation: "rad" or "deg"
};

// A leg's unit vector, enclosed: the direction as written, or the one its
// azimuth and elevation give, through the trig enclosures.
Vec3<Interval> leg_direction(const LegParams& leg);

struct MechanismParams {
  std::string preset;                   // "orthoglide", "uranesx", "custom" or "delta"
  std::optional<Real> leg_length;       // L; required by both presets
  std::optional<Real> base_radius;      // uranesx, delta: R
  std::optional<Real> platform_radius;  // uranesx, delta: r
  std::optional<Real> arm_length;       // delta: the actuated link a
  std::optional<Real> forearm_length;   // delta: the parallelogram f
  std::optional<Real> rail_radius;      // linear_delta: radius of the carriages' joints (R)
  std::optional<Real> effector_offset;  // linear_delta: radius of the effector's joints (r)
  std::optional<Real> rod_length;       // linear_delta: the diagonal rods (L)
  std::string name;                     // printed instead of the preset's (optional)
  std::string units;                    // printed and echoed, never interpreted
  std::vector<LegParams> legs;          // custom: exactly three
  // tsai_3upu: the legs' azimuths (default 0, 120, 240 degrees), in
  // angle_units, which is then required.
  std::optional<std::vector<Real>> azimuths;
  std::string angle_units = "rad";
};

struct CriteriaParams {
  Real psi_min;
  Real psi_max;
  // [criteria] kappa: kappa(J) = psi_3 / psi_1 at most this (> 1).
  std::optional<Real> kappa{};
  // kappa without psi: psi_min, psi_max are kKappaAlonePsi.
  bool psi_defaulted = false;
};

// The psi range of a scenario that bounds kappa alone: wide enough to
// bound nothing on a machine of ordinary scale, finite for the pencils.
inline constexpr const char* kKappaAlonePsi[2] = {"1e-9", "1e9"};

struct TaskParams {
  TaskKind kind = TaskKind::Pave;
  std::optional<Real> accuracy;              // required except for verify
  std::vector<std::array<Real, 2>> region;   // `dimension` rows, or empty: workspace bounds
  int threads = 0;                           // 0: all cores
  double time_limit = 0.0;                   // seconds; 0: none
  std::optional<std::size_t> max_boxes;
  std::optional<std::size_t> max_memory;     // bytes; default: max_memory_of()
  // pave: PaveOptions::peel, refresh_final and forecast (defaults: theirs)
  std::optional<int> peel;
  std::optional<bool> refresh_final;
  std::optional<bool> forecast;
  std::vector<Real> center;                  // verify: `dimension` coordinates
  std::optional<Real> edge;                  // verify: cube edge
};

// One swept parameter and its points.
struct SweepAxis {
  std::string parameter;    // "mechanism.base_radius", "criteria.psi_max", ... (parameters.hpp)
  std::string key;          // where each point's --set writes it: "criteria.psi[1]" for criteria.psi_max
  bool offsets = false;     // `given` are offsets added to the scenario's value
  std::vector<Real> given;  // the values or offsets as written (or made by from/to/steps)
  std::vector<Real> values; // the parameter at each point (exact sums for offsets)
};

struct SweepParams {
  // A one-parameter sweep (sweep.parameter): its only axis.
  std::string parameter;    // "mechanism.base_radius", "criteria.psi_max", ... (parameters.hpp)
  std::string key;          // where each point's --set writes it
  bool offsets = false;     // `given` are offsets added to the scenario's value
  std::vector<Real> given;  // the values or offsets as written
  std::vector<Real> values; // the parameter at each point (exact sums for offsets)
  // A design map ([[sweep.axes]], two or more): the full grid of its axes,
  // the first axis slowest (point index i0 * n1 + i1 for two axes); the
  // fields above are then empty. docs/scenarios.md, "Design maps".
  std::vector<SweepAxis> axes;
  std::vector<Real> paper;  // reference results, one per point (optional)
  std::vector<std::vector<Real>> paper_centers;  // one centre per point (optional)

  bool is_map() const { return !axes.empty(); }
  // The points solved: values.size(), or the product of the axes' sizes.
  std::size_t point_count() const;
};

// [optimize]: the interval of one design parameter over which
// task.kind = "optimize" maximises the certified cube (docs/scenarios.md).
struct OptimizeParams {
  std::string parameter;          // "mechanism.base_radius", ...
  bool offsets = false;           // `given` are offsets added to the scenario's value
  std::array<Real, 2> given;      // the ends as written
  std::array<Real, 2> range;      // the parameter's ends (exact sums for offsets), range[0] < range[1]
  std::optional<Real> min_width;  // pieces narrower than this are not split
  std::optional<std::size_t> max_pieces;
};

// A published result, for the problem it was given for: the scenario file's
// own mechanism, criteria and region (a sweep point's paper value: the
// file's, with the swept parameter at that point). When the run's problem
// differs from that one (an override changed a mechanism.*, criteria.* or
// task.region value), the reference does not apply, and `differs` says how:
// "criteria.psi differs: [0.5, 1.5] vs [0.5, 2]" (run's value vs the
// reference's, as exact literals; "unset" for a missing key).
// [limits]: actuator ranges and a passive joint angle limit; W becomes the
// dextrous set where every joint is within its limits (docs/method.md §3).
struct LimitsParams {
  using Rows = std::array<std::array<Real, 2>, 3>;
  std::optional<Rows> rho;      // linear actuators: rho_i in [min, max]
  std::optional<Rows> theta;    // revolute actuators (the Delta): theta_i in [min, max]
  std::optional<Real> passive;  // every passive joint angle at most this
  std::string angle_units = "rad";  // of theta and passive: "rad" or "deg"

  // What the solver takes, enclosed from the literals: the actuator bounds
  // in the model's joints() coordinates (rho_i, or t_i = tan(theta_i / 2)
  // for the Delta), and cos(passive).
  std::optional<std::array<std::array<Interval, 2>, 3>> joint_bounds;
  std::optional<Interval> passive_cos;
};

struct Reference {
  std::optional<Real> edge;
  std::vector<Real> center;  // empty or `dimension` coordinates
  std::vector<std::string> differs;  // empty: the reference applies

  bool applies() const { return differs.empty(); }
};

// One KEY=VALUE replacement applied to the parsed file before validation.
// VALUE is TOML; a bare word that is not TOML (uranesx, 7/13) is a string.
struct Override {
  std::string key;     // dotted, with [i] for array elements: mechanism.leg[0].length
  std::string value;
  std::string origin;  // how errors name it; "--set KEY" when empty
};

// Splits "KEY=VALUE"; throws ScenarioError when there is no '=' or no key.
Override parse_override(std::string_view assignment);

// The TOML keys the loader knows, "table.key" (for --help and suggestions).
const std::vector<std::string>& known_keys();

// [compare]: the machines task.kind = "compare" solves side by side, under
// the comparing scenario's [criteria], [limits] and [task]
// (docs/scenarios.md, "Comparing machines").
struct CompareMachine {
  std::string key;       // "compare.machines[1]": how errors and results name the entry
  std::string scenario;  // a scenario file whose [mechanism] is taken (as written), or empty: an inline table
  std::string path;      // that file, relative to the comparing scenario's directory
  std::vector<Override> sets;  // set = {KEY = VALUE}: mechanism.* overrides of that file
};

struct CompareParams {
  // "leg_length": every ratio is taken to the machine's leg length L
  // (edge/L, volume/L^3, stroke/L, det/L^3), which is the machine scaled to
  // L = 1 (psi does not change with scale); "overall_size": to the
  // machine's overall size S, the longest side of the bounding box of the
  // points of the task's region that every leg reaches (docs/scenarios.md);
  // "none": raw lengths.
  std::string normalise = "leg_length";
  Real pave_accuracy;  // the paving behind each volume bracket
  std::vector<CompareMachine> machines;
};

struct Scenario {
  std::string file;
  std::shared_ptr<const std::string> source;  // the text parsed (sweep points are read from it again)
  std::string description;
  MechanismParams mechanism;
  CriteriaParams criteria;
  TaskParams task;
  std::optional<SweepParams> sweep;
  std::optional<OptimizeParams> optimize;
  std::optional<Reference> reference;
  std::optional<LimitsParams> limits;
  std::optional<CompareParams> compare;  // task.kind = "compare"
  std::vector<Override> overrides;  // as applied, in order

  std::shared_ptr<const Mechanism> model;   // never null in a loaded scenario
  MachineDescription machine;               // the model's description (machine.hpp)
  int dimension = 3;                        // model->dimension()
};

// Reads and validates a scenario file; throws ScenarioError.
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});

// The same from text already in memory; `file` names it in errors.
Scenario parse_scenario(std::string_view text, const std::string& file,
                        const std::vector<Override>& overrides = {});

// The parameters that carry a tolerance, as (key, value) in the order
// docs/scenarios.md lists them: ("mechanism.base_radius", 7/13 ± 0.001),
// ("mechanism.leg[1].offset[0]", ...). Empty for an exact machine.
std::vector<std::pair<std::string, Real>> toleranced_parameters(const Scenario& scenario);

// The nominal design: the same scenario with every tolerance set to 0
// (each toleranced parameter replaced by its nominal literal) and the
// model rebuilt. A scenario without tolerances is returned as it is.
Scenario nominal_scenario(const Scenario& scenario);

// One corner of the tolerances' box, a real machine within them: parameter
// k of toleranced_parameters() at the lower end of its interval when bit k
// of `corner` is 0, at the upper end otherwise (the ends' exact literals,
// enclosed like any other), and the model rebuilt.
Scenario corner_scenario(const Scenario& scenario, unsigned long corner);

// The criterion as the solver takes it.
Criteria solver_criteria(const Scenario& scenario);

// task.region as a box containing every row's real interval (outward
// rounded), or the model's workspace bounds when no region is given.
// task.max_memory, or half the machine's physical memory without it
// (sysconf; 4 GiB where it cannot be read).
std::size_t max_memory_of(const Scenario& scenario);

Box task_region(const Scenario& scenario);

// The verify cube [c - e/2, c + e/2] from task.center and task.edge, as a
// box that contains the real cube; throws ScenarioError when either is
// missing.
Box task_cube(const Scenario& scenario);

// One scenario per sweep point, parsed from the scenario's text with its
// overrides and then one more, the swept parameter set to that point's
// value: exactly the scenario that `--set PARAMETER=VALUE` gives, so a
// sweep row is the solve with that override. `sweep` is cleared, task.kind
// "sweep" becomes "largest_cube", and the point's `paper` and
// `paper_centers` become its reference.
std::vector<Scenario> sweep_points(const Scenario& scenario);

// One scenario per machine of a comparison ([[compare.machines]]), in
// their order: the comparing scenario with [mechanism] replaced by the
// machine's (an inline table, or the [mechanism] of the file it names with
// its `set` overrides), task.kind "largest_cube" and no [compare]; so each
// is exactly the solve of that machine alone under the same criteria,
// limits and task. Empty for a scenario that compares nothing.
std::vector<Scenario> compare_machines(const Scenario& scenario);

// A comparison over a parameter ([compare] with [sweep]): per sweep point,
// its machines as compare_machines() gives them, with the point's value
// set. A machine's parameter (compare.machines[I].mechanism.KEY) becomes
// one more `set` of machine I, after its own; a parameter of the
// comparing scenario (criteria.*, limits.*) is set as --set would, for
// every machine. Empty unless the scenario compares over a sweep; a
// comparison's sweep_points() are empty.
std::vector<std::vector<Scenario>> compare_sweep_points(const Scenario& scenario);

// The scenario's model with one mechanism parameter (an [optimize]
// parameter) replaced by `value`, an interval: the family of machines whose
// parameter lies in it (a thin interval: one machine).
std::shared_ptr<const Mechanism> model_with(const Scenario& scenario, const std::string& parameter,
                                            const Interval& value);

// The scenario itself with that parameter replaced by `value` and the
// model rebuilt (its other tolerances kept): what a point of an optimize
// run solves when the machine has tolerances (its robust cube).
Scenario scenario_with(const Scenario& scenario, const std::string& parameter, const Interval& value);

}  // namespace dexcube::scenarios
