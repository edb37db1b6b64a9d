// The Reader, the schema of keys per table and the typed reads of TOML
// nodes that every section of a scenario uses (reader.hpp).
#include "reader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>

#include "dexcube/scenarios/parameters.hpp"
#include "spelling.hpp"

namespace dexcube::scenarios::detail {

// Keys per table, in the order docs/scenarios.md lists them.
const std::vector<std::pair<std::string, std::vector<std::string>>>& schema() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> tables = {
      {"", {"description", "mechanism", "criteria", "limits", "task", "sweep", "optimize", "compare", "reference"}},
      {"limits", {"rho", "theta", "passive", "angle_units"}},
      {"mechanism", [] {
         // the scalars from the table of machine keys (parameters.cpp)
         std::vector<std::string> keys = {"preset", "name"};
         for (const MachineKey& k : machine_keys()) keys.emplace_back(k.key);
         keys.emplace_back("units");
         keys.emplace_back("leg");
         keys.emplace_back("azimuths");
         keys.emplace_back("angle_units");
         return keys;
       }()},
      {"mechanism.leg", {"direction", "azimuth", "elevation", "angle_units", "offset", "length", "branch"}},
      {"criteria", {"psi", "kappa"}},
      {"task", {"kind", "accuracy", "region", "threads", "time_limit", "max_boxes", "max_memory", "center", "edge", "peel",
                "refresh_final", "forecast"}},
      {"sweep", {"parameter", "values", "offsets", "axes", "paper", "paper_centers"}},
      {"sweep.axes", {"parameter", "values", "offsets"}},
      {"sweep.range", {"from", "to", "steps"}},
      {"optimize", {"parameter", "values", "offsets", "min_width", "max_pieces"}},
      {"reference", {"edge", "center"}},
      {"compare", {"machines", "normalise", "pave_accuracy"}},
      // a machine: a [mechanism] table inline, or a scenario file's with overrides
      {"compare.machines", [] {
         std::vector<std::string> keys = {"scenario", "set", "preset", "name"};
         for (const MachineKey& k : machine_keys()) keys.emplace_back(k.key);
         keys.emplace_back("units");
         keys.emplace_back("leg");
         return keys;
       }()},
  };
  return tables;
}

namespace {

const std::vector<std::string>& table_keys(const std::string& table) {
  for (const auto& [name, keys] : schema()) {
    if (name == table) return keys;
  }
  static const std::vector<std::string> none;
  return none;
}

}  // namespace

std::string join(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

std::string indexed(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string one_line(std::string_view text) {
  std::string out;
  for (char c : trim(text)) {
    if (c == '\n') {
      out += "; ";
    } else if (c != '\r') {
      out += c;
    }
  }
  return out;
}

// The shortest decimal that reads back as x: equal to the literal written
// in the file whenever that literal had at most 15 significant digits.
std::string shortest_decimal(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

namespace {

// The piece of a line between two 1-based columns, which toml++ counts in
// code points, not bytes.
std::string_view columns(std::string_view line, std::size_t begin, std::size_t end) {
  std::size_t column = 1, i = 0, from = std::string_view::npos;
  while (i <= line.size()) {
    if (column == begin) from = i;
    if (column == end) break;
    if (i == line.size()) return {};
    ++i;
    while (i < line.size() && (static_cast<unsigned char>(line[i]) & 0xC0) == 0x80) ++i;
    ++column;
  }
  if (from == std::string_view::npos || column != end) return {};
  return line.substr(from, i - from);
}

}  // namespace

// ---- Reader ----------------------------------------------------------------

std::string Reader::label(const std::string& key) const {
  for (auto it = origins_.rbegin(); it != origins_.rend(); ++it) {
    const std::string& k = it->first;
    if (key == k) return it->second;
    if (key.size() > k.size() && key.compare(0, k.size(), k) == 0 &&
        (key[k.size()] == '.' || key[k.size()] == '[')) {
      return it->second + " (" + key + ")";
    }
  }
  return key;
}

void Reader::fail(const std::string& key, const std::string& message) const {
  throw ScenarioError(file_, label(key), message);
}

std::string Reader::float_literal(const toml::value<double>& node) const {
  const double x = node.get();
  const toml::source_region& src = node.source();
  if (src.path && src.begin.line == src.end.line) {
    const auto buffer = buffers_.find(*src.path);
    if (buffer != buffers_.end()) {
      bool ascii = false;
      const std::string_view text = line_of(*buffer->second, src.begin.line, ascii);
      // On an ASCII line a column is a byte: no walk along the line.
      const std::string_view piece =
          ascii && src.begin.column >= 1 && src.end.column >= src.begin.column && src.end.column - 1 <= text.size()
              ? text.substr(src.begin.column - 1, src.end.column - src.begin.column)
              : columns(text, src.begin.column, src.end.column);
      std::string token;
      for (char c : piece) {
        if (c != '_') token += c;
      }
      if (!token.empty() && token.front() == '+') token.erase(0, 1);
      double check = 0.0;
      const auto r = std::from_chars(token.data(), token.data() + token.size(), check);
      if (!token.empty() && r.ec == std::errc() && r.ptr == token.data() + token.size() &&
          check == x) {
        return token;
      }
    }
  }
  return shortest_decimal(x);
}

std::string_view Reader::line_of(const std::string& text, toml::source_index line, bool& ascii) const {
  Lines& lines = lines_[&text];
  if (lines.starts.empty()) {
    lines.starts.push_back(0);
    lines.ascii.push_back(1);
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') {
        lines.starts.push_back(i + 1);
        lines.ascii.push_back(1);
      } else if ((static_cast<unsigned char>(text[i]) & 0x80) != 0) {
        lines.ascii.back() = 0;
      }
    }
  }
  if (line == 0 || line > lines.starts.size()) return {};
  ascii = lines.ascii[line - 1] != 0;
  const std::size_t begin = lines.starts[line - 1];
  const std::size_t end = line < lines.starts.size() ? lines.starts[line] - 1 : text.size();
  return std::string_view(text).substr(begin, end - begin);
}

// ---- typed reads -------------------------------------------------------------

void check_keys(const Reader& r, const toml::table& table, const std::string& schema_name,
                const std::string& prefix) {
  const auto& known = table_keys(schema_name);
  for (const auto& [k, node] : table) {
    const std::string key(k.str());
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    const std::string near = closest(key, known);
    std::string hint = near.empty() ? "" : "; did you mean '" + join(prefix, near) + "'?";
    if (hint.empty()) {
      for (const auto& [other, keys] : schema()) {
        if (other != schema_name && std::find(keys.begin(), keys.end(), key) != keys.end()) {
          // A range is an inline table, not a [table] of its own.
          hint = "; '" + key + "' belongs in " +
                 (other.empty()              ? std::string("the top level")
                  : other == "sweep.range" ? std::string("a range, values = {from = A, to = B, steps = N}")
                                           : "[" + other + "]");
          break;
        }
      }
    }
    if (hint.empty()) {
      hint = "; known keys here:";
      for (const auto& candidate : known) hint += " " + candidate;
    }
    r.fail(join(prefix, key), "unknown key" + hint);
  }
}

const toml::table& as_table(const Reader& r, const toml::node& n, const std::string& key) {
  if (const auto* t = n.as_table()) return *t;
  r.fail(key, std::string("expected a table, got ") + type_name(n));
}

const toml::table* optional_table(const Reader& r, const toml::table& parent,
                                  const std::string& prefix, std::string_view name) {
  const toml::node* n = parent.get(name);
  return n ? &as_table(r, *n, join(prefix, name)) : nullptr;
}

const toml::table& required_table(const Reader& r, const toml::table& parent,
                                  const std::string& prefix, std::string_view name) {
  if (const auto* t = optional_table(r, parent, prefix, name)) return *t;
  r.fail(join(prefix, name), "missing; every scenario needs a [" + join(prefix, name) + "] table");
}

std::string read_string(const Reader& r, const toml::node& n, const std::string& key) {
  if (const auto* s = n.as_string()) return s->get();
  r.fail(key, std::string("expected a string, got ") + type_name(n));
}

std::int64_t read_integer(const Reader& r, const toml::node& n, const std::string& key) {
  if (const auto* i = n.as_integer()) return i->get();
  if (const auto* f = n.as_floating_point()) {
    const double x = f->get();
    if (std::isfinite(x) && x == std::trunc(x) && std::fabs(x) < 9.0e15) {
      return static_cast<std::int64_t>(x);
    }
  }
  r.fail(key, std::string("expected an integer, got ") + type_name(n));
}

// A name printed in summaries and figures: one line of 1 to 40 printable
// characters.
std::string read_label(const Reader& r, const toml::node& n, const std::string& key) {
  const std::string s = read_string(r, n, key);
  constexpr std::size_t kMax = 40;
  const bool printable = std::all_of(s.begin(), s.end(), [](char c) {
    return static_cast<unsigned char>(c) >= 0x20 && c != 0x7f;
  });
  if (trim(s).empty() || s.size() > kMax || !printable || trim(s) != s) {
    r.fail(key, "expected 1 to " + std::to_string(kMax) +
                    " printable characters on one line, without leading or trailing spaces, got \"" +
                    shown(one_line(s)) + "\"");
  }
  return s;
}

bool read_bool(const Reader& r, const toml::node& n, const std::string& key) {
  if (const auto* b = n.as_boolean()) return b->get();
  r.fail(key, std::string("expected true or false, got ") + type_name(n));
}

const toml::array& read_array(const Reader& r, const toml::node& n, const std::string& key,
                              const std::string& what) {
  if (const auto* a = n.as_array()) return *a;
  r.fail(key, "expected " + what + ", got " + type_name(n));
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + ("\"" + names[i] + "\"");
  }
  return out;
}

std::string choose(const Reader& r, const toml::node& n, const std::string& key,
                   const std::vector<std::string>& names) {
  const std::string value = read_string(r, n, key);
  if (std::find(names.begin(), names.end(), value) != names.end()) return value;
  const std::string hint = closest(value, names);
  r.fail(key, "unknown value \"" + shown(value) + "\"; expected " + quoted_list(names) +
                  (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)"));
}

}  // namespace dexcube::scenarios::detail
