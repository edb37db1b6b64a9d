// Tsai's translational 3-UPU for the checker, written from docs/method.md
// §1 ("Tsai's 3-UPU"), not from dexcube's models/tsai_3upu.hpp.
//
// Leg i at phi_i = 0, 120, 240 degrees, u_i = (cos phi_i, sin phi_i, 0):
// base joint R u_i, platform joint p + r u_i, leg vector
//   w_i = p + (r - R) u_i,   rho_i = |w_i|   (the actuated leg length).
// A p' = B rho' with A's rows w_i and B = diag(rho_i). The checker tests
// the pencil of that velocity equation as it stands, (A A^T, B^2):
//   P_lo = W - lo diag(c),  P_hi = hi diag(c) - W,
//   W_ij = w_i . w_j,  c_i = rho_i^2 = W_ii,
// polynomial in p. Where every rho_i > 0 it is congruent, by diag(rho_i),
// to the pencil of the unit leg directions (the solver's form, L_i = 1,
// B = I), so it has the same inertia, and its determinants have the same
// signs: c_i > 0 plays the part of the linear machines' clearance.
#pragma once

#include <array>
#include <cstddef>

#include "interval.hpp"

namespace check {

struct TsaiGeometry {
  I rr;                     // r - R
  std::array<I, 3> cu, su;  // cos phi_i, sin phi_i
};

inline I tsai_plus(const I& a, const I& c) { return a + c; }
inline D tsai_plus(const D& a, const I& c) { return {a.v + c, a.d}; }

// w_i at p (T = I or D).
template <class T>
std::array<T, 3> tsai_leg(const TsaiGeometry& g, std::size_t i, const std::array<T, 3>& p) {
  return {tsai_plus(p[0], g.rr * g.cu[i]), tsai_plus(p[1], g.rr * g.su[i]), p[2]};
}

// rho_i^2 = |w_i|^2; each coordinate occurs once, so over a box the natural
// extension is the exact range (up to rounding).
template <class T>
T tsai_rho_sq(const std::array<T, 3>& w) {
  T s = sqr(w[0]) + sqr(w[1]);
  return s + sqr(w[2]);
}

}  // namespace check
