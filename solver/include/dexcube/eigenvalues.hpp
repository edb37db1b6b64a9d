// The eigenvalues of a symmetric 3x3 in double precision, for the point
// evaluation (point_margins, the kappa criterion's margin): in closed form,
// without iterating (eigenvalues.cpp gives the method and why it stays
// accurate near repeated eigenvalues, where the plain trigonometric formula
// loses half the digits). Ascending, each within 8 u max |lambda| of the
// exact eigenvalue of the double matrix, u = 2^-53
// (tests/solver/eigenvalues_test.cpp, against MPFR); NaN for a matrix with
// a NaN or an infinite entry.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "dexcube/criterion.hpp"

namespace dexcube {

std::array<double, 3> eigenvalues(const Sym3<double>& m);

// The same for many matrices, out[i] = eigenvalues(m[i]) to the bit, in
// one vectorised pass (the batch point evaluation); min(m.size(),
// out.size()) of them.
void eigenvalues(std::span<const Sym3<double>> m, std::span<std::array<double, 3>> out);

// The same with the entries and the results one array each (n of each,
// no two overlapping), the layout the compiler vectorises (point_margins'
// batch builds M so).
struct Sym3Columns {
  const double *a00, *a01, *a02, *a11, *a12, *a22;
};
struct Ascending3Columns {
  double *lo, *mid, *hi;
};
void eigenvalues(const Sym3Columns& m, std::size_t n, const Ascending3Columns& out);

}  // namespace dexcube
