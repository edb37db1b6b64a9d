// [reference], and the differences between the problem run and the one
// the reference was given for (loader.hpp).
#include <toml++/toml.h>

#include <map>
#include <stdexcept>

#include "literal.hpp"
#include "loader.hpp"

namespace dexcube::scenarios::detail {

std::optional<Reference> read_reference(const Reader& r, const toml::table& root) {
  const toml::table* t = optional_table(r, root, "", "reference");
  if (t == nullptr) return std::nullopt;
  check_keys(r, *t, "reference", "reference");
  Reference ref;
  if (const toml::node* v = t->get("edge")) {
    ref.edge = read_length(r, *v, "reference.edge");
    require_positive(r, *ref.edge, "reference.edge");
  }
  if (const toml::node* v = t->get("center")) ref.center = read_lengths_at_most(r, *v, "reference.center", kMaxCoordinates, "coordinates");
  return ref;
}

// ---- the problem a reference belongs to --------------------------------------

namespace {

// A value as text that compares equal exactly when the values are equal:
// numbers (and strings holding literals) as their exact reduced literal,
// so 2.0, 2 and "2" agree and 0.1 and 0.10000000000000001 do not.
std::string canonical(const Reader& r, const toml::node& n) {
  std::string literal;
  if (const auto* i = n.as_integer()) {
    literal = std::to_string(i->get());
  } else if (const auto* f = n.as_floating_point()) {
    literal = r.float_literal(*f);
  } else if (const auto* str = n.as_string()) {
    literal = std::string(trim(str->get()));
    try {
      if (const auto parts = split_tolerance(literal)) {
        return add_literals(parts->value, "0") + " \u00b1 " + add_literals(parts->tolerance, "0");
      }
      return add_literals(literal, "0");
    } catch (const std::invalid_argument&) {
      return "\"" + str->get() + "\"";
    }
  } else if (const auto* b = n.as_boolean()) {
    return b->get() ? "true" : "false";
  } else if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + canonical(r, (*a)[i]);
    return out + "]";
  } else if (const auto* t = n.as_table()) {
    std::string out = "{";
    for (const auto& [k, v] : *t) out += (out.size() > 1 ? ", " : "") + std::string(k.str()) + " = " + canonical(r, v);
    return out + "}";
  } else {
    return type_name(n);
  }
  try {
    return add_literals(literal, "0");
  } catch (const std::invalid_argument&) {
    return literal;
  }
}

void flatten(const Reader& r, const toml::node& n, const std::string& key,
             std::map<std::string, std::string>& out) {
  if (const auto* t = n.as_table()) {
    for (const auto& [k, v] : *t) {
      // Echoed, never interpreted: the same machine under another label.
      if (key == "mechanism" && (k.str() == "units" || k.str() == "name")) continue;
      flatten(r, v, join(key, k.str()), out);
    }
    return;
  }
  const auto* a = n.as_array();
  if (a != nullptr && !a->empty() && a->is_array_of_tables()) {
    for (std::size_t i = 0; i < a->size(); ++i) flatten(r, (*a)[i], indexed(key, i), out);
    return;
  }
  out[key] = canonical(r, n);
}

// Every value that defines the problem: the machine, the criterion and
// the search region.
std::map<std::string, std::string> problem_values(const Reader& r, const toml::table& root) {
  std::map<std::string, std::string> out;
  if (const toml::node* m = root.get("mechanism")) flatten(r, *m, "mechanism", out);
  if (const toml::node* c = root.get("criteria")) flatten(r, *c, "criteria", out);
  if (const toml::node* l = root.get("limits")) flatten(r, *l, "limits", out);
  if (const toml::table* t = root.get_as<toml::table>("task")) {
    if (const toml::node* region = t->get("region")) flatten(r, *region, "task.region", out);
  }
  return out;
}

}  // namespace

std::vector<std::string> problem_differences(const Reader& r, const toml::table& run,
                                             const toml::table& reference) {
  const auto a = problem_values(r, run);
  const auto b = problem_values(r, reference);
  std::map<std::string, std::pair<std::string, std::string>> all;
  for (const auto& [k, v] : a) all[k].first = v;
  for (const auto& [k, v] : b) all[k].second = v;
  std::vector<std::string> out;
  for (const auto& [k, v] : all) {
    if (v.first == v.second) continue;
    out.push_back(k + " differs: " + (v.first.empty() ? "unset" : shown(v.first)) + " vs " +
                  (v.second.empty() ? "unset" : shown(v.second)));
  }
  return out;
}

}  // namespace dexcube::scenarios::detail
