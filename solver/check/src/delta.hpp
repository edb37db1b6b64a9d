// Clavel's Delta robot for the checker, written from docs/method.md §1
// ("Delta robot"), not from dexcube's models/delta.hpp.
//
// Leg i at phi_i = 0, 120, 240 degrees, u_i = (cos phi_i, sin phi_i, 0),
// v_i = z x u_i. With d_i = c_i - b_i = p + (r - R) u_i,
//   x = d_i . u_i = cos phi_i p_x + sin phi_i p_y + (r - R)   (u_i unit)
//   y = d_i . v_i = cos phi_i p_y - sin phi_i p_x,   z = p_z
//   Q = (x^2 + y^2 + z^2 + a^2 - f^2) / 2,   rho^2 = x^2 + z^2
//   B_ii^2 = a^2 rho^2 - Q^2   (leg i reaches p iff >= 0),   s = sqrt(B_ii^2)
//   a cos theta = (Q x - s z) / rho^2,   a sin theta = (-s x - Q z) / rho^2
// (the elbow-out mode: below the base, z < 0, the elbow's radial part
// a cos theta is the larger of the two solutions'). A's row i is the
// forearm w_i = c_i - e_i = (x - a cos theta) u_i + y v_i + (z + a sin theta) z,
// |w_i| = f, so the pencil of the linear machines applies with L_i = f and
// the clearance c_i = B_ii^2.
#pragma once

#include <array>

#include "interval.hpp"

namespace check {

struct DeltaGeometry {
  I rr;               // r - R
  I a, f;             // arm, forearm
  std::array<I, 3> cu, su;  // cos phi_i, sin phi_i
};

inline I lift(const I& x, const I&) { return x; }
inline D lift(const I& x, const D&) { return constant(x); }

// One leg's pieces at p (T = I or D).
template <class T>
struct DeltaLeg {
  T x, y, z, rho_sq, q, clearance;
};

template <class T>
DeltaLeg<T> delta_leg(const DeltaGeometry& g, std::size_t i, const std::array<T, 3>& p) {
  const T& like = p[0];
  DeltaLeg<T> l;
  l.x = g.cu[i] * p[0] + g.su[i] * p[1] + lift(g.rr, like);
  l.y = g.cu[i] * p[1] - g.su[i] * p[0];
  l.z = p[2];
  const T z2 = sqr(l.z);
  l.rho_sq = sqr(l.x) + z2;
  l.q = (l.rho_sq + sqr(l.y) + lift(sqr(g.a) - sqr(g.f), like)) * lift(I(0.5), like);
  l.clearance = sqr(g.a) * l.rho_sq - sqr(l.q);
  return l;
}

// a cos theta and a sin theta of the elbow-out mode, for s = sqrt(B_ii^2).
template <class T>
std::array<T, 2> delta_arm(const DeltaLeg<T>& l, const T& s) {
  return {(l.q * l.x - s * l.z) / l.rho_sq, -(s * l.x + l.q * l.z) / l.rho_sq};
}

// The forearm w_i in the world frame; every B_ii^2 must be > 0 on p.
template <class T>
std::array<T, 3> delta_forearm(const DeltaGeometry& g, std::size_t i, const DeltaLeg<T>& l) {
  const std::array<T, 2> arm = delta_arm(l, sqrt(l.clearance));
  const T radial = l.x - arm[0];
  const T vertical = l.z + arm[1];
  return {g.cu[i] * radial - g.su[i] * l.y, g.su[i] * radial + g.cu[i] * l.y, vertical};
}

// The forearm's vertical component u_i[2] = z + a sin theta.
template <class T>
T delta_forearm_z(const DeltaLeg<T>& l, const T& s) {
  return l.z + delta_arm(l, s)[1];
}

// The arm's joint coordinate t_i = tan(theta_i / 2) = a sin theta / (a + a
// cos theta) (docs/method.md §3), for s = sqrt(B_ii^2).
template <class T>
T delta_half_angle_tan(const DeltaGeometry& g, const DeltaLeg<T>& l, const T& s) {
  const std::array<T, 2> arm = delta_arm(l, s);
  return arm[1] / (lift(g.a, s) + arm[0]);
}

}  // namespace check
