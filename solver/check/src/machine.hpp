// The machines and the criterion, written for the checker from
// docs/method.md §1-§2 (not from dexcube's models/ or solver/).
//
// Leg i: unit actuator direction e_i, offset o_i - a0_i, length L_i, branch
// +-1. With q_i = p + offset_i, q_i perp its part perpendicular to e_i,
//   c_i   = L_i^2 - |q_i perp|^2                (clearance; cylinder i: c_i >= 0)
//   u_i   = q_i perp + branch_i sqrt(c_i) e_i
//   G_ij  = u_i . u_j  (G_ii = L_i^2)
//   P_lo  = G - lo diag(c),   P_hi = hi diag(c) - G,
//   lo = 1 / psi_max^2, hi = 1 / psi_min^2,
// and p is in W iff p is inside every cylinder and P_lo, P_hi are
// positive semidefinite.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "delta.hpp"
#include "interval.hpp"
#include "tsai.hpp"

namespace check {

struct Leg {
  std::array<I, 3> e;
  std::array<I, 3> offset;
  I length;
  int branch = 1;
  int axis = -1;       // k when e = +-(unit vector k) exactly, else -1
  double axis_sign = 1.0;
};

// [limits] rho (certificate version 2): W is then also restricted to
// rho_i in [lo_i, hi_i], with the actuator coordinate (docs/method.md §1)
//   rho_i = q_i . e_i - eta_i,   eta_i = branch_i sqrt(c_i).
struct RhoLimits {
  std::array<I, 3> lo, hi;  // enclosures of the literals
};

// [limits] theta of the Delta (version 2): W is then also restricted to
// theta_i in [min_i, max_i], i.e. t_i = tan(theta_i / 2) in [lo_i, hi_i]
// with lo_i, hi_i enclosures of tan(min_i / 2), tan(max_i / 2) (t is
// increasing in theta on (-pi, pi)).
struct ThetaLimits {
  std::array<I, 3> lo, hi;
};

struct Machine {
  std::array<Leg, 3> legs;  // the linear machines
  // The Delta robot (delta.hpp) instead of legs. Its W is also restricted
  // to its working mode: the elbow-out solution, at or below the base
  // plane (z <= 0), where that solution is the elbow-out one.
  std::optional<DeltaGeometry> delta;
  // Tsai's 3-UPU (tsai.hpp) instead of legs. Its W is also restricted to
  // its working mode below the base (z <= 0; at z = 0 every w_i is
  // horizontal, A is singular and no point is dextrous), and it needs rho
  // limits with rho_min > 0 (they bound its workspace).
  std::optional<TsaiGeometry> tsai;
  int dim = 3;  // 2 when every e_i = +-z: nothing depends on z (boxes have z = 0)
  I lo, hi;     // 1 / psi_max^2, 1 / psi_min^2
  std::optional<RhoLimits> rho;
  std::optional<ThetaLimits> theta;  // the Delta only
  // [limits] passive: an enclosure of cos(max), max in (0, pi/2). W is then
  // also restricted to every passive angle <= max, i.e. its cosine >= cos(max)
  // (docs/method.md §3): cos beta_i = sqrt(c_i) / L_i for a linear leg
  // against its actuator axis, cos gamma_i = -u_i[2] / f for the Delta's
  // forearm against the platform normal.
  std::optional<I> passive_cos;
  // [criteria] kappa: an enclosure of kappa_max^2. W is then also
  // restricted to kappa(J) = psi_3 / psi_1 <= kappa_max (docs/method.md §3).
  std::optional<I> kappa_sq;
};

// An axis-aligned box; for dim 2 only x and y are used (z is 0).
struct Box {
  std::array<double, 3> lo{0.0, 0.0, 0.0};
  std::array<double, 3> hi{0.0, 0.0, 0.0};
};

bool operator==(const Box& a, const Box& b);

// Sets each leg's axis and the dimension; false with a reason when a
// direction is not a unit vector or parallel legs are not along z.
bool finish_machine(Machine& m, std::string& why);

// Proven: every point of the box is in W (the cylinders strictly, det P_lo
// and det P_hi certainly positive on the box, both pencils positive
// definite at the box's midpoint, so by continuity everywhere; with rho
// limits, every rho_i certainly within them on the box).
bool inside(const Machine& m, const Box& x);

// Proven as inside() is, with the pencils' positive definiteness over the
// whole box shown from their entries' enclosures by a perturbation bound
// (machine.cpp) instead of their determinants and the midpoint: looser
// in x, and far tighter where the entries depend on interval parameters
// (a tolerance certificate's family of machines).
bool inside_entrywise(const Machine& m, const Box& x);

// Proven: no point of the box is in W (outside a cylinder, or a principal
// minor of P_lo or P_hi certainly negative on the whole box, or some rho_i
// certainly beyond a limit at every point of the box inside cylinder i).
bool outside(const Machine& m, const Box& x);

// The same, bisecting the box up to `depth` times when undecided.
bool inside_by_bisection(const Machine& m, const Box& x, int depth);
bool outside_by_bisection(const Machine& m, const Box& x, int depth);

// Proven: for every centre c in the box, a f_1(c) + b f_2(c) < 0, where
// f_j(c) = det P_j(c + h s_j) (P_j = P_lo for pencil 0, P_hi for 1), so at
// each centre one of the points c + h s_j is not in W. Bisects up to
// `depth` times.
bool pair_holds(const Machine& m, const Box& c, const std::array<std::array<double, 3>, 2>& s, double h,
                const std::array<int, 2>& pencils, const std::array<double, 2>& weights, int depth);

// Enclosures of rho_i over the part of the box inside cylinder i (empty
// when no point of the box is): the natural extension, intersected with
// the mean-value form where c_i > 0 on the whole box.
std::array<I, 3> rho_enclosure(const Machine& m, const Box& x);

// Enclosures over the box, for the tests (tests/check/): the clearances
// c_i (B_ii^2 for the Delta), the pencil P_lo (which 0) or P_hi (1) by
// its natural extension (every c_i must be > 0 on the box), and its
// determinant as the inside test takes it (natural extension intersected
// with the mean-value form).
std::array<I, 3> clearance_enclosure(const Machine& m, const Box& x);
std::array<std::array<I, 3>, 3> pencil_enclosure(const Machine& m, const Box& x, int which);
I det_pencil_enclosure(const Machine& m, const Box& x, int which);

// The Delta's t_i over the part of the box that leg i reaches (empty when
// it reaches none of it): the natural extension, intersected with the
// mean-value form where B_ii^2 > 0 on the whole box.
std::array<I, 3> half_angle_enclosure(const Machine& m, const Box& x);

// With a passive limit: for each leg, an enclosure of a margin that is >= 0
// exactly where the passive angle is within the limit, over the part of the
// box the leg reaches (empty when none): c_i - L_i^2 cos^2(max) for a
// linear leg (cos beta_i >= cos(max) > 0, squared), -u_i[2] - f cos(max) for
// the Delta. Natural extension intersected with the mean-value form where
// the leg reaches the whole box.
std::array<I, 3> passive_margin_enclosure(const Machine& m, const Box& x);

// The box c + h s, outward rounded.
Box shifted(const Box& c, double h, const std::array<double, 3>& s, int dim);

// Bounds of the cylinders' intersection from the axis-aligned legs: every
// point of W has lo_k <= p_k <= hi_k (infinite when no leg bounds p_k).
Box workspace_bounds(const Machine& m);

// Bisects x at the midpoint 0.5 * (lo + hi) (rounded to nearest, as the
// solver's mid()) of coordinate k.
std::array<Box, 2> bisect(const Box& x, int k);
int widest(const Box& x, int dim);

}  // namespace check
