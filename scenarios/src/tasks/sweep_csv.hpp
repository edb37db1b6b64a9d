// The --csv table of a sweep and of a design map, in one layout: for each
// swept parameter its value as a number and the literal written (and, for
// offsets, the offset as a number and as written), then the results. Every
// value column is a number (or empty), so pandas.read_csv, numpy's
// genfromtxt(names=True) and Python's csv module read it with no options.
// docs/scenarios.md, "Sweeps".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dexcube/largest_cube.hpp"
#include "dexcube/scenarios/scenario.hpp"

namespace dexcube::scenarios {

// One swept parameter as the table names it.
struct CsvAxis {
  std::string parameter;  // "mechanism.base_radius"
  bool offsets = false;   // the points were given as offsets: two more columns
};

// "base_radius" for mechanism.base_radius, "criteria_psi_max" for
// criteria.psi_max, "leg_0_offset_1" for mechanism.leg[0].offset[1]: a
// name that is an identifier, which genfromtxt(names=True) keeps as it is;
// "machines_1_base_radius" for a comparison's compare.machines[1].mechanism.base_radius.
std::string csv_column_name(const std::string& parameter);

// The parameter columns, each followed by a comma: the header's, and one
// row's (per axis its value and what was written).
std::string csv_axis_header(const std::vector<CsvAxis>& axes);
std::string csv_axis_cells(const std::vector<CsvAxis>& axes, const std::vector<const Real*>& values,
                           const std::vector<const Real*>& given);

class SweepCsv {
 public:
  explicit SweepCsv(std::vector<CsvAxis> axes);
  // One point: per axis its value and what was written (the offset for an
  // axis of offsets, else the value again), then its result.
  void add_row(const std::vector<const Real*>& values, const std::vector<const Real*>& given,
               const LargestCubeResult& r, std::optional<double> paper);
  const std::string& text() const { return text_; }

 private:
  std::vector<CsvAxis> axes_;
  std::string text_;
};

}  // namespace dexcube::scenarios
