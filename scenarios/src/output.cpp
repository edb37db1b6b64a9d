#include "dexcube/scenarios/output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

#ifndef DEXCUBE_VERSION
#define DEXCUBE_VERSION "unknown"
#endif

namespace dexcube::scenarios {

const char* version() { return DEXCUBE_VERSION; }

nlohmann::json to_json(const Interval& x) { return nlohmann::json::array({x.inf(), x.sup()}); }

double nearest_double(const Real& x) {
  // A toleranced parameter is reported by its nominal value.
  const std::string& literal = x.nominal.empty() ? x.literal : x.nominal;
  if (literal.find('/') == std::string::npos) {
    std::string_view text = literal;
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    double d = 0.0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), d);
    if (r.ec == std::errc() && r.ptr == text.data() + text.size() && contains(x.value, d)) return d;
  }
  return mid(x.value);
}

std::string fixed(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  std::string out = buf;
  if (out.front() == '-' && out.find_first_not_of("-0.") == std::string::npos) out.erase(0, 1);
  return out;
}

std::string length_unit(const Scenario& s) {
  const std::string& u = s.mechanism.units;
  return u.empty() || u == "normalized" ? std::string() : " " + u;
}

std::string machine_text(const Scenario& s) {
  std::string out = s.model->name() + " (" + std::to_string(s.dimension) + "D";
  if (!s.mechanism.units.empty()) out += ", units: " + s.mechanism.units;
  return out + ")";
}

namespace {

using nlohmann::json;

json literals(const std::vector<Real>& xs) {
  json out = json::array();
  for (const Real& x : xs) out.push_back(x.literal);
  return out;
}

json literals(const Vec3<Real>& xs) { return json::array({xs[0].literal, xs[1].literal, xs[2].literal}); }

json mechanism_literals(const MechanismParams& m) {
  json out = {{"preset", m.preset}};
  if (m.leg_length) out["leg_length"] = m.leg_length->literal;
  if (m.base_radius) out["base_radius"] = m.base_radius->literal;
  if (m.platform_radius) out["platform_radius"] = m.platform_radius->literal;
  if (m.arm_length) out["arm_length"] = m.arm_length->literal;
  if (m.forearm_length) out["forearm_length"] = m.forearm_length->literal;
  if (m.rail_radius) out["rail_radius"] = m.rail_radius->literal;
  if (m.effector_offset) out["effector_offset"] = m.effector_offset->literal;
  if (m.rod_length) out["rod_length"] = m.rod_length->literal;
  if (!m.name.empty()) out["name"] = m.name;
  if (!m.units.empty()) out["units"] = m.units;
  if (!m.legs.empty()) {
    json legs = json::array();
    for (const LegParams& leg : m.legs) {
      legs.push_back({{"direction", literals(leg.direction)},
                      {"offset", literals(leg.offset)},
                      {"length", leg.length.literal},
                      {"branch", leg.branch}});
    }
    out["leg"] = legs;
  }
  return out;
}

json criteria_json(const CriteriaParams& c) {
  return {{"psi", json::array({c.psi_min.literal, c.psi_max.literal})}};
}

json task_json(const TaskParams& t) {
  json out = {{"kind", to_string(t.kind)}, {"threads", t.threads}, {"time_limit", t.time_limit}};
  if (t.accuracy) out["accuracy"] = t.accuracy->literal;
  if (!t.region.empty()) {
    json rows = json::array();
    for (const auto& row : t.region) rows.push_back({row[0].literal, row[1].literal});
    out["region"] = rows;
  }
  if (t.max_boxes) out["max_boxes"] = *t.max_boxes;
  if (!t.center.empty()) out["center"] = literals(t.center);
  if (t.edge) out["edge"] = t.edge->literal;
  return out;
}

json sweep_json(const SweepParams& s) {
  json out = {{"parameter", s.parameter},
              {s.offsets ? "offsets" : "values", literals(s.given)},
              {"points", literals(s.values)}};
  if (!s.paper.empty()) out["paper"] = literals(s.paper);
  if (!s.paper_centers.empty()) {
    json centers = json::array();
    for (const auto& c : s.paper_centers) centers.push_back(literals(c));
    out["paper_centers"] = centers;
  }
  return out;
}

json reference_json(const Reference& r) {
  json out = json::object();
  if (r.edge) out["edge"] = r.edge->literal;
  if (!r.center.empty()) out["center"] = literals(r.center);
  return out;
}

// The temporary files a signal must remove, one slot per live OutputFile
// (the JSON result and the --svg/--vtk/--obj figures); fixed buffers
// because the handler may only make async-signal-safe calls.
constexpr int kTempSlots = 8;
char g_temp_path[kTempSlots][4096] = {};

// Lock-free, so the handler may set it (async-signal-safe).
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);
volatile std::sig_atomic_t g_catching = 0;       // catch_interrupts() was called
volatile std::sig_atomic_t g_clear_progress = 0;  // stderr shows a progress line

extern "C" void on_signal(int sig) {
  if (g_catching != 0 && !g_interrupted.load()) {
    g_interrupted.store(true);
    return;
  }
  for (auto& path : g_temp_path) {
    if (path[0] != '\0') ::unlink(path);
  }
  if (g_clear_progress != 0) {
    const char clear[] = "\r\033[K";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, clear, sizeof clear - 1);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void install_handlers() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, on_signal);
}

[[noreturn]] void io_error(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

void catch_interrupts(bool progress_line) {
  g_clear_progress = progress_line ? 1 : 0;
  g_catching = 1;
  install_handlers();
}

const std::atomic<bool>& interrupt_flag() { return g_interrupted; }

json scenario_json(const Scenario& s) {
  json overrides = json::array();
  for (const Override& o : s.overrides) overrides.push_back(o.key + "=" + o.value);
  json out = {{"file", s.file},
              {"overrides", overrides},
              {"mechanism", mechanism_literals(s.mechanism)},
              {"criteria", criteria_json(s.criteria)},
              {"task", task_json(s.task)}};
  if (!s.description.empty()) out["description"] = s.description;
  if (s.sweep) out["sweep"] = sweep_json(*s.sweep);
  if (s.reference) out["reference"] = reference_json(*s.reference);
  if (s.limits) {
    json rho = json::array();
    for (const auto& row : s.limits->rho) rho.push_back(json::array({row[0].literal, row[1].literal}));
    out["limits"] = {{"rho", rho}};
  }
  return out;
}

json result_header(const Scenario& s, std::string_view task) {
  json mechanism = mechanism_literals(s.mechanism);
  mechanism["name"] = s.model->name();
  mechanism["dimension"] = s.dimension;
  json criteria = criteria_json(s.criteria);
  criteria["psi_enclosure"] = {to_json(s.criteria.psi_min.value), to_json(s.criteria.psi_max.value)};
  if (s.limits) {
    json rho = json::array();
    for (const auto& row : s.limits->rho) rho.push_back(json::array({row[0].literal, row[1].literal}));
    criteria["rho_limits"] = rho;
  }
  return {{"task", std::string(task)},
          {"dexcube_version", version()},
          {"mechanism", mechanism},
          {"criteria", criteria},
          {"scenario", scenario_json(s)}};
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw std::runtime_error("--json: empty file name");
  if (to_stdout()) return;
  temp_ = path_ + ".tmp.XXXXXX";
  if (temp_.size() >= sizeof g_temp_path[0]) throw std::runtime_error(path_ + ": path too long");
  for (int i = 0; i < kTempSlots && slot_ < 0; ++i) {
    if (g_temp_path[i][0] == '\0') slot_ = i;
  }
  if (slot_ < 0) throw std::runtime_error(path_ + ": too many output files");
  fd_ = ::mkstemp(temp_.data());
  if (fd_ < 0) io_error(path_, "cannot create the result file");
  std::strcpy(g_temp_path[slot_], temp_.c_str());
  install_handlers();
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!temp_.empty()) {
    ::unlink(temp_.c_str());
    g_temp_path[slot_][0] = '\0';
  }
}

void OutputFile::commit(const nlohmann::json& result) { commit_text(result.dump(2) + "\n"); }

void OutputFile::commit_text(std::string_view text) {
  if (to_stdout()) {
    std::cout << text << std::flush;
    if (!std::cout) throw std::runtime_error("--json -: cannot write to standard output");
    return;
  }
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) io_error(temp_, "cannot write");
    done += static_cast<std::size_t>(n);
  }
  // mkstemp makes the file 0600; a result is an ordinary file.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd_, 0666 & ~mask);
  if (::fsync(fd_) != 0) io_error(temp_, "cannot write");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) io_error(temp_, "cannot write");
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) io_error(path_, "cannot rename the result into place");
  temp_.clear();
  g_temp_path[slot_][0] = '\0';
}

}  // namespace dexcube::scenarios
