// The exact second check of a certified cube: it lies in the geometric
// workspace, the intersection of the three leg cylinders of the PKM.
//
// The interval certifier proves the dextrous criterion on a box; this check
// decides, in exact arithmetic (CGAL: GMP rationals and the field Q(sqrt 3)),
// that every point of the box reaches every leg, independently of any
// floating-point rounding. A cylinder is convex, so an axis-aligned box lies
// in it iff all its corners do; the box endpoints are doubles, hence exact
// rationals, and the cylinder data are the literals of the scenario file
// (PkmSpec::exact), so no value is rounded anywhere in the decision.
//
// CGAL stays behind this header: only std and dexcube types appear here.
#pragma once

#include <array>
#include <cstddef>

#include "dexcube/box.hpp"
#include "dexcube/models/machine.hpp"  // ExactCylinder

namespace dexcube {

// Declared only: a caller that has a PkmSpec includes linear_pkm.hpp itself,
// and the rest (the scenarios' exact step) see only the machine description.
struct PkmSpec;

struct ExactCheckResult {
  // Every corner lies in every (closed) cylinder: decided exactly.
  bool inside = false;
  // When !inside: the cylinder and corner with the smallest (most negative)
  // clearance (on a tie the first corner, then the lowest cylinder, in the
  // order x fastest from the lower ends).
  int failing_cylinder = -1;
  std::array<double, 3> failing_corner{};
  // min over corners and cylinders of length^2 - dist^2 (squared units),
  // the exact minimum rounded to a double with a relative error of a few
  // ulps: for reports only, the verdict is `inside`.
  double min_clearance = 0.0;
  // 2^dimension: the corners in the first `dimension` coordinates.
  std::size_t corners_checked = 0;
};

// Decides whether `box` lies in the intersection of the cylinders of
// spec.exact. With dimension 2 (a planar machine, every axis z) only the x-y
// rectangle counts and box[2] is ignored; with dimension 3 all 8 corners do.
// Throws std::invalid_argument when !spec.has_exact, dimension is not 2 or
// 3, a cylinder depends on a coordinate the dimension ignores, the box is
// empty or unbounded in a checked coordinate, or a literal is malformed
// (also: zero denominator, length <= 0, factor sign not +-1, axis not 0-2).
ExactCheckResult exact_box_in_cylinders(const PkmSpec& spec, const Box& box, int dimension);

// The same from the cylinders alone (a machine's description, machine.hpp).
ExactCheckResult exact_box_in_cylinders(const std::array<ExactCylinder, 3>& cylinders, const Box& box,
                                        int dimension);

}  // namespace dexcube
