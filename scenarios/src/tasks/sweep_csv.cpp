#include "sweep_csv.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "dexcube/scenarios/output.hpp"
#include "solve_parts.hpp"

namespace dexcube::scenarios {

namespace {

// The shortest decimal that reads back as the same double ("0.1", not
// "0.10000000000000001"); "inf" for an unproven bound.
std::string number(double x) { return fmt::format("{}", x + 0.0); }

// A field as RFC 4180 quotes it, only when it must be.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string csv_column_name(const std::string& parameter) {
  std::string out;
  for (char c : short_key(parameter)) {
    const bool word = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (word) {
      out += c;
    } else if (!out.empty() && out.back() != '_') {
      out += '_';
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

SweepCsv::SweepCsv(std::vector<CsvAxis> axes) : axes_(std::move(axes)) {
  for (const CsvAxis& a : axes_) {
    const std::string name = csv_column_name(a.parameter);
    text_ += name + "," + name + "_literal,";
    if (a.offsets) text_ += name + "_offset," + name + "_offset_literal,";
  }
  text_ += "center_x,center_y,center_z,edge,edge_upper,paper,termination,seconds\n";
}

void SweepCsv::add_row(const std::vector<const Real*>& values, const std::vector<const Real*>& given,
                       const LargestCubeResult& r, std::optional<double> paper) {
  if (values.size() != axes_.size() || given.size() != axes_.size()) {
    throw std::logic_error("SweepCsv::add_row: one value and one given per axis");
  }
  for (std::size_t k = 0; k < axes_.size(); ++k) {
    text_ += number(nearest_double(*values[k])) + "," + field(values[k]->literal) + ",";
    if (axes_[k].offsets) text_ += number(nearest_double(*given[k])) + "," + field(given[k]->literal) + ",";
  }
  const std::optional<Point>& c = r.center;
  text_ += fmt::format("{},{},{},{},{},{},{},{:.6g}\n", c ? number((*c)[0]) : "", c ? number((*c)[1]) : "",
                       c && r.dimension == 3 ? number((*c)[2]) : "", number(r.edge), number(r.edge_upper),
                       paper ? number(*paper) : "", to_string(r.termination), r.stats.seconds);
}

}  // namespace dexcube::scenarios
