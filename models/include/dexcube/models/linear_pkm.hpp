// The family: three linear actuators, parallelogram legs of length L_i.
//
// Leg i: the carriage a_i = a0_i + rho_i e_i slides along the unit
// direction e_i; the leg ends at the platform point b_i = p + o_i. With
// q_i = p + o_i - a0_i (the spec's `offset` is o_i - a0_i),
//   u_i   = b_i - a_i = q_i perp + eta_i e_i,
//   eta_i = branch_i sqrt(L_i^2 - |q_i perp|^2),
//   rho_i = q_i . e_i - eta_i.
// The Orthoglide (orthogonal e_i) and the UraneSX (parallel e_i) are presets.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dexcube/box.hpp"
#include "dexcube/interval.hpp"
#include "dexcube/mechanism.hpp"
#include "dexcube/models/machine.hpp"

namespace dexcube {

struct LegSpec {
  Vec3<Interval> direction;  // e_i, a unit vector (enclosed)
  Vec3<Interval> offset;     // o_i - a0_i
  Interval length;           // L_i > 0
  int branch = +1;           // sign of eta_i = u_i . e_i: +1, carriage behind b_i
};

// How the legs depend on up to three design parameters theta_j (the
// UraneSX's L, R and r; the Orthoglide's L): linearly, leg i's offset being
// sum_j theta_j offset_slope[i][j] and its length sum_j theta_j
// length_slope[i][j], for every theta in `box`. With a tolerance `box` is
// wide and the verifier takes a mean-value form in theta (docs/method.md
// §7); count 0 describes nothing (custom machines), and the verifier keeps
// the natural enclosure over the family.
struct PkmParameters {
  int count = 0;
  std::array<Interval, 3> box{};
  std::array<std::array<Vec3<Interval>, 3>, 3> offset_slope{};  // [leg][j]
  std::array<std::array<Interval, 3>, 3> length_slope{};        // [leg][j]
};

struct PkmSpec {
  std::string name;
  std::array<LegSpec, 3> legs;
  // The legs' dependence on the design parameters (legs[i] encloses it
  // over parameters.box).
  PkmParameters parameters;
  // Present when every direction is a coordinate axis and every parameter
  // came from a decimal or rational literal.
  bool has_exact = false;
  // The legs carry toleranced parameters (intervals wider than a literal's
  // enclosure) and `exact` describes the nominal machine only.
  bool exact_is_nominal = false;
  std::array<ExactCylinder, 3> exact;
};

// The Orthoglide: e_i the coordinate axes, isotropic at the origin where
// every leg is aligned with its actuator (paper §2). `leg_length` is a
// decimal or rational literal.
PkmSpec orthoglide_spec(const std::string& leg_length);

// The same from an enclosure, which may be a whole interval of leg
// lengths (a tolerance): the legs only, has_exact false.
PkmSpec orthoglide_spec(const Interval& leg_length);

// The UraneSX: all e_i = z, base points at radius R and platform points at
// radius r, at 0, 120 and 240 degrees with the first on +x (paper §2, §4.2).
PkmSpec uranesx_spec(const std::string& leg_length, const std::string& big_r,
                     const std::string& small_r);

// The same from enclosures, which may be whole intervals (tolerances): the
// legs only, has_exact false. Each leg's offset encloses (r - R)(cos, sin)
// for every R and r in theirs.
PkmSpec uranesx_spec(const Interval& leg_length, const Interval& big_r, const Interval& small_r);

// Builds the mechanism; throws std::invalid_argument naming the leg and
// what is wrong (non-unit direction, L <= 0, branch not +-1, ...).
std::unique_ptr<Mechanism> make_mechanism(const PkmSpec& spec);

// The mechanism with its description (machine.hpp): linear actuators, the
// legs' cylinders, spec.exact when spec.has_exact, det A and det B.
Machine make_machine(const PkmSpec& spec);

}  // namespace dexcube
