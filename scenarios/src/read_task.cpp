// [task], and the checks of its points and accuracy against the model
// built (loader.hpp).
#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "dexcube/scenarios/output.hpp"
#include "loader.hpp"

namespace dexcube::scenarios::detail {

namespace {

const std::vector<std::string> kKinds = {"verify", "pave", "largest_cube", "sweep", "optimize", "compare"};

}  // namespace

TaskParams read_task(const Reader& r, const toml::table& root) {
  const toml::table& t = required_table(r, root, "", "task");
  check_keys(r, t, "task", "task");
  TaskParams task;
  const toml::node* kind = t.get("kind");
  if (kind == nullptr) r.fail("task.kind", "missing; expected " + quoted_list(kKinds));
  const std::string k = choose(r, *kind, "task.kind", kKinds);
  task.kind = k == "verify"         ? TaskKind::Verify
              : k == "pave"         ? TaskKind::Pave
              : k == "largest_cube" ? TaskKind::LargestCube
              : k == "optimize"     ? TaskKind::Optimize
              : k == "compare"      ? TaskKind::Compare
                                    : TaskKind::Sweep;

  if (const toml::node* v = t.get("accuracy")) {
    task.accuracy = read_length(r, *v, "task.accuracy");
    require_positive(r, *task.accuracy, "task.accuracy");
  } else if (task.kind != TaskKind::Verify) {
    r.fail("task.accuracy", "missing; task kind \"" + k + "\" needs an accuracy > 0");
  }
  if (const toml::node* v = t.get("region")) {
    const std::string what = "rows [min, max], one per coordinate";
    const toml::array& rows = read_array(r, *v, "task.region", "an array of " + what);
    if (rows.empty()) {
      r.fail("task.region", "expected an array of " + what +
                                ", got an empty array (leave task.region out for the workspace bounds)");
    }
    // Before any row is read: the exact count (the machine's dimension) is
    // checked once the model is built.
    if (rows.size() > kMaxCoordinates) {
      r.fail("task.region", "expected an array of " + what + ", at most " + std::to_string(kMaxCoordinates) +
                                ", got " + std::to_string(rows.size()) + " rows");
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::string key = indexed("task.region", i);
      const std::vector<Real> row = read_lengths(r, rows[i], key, 2, "a row [min, max]");
      if (!exactly_less(row[0], row[1])) {
        r.fail(key, "expected min < max, got [" + short_text(row[0].literal) + ", " + short_text(row[1].literal) + "]");
      }
      task.region.push_back({row[0], row[1]});
    }
  }
  if (const toml::node* v = t.get("threads")) {
    const std::int64_t n = read_integer(r, *v, "task.threads");
    // More would exceed what oneTBB gives one process (it warns and
    // ignores the request).
    const std::int64_t most = std::max<std::int64_t>(256, 4 * std::int64_t{std::thread::hardware_concurrency()});
    if (n < 0 || n > most) {
      r.fail("task.threads", "expected 0 (all cores) to " + std::to_string(most) + ", got " + std::to_string(n));
    }
    task.threads = static_cast<int>(n);
  }
  if (const toml::node* v = t.get("time_limit")) {
    const Real limit = read_real(r, *v, "task.time_limit");
    require_nonnegative(r, limit, "task.time_limit");
    task.time_limit = nearest_double(limit);  // the literal's own double: "1e-12" is 1e-12
  }
  if (const toml::node* v = t.get("max_boxes")) {
    const std::int64_t n = read_integer(r, *v, "task.max_boxes");
    if (n <= 0) r.fail("task.max_boxes", "expected an integer > 0, got " + std::to_string(n));
    task.max_boxes = static_cast<std::size_t>(n);
  }
  if (const toml::node* v = t.get("max_memory")) {
    const std::int64_t n = read_integer(r, *v, "task.max_memory");
    constexpr std::int64_t kMin = std::int64_t{1} << 20;
    if (n < kMin) {
      r.fail("task.max_memory", "expected a number of bytes >= 1048576 (1 MiB), got " + std::to_string(n));
    }
    task.max_memory = static_cast<std::size_t>(n);
  }
  if (const toml::node* v = t.get("peel")) {
    const std::int64_t n = read_integer(r, *v, "task.peel");
    if (n < 0 || n > 8) r.fail("task.peel", "expected an integer from 0 to 8, got " + std::to_string(n));
    task.peel = static_cast<int>(n);
  }
  if (const toml::node* v = t.get("refresh_final")) task.refresh_final = read_bool(r, *v, "task.refresh_final");
  if (const toml::node* v = t.get("forecast")) task.forecast = read_bool(r, *v, "task.forecast");
  if (const toml::node* v = t.get("center")) task.center = read_lengths_at_most(r, *v, "task.center", kMaxCoordinates, "coordinates");
  if (const toml::node* v = t.get("edge")) {
    task.edge = read_length(r, *v, "task.edge");
    require_positive(r, *task.edge, "task.edge");
  }
  return task;
}

namespace {

std::string coordinates(int dim) { return dim == 2 ? "(x, y)" : "(x, y, z)"; }

std::string planar_note(const Scenario& s) {
  return s.dimension == 2 ? " for the planar " + s.model->name() : "";
}

void check_point(const Reader& r, const Scenario& s, const std::vector<Real>& point,
                 const std::string& key) {
  if (point.size() != static_cast<std::size_t>(s.dimension)) {
    r.fail(key, "expected " + std::to_string(s.dimension) + " coordinates " +
                    coordinates(s.dimension) + planar_note(s) + ", got " +
                    std::to_string(point.size()));
  }
}

}  // namespace

void check_dimensions(const Reader& r, const Scenario& s) {
  if (!s.task.region.empty() && s.task.region.size() != static_cast<std::size_t>(s.dimension)) {
    r.fail("task.region", "expected " + std::to_string(s.dimension) + " rows " +
                              (s.dimension == 2 ? "[[xmin, xmax], [ymin, ymax]]"
                                                : "[[xmin, xmax], [ymin, ymax], [zmin, zmax]]") +
                              planar_note(s) + ", got " + std::to_string(s.task.region.size()));
  }
  if (!s.task.center.empty()) check_point(r, s, s.task.center, "task.center");
  if (s.reference && !s.reference->center.empty()) {
    check_point(r, s, s.reference->center, "reference.center");
  }
  if (s.sweep) {
    for (std::size_t i = 0; i < s.sweep->paper_centers.size(); ++i) {
      check_point(r, s, s.sweep->paper_centers[i], indexed("sweep.paper_centers", i));
    }
  }
}

namespace {

// The finest task.accuracy accepted: 2^-40 times the largest magnitude of
// a coordinate in the search region (task.region, or the workspace
// bounds). Doubles there are 2^-52 of it apart, so a bound on an edge or
// a box width cannot come within 4096 of their spacings of the exact
// value: a finer accuracy is never reached, and the run would go on to its
// limits (5e-324 kept a UraneSX solve at a gap of 1.2e-7 past 90 s).
// Exact: a power of two times a double.
constexpr int kAccuracyBits = 40;

// x > 0 rounded up to two significant digits ("9.1e-13" for 2^-40), so
// that the value printed is accepted.
std::string decimal_at_least(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1e", x);  // "9.1e-13": rounded to nearest
  double back = 0.0;
  std::from_chars(buf, buf + std::strlen(buf), back);
  if (back >= x) return buf;
  // One unit up in the second digit: "9.1" -> "9.2", "9.9" -> "1.0e+1".
  int first = buf[0] - '0', second = buf[2] - '0';
  int exponent = std::atoi(buf + 4);
  if (++second == 10) second = 0, ++first;
  if (first == 10) first = 1, ++exponent;
  std::snprintf(buf, sizeof buf, "%d.%de%+03d", first, second, exponent);
  return buf;
}

}  // namespace

void check_accuracy(const Reader& r, const Scenario& s) {
  const Box region = task_region(s);
  double magnitude = 0.0;
  for (int k = 0; k < s.dimension; ++k) {
    const Interval& row = region[static_cast<std::size_t>(k)];
    magnitude = std::max({magnitude, std::fabs(row.inf()), std::fabs(row.sup())});
  }
  if (!(magnitude > 0.0) || !std::isfinite(magnitude)) return;
  const double floor = std::ldexp(magnitude, -kAccuracyBits);
  if (s.task.accuracy->value.sup() >= floor) return;
  r.fail("task.accuracy", "expected at least " + decimal_at_least(floor) + " (2^-" + std::to_string(kAccuracyBits) +
                              " times " + shortest_decimal(magnitude) +
                              ", the largest coordinate of the region: doubles cannot resolve finer), got " +
                              short_text(s.task.accuracy->literal));
}

}  // namespace dexcube::scenarios::detail
