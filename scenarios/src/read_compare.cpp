// [compare] and the scenario each compared machine is read as
// (loader.hpp). A machine is a [mechanism] table, written inline in
// [[compare.machines]] or taken from another scenario file with `set`
// overrides; either way it becomes the comparing scenario with that
// [mechanism], read by the same loader as any scenario.
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "loader.hpp"

namespace dexcube::scenarios::detail {

namespace {

const std::vector<std::string> kNormalise = {"leg_length", "overall_size", "none"};

// The tables a machine's set may not reach into.
const std::vector<std::string> kTables = {"description", "criteria", "limits", "task", "sweep",
                                          "optimize", "compare", "reference"};

// At most this many machines: each is solved and paved, and the figure
// puts their panels side by side.
constexpr std::size_t kMaxMachines = 8;

bool is_compare(const toml::table& root) {
  const toml::table* task = root.get_as<toml::table>("task");
  const toml::node* kind = task == nullptr ? nullptr : task->get("kind");
  return kind != nullptr && kind->value<std::string>() == std::optional<std::string>("compare");
}

// A set value as TOML text for an Override: a float keeps the token the
// user wrote (Reader::float_literal), anything else as toml++ writes it.
std::string toml_text(const Reader& r, const toml::node& n) {
  if (const auto* f = n.as_floating_point()) return r.float_literal(*f);
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + toml_text(r, *a->get(i));
    return out + "]";
  }
  std::ostringstream o;
  n.visit([&](const auto& v) { o << v; });
  return o.str();
}

// set = {leg_length = 2} or {mechanism.leg_length = 2}: dotted keys are
// nested tables in TOML, so the keys are joined back; "mechanism." is
// implied when absent.
void flatten_sets(const Reader& r, const toml::table& t, const std::string& prefix, const std::string& origin,
                  std::vector<Override>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table()) {
      flatten_sets(r, *sub, key, origin, out);
      continue;
    }
    const std::string first = key.substr(0, key.find_first_of(".["));
    const std::string full = first == "mechanism" ? key : "mechanism." + key;
    if (first != "mechanism" && std::find(kTables.begin(), kTables.end(), first) != kTables.end()) {
      r.fail(origin + "." + key, "a machine's set changes its [mechanism] only (mechanism.KEY or KEY); the "
                                 "criteria, limits and task are the comparing scenario's");
    }
    out.push_back({full, toml_text(r, v), origin + "." + key});
  }
}

std::string relative_to(const std::string& file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  return dir.empty() ? path : (dir / p).string();
}

}  // namespace

std::optional<CompareParams> read_compare(const Reader& r, const toml::table& root) {
  const toml::node* table = root.get("compare");
  if (!is_compare(root)) {
    if (table != nullptr) {
      r.fail("compare", "only task.kind = \"compare\" reads [compare]; set task.kind = \"compare\" or remove it");
    }
    return std::nullopt;
  }
  if (root.get("mechanism") != nullptr) {
    r.fail("mechanism", "a comparison takes its machines from [[compare.machines]] (each a [mechanism] table, "
                        "or scenario = \"FILE\"); move this table there");
  }
  if (root.get("reference") != nullptr) {
    r.fail("reference", "a comparison reads no [reference]; give each machine's paper value in its own scenario");
  }
  if (table == nullptr) r.fail("compare", "missing; task.kind = \"compare\" needs [[compare.machines]]");
  const toml::table& t = as_table(r, *table, "compare");
  check_keys(r, t, "compare", "compare");
  CompareParams c;
  if (const toml::node* v = t.get("normalise")) c.normalise = choose(r, *v, "compare.normalise", kNormalise);
  const toml::node* accuracy = t.get("pave_accuracy");
  if (accuracy == nullptr) {
    r.fail("compare.pave_accuracy", "missing; the paving behind each machine's volume bracket needs an accuracy > 0 "
                                    "(boundary boxes no wider than it; 0.02 paves the paper's comparison in about a "
                                    "second)");
  }
  c.pave_accuracy = read_real(r, *accuracy, "compare.pave_accuracy");
  require_positive(r, c.pave_accuracy, "compare.pave_accuracy");
  const toml::node* machines = t.get("machines");
  if (machines == nullptr) r.fail("compare.machines", "missing; list the machines as [[compare.machines]] tables");
  const toml::array& list = read_array(r, *machines, "compare.machines", "an array of machine tables");
  if (list.size() < 2 || list.size() > kMaxMachines) {
    r.fail("compare.machines", "expected 2 to " + std::to_string(kMaxMachines) + " machines, got " +
                                   std::to_string(list.size()));
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    CompareMachine m;
    m.key = indexed("compare.machines", i);
    const toml::table& entry = as_table(r, *list.get(i), m.key);
    check_keys(r, entry, "compare.machines", m.key);
    if (const toml::node* v = entry.get("scenario")) {
      m.scenario = read_string(r, *v, join(m.key, "scenario"));
      if (m.scenario.empty()) r.fail(join(m.key, "scenario"), "expected a scenario file name, got an empty string");
      m.path = relative_to(r.file(), m.scenario);
      for (const auto& [k, node] : entry) {
        const std::string key(k.str());
        if (key != "scenario" && key != "set" && key != "name") {
          r.fail(join(m.key, key), "a machine given by scenario = \"" + m.scenario +
                                       "\" takes only `name` and `set` besides; write mechanism keys as set = {" +
                                       key + " = ...}");
        }
      }
      if (const toml::node* s = entry.get("set")) {
        flatten_sets(r, as_table(r, *s, join(m.key, "set")), "", join(m.key, "set"), m.sets);
      }
    } else if (entry.get("set") != nullptr) {
      r.fail(join(m.key, "set"), "only a machine given by scenario = \"FILE\" takes set; write the key in the "
                                 "machine's table");
    }
    c.machines.push_back(std::move(m));
  }
  return c;
}

toml::table machine_root(Reader& r, const toml::table& root, const CompareParams& compare, std::size_t i,
                         std::size_t first_override) {
  const CompareMachine& m = compare.machines[i];
  toml::table out = root;
  out.erase("compare");
  out.erase("reference");
  // A comparison's [sweep] is the comparison's: a point reaches a machine
  // through its sets (compare_sweep_points).
  out.erase("sweep");
  const toml::table& entry = *root.get_as<toml::table>("compare")->get_as<toml::array>("machines")->get(i)->as_table();
  if (m.scenario.empty()) {
    r.add_origin("mechanism", m.key);
    // An inline machine takes no `set` of its own; a sweep point's are
    // applied to its table as to a file's [mechanism].
    toml::table wrapper;
    wrapper.insert_or_assign("mechanism", toml::table(entry));
    for (std::size_t k = 0; k < m.sets.size(); ++k) apply_override(r, wrapper, m.sets[k], first_override + k);
    out.insert_or_assign("mechanism", *wrapper.get_as<toml::table>("mechanism"));
    return out;
  }
  const std::string origin = join(m.key, "scenario");
  std::string text;
  try {
    text = read_scenario_text(m.path);
  } catch (const ScenarioError& e) {
    r.fail(origin, e.what());
  }
  // Its own buffer name: the floats' literals are read back from this text.
  const std::string source = "\x1f " + m.key;
  r.add_buffer(source, text);
  toml::table file;
  try {
    file = toml::parse(std::string_view(text), std::string_view(source));
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    r.fail(origin, m.path + ": line " + std::to_string(at.line) + ", column " + std::to_string(at.column) +
                       ": invalid TOML: " + one_line(e.description()));
  }
  if (is_compare(file)) {
    r.fail(origin, m.path + " is a comparison itself; name a scenario of one machine");
  }
  // The file as a scenario of its own, with the overrides: an error in it
  // names that file and key.
  try {
    (void)parse_scenario(text, m.path, m.sets);
  } catch (const ScenarioError& e) {
    r.fail(origin, e.what());
  }
  for (std::size_t k = 0; k < m.sets.size(); ++k) apply_override(r, file, m.sets[k], first_override + k);
  toml::table mechanism = *file.get_as<toml::table>("mechanism");
  if (const toml::node* name = entry.get("name")) {
    mechanism.insert_or_assign("name", read_string(r, *name, join(m.key, "name")));
  }
  r.add_origin("mechanism", m.key + " (" + m.path + ")");
  out.insert_or_assign("mechanism", std::move(mechanism));
  return out;
}

}  // namespace dexcube::scenarios::detail
