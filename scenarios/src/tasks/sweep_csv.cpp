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
  // A comparison's machine parameter, compare.machines[1].mechanism.base_radius: machines_1_base_radius.
  std::string name = short_key(parameter);
  const std::string machines = "compare.machines[", mechanism = "].mechanism.";
  if (name.rfind(machines, 0) == 0 && name.find(mechanism) != std::string::npos) {
    const std::size_t at = name.find(mechanism);
    name = "machines_" + name.substr(machines.size(), at - machines.size()) + "_" + name.substr(at + mechanism.size());
  }
  for (char c : name) {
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

std::string csv_axis_header(const std::vector<CsvAxis>& axes) {
  std::string out;
  for (const CsvAxis& a : axes) {
    const std::string name = csv_column_name(a.parameter);
    out += name + "," + name + "_literal,";
    if (a.offsets) out += name + "_offset," + name + "_offset_literal,";
  }
  return out;
}

std::string csv_axis_cells(const std::vector<CsvAxis>& axes, const std::vector<const Real*>& values,
                           const std::vector<const Real*>& given) {
  if (values.size() != axes.size() || given.size() != axes.size()) {
    throw std::logic_error("csv_axis_cells: one value and one given per axis");
  }
  std::string out;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    out += number(nearest_double(*values[k])) + "," + field(values[k]->literal) + ",";
    if (axes[k].offsets) out += number(nearest_double(*given[k])) + "," + field(given[k]->literal) + ",";
  }
  return out;
}

SweepCsv::SweepCsv(std::vector<CsvAxis> axes) : axes_(std::move(axes)) {
  text_ = csv_axis_header(axes_) + "center_x,center_y,center_z,edge,edge_upper,paper,termination,seconds\n";
}

void SweepCsv::add_row(const std::vector<const Real*>& values, const std::vector<const Real*>& given,
                       const LargestCubeResult& r, std::optional<double> paper) {
  text_ += csv_axis_cells(axes_, values, given);
  const std::optional<Point>& c = r.center;
  text_ += fmt::format("{},{},{},{},{},{},{},{:.6g}\n", c ? number((*c)[0]) : "", c ? number((*c)[1]) : "",
                       c && r.dimension == 3 ? number((*c)[2]) : "", number(r.edge), number(r.edge_upper),
                       paper ? number(*paper) : "", to_string(r.termination), r.stats.seconds);
}

}  // namespace dexcube::scenarios
