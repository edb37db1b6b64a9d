#include "dexcube/scenarios/scenario.hpp"

#include "dexcube/scenarios/parameters.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <system_error>
#include <thread>
#include <utility>

#include "dexcube/models/delta.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/trig.hpp"
#include "dexcube/rational.hpp"
#include "dexcube/scenarios/format.hpp"
#include "literal.hpp"
#include "spelling.hpp"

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
  }
  return "unknown";
}

namespace {

// The model refuses directions farther than this from unit length
// (models/src/linear_pkm.cpp); the loader says so first, with the value.
constexpr double kUnitTolerance = 1e-12;

// Keys per table, in the order docs/scenarios.md lists them.
const std::vector<std::pair<std::string, std::vector<std::string>>>& schema() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> tables = {
      {"", {"description", "mechanism", "criteria", "limits", "task", "sweep", "optimize", "reference"}},
      {"limits", {"rho", "theta", "passive", "angle_units"}},
      {"mechanism", [] {
         // the scalars from the table of machine keys (parameters.cpp)
         std::vector<std::string> keys = {"preset", "name"};
         for (const MachineKey& k : machine_keys()) keys.emplace_back(k.key);
         keys.emplace_back("units");
         keys.emplace_back("leg");
         return keys;
       }()},
      {"mechanism.leg", {"direction", "azimuth", "elevation", "angle_units", "offset", "length", "branch"}},
      {"criteria", {"psi"}},
      {"task", {"kind", "accuracy", "region", "threads", "time_limit", "max_boxes", "max_memory", "center", "edge", "peel",
                "refresh_final", "forecast"}},
      {"sweep", {"parameter", "values", "offsets", "axes", "paper", "paper_centers"}},
      {"sweep.axes", {"parameter", "values", "offsets"}},
      {"sweep.range", {"from", "to", "steps"}},
      {"optimize", {"parameter", "values", "offsets", "min_width", "max_pieces"}},
      {"reference", {"edge", "center"}},
  };
  return tables;
}

const std::vector<std::string>& table_keys(const std::string& table) {
  for (const auto& [name, keys] : schema()) {
    if (name == table) return keys;
  }
  static const std::vector<std::string> none;
  return none;
}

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

// Everything the loader needs while reading one scenario: where each
// parsed buffer came from (for the text of float literals) and which keys
// an override put there (for naming it in errors).
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  void add_buffer(std::string source_path, std::string text) {
    buffers_[std::move(source_path)] = std::make_shared<const std::string>(std::move(text));
  }
  // Shared, not copied: a Reader is copied for every sweep point.
  void add_buffer(std::string source_path, std::shared_ptr<const std::string> text) {
    buffers_[std::move(source_path)] = std::move(text);
  }
  void add_origin(std::string key, std::string origin) {
    origins_.emplace_back(std::move(key), std::move(origin));
  }

  // How an error names `key`: the key itself, or the override that set it
  // or one of its parents.
  std::string label(const std::string& key) const {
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

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw ScenarioError(file_, label(key), message);
  }

  // The decimal text of a TOML float: the token as written when the
  // source region can be read back and denotes the same double, else the
  // shortest round-trip decimal (see docs/scenarios.md, "Numbers").
  std::string float_literal(const toml::value<double>& node) const {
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

 private:
  std::string file_;
  // Line `line` (1-based) of `text`, found through an index of the line
  // starts built once per buffer, so that reading every float of a file
  // costs linear time (a sweep may hold 10,000 values).
  // `ascii` says whether the line is pure ASCII.
  std::string_view line_of(const std::string& text, toml::source_index line, bool& ascii) const {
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

  struct Lines {
    std::vector<std::size_t> starts;
    std::vector<char> ascii;
  };

  std::map<std::string, std::shared_ptr<const std::string>> buffers_;
  // Keyed by the buffer's address: the buffers are shared and immutable.
  mutable std::map<const std::string*, Lines> lines_;
  std::vector<std::pair<std::string, std::string>> origins_;
};

// ---- bounds checked before toml++ reads a text ---------------------------------

// toml++ descends recursively into tables, arrays, inline tables and the
// segments of a dotted key: a key 50,000 segments deep overflows the stack
// (issue 18). A scenario needs at most 5 (sweep.axes[1].values.from), so
// the text is refused beyond this many, before it is parsed.
constexpr std::size_t kMaxNesting = 32;

// The largest scenario file read (docs/scenarios.md, "Limits").
constexpr std::size_t kMaxScenarioBytes = std::size_t{1} << 20;

// Where a text first nests deeper than kMaxNesting: 1-based line and
// column (in code points, as toml++ counts them). One pass over the text
// that skips comments and all four kinds of TOML string (whose dots and
// brackets are text), and counts the open [ and { (a [table] header's
// brackets too) plus the dots of the key being read.
struct NestingExcess {
  std::size_t line = 0, column = 0;
};

std::optional<NestingExcess> excess_nesting(std::string_view text) {
  enum class Open : char { Header, Array, Inline };
  std::vector<Open> open;
  std::size_t line = 1, line_start = 0, dots = 0;
  bool key = true;  // at a key (or a header's name), where dots nest
  const auto at = [&](std::size_t i) {
    std::size_t column = 1;
    for (std::size_t k = line_start; k < i; ++k) column += (static_cast<unsigned char>(text[k]) & 0xC0) != 0x80;
    return NestingExcess{line, column};
  };
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = ++i;
      if (open.empty()) key = true, dots = 0;
      continue;
    }
    if (c == '#') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      const bool basic = c == '"';
      if (text.substr(i, 3) == std::string_view(basic ? "\"\"\"" : "'''")) {
        i += 3;
        while (i < n) {
          if (basic && text[i] == '\\') {
            if (i + 1 < n && text[i + 1] == '\n') ++line, line_start = i + 2;
            i += 2;
            continue;
          }
          if (text[i] == '\n') ++line, line_start = i + 1;
          if (text[i] != c) {
            ++i;
            continue;
          }
          std::size_t run = 0;
          while (i + run < n && text[i + run] == c) ++run;
          // Up to two quotes of the content may touch the closing three.
          i += std::min<std::size_t>(run, 5);
          if (run >= 3) break;
        }
      } else {
        ++i;
        while (i < n && text[i] != c && text[i] != '\n') i += basic && text[i] == '\\' ? 2 : 1;
        if (i < n && text[i] == c) ++i;
      }
      continue;
    }
    if (key && c == '.') {
      ++dots;
    } else if (key && c == '=') {
      key = false, dots = 0;
    } else if (c == '[') {
      const bool header = key && dots == 0 && (open.empty() || open.back() == Open::Header);
      open.push_back(header ? Open::Header : Open::Array);
      if (!header) key = false;
    } else if (c == '{') {
      open.push_back(Open::Inline);
      key = true, dots = 0;
    } else if (c == ']' || c == '}') {
      if (!open.empty()) open.pop_back();
      if (open.empty() || open.back() != Open::Header) key = false, dots = 0;
    } else if (c == ',' && !open.empty() && open.back() == Open::Inline) {
      key = true, dots = 0;
    }
    if (open.size() + dots > kMaxNesting) return at(i);
    ++i;
  }
  return std::nullopt;
}

std::string nesting_message() {
  return "nested more than " + std::to_string(kMaxNesting) +
         " deep (each open [ or {, and each segment of a dotted key, counts one); a scenario needs at most 5";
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

// The exact value of a literal the loader has already read (so it parses).
Rational exact_value(const std::string& literal) { return Rational(parse_number(literal)); }

// a < b for the values the literals denote (neither carries a tolerance).
bool exactly_less(const Real& a, const Real& b) {
  if (certainly_less(a.value, b.value)) return true;  // no GMP for the usual case
  return (exact_value(b.literal) - exact_value(a.literal)).sign() > 0;
}

// Whether a value may carry a tolerance ("7/13 ± 0.001"): mechanism
// lengths, radii and offsets may; a criterion, an accuracy, a region, a
// direction (held to unit length) or a result to compare with may not.
enum class Tolerance { Refused, Allowed };

// A literal as an error message shows it: at most 40 characters, the
// middle elided.
std::string short_text(const std::string& literal) { return shown(literal, 40); }

// The enclosure of one number of a parsed literal, refused beyond the doubles.
Interval enclose_number(const Reader& r, const NumberLiteral& number, const std::string& key) {
  const Interval value = enclose_tightly(number);
  if (!std::isfinite(value.inf()) || !std::isfinite(value.sup())) {
    r.fail(key, "expected a number of magnitude at most 1.8e308 (a double), got " + short_text(number.text));
  }
  return value;
}

// The literal parsed once (dexcube/literal.hpp); its enclosure from the
// exact value, or from the exact ends value -+ tolerance, never from
// rounded doubles: one outward rounding per end.
Real enclose_literal(const Reader& r, std::string literal, const std::string& key,
                     Tolerance tolerance = Tolerance::Refused) {
  Literal parsed;
  try {
    parsed = parse_literal(literal);
  } catch (const LiteralError& e) {
    if (!has_tolerance_sign(literal)) {
      if (e.kind() == LiteralError::Kind::Exponent) {
        r.fail(key, "expected a decimal or rational literal with a decimal exponent within \u00b1" +
                        std::to_string(kMaxDecimalExponent) + ", got \"" + short_text(literal) + "\"");
      }
      r.fail(key, "expected a decimal or rational literal such as \"0.086\" or \"3/26\", got \"" +
                      short_text(literal) + "\"");
    }
    r.fail(key, std::string("expected VALUE \u00b1 TOLERANCE (a decimal or rational literal each, the tolerance >= 0): ") +
                    e.what() + ", in \"" + short_text(literal) + "\"");
  }
  Real out;
  if (!parsed.tolerance) {
    out.value = enclose_number(r, parsed.value, key);
    out.nominal = literal;
    out.literal = std::move(literal);
    return out;
  }
  if (tolerance == Tolerance::Refused) {
    r.fail(key, "expected a number without a tolerance (only mechanism lengths, radii and leg offsets may carry "
                "one), got \"" + short_text(literal) + "\"");
  }
  (void)enclose_number(r, parsed.value, key);  // the value itself must be finite
  // The exact ends, written as literals, are enclosed like any literal.
  const ToleranceLiteral parts = tolerance_parts(parsed);
  const Interval lower = enclose_number(r, parse_number(parts.lower), key);
  const Interval upper = enclose_number(r, parse_number(parts.upper), key);
  out.literal = std::move(literal);
  out.value = Interval(lower.inf(), upper.sup());
  out.nominal = parts.value;
  out.tolerance = parts.tolerance;
  return out;
}

Real read_real(const Reader& r, const toml::node& n, const std::string& key,
               Tolerance tolerance = Tolerance::Refused) {
  if (const auto* i = n.as_integer()) return enclose_literal(r, std::to_string(i->get()), key);
  if (const auto* f = n.as_floating_point()) {
    if (!std::isfinite(f->get())) {
      r.fail(key, "expected a finite number, got " + shortest_decimal(f->get()));  // inf or nan
    }
    return enclose_literal(r, r.float_literal(*f), key);
  }
  if (const auto* s = n.as_string()) return enclose_literal(r, std::string(trim(s->get())), key, tolerance);
  r.fail(key, std::string("expected a number or a string holding a decimal or rational "
                          "literal (\"3/26\"), got ") +
                  type_name(n));
}

// The most points a sweep axis may have, as an explicit list of values or
// offsets or as a range's steps (docs/scenarios.md, "Limits").
constexpr std::size_t kMaxSweepPoints = 10000;
// The most coordinates a point has (task.center, reference.center, a row
// of sweep.paper_centers): refused beyond this before any is read; the
// exact dimension is checked once the model is built.
constexpr std::size_t kMaxCoordinates = 3;

// An array of reals, refused when it holds more than `most` elements
// before any element is converted (`why` says where the cap comes from).
std::vector<Real> read_reals_at_most(const Reader& r, const toml::node& n, const std::string& key, std::size_t most,
                                     const std::string& why, Tolerance tolerance = Tolerance::Refused) {
  const toml::array& a = read_array(r, n, key, "an array of numbers");
  if (a.size() > most) {
    r.fail(key, "expected at most " + std::to_string(most) + " " + why + ", got " + std::to_string(a.size()));
  }
  std::vector<Real> out;
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(read_real(r, a[i], indexed(key, i), tolerance));
  return out;
}

// A fixed number of reals (a vector or a [min, max] pair).
std::vector<Real> read_reals(const Reader& r, const toml::node& n, const std::string& key,
                             std::size_t count, const std::string& what,
                             Tolerance tolerance = Tolerance::Refused) {
  const toml::array& a = read_array(r, n, key, what);
  if (a.size() != count) {
    r.fail(key, "expected " + what + ", got " + count_of(a.size(), "element"));
  }
  return read_reals_at_most(r, n, key, count, what, tolerance);
}

void require_positive(const Reader& r, const Real& x, const std::string& key) {
  if (certainly_positive(x.value)) return;
  if (x.value.sup() > 0.0 && x.value.inf() >= 0.0) {
    r.fail(key, "expected a number > 0 that a double can tell from 0 (at least 4.9e-324, the smallest), got " +
                    short_text(x.literal));
  }
  r.fail(key, "expected a number > 0, got " + short_text(x.literal));
}

void require_nonnegative(const Reader& r, const Real& x, const std::string& key) {
  if (!certainly_nonnegative(x.value)) r.fail(key, "expected a number >= 0, got " + short_text(x.literal));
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

// ---- overrides -------------------------------------------------------------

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
      if (array == nullptr) r.fail(key, "'" + shown(seg.name) + "' is not an array");
      if (index >= array->size()) {
        r.fail(key, "'" + shown(seg.name) + "' has " + count_of(array->size(), "element") + ", no element " +
                        std::to_string(index));
      }
      if (last && k + 1 == seg.indices.size()) {
        value.visit([&](auto& v) { array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(index), std::move(v)); });
        return;
      }
      node = array->get(index);
    }
    table = node->as_table();
    if (table == nullptr) r.fail(key, "'" + shown(seg.name) + "' is " + type_name(*node) + ", not a table");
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
    if (!bare_word(ov.value) && !tolerance_word(ov.value)) {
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

// ---- sections ----------------------------------------------------------------

// An angle literal in radians, enclosed: from degrees through an enclosure
// of pi (trig.hpp).
Interval radians(const Real& angle, const std::string& units) {
  return units == "deg" ? radians_from_degrees(angle.value) : angle.value;
}

// The presets, from their table (parameters.cpp).
const std::vector<std::string>& presets() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const PresetKeys& p : preset_keys()) out.push_back(p.preset);
    return out;
  }();
  return names;
}
const std::vector<std::string> kKinds = {"verify", "pave", "largest_cube", "sweep", "optimize"};

LegParams read_leg(const Reader& r, const toml::node& n, const std::string& key,
                   const std::optional<Real>& default_length) {
  const toml::table& t = as_table(r, n, key);
  check_keys(r, t, "mechanism.leg", key);
  LegParams leg;
  const std::string vec = "an array of 3 numbers [x, y, z]";
  const bool angles = t.get("azimuth") != nullptr || t.get("elevation") != nullptr;
  if (angles) {
    // The direction as two angles: (cos e cos a, cos e sin a, sin e),
    // enclosed, so it is a unit vector within its enclosure and may carry
    // a tolerance like any angle.
    if (t.get("direction") != nullptr) {
      r.fail(join(key, "direction"), "give the direction or its azimuth and elevation, not both");
    }
    for (const char* name : {"azimuth", "elevation"}) {
      if (t.get(name) == nullptr) {
        r.fail(join(key, name), "missing; a direction given as angles needs azimuth and elevation");
      }
    }
    if (const toml::node* u = t.get("angle_units")) {
      leg.angle_units = choose(r, *u, join(key, "angle_units"), {"rad", "deg"});
    }
    leg.azimuth = read_real(r, *t.get("azimuth"), join(key, "azimuth"), Tolerance::Allowed);
    leg.elevation = read_real(r, *t.get("elevation"), join(key, "elevation"), Tolerance::Allowed);
    const Vec3<Interval> e = leg_direction(leg);
    for (std::size_t k = 0; k < 3; ++k) leg.direction[k].value = e[k];
  } else if (t.get("angle_units") != nullptr) {
    r.fail(join(key, "angle_units"), "only used with azimuth and elevation");
  }
  for (const char* name : {"direction", "offset"}) {
    if (angles && std::string_view(name) == "direction") continue;
    const std::string k = join(key, name);
    const toml::node* v = t.get(name);
    if (v == nullptr) {
      r.fail(k, std::string("missing; every leg needs a ") + name + " " + vec +
                    (std::string_view(name) == "direction" ? " (or azimuth and elevation)" : ""));
    }
    const std::vector<Real> xyz = read_reals(r, *v, k, 3, vec,
                                             std::string_view(name) == "offset" ? Tolerance::Allowed
                                                                                : Tolerance::Refused);
    Vec3<Real>& dst = std::string_view(name) == "direction" ? leg.direction : leg.offset;
    for (int i = 0; i < 3; ++i) dst[static_cast<std::size_t>(i)] = xyz[static_cast<std::size_t>(i)];
  }
  const Interval norm_sq =
      sqr(leg.direction[0].value) + sqr(leg.direction[1].value) + sqr(leg.direction[2].value);
  if (!angles && !contains(norm_sq, 1.0) && !(std::fabs(mid(norm_sq) - 1.0) < kUnitTolerance)) {
    std::ostringstream got;
    got.precision(17);
    got << mid(norm_sq);
    r.fail(join(key, "direction"),
           "expected a unit vector (|e|^2 = 1 within 1e-12), got |e|^2 = " + got.str() +
               "; write the components with at least 13 significant digits, as exact "
               "values such as \"3/5\", or as azimuth and elevation");
  }
  if (const toml::node* v = t.get("length")) {
    leg.length = read_real(r, *v, join(key, "length"), Tolerance::Allowed);
  } else if (default_length) {
    leg.length = *default_length;
  } else {
    r.fail(join(key, "length"), "missing; give the leg a length or set mechanism.leg_length");
  }
  require_positive(r, leg.length, join(key, "length"));
  if (const toml::node* v = t.get("branch")) {
    const std::int64_t b = read_integer(r, *v, join(key, "branch"));
    if (b != 1 && b != -1) r.fail(join(key, "branch"), "expected 1 or -1, got " + std::to_string(b));
    leg.branch = static_cast<int>(b);
  }
  return leg;
}

MechanismParams read_mechanism(const Reader& r, const toml::table& root) {
  const toml::table& t = required_table(r, root, "", "mechanism");
  check_keys(r, t, "mechanism", "mechanism");
  MechanismParams m;
  const toml::node* preset = t.get("preset");
  if (preset == nullptr) r.fail("mechanism.preset", "missing; expected " + quoted_list(presets()));
  m.preset = choose(r, *preset, "mechanism.preset", presets());
  if (const toml::node* v = t.get("units")) {
    m.units = read_label(r, *v, "mechanism.units");
  }
  if (const toml::node* v = t.get("name")) m.name = read_label(r, *v, "mechanism.name");

  // The scalars, each from the table of machine keys (parameters.cpp):
  // read where the preset reads it, required where it needs it, refused
  // where it does not, with the presets that do.
  const PresetKeys& preset_table = keys_of_preset(m.preset);
  for (const MachineKey& k : machine_keys()) {
    const std::string key = join("mechanism", k.key);
    const toml::node* v = t.get(k.key);
    const bool reads = preset_reads(preset_table, k.key);
    if (v != nullptr && !reads) {
      std::vector<std::string> users, own;
      for (const PresetKeys& p : preset_keys()) {
        if (preset_reads(p, k.key)) users.push_back(p.preset);
      }
      for (const char* own_key : preset_table.required) own.push_back(own_key);
      for (const char* own_key : preset_table.optional) own.push_back(own_key);
      std::string list;
      for (std::size_t i = 0; i < own.size(); ++i) list += (i ? ", " : "") + own[i];
      r.fail(key, std::string("only used by preset") + (users.size() == 1 ? " " : "s ") + quoted_list(users) +
                      "; preset \"" + m.preset + "\" reads " + (list.empty() ? "its legs" : list));
    }
    if (v == nullptr) {
      for (const char* needed : preset_table.required) {
        if (std::string_view(needed) == k.key) r.fail(key, "missing; preset \"" + m.preset + "\" needs " + k.what);
      }
      continue;
    }
    Real x = read_real(r, *v, key, Tolerance::Allowed);
    if (k.sign == Sign::Positive) require_positive(r, x, key);
    if (k.sign == Sign::NonNegative) require_nonnegative(r, x, key);
    m.*k.slot = std::move(x);
  }
  const toml::node* legs = t.get("leg");
  if (m.preset == "custom") {
    const std::string what = "three [[mechanism.leg]] tables";
    if (legs == nullptr) r.fail("mechanism.leg", "missing; preset \"custom\" needs " + what);
    const toml::array& a = read_array(r, *legs, "mechanism.leg", what);
    if (a.size() != 3) {
      r.fail("mechanism.leg", "expected " + what + ", got " + std::to_string(a.size()));
    }
    for (std::size_t i = 0; i < 3; ++i) {
      m.legs.push_back(read_leg(r, a[i], indexed("mechanism.leg", i), m.leg_length));
    }
  } else if (legs != nullptr) {
    r.fail("mechanism.leg", "only used by preset \"custom\"");
  }
  return m;
}

CriteriaParams read_criteria(const Reader& r, const toml::table& root) {
  const toml::table& t = required_table(r, root, "", "criteria");
  check_keys(r, t, "criteria", "criteria");
  const toml::node* psi = t.get("psi");
  const std::string what = "[psi_min, psi_max]";
  if (psi == nullptr) r.fail("criteria.psi", "missing; expected " + what);
  const std::vector<Real> bounds = read_reals(r, *psi, "criteria.psi", 2, what);
  CriteriaParams c{bounds[0], bounds[1]};
  if (!certainly_positive(c.psi_min.value)) {
    r.fail("criteria.psi", "expected psi_min > 0, got " + short_text(c.psi_min.literal));
  }
  // Compared as the exact values the literals denote, not as doubles:
  // ["0.5", "0.50000000000000000000000001"] is ordered although both
  // enclosures hold 0.5. Such a criterion is accepted; the certifier works
  // with the enclosures and so proves nothing inside where they overlap.
  if (!exactly_less(c.psi_min, c.psi_max)) {
    r.fail("criteria.psi", "expected psi_min < psi_max, got [" + short_text(c.psi_min.literal) + ", " +
                               short_text(c.psi_max.literal) + "]");
  }
  return c;
}


LimitsParams::Rows read_limit_rows(const Reader& r, const toml::node& n, const std::string& key) {
  const std::string what = "[min, max] for every actuator, or three rows [[min, max], [min, max], [min, max]]";
  const toml::array& a = read_array(r, n, key, what);
  const bool one_row = !a.empty() && !a[0].is_array();
  if (!one_row && a.size() != 3) r.fail(key, "expected " + what + ", got " + count_of(a.size(), "row"));
  LimitsParams::Rows rows;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string row_key = one_row ? key : indexed(key, i);
    const std::vector<Real> row = read_reals(r, one_row ? n : a[i], row_key, 2, "a row [min, max]");
    if (!exactly_less(row[0], row[1])) {
      r.fail(row_key, "expected min < max, got [" + short_text(row[0].literal) + ", " + short_text(row[1].literal) + "]");
    }
    rows[i] = {row[0], row[1]};
  }
  return rows;
}

std::optional<LimitsParams> read_limits(const Reader& r, const toml::table& root, const MechanismParams& m) {
  const toml::table* t = optional_table(r, root, "", "limits");
  if (t == nullptr) return std::nullopt;
  check_keys(r, *t, "limits", "limits");
  const bool revolute = m.preset == "delta";
  LimitsParams limits;
  if (const toml::node* units = t->get("angle_units")) {
    limits.angle_units = choose(r, *units, "limits.angle_units", {"rad", "deg"});
  }
  const std::string half_turn = limits.angle_units == "deg" ? "180" : "pi";
  if (const toml::node* rho = t->get("rho")) {
    if (revolute) r.fail("limits.rho", "only for linear actuators; preset \"delta\" takes limits.theta (arm angles)");
    limits.rho = read_limit_rows(r, *rho, "limits.rho");
    std::array<std::array<Interval, 2>, 3> bounds;
    for (std::size_t i = 0; i < 3; ++i) bounds[i] = {(*limits.rho)[i][0].value, (*limits.rho)[i][1].value};
    limits.joint_bounds = bounds;
  }
  if (const toml::node* theta = t->get("theta")) {
    if (!revolute) r.fail("limits.theta", "only for revolute actuators (preset \"delta\"); linear actuators take limits.rho");
    limits.theta = read_limit_rows(r, *theta, "limits.theta");
    const bool one_row = !theta->as_array()->empty() && !(*theta->as_array())[0].is_array();
    // The Delta's joints are t = tan(theta / 2), increasing on (-pi, pi).
    std::array<std::array<Interval, 2>, 3> bounds;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 2; ++j) {
        const Real& angle = (*limits.theta)[i][j];
        try {
          bounds[i][j] = tan_half_enclosure(radians(angle, limits.angle_units));
        } catch (const std::domain_error&) {
          r.fail(indexed(one_row ? std::string("limits.theta") : indexed("limits.theta", i), j),
                 "expected an angle within (-" + half_turn + ", " + half_turn + ") (limits.angle_units = \"" +
                     limits.angle_units + "\"), got " + short_text(angle.literal));
        }
      }
    }
    limits.joint_bounds = bounds;
  }
  if (const toml::node* passive = t->get("passive")) {
    limits.passive = read_real(r, *passive, "limits.passive");
    const Interval angle = radians(*limits.passive, limits.angle_units);
    const Interval right = pi_enclosure() / Interval(2.0);
    // A linear machine's passive angle lies in [0, pi/2] (cos = |eta| / L),
    // so a right angle or more would limit nothing.
    if (!certainly_positive(angle) || !certainly_less(angle, right)) {
      r.fail("limits.passive", "expected an angle > 0 and below a right angle (" +
                                   std::string(limits.angle_units == "deg" ? "90" : "pi/2") + "), got " +
                                   short_text(limits.passive->literal));
    }
    limits.passive_cos = cos_enclosure(angle);
  }
  if (!limits.rho && !limits.theta && !limits.passive) {
    r.fail("limits", std::string("expected ") + (revolute ? "theta" : "rho") + " or passive");
  }
  if (t->get("angle_units") != nullptr && !limits.theta && !limits.passive) {
    r.fail("limits.angle_units", "only used with limits.theta or limits.passive (limits.rho is a length)");
  }
  return limits;
}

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
                                    : TaskKind::Sweep;

  if (const toml::node* v = t.get("accuracy")) {
    task.accuracy = read_real(r, *v, "task.accuracy");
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
      const std::vector<Real> row = read_reals(r, rows[i], key, 2, "a row [min, max]");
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
    task.time_limit = mid(limit.value);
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
  if (const toml::node* v = t.get("center")) task.center = read_reals_at_most(r, *v, "task.center", kMaxCoordinates, "coordinates");
  if (const toml::node* v = t.get("edge")) {
    task.edge = read_real(r, *v, "task.edge");
    require_positive(r, *task.edge, "task.edge");
  }
  return task;
}

// The parameter a sweep axis, a map axis or optimize names, from the
// parameter table of the scenario read so far (parameters.hpp).
Parameter choose_parameter(const Reader& r, const toml::node* n, const std::string& key, const Scenario& s) {
  const std::vector<std::string> names = parameter_names(s);
  if (n == nullptr) r.fail(key, "missing; expected a parameter: " + quoted_list(names));
  const std::string name = read_string(r, *n, key);
  if (auto p = find_parameter(s, name)) return *p;
  const std::string why = why_not_a_parameter(s, name);
  if (!why.empty()) r.fail(key, why);
  const std::string hint = closest(name, names);
  r.fail(key, "unknown parameter \"" + shown(name) + "\"; expected " + quoted_list(names) +
                  (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)"));
}

// A value the parameter may take.
void require_sign(const Reader& r, const Parameter& p, const Real& x, const std::string& key) {
  if (p.sign == Sign::Positive) require_positive(r, x, key);
  if (p.sign == Sign::NonNegative) require_nonnegative(r, x, key);
}

// The given points of a sweep axis: an array (`values = [0.9, 1.1]`) or an
// evenly spaced range (`values = {from = 0.9, to = 1.1, steps = 3}`),
// whose points are exact literals (0.9, 1, 1.1), never rounded doubles.
std::vector<Real> read_sweep_given(const Reader& r, const toml::node& n, const std::string& key,
                                   Tolerance tolerance) {
  const toml::table* range = n.as_table();
  if (range == nullptr) {
    if (n.as_array() == nullptr) {
      r.fail(key, std::string("expected an array of numbers or a range {from = A, to = B, steps = N}, got ") +
                      type_name(n));
    }
    return read_reals_at_most(r, n, key, kMaxSweepPoints, "values (the most a sweep axis may have, as a range's steps)",
                      tolerance);
  }
  check_keys(r, *range, "sweep.range", key);
  for (const char* part : {"from", "to", "steps"}) {
    if (range->get(part) == nullptr) r.fail(join(key, part), "missing; a range needs from, to and steps");
  }
  const Real from = read_real(r, *range->get("from"), join(key, "from"));
  const Real to = read_real(r, *range->get("to"), join(key, "to"));
  const std::int64_t steps = read_integer(r, *range->get("steps"), join(key, "steps"));
  constexpr auto kMaxSteps = static_cast<std::int64_t>(kMaxSweepPoints);
  if (steps < 2 || steps > kMaxSteps) {
    r.fail(join(key, "steps"), "expected an integer from 2 to " + std::to_string(kMaxSteps) +
                                   " (the number of points, both ends included), got " + std::to_string(steps));
  }
  if (!certainly_positive(to.value - from.value)) {
    r.fail(join(key, "to"), "expected to > from, got from = " + short_text(from.literal) + ", to = " + short_text(to.literal));
  }
  std::vector<Real> out;
  for (std::int64_t i = 0; i < steps; ++i) {
    const std::string point = range_literal(from.literal, to.literal, static_cast<unsigned long>(i),
                                            static_cast<unsigned long>(steps - 1));
    out.push_back(enclose_literal(r, point, indexed(key, static_cast<std::size_t>(i))));
  }
  return out;
}

// One swept parameter, from the [sweep] table itself or one [[sweep.axes]]
// entry (`prefix` names it in errors: "sweep" or "sweep.axes[1]").
SweepAxis read_sweep_axis(const Reader& r, const toml::table& t, const std::string& prefix, const Scenario& scenario) {
  SweepAxis s;
  const Parameter parameter = choose_parameter(r, t.get("parameter"), join(prefix, "parameter"), scenario);
  s.parameter = parameter.name;
  s.key = parameter.key;
  const std::optional<Real> base = parameter.value;
  const toml::node* values = t.get("values");
  const toml::node* offsets = t.get("offsets");
  if ((values == nullptr) == (offsets == nullptr)) {
    r.fail(join(prefix, values ? "offsets" : "values"),
           "give exactly one of " + join(prefix, "values") + " (the parameter itself) or " +
               join(prefix, "offsets") + " (added to its scenario value)");
  }
  s.offsets = offsets != nullptr;
  const std::string key = join(prefix, s.offsets ? "offsets" : "values");
  // Values are the parameter itself, so they may carry a tolerance; offsets
  // are exact.
  s.given = read_sweep_given(r, s.offsets ? *offsets : *values, key,
                             s.offsets || !parameter.tolerance ? Tolerance::Refused : Tolerance::Allowed);
  if (s.given.empty()) r.fail(key, "expected at least one value");
  for (std::size_t i = 0; i < s.given.size(); ++i) {
    Real x = s.given[i];
    if (s.offsets) {
      // R' = R + lambda, kept exact so the point is still a literal.
      // A toleranced parameter keeps its tolerance: R' = (R + lambda) ± t.
      std::string sum;
      try {
        sum = add_literals(base->nominal, s.given[i].literal);
      } catch (const std::invalid_argument& e) {
        r.fail(indexed(key, i), e.what());
      }
      if (base->has_tolerance()) sum += " \u00b1 " + base->tolerance;
      x = enclose_literal(r, sum, indexed(key, i), Tolerance::Allowed);
      x.value = intersect(x.value, base->value + s.given[i].value);
    }
    require_sign(r, parameter, x, indexed(key, i));
    s.values.push_back(std::move(x));
  }
  return s;
}

// A design map: the axes of [[sweep.axes]], two or more distinct parameters.
std::vector<SweepAxis> read_sweep_axes(const Reader& r, const toml::node& n, const Scenario& scenario) {
  const toml::array& a = read_array(r, n, "sweep.axes", "an array of tables ([[sweep.axes]])");
  if (a.size() < 2) {
    r.fail("sweep.axes", "expected two or more axes, got " + std::to_string(a.size()) +
                             "; a sweep of one parameter is written with sweep.parameter");
  }
  std::vector<SweepAxis> axes;
  std::size_t points = 1;
  // 100 x 100 designs is the largest map; beyond 1e5 the points
  // alone (a scenario each, checked when loaded) take minutes.
  constexpr std::size_t kMaxPoints = 100000;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string prefix = indexed("sweep.axes", i);
    const toml::table& t = as_table(r, a[i], prefix);
    check_keys(r, t, "sweep.axes", prefix);
    axes.push_back(read_sweep_axis(r, t, prefix, scenario));
    for (std::size_t k = 0; k < i; ++k) {
      if (axes[k].parameter == axes[i].parameter) {
        r.fail(join(prefix, "parameter"), axes[i].parameter + " is already swept by " + indexed("sweep.axes", k));
      }
    }
    points *= axes[i].values.size();
    if (points > kMaxPoints) {
      r.fail("sweep.axes", "the grid has more than " + std::to_string(kMaxPoints) + " points");
    }
  }
  return axes;
}

std::optional<SweepParams> read_sweep(const Reader& r, const toml::table& root, const Scenario& scenario,
                                      TaskKind kind) {
  const toml::table* t = optional_table(r, root, "", "sweep");
  if (t == nullptr) {
    if (kind == TaskKind::Sweep) {
      r.fail("sweep", "missing; task kind \"sweep\" needs a [sweep] table");
    }
    return std::nullopt;
  }
  check_keys(r, *t, "sweep", "sweep");
  SweepParams s;
  if (const toml::node* axes = t->get("axes")) {
    for (const char* single : {"parameter", "values", "offsets"}) {
      if (t->get(single) != nullptr) {
        r.fail(join("sweep", single), "a design map gives its parameters in [[sweep.axes]]; drop sweep." +
                                          std::string(single) + " or sweep.axes");
      }
    }
    s.axes = read_sweep_axes(r, *axes, scenario);
  } else {
    SweepAxis axis = read_sweep_axis(r, *t, "sweep", scenario);
    s.parameter = std::move(axis.parameter);
    s.key = std::move(axis.key);
    s.offsets = axis.offsets;
    s.given = std::move(axis.given);
    s.values = std::move(axis.values);
  }
  const std::size_t n = s.point_count();
  if (const toml::node* v = t->get("paper")) {
    const std::size_t given = read_array(r, *v, "sweep.paper", "an array of numbers").size();
    if (given != n) {
      r.fail("sweep.paper", "expected " + count_of(n, "value") + ", one per sweep point, got " + std::to_string(given));
    }
    s.paper = read_reals(r, *v, "sweep.paper", n, "values, one per sweep point");
  }
  if (const toml::node* v = t->get("paper_centers")) {
    const toml::array& a = read_array(r, *v, "sweep.paper_centers", "an array of centres");
    if (a.size() != n) {
      r.fail("sweep.paper_centers", "expected " + count_of(n, "centre") + ", one per sweep point, got " +
                                        std::to_string(a.size()));
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
      s.paper_centers.push_back(read_reals_at_most(r, a[i], indexed("sweep.paper_centers", i), kMaxCoordinates, "coordinates"));
    }
  }
  return s;
}

// [optimize]: like [sweep], with the two ends of an interval.
std::optional<OptimizeParams> read_optimize(const Reader& r, const toml::table& root, const Scenario& scenario,
                                            TaskKind kind) {
  const MechanismParams& m = scenario.mechanism;
  const toml::table* t = optional_table(r, root, "", "optimize");
  if (t == nullptr) {
    if (kind == TaskKind::Optimize) r.fail("optimize", "missing; task kind \"optimize\" needs an [optimize] table");
    return std::nullopt;
  }
  check_keys(r, *t, "optimize", "optimize");
  OptimizeParams o;
  const Parameter parameter = choose_parameter(r, t->get("parameter"), "optimize.parameter", scenario);
  o.parameter = parameter.name;
  const std::optional<Real> base = parameter.value;
  // optimize varies the machine: each piece of the interval is a family of
  // machines, whose model is built over it.
  if (kind == TaskKind::Optimize && !parameter.machine) {
    r.fail("optimize.parameter", parameter.name + " is not a parameter of the machine; optimize varies the machine "
                                 "(a criterion or a limit is swept: task.kind = \"sweep\")");
  }
  // A custom machine's legs copy leg_length when read, so a piece's model
  // would not see it (a leg's own length is a parameter: vary that); the
  // Delta's default region depends on its working mode, which a piece's
  // workspace bounds do not know, so it needs task.region. Checked only
  // when optimizing: like [sweep], the table may sit in a scenario run as
  // another kind.
  if (kind == TaskKind::Optimize && m.preset == "custom" && o.parameter == "mechanism.leg_length") {
    r.fail("optimize.parameter", "a custom machine's legs copy mechanism.leg_length when read; optimize one leg's "
                                 "length (mechanism.leg[0].length, ...) instead");
  }
  if (kind == TaskKind::Optimize && m.preset == "delta" && scenario.task.region.empty()) {
    r.fail("task.region", "missing; optimizing a Delta needs a region below the base plane (its default region "
                          "depends on the working mode, which each machine of the interval has its own)");
  }
  if (kind == TaskKind::Optimize && base->has_tolerance()) {
    r.fail(o.parameter, "an optimized parameter takes no tolerance (got " + short_text(base->literal) + ")");
  }
  const toml::node* values = t->get("values");
  const toml::node* offsets = t->get("offsets");
  if ((values == nullptr) == (offsets == nullptr)) {
    r.fail(values ? "optimize.offsets" : "optimize.values",
           "give exactly one of optimize.values = [min, max] (the parameter itself) or optimize.offsets = "
           "[min, max] (added to its scenario value)");
  }
  o.offsets = offsets != nullptr;
  const std::string key = o.offsets ? "optimize.offsets" : "optimize.values";
  const std::size_t count = read_array(r, o.offsets ? *offsets : *values, key, "an array [min, max]").size();
  if (count != 2) r.fail(key, "expected [min, max], two numbers, got " + std::to_string(count));
  const std::vector<Real> given = read_reals(r, o.offsets ? *offsets : *values, key, 2, "numbers [min, max]");
  for (std::size_t i = 0; i < 2; ++i) {
    o.given[i] = given[i];
    Real x = given[i];
    if (o.offsets) {
      try {
        x = enclose_literal(r, add_literals(base->nominal, given[i].literal), indexed(key, i));
      } catch (const std::invalid_argument& e) {
        r.fail(indexed(key, i), e.what());
      }
      x.value = intersect(x.value, base->value + given[i].value);
    }
    require_sign(r, parameter, x, indexed(key, i));
    o.range[i] = std::move(x);
  }
  if (!(o.range[0].value.sup() < o.range[1].value.inf())) {
    r.fail(key, "expected min < max, got [" + short_text(o.given[0].literal) + ", " +
                    short_text(o.given[1].literal) + "]");
  }
  if (const toml::node* v = t->get("min_width")) {
    o.min_width = read_real(r, *v, "optimize.min_width");
    require_positive(r, *o.min_width, "optimize.min_width");
  }
  if (const toml::node* v = t->get("max_pieces")) {
    const std::int64_t n = read_integer(r, *v, "optimize.max_pieces");
    if (n <= 0) r.fail("optimize.max_pieces", "expected an integer > 0, got " + std::to_string(n));
    o.max_pieces = static_cast<std::size_t>(n);
  }
  return o;
}

std::optional<Reference> read_reference(const Reader& r, const toml::table& root) {
  const toml::table* t = optional_table(r, root, "", "reference");
  if (t == nullptr) return std::nullopt;
  check_keys(r, *t, "reference", "reference");
  Reference ref;
  if (const toml::node* v = t->get("edge")) {
    ref.edge = read_real(r, *v, "reference.edge");
    require_positive(r, *ref.edge, "reference.edge");
  }
  if (const toml::node* v = t->get("center")) ref.center = read_reals_at_most(r, *v, "reference.center", kMaxCoordinates, "coordinates");
  return ref;
}

// ---- the model ---------------------------------------------------------------

bool any_tolerance(const MechanismParams& m) {
  for (const auto* x : {&m.leg_length, &m.base_radius, &m.platform_radius, &m.arm_length, &m.forearm_length,
                        &m.rail_radius, &m.effector_offset, &m.rod_length}) {
    if (*x && (*x)->has_tolerance()) return true;
  }
  for (const LegParams& leg : m.legs) {
    if (leg.length.has_tolerance()) return true;
    for (const Real& x : leg.offset) {
      if (x.has_tolerance()) return true;
    }
  }
  return false;
}

// The legs from the enclosures (a toleranced parameter is a wide interval),
// the exact cylinders from the nominal literals: with a tolerance they
// describe the nominal machine only (PkmSpec::exact_is_nominal).
PkmSpec build_spec(const MechanismParams& m) {
  const bool nominal_only = any_tolerance(m);
  if (m.preset == "linear_delta") {
    PkmSpec spec = uranesx_spec(m.rod_length->nominal, m.rail_radius->nominal, m.effector_offset->nominal);
    const PkmSpec over = uranesx_spec(m.rod_length->value, m.rail_radius->value, m.effector_offset->value);
    spec.legs = over.legs;
    spec.parameters = over.parameters;
    spec.exact_is_nominal = nominal_only;
    spec.name = "linear_delta";
    return spec;
  }
  if (m.preset == "orthoglide") {
    PkmSpec spec = orthoglide_spec(m.leg_length->nominal);
    const PkmSpec over = orthoglide_spec(m.leg_length->value);
    spec.legs = over.legs;
    spec.parameters = over.parameters;
    spec.exact_is_nominal = nominal_only;
    return spec;
  }
  if (m.preset == "uranesx") {
    PkmSpec spec = uranesx_spec(m.leg_length->nominal, m.base_radius->nominal, m.platform_radius->nominal);
    const PkmSpec over = uranesx_spec(m.leg_length->value, m.base_radius->value, m.platform_radius->value);
    spec.legs = over.legs;
    spec.parameters = over.parameters;  // how the legs depend on L, R, r
    spec.exact_is_nominal = nominal_only;
    return spec;
  }
  PkmSpec spec;
  spec.name = "custom";
  spec.has_exact = true;
  spec.exact_is_nominal = nominal_only;
  for (std::size_t i = 0; i < 3; ++i) {
    const LegParams& leg = m.legs[i];
    LegSpec& out = spec.legs[i];
    out.direction = leg_direction(leg);
    for (std::size_t k = 0; k < 3; ++k) out.offset[k] = leg.offset[k].value;
    out.length = leg.length.value;
    out.branch = leg.branch;
    // Exact cylinders exist when e_i is a signed coordinate axis; the axis
    // passes through p = -offset (clearance = L^2 - |(p + offset) perp|^2).
    int axis = -1;
    for (int k = 0; k < 3; ++k) {
      const Interval& e = out.direction[static_cast<std::size_t>(k)];
      if (is_thin(e) && std::fabs(e.inf()) == 1.0) axis = k;
    }
    if (axis < 0) {
      spec.has_exact = false;
      continue;
    }
    ExactCylinder& cyl = spec.exact[i];
    cyl.axis = axis;
    cyl.length = leg.length.nominal;
    for (std::size_t k = 0; k < 3; ++k) {
      cyl.rational[k] =
          static_cast<int>(k) == axis ? "0" : negate_literal(leg.offset[k].nominal);
      cyl.sqrt3[k] = "0";
    }
  }
  return spec;
}

void build_model(const Reader& r, Scenario& s, const std::string& key) {
  try {
    Machine machine;
    const MechanismParams& m = s.mechanism;
    if (m.preset == "delta") {
      // Revolute actuators (models/delta.hpp).
      machine = make_machine(DeltaSpec{m.name.empty() ? "delta" : m.name, m.base_radius->value,
                                       m.platform_radius->value, m.arm_length->value, m.forearm_length->value});
    } else {
      PkmSpec spec = build_spec(m);
      if (!m.name.empty()) spec.name = m.name;
      machine = make_machine(spec);
    }
    s.model = std::move(machine.mechanism);
    s.machine = std::move(machine.description);
  } catch (const std::invalid_argument& e) {
    r.fail(key, one_line(e.what()));
  }
  s.dimension = s.model->dimension();
}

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

// ---- the problem a reference belongs to --------------------------------------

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

// Only a regular file is read: a FIFO with no writer would block forever
// and a device may never end. Read errors are reported as such.
std::string read_file(const std::string& path) {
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

}  // namespace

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

// A sweep point: each swept parameter set to its value through the same
// path as --set (an override, in axis order), the point's paper values as
// its reference.
struct SweepPoint {
  struct Setting {
    std::string parameter;
    Real value;
    std::string origin;  // "sweep.offsets[2]", "sweep.axes[1].values[0]": how errors name it
  };
  std::vector<Setting> settings;
  std::optional<Real> paper;
  std::vector<Real> paper_center;
};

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
  return s;
}

SweepPoint sweep_point(const SweepParams& sweep, std::size_t i) {
  SweepPoint p;
  if (!sweep.is_map()) {
    p.settings.push_back({sweep.key, sweep.values[i], indexed(sweep.offsets ? "sweep.offsets" : "sweep.values", i)});
  } else {
    // Grid order: the last axis fastest.
    std::vector<std::size_t> at(sweep.axes.size());
    std::size_t rest = i;
    for (std::size_t k = sweep.axes.size(); k-- > 0;) {
      at[k] = rest % sweep.axes[k].values.size();
      rest /= sweep.axes[k].values.size();
    }
    for (std::size_t k = 0; k < sweep.axes.size(); ++k) {
      const SweepAxis& axis = sweep.axes[k];
      p.settings.push_back({axis.key, axis.values[at[k]],
                            indexed(indexed("sweep.axes", k) + (axis.offsets ? ".offsets" : ".values"), at[k])});
    }
  }
  if (i < sweep.paper.size()) p.paper = sweep.paper[i];
  if (i < sweep.paper_centers.size()) p.paper_center = sweep.paper_centers[i];
  return p;
}

}  // namespace

Vec3<Interval> leg_direction(const LegParams& leg) {
  if (!leg.azimuth) return {leg.direction[0].value, leg.direction[1].value, leg.direction[2].value};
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
  // Every point is checked now, not when the sweep reaches it.
  (void)sweep_points(s);
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  return parse_scenario(read_file(path), path, overrides);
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

std::shared_ptr<const Mechanism> model_with(const Scenario& scenario, const std::string& parameter,
                                            const Interval& value) {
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
  return out.model;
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
  if (!scenario.sweep) return points;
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
