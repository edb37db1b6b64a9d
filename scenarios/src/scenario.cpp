#include "dexcube/scenarios/scenario.hpp"

#include "dexcube/scenarios/parameters.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <toml++/toml.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <utility>

#include "dexcube/trig.hpp"
#include "literal.hpp"
#include "loader.hpp"

namespace dexcube::scenarios {

namespace {

// The length of the UTF-8 sequence at s[i] and its code point, or 0 when
// the byte starts no valid sequence (a stray continuation byte, an
// overlong form, a surrogate, beyond U+10FFFF, a sequence cut short).
std::size_t utf8_unit(std::string_view s, std::size_t i, char32_t& cp) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b = byte(i);
  if (b < 0x80) {
    cp = b;
    return 1;
  }
  std::size_t n = 0;
  char32_t min = 0;
  if ((b & 0xE0) == 0xC0) {
    n = 2, cp = b & 0x1F, min = 0x80;
  } else if ((b & 0xF0) == 0xE0) {
    n = 3, cp = b & 0x0F, min = 0x800;
  } else if ((b & 0xF8) == 0xF0) {
    n = 4, cp = b & 0x07, min = 0x10000;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

// Code points a terminal acts on rather than shows: C0, DEL, C1, and the
// line separators and bidirectional overrides that can make one line look
// like two or reorder what it says.
bool terminal_control(char32_t cp) {
  return cp < 0x20 || (cp >= 0x7F && cp < 0xA0) || cp == 0x2028 || cp == 0x2029 ||
         (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069);
}

void append_escaped(std::string& out, std::string_view s) {
  char buf[16];
  for (std::size_t i = 0; i < s.size();) {
    char32_t cp = 0;
    const std::size_t n = utf8_unit(s, i, cp);
    if (n == 0) {
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(s[i])));
      out += buf;
      ++i;
      continue;
    }
    if (!terminal_control(cp)) {
      out.append(s.substr(i, n));
    } else if (cp == '\n') {
      out += "\\n";
    } else if (cp == '\r') {
      out += "\\r";
    } else if (cp == '\t') {
      out += "\\t";
    } else if (cp < 0x80) {
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(cp));
      out += buf;
    } else {
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(cp));
      out += buf;
    }
    i += n;
  }
}

}  // namespace

std::string shown(std::string_view text, std::size_t max) {
  // Units: code points, or single bytes that start none.
  std::vector<std::size_t> starts;
  if (max != std::string_view::npos) {
    for (std::size_t i = 0; i < text.size();) {
      starts.push_back(i);
      char32_t cp = 0;
      const std::size_t n = utf8_unit(text, i, cp);
      i += n == 0 ? 1 : n;
    }
  }
  std::string out;
  if (max == std::string_view::npos || starts.size() <= max || max < 8) {
    append_escaped(out, text);
    return out;
  }
  const std::size_t keep = (max - 4) / 2;
  append_escaped(out, text.substr(0, starts[keep]));
  out += "...";
  append_escaped(out, text.substr(starts[starts.size() - keep]));
  out += " (" + std::to_string(starts.size()) + " characters)";
  return out;
}

ScenarioError::ScenarioError(std::string file, std::string key, std::string message)
    : std::runtime_error(""),
      file_(shown(file, 4096)),
      key_(shown(key, 160)),
      message_(shown(message, 2048)) {
  std::string line;
  if (!file_.empty()) line += file_ + ": ";
  if (!key_.empty()) line += key_ + ": ";
  static_cast<std::runtime_error&>(*this) = std::runtime_error(line + message_);
}

const char* to_string(TaskKind kind) {
  switch (kind) {
    case TaskKind::Verify: return "verify";
    case TaskKind::Pave: return "pave";
    case TaskKind::LargestCube: return "largest_cube";
    case TaskKind::Sweep: return "sweep";
    case TaskKind::Optimize: return "optimize";
    case TaskKind::Compare: return "compare";
  }
  return "unknown";
}

// The loader's sections and typed reads (loader.hpp, reader.hpp).
using namespace detail;

namespace {

// The largest scenario file read (docs/scenarios.md, "Limits").
constexpr std::size_t kMaxScenarioBytes = std::size_t{1} << 20;

}  // namespace

// Only a regular file is read: a FIFO with no writer would block forever
// and a device may never end. Read errors are reported as such.
std::string detail::read_scenario_text(const std::string& path) {
  const auto fail = [&](const std::string& why) -> std::string {
    throw ScenarioError(path, "", "cannot read the scenario: " + why);
  };
  // O_NONBLOCK: opening a FIFO must not wait for a writer (it is then
  // refused below).
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fail(errno == ENOENT ? std::string("no such file") : std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return fail(std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return fail("it is a directory");
  if (!S_ISREG(st.st_mode)) {
    return fail(std::string("not a regular file (") +
                (S_ISFIFO(st.st_mode) ? "a FIFO" : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device" : "a socket") +
                ")");
  }
  // Scenarios are a few kilobytes, a sweep of 10,000 explicit values some
  // 100 KB: the cap bounds what toml++ builds (a 49 MB file of region
  // rows took 5 GB before its refusal) and what a wrong path costs. The
  // size is checked before reading, and again while reading (a file that
  // grows, or a /proc file whose size reads 0).
  const auto too_large = [&](const std::string& size) {
    return fail(size + ", more than " + std::to_string(kMaxScenarioBytes) + " (1 MiB), the most a scenario may hold");
  };
  if (st.st_size > static_cast<off_t>(kMaxScenarioBytes)) {
    return too_large(std::to_string(st.st_size) + " bytes");
  }
  std::string text;
  char buf[65536];
  while (true) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) return fail(std::strerror(errno));
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > kMaxScenarioBytes) return too_large("at least " + std::to_string(text.size()) + " bytes");
  }
  return text;
}

Real parse_real(std::string_view literal, const std::string& key) {
  return enclose_literal(Reader(""), std::string(trim(literal)), key);
}

Override parse_override(std::string_view assignment) {
  const auto eq = assignment.find('=');
  const std::string_view key = trim(assignment.substr(0, eq));
  if (eq == std::string_view::npos || key.empty()) {
    throw ScenarioError("", "--set " + std::string(assignment),
                        "expected KEY=VALUE, such as task.accuracy=1e-4");
  }
  const std::string_view value = trim(assignment.substr(eq + 1));
  if (value.empty()) {
    throw ScenarioError("", "--set " + std::string(key), "missing VALUE after '='");
  }
  return Override{std::string(key), std::string(value), ""};
}

const std::vector<std::string>& known_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out;
    for (const auto& [table, names] : schema()) {
      for (const auto& name : names) out.push_back(join(table, name));
    }
    return out;
  }();
  return keys;
}

namespace {

// The file parsed and the overrides applied: done once, then read as the
// scenario or copied for each sweep point (without the sweep table, so a
// point costs the same whatever the number of points).
struct Prepared {
  Reader reader;
  toml::table root;            // the file with the overrides
  toml::table reference_root;  // the problem the file's [reference] was given for: the file's own
};

Prepared prepare(const std::shared_ptr<const std::string>& text, const std::string& file,
                 const std::vector<Override>& overrides) {
  Prepared p{Reader(file), {}, {}};
  const std::string source = "\x1f file";
  p.reader.add_buffer(source, text);
  if (const auto excess = excess_nesting(*text)) {
    throw ScenarioError(file, "line " + std::to_string(excess->line) + ", column " + std::to_string(excess->column),
                        nesting_message());
  }
  try {
    p.root = toml::parse(std::string_view(*text), std::string_view(source));
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    throw ScenarioError(file,
                        "line " + std::to_string(at.line) + ", column " + std::to_string(at.column),
                        "invalid TOML: " + one_line(e.description()));
  }
  p.reference_root = p.root;
  for (std::size_t i = 0; i < overrides.size(); ++i) apply_override(p.reader, p.root, overrides[i], i);
  return p;
}

Scenario read_scenario(Reader r, toml::table root, toml::table reference_root,
                       const std::shared_ptr<const std::string>& text, const std::string& file,
                       const std::vector<Override>& overrides, const SweepPoint* point) {
  if (point != nullptr) {
    std::vector<Override> sets;
    for (const SweepPoint::Setting& p : point->settings) {
      sets.push_back({p.parameter, "\"" + p.value.literal + "\"", p.origin});
    }
    for (std::size_t i = 0; i < sets.size(); ++i) apply_override(r, root, sets[i], overrides.size() + i);
    root.erase("sweep");
    if (toml::table* task = root.get_as<toml::table>("task")) {
      const toml::node* kind = task->get("kind");
      if (kind != nullptr && kind->value<std::string>() == std::optional<std::string>("sweep")) {
        task->insert_or_assign("kind", "largest_cube");
      }
    }
    // The paper's value at this point belongs to the file's problem with
    // the parameter at this value.
    if (point->paper || !point->paper_center.empty()) {
      for (std::size_t i = 0; i < sets.size(); ++i) {
        apply_override(r, reference_root, sets[i], overrides.size() + i);
      }
    }
  }

  check_keys(r, root, "", "");
  Scenario s;
  s.file = file;
  s.source = text;
  s.overrides = overrides;
  if (const toml::node* v = root.get("description")) s.description = read_string(r, *v, "description");
  s.compare = read_compare(r, root);
  // The comparison's [sweep], read once its machines are (below).
  const bool compare_sweep = s.compare && root.get("sweep") != nullptr;
  const toml::table compare_root = compare_sweep ? root : toml::table();
  if (s.compare) root = machine_root(r, root, *s.compare, 0, overrides.size());
  // Lengths are read in mechanism.units (read_length), so it is known first.
  if (const auto* units = root.at_path("mechanism.units").as_string()) r.set_units(std::string(trim(units->get())));
  s.mechanism = read_mechanism(r, root);
  s.criteria = read_criteria(r, root);
  s.limits = read_limits(r, root, s.mechanism);
  s.task = read_task(r, root);
  s.sweep = read_sweep(r, root, s, s.task.kind);
  s.optimize = read_optimize(r, root, s, s.task.kind);
  s.reference = read_reference(r, root);
  if (point != nullptr && (point->paper || !point->paper_center.empty())) {
    Reference ref;
    ref.edge = point->paper;
    ref.center = point->paper_center;
    s.reference = ref;
  }
  if (s.reference) s.reference->differs = problem_differences(r, root, reference_root);
  std::string model_key = "mechanism";
  if (point != nullptr) {
    model_key.clear();
    for (const SweepPoint::Setting& p : point->settings) model_key += (model_key.empty() ? "" : ", ") + p.origin;
  }
  build_model(r, s, model_key);
  check_dimensions(r, s);
  if (s.task.accuracy) check_accuracy(r, s);
  if (compare_sweep) {
    const std::vector<Scenario> machines = compare_machines(s);
    s.sweep = read_sweep(r, compare_root, s, s.task.kind, &machines);
  }
  return s;
}

// The scenarios of a comparison's machines, from the comparing scenario's
// `root` (its overrides applied) and `compare` (a sweep point's sets
// added to its machines'), as compare_machines() describes.
std::vector<Scenario> machines_of(const Reader& reader, const toml::table& root, const CompareParams& compare,
                                  const Scenario& scenario, std::size_t first_override) {
  std::vector<Scenario> machines;
  for (std::size_t i = 0; i < compare.machines.size(); ++i) {
    Reader r = reader;
    toml::table machine = machine_root(r, root, compare, i, first_override);
    machine.get_as<toml::table>("task")->insert_or_assign("kind", "largest_cube");
    machines.push_back(read_scenario(std::move(r), machine, machine, scenario.source, scenario.file,
                                     scenario.overrides, nullptr));
  }
  return machines;
}

}  // namespace

Vec3<Interval> leg_direction(const LegParams& leg) {
  if (!leg.azimuth) {
    // The unit vector d / |d| of the written direction, enclosed: a
    // direction of 13 decimals, or ("60/61", "0", "11/61"), is a unit
    // vector only to within its rounding, and the model needs |e| = 1. The
    // certificate's checker normalises the same literals the same way
    // (docs/certificate.md), so both read one machine. An exact unit vector
    // such as (0, 0, 1) stays exact.
    const Vec3<Interval> d{leg.direction[0].value, leg.direction[1].value, leg.direction[2].value};
    const Interval norm_sq = sqr(d[0]) + sqr(d[1]) + sqr(d[2]);
    if (is_thin(norm_sq) && norm_sq.inf() == 1.0) return d;
    const Interval norm = sqrt(norm_sq);
    return {d[0] / norm, d[1] / norm, d[2] / norm};
  }
  const Interval a = radians(*leg.azimuth, leg.angle_units);
  const Interval e = radians(*leg.elevation, leg.angle_units);
  const Interval ce = cos_enclosure(e);
  return {ce * cos_enclosure(a), ce * sin_enclosure(a), sin_enclosure(e)};
}

Scenario parse_scenario(std::string_view text, const std::string& file,
                        const std::vector<Override>& overrides) {
  const auto shared = std::make_shared<const std::string>(text);
  Prepared p = prepare(shared, file, overrides);
  Scenario s = read_scenario(std::move(p.reader), std::move(p.root), std::move(p.reference_root), shared, file,
                             overrides, nullptr);
  // Every point (every machine compared) is checked now, not when the run
  // reaches it.
  (void)sweep_points(s);
  (void)compare_machines(s);
  (void)compare_sweep_points(s);
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  return parse_scenario(read_scenario_text(path), path, overrides);
}

namespace {

// A custom leg without a length of its own copies mechanism.leg_length
// when read: its length is that parameter, listed once, under that name.
bool copies_leg_length(const MechanismParams& m, const std::string& parameter, const Real& x) {
  return m.leg_length && parameter.rfind("mechanism.leg[", 0) == 0 &&
         parameter.size() > 7 && parameter.compare(parameter.size() - 7, 7, ".length") == 0 &&
         m.leg_length->literal == x.literal;
}

}  // namespace

std::vector<std::pair<std::string, Real>> toleranced_parameters(const Scenario& scenario) {
  std::vector<std::pair<std::string, Real>> out;
  for (const Parameter& p : parameters(scenario)) {
    if (!p.machine || !p.value.has_tolerance()) continue;
    if (copies_leg_length(scenario.mechanism, p.name, p.value)) continue;
    out.emplace_back(p.name, p.value);
  }
  return out;
}

namespace {

// The scenario with each toleranced parameter replaced by the exact
// literal `pick(key, x)` and the model rebuilt: the nominal machine, or
// one corner of the tolerances' box.
Scenario with_parameters(const Scenario& scenario,
                         const std::function<std::string(const std::string&, const Real&)>& pick) {
  Scenario out = scenario;
  const Reader r(scenario.file);
  const MechanismParams& given = scenario.mechanism;
  for_each_parameter(out, [&](const Parameter& p, Real& x) {
    if (!p.machine || !x.has_tolerance()) return;
    // A leg that copies mechanism.leg_length takes that parameter's end.
    const std::string key = copies_leg_length(given, p.name, x) ? "mechanism.leg_length" : p.name;
    x = enclose_literal(r, pick(key, x), key);
  });
  build_model(r, out, "mechanism");
  return out;
}

}  // namespace

Scenario nominal_scenario(const Scenario& scenario) {
  if (toleranced_parameters(scenario).empty()) return scenario;
  return with_parameters(scenario, [](const std::string&, const Real& x) { return x.nominal; });
}

Scenario corner_scenario(const Scenario& scenario, unsigned long corner) {
  const auto params = toleranced_parameters(scenario);
  return with_parameters(scenario, [&](const std::string& key, const Real& x) {
    const auto parts = split_tolerance(x.literal);
    for (std::size_t k = 0; k < params.size(); ++k) {
      if (params[k].first == key) return ((corner >> k) & 1UL) != 0 ? parts->upper : parts->lower;
    }
    return x.nominal;  // not reached: every toleranced parameter is listed
  });
}

std::vector<Scenario> compare_machines(const Scenario& scenario) {
  if (!scenario.compare) return {};
  const Prepared p = prepare(scenario.source, scenario.file, scenario.overrides);
  return machines_of(p.reader, p.root, *scenario.compare, scenario, scenario.overrides.size());
}

std::vector<std::vector<Scenario>> compare_sweep_points(const Scenario& scenario) {
  std::vector<std::vector<Scenario>> points;
  if (!scenario.compare || !scenario.sweep) return points;
  const Prepared p = prepare(scenario.source, scenario.file, scenario.overrides);
  const std::string prefix = "compare.machines[";
  for (std::size_t n = 0; n < scenario.sweep->point_count(); ++n) {
    const SweepPoint point = sweep_point(*scenario.sweep, n);
    Reader r = p.reader;
    toml::table root = p.root;
    CompareParams compare = *scenario.compare;
    std::size_t index = scenario.overrides.size();
    for (const SweepPoint::Setting& setting : point.settings) {
      const std::string value = "\"" + setting.value.literal + "\"";
      if (setting.parameter.rfind(prefix, 0) == 0) {
        // compare.machines[I].mechanism.KEY (read_sweep checked the form):
        // one more set of machine I, after its own.
        const std::size_t close = setting.parameter.find(']');
        const std::size_t i = std::stoul(setting.parameter.substr(prefix.size(), close - prefix.size()));
        compare.machines[i].sets.push_back({setting.parameter.substr(close + 2), value, setting.origin});
      } else {
        apply_override(r, root, {setting.parameter, value, setting.origin}, index++);
      }
    }
    points.push_back(machines_of(r, root, compare, scenario, index));
  }
  return points;
}

std::shared_ptr<const Mechanism> model_with(const Scenario& scenario, const std::string& parameter,
                                            const Interval& value) {
  return scenario_with(scenario, parameter, value).model;
}

Scenario scenario_with(const Scenario& scenario, const std::string& parameter, const Interval& value) {
  Scenario out = scenario;
  const std::optional<Parameter> p = find_parameter(scenario, parameter);
  Real* slot = parameter_slot(out, parameter);
  if (!p || !p->machine || slot == nullptr) {
    const std::string why = why_not_a_parameter(scenario, parameter);
    throw ScenarioError(scenario.file, parameter,
                        why.empty() ? "not a parameter of the machine that can be varied" : why);
  }
  slot->value = value;
  build_model(Reader(scenario.file), out, parameter);
  return out;
}

Criteria solver_criteria(const Scenario& scenario) {
  Criteria c{scenario.criteria.psi_min.value, scenario.criteria.psi_max.value};
  if (scenario.limits && scenario.limits->joint_bounds) {
    std::array<Interval, 3> lo, hi;
    for (std::size_t i = 0; i < 3; ++i) {
      lo[i] = (*scenario.limits->joint_bounds)[i][0];
      hi[i] = (*scenario.limits->joint_bounds)[i][1];
    }
    c.joint_lo = lo;
    c.joint_hi = hi;
  }
  if (scenario.limits) c.passive_cos_min = scenario.limits->passive_cos;
  if (scenario.criteria.kappa) c.kappa_max = scenario.criteria.kappa->value;
  return c;
}

std::size_t max_memory_of(const Scenario& scenario) {
  if (scenario.task.max_memory) return *scenario.task.max_memory;
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return std::size_t{4} << 30;
  return static_cast<std::size_t>(pages) / 2 * static_cast<std::size_t>(page);
}

Box task_region(const Scenario& scenario) {
  if (scenario.task.region.empty()) {
    Box bounds = scenario.model->workspace_bounds();
    // The Delta's working mode is the elbow-out one below the base plane;
    // above it the same formulas describe the other mode.
    if (scenario.machine.below_base) bounds[2] = Interval(bounds[2].inf(), 0.0);
    return bounds;
  }
  Box box{Interval(0.0), Interval(0.0), Interval(0.0)};
  for (std::size_t k = 0; k < scenario.task.region.size(); ++k) {
    const auto& row = scenario.task.region[k];
    box[k] = Interval(row[0].value.inf(), row[1].value.sup());
  }
  return box;
}

Box task_cube(const Scenario& scenario) {
  const std::string file = scenario.file;
  if (scenario.task.center.empty()) {
    throw ScenarioError(file, "task.center",
                        "missing; verify needs the cube's centre: give --center X,Y,Z (X,Y for a planar machine), "
                        "or task.center in the scenario");
  }
  if (!scenario.task.edge) {
    throw ScenarioError(file, "task.edge",
                        "missing; verify needs the cube's edge length: give --edge E, or task.edge in the scenario");
  }
  // cube_box() takes a double centre; a decimal centre such as 0.086 is not
  // one, so the box is built from the enclosures to contain the real cube.
  const Interval h = scenario.task.edge->value * Interval(0.5);
  Box box{Interval(0.0), Interval(0.0), Interval(0.0)};
  for (std::size_t k = 0; k < scenario.task.center.size(); ++k) {
    const Interval& c = scenario.task.center[k].value;
    box[k] = Interval((c - h).inf(), (c + h).sup());
  }
  return box;
}

std::size_t SweepParams::point_count() const {
  if (axes.empty()) return values.size();
  std::size_t n = 1;
  for (const SweepAxis& a : axes) n *= a.values.size();
  return n;
}

std::vector<Scenario> sweep_points(const Scenario& scenario) {
  std::vector<Scenario> points;
  if (!scenario.sweep || scenario.compare) return points;  // a comparison's: compare_sweep_points()
  Prepared p = prepare(scenario.source, scenario.file, scenario.overrides);
  p.root.erase("sweep");
  p.reference_root.erase("sweep");
  for (std::size_t i = 0; i < scenario.sweep->point_count(); ++i) {
    const SweepPoint point = sweep_point(*scenario.sweep, i);
    points.push_back(
        read_scenario(p.reader, p.root, p.reference_root, scenario.source, scenario.file, scenario.overrides, &point));
  }
  return points;
}

}  // namespace dexcube::scenarios
