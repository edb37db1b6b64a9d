// Clavel's Delta robot: three revolute actuators at 0, 120 and 240 degrees
// about the vertical axis, each driving an arm whose elbow carries a
// parallelogram forearm to the platform (issue 12).
//
// Leg i, with u_i = (cos phi_i, sin phi_i, 0), phi_i = 0, 120, 240 degrees
// (the first towards +x) and v_i = z x u_i:
//   base joint      b_i = R u_i
//   elbow           e_i = b_i + a (cos theta_i u_i - sin theta_i z)
//   platform joint  c_i = p + r u_i,        |c_i - e_i| = f.
// With d_i = c_i - b_i = x u_i + y v_i + z z (x radial, y tangential),
// Q = (|d_i|^2 + a^2 - f^2) / 2 and rho^2 = x^2 + z^2, the constraint reads
// x cos theta - z sin theta = Q / a, so that, with s = sqrt(a^2 rho^2 - Q^2),
//   a cos theta = (Q x + sigma s z) / rho^2,  a sin theta = (sigma s x - Q z) / rho^2:
// square roots and one division, no trigonometry. sigma = -1 is the working
// mode with the elbow farther from the vertical axis when the platform is
// below the base (z < 0).
//
// Differentiating |c_i - e_i|^2 = f^2 gives A p' = B theta' with A's rows
// u_i = c_i - e_i (|u_i| = f) and B = diag(u_i . de_i/dtheta_i), and
// B_ii = -sigma s, so B_ii^2 = a^2 rho^2 - Q^2: a polynomial in p that is
// negative exactly where leg i cannot reach p. It plays the part of the
// linear machines' clearance (mechanism.hpp), so the pencil criterion of
// docs/method.md applies unchanged; psi then has units of length per
// radian.
#pragma once

#include <memory>
#include <string>

#include "dexcube/interval.hpp"
#include "dexcube/mechanism.hpp"
#include "dexcube/models/machine.hpp"

namespace dexcube {

struct DeltaSpec {
  std::string name = "delta";
  Interval base_radius;      // R, enclosed from its literal
  Interval platform_radius;  // r
  Interval arm_length;       // a, the actuated link
  Interval forearm_length;   // f, the parallelogram
};

// Throws std::invalid_argument when a length is not a finite number > 0.
// joints() of the result are t_i = tan(theta_i / 2) (an exact rational
// function of the square roots above, increasing in theta_i on (-pi, pi)),
// so that their enclosures need no trigonometric function: theta_i =
// 2 atan(t_i).
std::unique_ptr<Mechanism> make_delta(const DeltaSpec& spec);

// The mechanism with its description (machine.hpp): revolute actuators,
// the working mode below the base, no cylinders, no exact check.
Machine make_machine(const DeltaSpec& spec);

}  // namespace dexcube
