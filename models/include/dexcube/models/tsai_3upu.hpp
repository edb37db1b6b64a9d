// Tsai's translational 3-UPU (issue 20): three legs of variable length,
// each with a universal joint on the base, an actuated prismatic joint and
// a universal joint on the platform, which only translates.
//
// Leg i, with u_i = (cos phi_i, sin phi_i, 0), phi_i = 0, 120, 240 degrees
// (or the spec's azimuths):
//   base joint      b_i = R u_i
//   platform joint  p + a_i,  a_i = r u_i
//   leg vector      w_i = p + a_i - b_i = p + (r - R) u_i,  rho_i = |w_i|.
// Differentiating rho_i^2 = w_i . w_i gives A p' = B rho' with A's rows
// w_i^T and B = diag(rho_i) (docs/method.md §1, "Tsai's 3-UPU"). J = A^-1 B
// does not change when row i of A and of B is scaled by the same s_i;
// with s_i = 1 / rho_i the rows of A are the unit leg directions
// n_i = w_i / rho_i and B = I. That is the Mechanism concept's Gram form
// with L_i^2 = 1, clearance_i = 1 (= B_ii^2) and gram_ij = n_i . n_j, and
// psi_i, the singular values of J, are dimensionless.
//
// The clearance cannot vanish at the legs' singular points rho_i = 0
// without changing the pencil (B_ii^2 = 1 is forced by L_i^2 = 1): it is 1
// where n_i is defined, and an enclosure that may hold rho_i = 0 gives
// [0, 1], which is not certainly positive, so that no box where a leg may
// have length zero is called Inside (the verifier needs every clearance
// certainly positive). The workspace's boundary is the strokes
// rho_i in [rho_min, rho_max] ([limits] rho, required, rho_min > 0).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "dexcube/interval.hpp"
#include "dexcube/mechanism.hpp"
#include "dexcube/models/machine.hpp"

namespace dexcube {

struct TsaiSpec {
  std::string name = "tsai_3upu";
  Interval base_radius;      // R, enclosed from its literal
  Interval platform_radius;  // r
  // The legs' azimuths phi_i in radians, enclosed; absent: 0, 120 and 240
  // degrees, with their exact cosines and sines (1, -1/2, sqrt(3)/2 ...).
  std::optional<std::array<Interval, 3>> azimuth;
  // rho_max of each leg (the strokes' upper ends): p lies in the ball of
  // that radius about b_i - a_i, which bounds the workspace.
  std::array<Interval, 3> stroke_max;
};

// Throws std::invalid_argument when a radius is not a finite number >= 0
// (R > 0), or a stroke is not a finite number > 0. joints() are the leg
// lengths rho_i; passive_cosines() are cos of the angle between leg i and
// the downward vertical, -w_i[2] / rho_i (the universal joints' cone
// angle, the same at the base and at the platform, which stays parallel to
// the base).
std::unique_ptr<Mechanism> make_tsai_3upu(const TsaiSpec& spec);

// The mechanism with its description (machine.hpp): linear actuators (the
// legs' lengths), the working mode below the base, no cylinders, no exact
// check, det A and det B of the unscaled velocity equation for eval.
Machine make_machine(const TsaiSpec& spec);

}  // namespace dexcube
