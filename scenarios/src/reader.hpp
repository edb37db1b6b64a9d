// Internal to the scenario loader: the Reader that carries one scenario's
// buffers and override origins, the schema of keys per table, and the
// typed reads of TOML nodes that every section uses. The sections
// themselves are declared in loader.hpp.
#pragma once

#include <toml++/toml.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dexcube/scenarios/parameters.hpp"
#include "dexcube/scenarios/scenario.hpp"

namespace dexcube::scenarios::detail {

// ---- text and the schema (reader.cpp) -------------------------------------------

const std::vector<std::pair<std::string, std::vector<std::string>>>& schema();
std::string join(const std::string& prefix, std::string_view key);
std::string indexed(const std::string& key, std::size_t i);
const char* type_name(const toml::node& n);
std::string_view trim(std::string_view s);
std::string one_line(std::string_view text);
std::string shortest_decimal(double x);

// Everything the loader needs while reading one scenario: where each
// parsed buffer came from (for the text of float literals) and which keys
// an override put there (for naming it in errors).
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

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
  std::string label(const std::string& key) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  // The decimal text of a TOML float: the token as written when the
  // source region can be read back and denotes the same double, else the
  // shortest round-trip decimal (see docs/scenarios.md, "Numbers").
  std::string float_literal(const toml::value<double>& node) const;

  // mechanism.units as written (empty when not given): when it is a
  // length unit ("m", "cm", "mm"), a length may carry a unit of its own,
  // "800 mm", converted exactly into it (read_length); else it is a label.
  const std::string& units() const { return units_; }
  void set_units(std::string units) { units_ = std::move(units); }

 private:
  std::string file_;
  std::string units_;
  // Line `line` (1-based) of `text`, found through an index of the line
  // starts built once per buffer, so that reading every float of a file
  // costs linear time (a sweep may hold 10,000 values).
  // `ascii` says whether the line is pure ASCII.
  std::string_view line_of(const std::string& text, toml::source_index line, bool& ascii) const;

  struct Lines {
    std::vector<std::size_t> starts;
    std::vector<char> ascii;
  };

  std::map<std::string, std::shared_ptr<const std::string>> buffers_;
  // Keyed by the buffer's address: the buffers are shared and immutable.
  mutable std::map<const std::string*, Lines> lines_;
  std::vector<std::pair<std::string, std::string>> origins_;
};

// ---- bounds checked before toml++ reads a text (nesting.cpp) ----------------------

// toml++ descends recursively into tables, arrays, inline tables and the
// segments of a dotted key: a key 50,000 segments deep overflows the stack
// (issue 18). A scenario needs at most 5 (sweep.axes[1].values.from), so
// the text is refused beyond this many, before it is parsed.
constexpr std::size_t kMaxNesting = 32;

// Where a text first nests deeper than kMaxNesting: 1-based line and
// column (in code points, as toml++ counts them). One pass over the text
// that skips comments and all four kinds of TOML string (whose dots and
// brackets are text), and counts the open [ and { (a [table] header's
// brackets too) plus the dots of the key being read.
struct NestingExcess {
  std::size_t line = 0, column = 0;
};

std::optional<NestingExcess> excess_nesting(std::string_view text);
std::string nesting_message();

// ---- typed reads (reader.cpp) ------------------------------------------------------

void check_keys(const Reader& r, const toml::table& table, const std::string& schema_name,
                const std::string& prefix);
const toml::table& as_table(const Reader& r, const toml::node& n, const std::string& key);
const toml::table* optional_table(const Reader& r, const toml::table& parent,
                                  const std::string& prefix, std::string_view name);
const toml::table& required_table(const Reader& r, const toml::table& parent,
                                  const std::string& prefix, std::string_view name);
std::string read_string(const Reader& r, const toml::node& n, const std::string& key);
std::int64_t read_integer(const Reader& r, const toml::node& n, const std::string& key);
std::string read_label(const Reader& r, const toml::node& n, const std::string& key);
bool read_bool(const Reader& r, const toml::node& n, const std::string& key);
const toml::array& read_array(const Reader& r, const toml::node& n, const std::string& key,
                              const std::string& what);
std::string quoted_list(const std::vector<std::string>& names);
std::string choose(const Reader& r, const toml::node& n, const std::string& key,
                   const std::vector<std::string>& names);

// ---- numbers (read_numbers.cpp) ----------------------------------------------------

// Whether a value may carry a tolerance ("7/13 ± 0.001"): mechanism
// lengths, radii and offsets may; a criterion, an accuracy, a region, a
// direction (held to unit length) or a result to compare with may not.
enum class Tolerance { Refused, Allowed };

bool exactly_less(const Real& a, const Real& b);
std::string short_text(const std::string& literal);
Real enclose_literal(const Reader& r, std::string literal, const std::string& key,
                     Tolerance tolerance = Tolerance::Refused);
Real read_real(const Reader& r, const toml::node& n, const std::string& key,
               Tolerance tolerance = Tolerance::Refused);

// The units a length may be written in (docs/scenarios.md, "Units"), and
// whether `units` (mechanism.units) is one of them.
const std::vector<std::string>& length_units();
bool is_length_unit(const std::string& units);

// A length: a number in the mechanism's units, or a string that may end
// in a unit ("800 mm", "0.8 m", "800 ± 0.05 mm") when mechanism.units is a
// length unit; the literal is converted exactly into mechanism.units
// ("0.8"), so every later reader (the echo, the certificate) sees a plain
// literal. A unit on a value that is not a length is refused by read_real.
Real read_length(const Reader& r, const toml::node& n, const std::string& key,
                 Tolerance tolerance = Tolerance::Refused);
// The literal text of a length converted as read_length does.
std::string length_in_units(const Reader& r, std::string_view text, const std::string& key);

// The most coordinates a point has (task.center, reference.center, a row
// of sweep.paper_centers): refused beyond this before any is read; the
// exact dimension is checked once the model is built.
constexpr std::size_t kMaxCoordinates = 3;

std::vector<Real> read_reals_at_most(const Reader& r, const toml::node& n, const std::string& key, std::size_t most,
                                     const std::string& why, Tolerance tolerance = Tolerance::Refused);
std::vector<Real> read_reals(const Reader& r, const toml::node& n, const std::string& key,
                             std::size_t count, const std::string& what,
                             Tolerance tolerance = Tolerance::Refused);
// The same, of lengths (read_length).
std::vector<Real> read_lengths_at_most(const Reader& r, const toml::node& n, const std::string& key, std::size_t most,
                                       const std::string& why, Tolerance tolerance = Tolerance::Refused);
std::vector<Real> read_lengths(const Reader& r, const toml::node& n, const std::string& key,
                               std::size_t count, const std::string& what,
                               Tolerance tolerance = Tolerance::Refused);
void require_positive(const Reader& r, const Real& x, const std::string& key);
void require_nonnegative(const Reader& r, const Real& x, const std::string& key);
// A value a parameter of that sign may take (parameters.hpp): > 0, >= 0 or any.
void require_sign(const Reader& r, Sign sign, const Real& x, const std::string& key);

}  // namespace dexcube::scenarios::detail
