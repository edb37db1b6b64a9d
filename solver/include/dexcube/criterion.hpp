// The kinetostatic criterion psi_min <= psi_i <= psi_max in a form that
// needs no matrix inverse.
//
// psi_i are the singular values of J = A^{-1} B (paper §3.2). The squares
// 1/psi_i^2 are the eigenvalues of M = J^{-T} J^{-1} = A^T B^{-2} A, which
// are also those of B^{-1} A A^T B^{-1}, that is, the generalised eigenvalues
// of the pencil (A A^T, B^2). Inside the cylinders B^2 = diag(clearance_i)
// is positive definite, so with lo = 1/psi_max^2 and hi = 1/psi_min^2
//
//   all psi_i in [psi_min, psi_max]
//     <=>  P_lo = A A^T - lo B^2  is positive semidefinite, and
//          P_hi = hi B^2 - A A^T  is positive semidefinite
//
// (congruence by B^{-1}). Both are polynomial in the clearances and the
// Gram entries u_i . u_j, with diagonals L_i^2 - lo c_i and hi c_i - L_i^2.
// A point outside cylinder i has hi c_i - L_i^2 < 0, so the same test
// rejects it: no separate case for the geometric workspace is needed there.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>

#include "dexcube/interval.hpp"
#include "dexcube/mechanism.hpp"

namespace dexcube {

struct Criteria {
  Interval psi_min;  // enclosure of the scenario's lower bound
  Interval psi_max;  // enclosure of the scenario's upper bound
  // Actuator limits: W also requires joint_lo[i] <= q_i <= joint_hi[i] for
  // the mechanism's joints() coordinates q_i (rho_i for linear actuators),
  // each bound an enclosure of the scenario's literal. Absent: no limits.
  std::optional<std::array<Interval, 3>> joint_lo{};
  std::optional<std::array<Interval, 3>> joint_hi{};
  // Passive joint limits: W also requires passive_cosines(p)_i >= this for
  // every leg (the passive angle at most the limit whose cosine this
  // encloses). Absent: no limit.
  std::optional<Interval> passive_cos_min{};
  // Conditioning: W also requires kappa(J) = psi_3 / psi_1 <= this, an
  // enclosure of the scenario's literal (criteria/kappa.cpp). Absent: no
  // bound.
  std::optional<Interval> kappa_max{};

  // Whether W has criteria besides the psi pencils (constraint.hpp).
  bool has_constraints() const { return joint_lo || joint_hi || passive_cos_min || kappa_max; }

  // Bounds on the eigenvalues of M = (J J^T)^{-1}, enclosed.
  Interval lambda_lo() const { return Interval(1.0) / sqr(psi_max); }
  Interval lambda_hi() const { return Interval(1.0) / sqr(psi_min); }
};

// A symmetric 3x3 matrix by its upper triangle.
template <class T>
struct Sym3 {
  T a00, a01, a02, a11, a12, a22;
};

template <class T>
T det(const Sym3<T>& m) {
  // cofactor expansion along the first row
  return m.a00 * (m.a11 * m.a22 - sqr_of(m.a12)) - m.a01 * (m.a01 * m.a22 - m.a12 * m.a02) +
         m.a02 * (m.a01 * m.a12 - m.a11 * m.a02);
}

// det over a box with its gradient, by Jacobi's formula
//   grad det P = sum_ij cof_ij(P) grad P_ij,
// with the cofactors enclosed from the entries' value enclosures: for every
// x in the box, cof_ij(P(x)) lies in cof_ij(P(X)) and grad P_ij(x) in the
// dual's gradient part, so the result encloses grad det over X. Half the
// products of differentiating the cofactor expansion directly.
template <class T, int N>
Dual<T, N> det(const Sym3<Dual<T, N>>& m) {
  const T c00 = m.a11.v * m.a22.v - sqr_of(m.a12.v);
  const T c01 = m.a12.v * m.a02.v - m.a01.v * m.a22.v;
  const T c02 = m.a01.v * m.a12.v - m.a11.v * m.a02.v;
  const T c11 = m.a00.v * m.a22.v - sqr_of(m.a02.v);
  const T c12 = m.a01.v * m.a02.v - m.a00.v * m.a12.v;
  const T c22 = m.a00.v * m.a11.v - sqr_of(m.a01.v);
  Dual<T, N> r(m.a00.v * c00 + m.a01.v * c01 + m.a02.v * c02);
  // off-diagonal entries appear twice in the symmetric matrix
  const T t01 = c01 + c01, t02 = c02 + c02, t12 = c12 + c12;
  for (int k = 0; k < N; ++k) {
    r.d[k] = c00 * m.a00.d[k] + c11 * m.a11.d[k] + c22 * m.a22.d[k] + t01 * m.a01.d[k] +
             t02 * m.a02.d[k] + t12 * m.a12.d[k];
  }
  return r;
}

// Leading principal minors m1, m2 (m3 is det).
template <class T>
T minor1(const Sym3<T>& m) { return m.a00; }
template <class T>
T minor2(const Sym3<T>& m) { return m.a00 * m.a11 - sqr_of(m.a01); }

// P_lo = A A^T - lo B^2. T is the scalar of the evaluation (double,
// Interval or a dual over one), C that of the constants lo and L_i^2.
template <class T, class C>
Sym3<T> lower_pencil(const LegGram<T>& g, const std::array<C, 3>& length_sq, const C& lo) {
  return {T(length_sq[0]) - lo * g.clearance[0], g.gram[0], g.gram[1],
          T(length_sq[1]) - lo * g.clearance[1], g.gram[2], T(length_sq[2]) - lo * g.clearance[2]};
}

// P_hi = hi B^2 - A A^T.
template <class T, class C>
Sym3<T> upper_pencil(const LegGram<T>& g, const std::array<C, 3>& length_sq, const C& hi) {
  return {hi * g.clearance[0] - T(length_sq[0]), -g.gram[0], -g.gram[1],
          hi * g.clearance[1] - T(length_sq[1]), -g.gram[2], hi * g.clearance[2] - T(length_sq[2])};
}

// Point evaluation in double precision, for local solvers and sampling:
// the eigenvalues of M, the transmission factors psi, and signed margins.
struct PointMargins {
  bool in_cylinders = false;         // every clearance > 0
  std::array<double, 3> clearance{}; // L_i^2 - |q_i perp|^2
  std::array<double, 3> psi{};       // ascending; NaN outside the cylinders
  double lower = 0.0;                // min psi - psi_min  (>= 0 required)
  double upper = 0.0;                // psi_max - max psi  (>= 0 required)
  // With joint limits: min over i of q_i - joint_lo_i, joint_hi_i - q_i
  // and passive cosine_i - passive_cos_min (>= 0 required); +inf without
  // limits.
  double joints = std::numeric_limits<double>::infinity();
  // With kappa_max: 2 log(kappa_max / kappa) (>= 0 required); +inf without.
  double kappa = std::numeric_limits<double>::infinity();
  // min(lower, upper, joints, kappa), or the most negative clearance
  // (negated distance-like) outside the cylinders: >= 0 iff the point is
  // dextrous.
  double margin() const;
};

PointMargins point_margins(const Mechanism& mech, const Point& p, const Criteria& criteria);

// The same at many points: out[i] = point_margins(mech, p[i], criteria) to
// the bit, M's eigenvalues found a block of points at a time in one
// vectorised pass (eigenvalues.hpp), for Scenario.eval's 10^6 points;
// min(p.size(), out.size()) of them.
void point_margins(const Mechanism& mech, std::span<const Point> p, const Criteria& criteria,
                   std::span<PointMargins> out);

// M = |B|^{-1} A A^T |B|^{-1} at p in double precision, whose eigenvalues
// are 1/psi_i^2 (the matrix point_margins and the kappa criterion take
// apart), and 1/sqrt(clearance_i). Only the clearances when p is outside a
// cylinder.
struct TransmissionMatrix {
  bool in_cylinders = false;
  std::array<double, 3> clearance{};
  Sym3<double> m{};
  std::array<double, 3> inv_sqrt_clearance{};
};

TransmissionMatrix transmission_matrix(const Mechanism& mech, const Point& p);

}  // namespace dexcube
