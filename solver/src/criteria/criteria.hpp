// The registered criteria's instances (one per file of this directory),
// for registry.cpp.
#pragma once

#include <cmath>

#include "dexcube/constraint.hpp"

namespace dexcube {

// p as dual variables over thin intervals: the derivatives the rows take.
inline Vec3<DualI> thin_variables(const Point& p) {
  return {DualI::variable(Interval(p[0]), 0), DualI::variable(Interval(p[1]), 1),
          DualI::variable(Interval(p[2]), 2)};
}

// The row value * unit with gradient sign * d' * unit (first `dim`
// coordinates); -1 with a zero gradient where the value is not finite
// (a leg cannot reach the point).
inline void add_row(MarginRows& out, double value, const DualI& d, double sign, double unit, int dim) {
  Point g{};
  const bool finite = std::isfinite(value);
  for (int k = 0; k < dim; ++k) g[static_cast<std::size_t>(k)] = finite ? sign * mid(d.d[k]) * unit : 0.0;
  out.add(finite ? value * unit : -1.0, g);
}

const Constraint& joint_limits();   // joint_limits.cpp
const Constraint& passive_limit();  // passive_limit.cpp
const Constraint& kappa_limit();    // kappa.cpp

}  // namespace dexcube
