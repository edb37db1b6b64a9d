// --set overrides and sweep points written into the parsed file (loader.hpp).
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>
#include <system_error>

#include "dexcube/scenarios/format.hpp"
#include "dexcube/scenarios/parameters.hpp"
#include "loader.hpp"

namespace dexcube::scenarios::detail {

namespace {

// A word that is not TOML but clearly meant as a string: uranesx, 7/13.
// A word that starts with a letter may hold brackets: a parameter's key
// path, mechanism.leg[0].length (no TOML value starts with a letter but
// true, false, inf and nan, which parse).
bool bare_word(std::string_view v) {
  if (v.empty()) return false;
  const bool path = std::isalpha(static_cast<unsigned char>(v.front())) != 0;
  return std::all_of(v.begin(), v.end(), [path](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_+-./", c) != nullptr ||
           (path && (c == '[' || c == ']'));
  });
}

// A literal with a tolerance, typed without quotes: 7/13 ± 0.001,
// "7/13 +- 0.001" (the shell strips the quotes, the spaces stay).
bool tolerance_word(std::string_view v) {
  const bool sign = v.find("\u00b1") != std::string_view::npos || v.find("+-") != std::string_view::npos;
  if (!sign) return false;
  std::string rest;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v.substr(i, 2) == "\u00b1") {
      ++i;
    } else if (v[i] != ' ') {
      rest += v[i];
    }
  }
  return bare_word(rest);
}

// A length with its unit, typed without quotes: 800 mm, 800 ± 0.5 mm (the
// shell strips the quotes, the space before the unit stays).
bool unit_word(std::string_view v) {
  const auto space = v.find_last_of(' ');
  if (space == std::string_view::npos || space + 1 == v.size()) return false;
  const std::string_view unit = v.substr(space + 1);
  const bool letters = std::all_of(unit.begin(), unit.end(), [](char c) { return std::isalpha(static_cast<unsigned char>(c)); });
  std::string_view number = v.substr(0, space);
  while (!number.empty() && number.back() == ' ') number.remove_suffix(1);
  return letters && (bare_word(number) || tolerance_word(number));
}

struct Segment {
  std::string name;
  std::vector<std::size_t> indices;
};

std::vector<Segment> split_key(const Reader& r, const std::string& key) {
  std::vector<Segment> out;
  std::size_t i = 0;
  while (true) {
    Segment seg;
    while (i < key.size() && key[i] != '.' && key[i] != '[') seg.name += key[i++];
    if (seg.name.empty()) r.fail(key, "malformed key: expected NAME(.NAME)*, with [i] for elements");
    while (i < key.size() && key[i] == '[') {
      const auto close = key.find(']', i);
      std::size_t index = 0;
      const char* first = key.data() + i + 1;
      const char* last = close == std::string::npos ? first : key.data() + close;
      const auto res = std::from_chars(first, last, index);
      if (close == std::string::npos || first == last || res.ptr != last) {
        r.fail(key, "malformed key: expected an element index such as leg[0]");
      }
      if (res.ec != std::errc()) {
        r.fail(key, "malformed key: element index " + shown(std::string_view(first, last)) + " is too large");
      }
      seg.indices.push_back(index);
      i = close + 1;
    }
    out.push_back(std::move(seg));
    if (out.size() > kMaxNesting) {
      r.fail(key, "malformed key: more than " + std::to_string(kMaxNesting) + " segments; no scenario key has more than 4");
    }
    if (i == key.size()) break;
    if (key[i] != '.') r.fail(key, "malformed key: expected '.' after ']'");
    ++i;
  }
  return out;
}

// Moves `value` into `root` at `key`, creating tables on the way.
void place(const Reader& r, toml::table& root, const std::string& key, toml::node& value) {
  const std::vector<Segment> segments = split_key(r, key);
  toml::table* table = &root;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Segment& seg = segments[s];
    const bool last = s + 1 == segments.size();
    if (last && seg.indices.empty()) {
      value.visit([&](auto& v) { table->insert_or_assign(seg.name, std::move(v)); });
      return;
    }
    toml::node* node = table->get(seg.name);
    if (node == nullptr) {
      if (!seg.indices.empty()) r.fail(key, "no array '" + shown(seg.name) + "' to index");
      table->insert(seg.name, toml::table{});
      node = table->get(seg.name);
    }
    for (std::size_t k = 0; k < seg.indices.size(); ++k) {
      toml::array* array = node->as_array();
      const std::size_t index = seg.indices[k];
      // std::string("'"), not "'": GCC 12 at -O3 warns (-Wrestrict, a false
      // positive) on "'" + std::string in this unit.
      if (array == nullptr) r.fail(key, std::string("'") + shown(seg.name) + "' is not an array");
      if (index >= array->size()) {
        r.fail(key, std::string("'") + shown(seg.name) + "' has " + count_of(array->size(), "element") +
                        ", no element " + std::to_string(index));
      }
      if (last && k + 1 == seg.indices.size()) {
        value.visit([&](auto& v) { array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(index), std::move(v)); });
        return;
      }
      node = array->get(index);
    }
    table = node->as_table();
    if (table == nullptr) {
      r.fail(key, std::string("'") + shown(seg.name) + "' is " + type_name(*node) + ", not a table");
    }
  }
}

// limits.rho = [min, max] is one row for every actuator: before a --set of
// one actuator's bound (limits.rho[1][0]) it becomes three rows, the same
// limits, so that the bound set is that actuator's alone.
void expand_limit_rows(toml::table& root, const std::string& key) {
  for (const char* name : {"rho", "theta"}) {
    const std::string prefix = std::string("limits.") + name + "[";
    if (key.rfind(prefix, 0) != 0 || key.find("][") == std::string::npos) continue;
    toml::table* limits = root.get_as<toml::table>("limits");
    toml::array* rows = limits == nullptr ? nullptr : limits->get_as<toml::array>(name);
    if (rows == nullptr || rows->empty() || rows->get(0)->is_array()) continue;
    toml::array three;
    for (int i = 0; i < 3; ++i) three.push_back(*rows);
    limits->insert_or_assign(name, std::move(three));
  }
}

}  // namespace

void apply_override(Reader& r, toml::table& root, const Override& ov, std::size_t index) {
  const std::string origin = ov.origin.empty() ? "--set " + ov.key : ov.origin;
  r.add_origin(ov.key, origin);
  // An error about the array an alias writes into (criteria.psi for
  // criteria.psi_max) names the override too.
  if (const std::string key = parameter_key(ov.key); key != ov.key) r.add_origin(key.substr(0, key.find('[')), origin);
  const std::string source = "\x1f override " + std::to_string(index);
  std::string text = "v = " + ov.value;
  if (excess_nesting(text)) r.fail(ov.key, "the value is " + nesting_message());
  toml::table parsed;
  try {
    parsed = toml::parse(std::string_view(text), std::string_view(source));
  } catch (const toml::parse_error& e) {
    if (!bare_word(ov.value) && !tolerance_word(ov.value) && !unit_word(ov.value)) {
      r.fail(ov.key, "cannot read '" + shown(ov.value) + "' as a TOML value (" +
                         one_line(e.description()) + "); quote strings: KEY='\"text\"'");
    }
    text = "v = \"" + ov.value + "\"";
    parsed = toml::parse(std::string_view(text), std::string_view(source));
  }
  if (parsed.size() != 1 || !parsed.contains("v")) {
    r.fail(ov.key, "expected a single TOML value, got '" + shown(ov.value) + "'");
  }
  r.add_buffer(source, text);
  // A parameter's name from the table where the file has no such key:
  // criteria.psi_max is criteria.psi[1].
  const std::string key = parameter_key(ov.key);
  expand_limit_rows(root, key);
  place(r, root, key, *parsed.get("v"));
}

}  // namespace dexcube::scenarios::detail
