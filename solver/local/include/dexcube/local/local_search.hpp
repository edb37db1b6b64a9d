// Local (non-rigorous) optimisation for the largest-cube search: proposals
// for the certifier and candidate witnesses for the upper bound. Everything
// here is double precision and heuristic; nothing it returns is trusted
// without a verify() or certify_inside() on top.
//
// The backends (NLopt's SLSQP, Ipopt) stay behind this header: it exposes
// only dexcube types.
#pragma once

#include <array>
#include <cstddef>

#include "dexcube/box.hpp"
#include "dexcube/constraint.hpp"
#include "dexcube/criterion.hpp"
#include "dexcube/deadline.hpp"
#include "dexcube/mechanism.hpp"

namespace dexcube::local {

enum class Backend { Nlopt, Ipopt };

// The largest psi_max a proposal model should use (or 16 psi_min, when
// larger), and the criteria with psi_max clamped to it. Near a parallel singularity (det A = 0, psi_3
// unbounded) the points beyond psi_max form a wall about 1/psi_max thick.
// Much beyond 1e3 the functions below cannot see it: the invariant
// det(D P_lo D) is negative there by at most about 1/psi_max^2, under the
// subproblems' feasibility tolerance, and near DBL_MAX the log-margin
// log lambda_min + 2 log psi_max is positive at every point that double
// can tell from the singularity. A cube across the wall is not dextrous
// (beyond it psi is in range again), and the certifier can neither prove
// nor refute it. A smaller psi_max only makes proposals more cautious;
// the certifier, which uses the scenario's enclosure, decides.
inline constexpr double kModelPsiMax = 1e3;
Criteria model_criteria(const Criteria& criteria);

// The criterion as two functions that are smooth where the extreme
// eigenvalues of M = (J J^T)^{-1} are simple (criterion.hpp):
//   g_lo = log lambda_min(M) - log(1/psi_max^2)   (>= 0: psi_max respected)
//   g_hi = log(1/psi_min^2) - log lambda_max(M)   (>= 0: psi_min respected)
// Outside a cylinder both are -50 + (the most negative clearance).
struct SmoothMargins {
  std::array<double, 2> g{};
  std::array<Point, 2> gradient{};  // d g_j / d p (z part is 0 for dimension 2)
  double margin() const { return g[0] < g[1] ? g[0] : g[1]; }
};

SmoothMargins smooth_margins(const Mechanism& mech, const Criteria& criteria, const Point& p);

// The criterion as six polynomials that stay smooth where eigenvalues
// coincide (the non-smooth optima of the max-min problem, where psi_max is
// active on two equal singular values): with D = diag(1 / L_i), D P_lo D
// and D P_hi D are semidefinite iff the coefficients e1 (trace), e2 (sum of
// the principal 2x2 minors) and e3 (determinant) of each are >= 0.
// e[0..2] for P_lo, e[3..5] for P_hi. Outside a cylinder all six are
// -1 + the most negative relative clearance.
struct PencilInvariants {
  std::array<double, 6> e{};
  std::array<Point, 6> gradient{};
};

PencilInvariants pencil_invariants(const Mechanism& mech, const Criteria& criteria, const Point& p);

// The criteria of `criteria` besides the psi pencils (actuator and passive
// limits, kappa: constraint.hpp) as smooth functions >= 0 at p, with
// their gradients, each type's rows in the registry's order; count = 0
// without such criteria. The count does not depend on p.
MarginRows constraint_rows(const Mechanism& mech, const Criteria& criteria, const Point& p);

// min(g_lo, g_hi) alone, without derivatives.
double margin_value(const Mechanism& mech, const Criteria& criteria, const Point& p);

struct WorstPoint {
  Point point{};
  double margin = 0.0;  // min(g_lo, g_hi) at point
  std::size_t evaluations = 0;
};

// An approximate minimiser of the margin over a box (first dimension()
// coordinates): a 3^dim (or 5^dim when `fine`) grid of starts, then local
// descents from the lowest few. Returns at once, without descending, when
// a start already has margin < good_enough (a search for any point outside
// W can stop at the first one). `descents` local descents start from the
// lowest grid points (0: the grid alone).
WorstPoint worst_point(const Mechanism& mech, const Criteria& criteria, const Box& box,
                       Backend backend, bool fine = false, double good_enough = -1e300,
                       int descents = 2);

struct LocalCubeOptions {
  Backend backend = Backend::Nlopt;
  Box region{};           // centres are kept in here
  int max_exchanges = 25; // outer iterations of the exchange method
  // Checked before each subproblem: once passed, the cube reached so far
  // is returned (a proposal like any other; the certifier decides).
  Deadline deadline{};
};

struct LocalCube {
  Point center{};
  double half_edge = 0.0;  // approximate h*(center)
  bool converged = false;  // the worst point of the final cube has margin >= -1e-8
  std::size_t evaluations = 0;
};

// The exchange method for the semi-infinite program
//   max h  s.t.  c + h s in W  for all s in [-1, 1]^dim,
// each point's membership written as the six pencil invariants >= 0
// (epigraph form, exact first derivatives by forward-mode AD),
// started from `start`: solve the program over a finite set S of relative
// points (corners, edge midpoints, face centres), add the worst point of
// the cube found by worst_point(), repeat.
LocalCube local_largest_cube(const Mechanism& mech, const Criteria& criteria, const Point& start,
                             const LocalCubeOptions& options);

}  // namespace dexcube::local
