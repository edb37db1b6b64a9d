// The mechanism concept the solver works with.
//
// A 3-leg translational PKM with linear actuators: leg i joins the carriage
// a_i, sliding along the unit direction e_i, to the platform point b_i, with
// |b_i - a_i| = L_i. With u_i = b_i - a_i and eta_i = u_i . e_i, the paper's
// eq. (2)-(3) give A p' = B rho' with A's rows u_i^T and B = diag(eta_i).
//
// The solver never needs A^{-1}. It needs, at a point p (or over a box),
//   clearance_i = L_i^2 - |q_i perp|^2  (>= 0 inside cylinder i; = eta_i^2)
//   gram_ij     = u_i . u_j             (i < j; gram_ii = L_i^2 exactly)
// from which criterion.hpp builds the pencil (A A^T, B^2) whose generalised
// eigenvalues are 1/psi_i^2. models/ implements this interface once, as a
// template over the scalar type, for double, Interval and their duals.
#pragma once

#include <array>
#include <string>

#include "dexcube/ball.hpp"
#include "dexcube/box.hpp"
#include "dexcube/dual.hpp"
#include "dexcube/interval.hpp"

namespace dexcube {

using DualD = Dual<double, 3>;
using DualI = Dual<Interval, 3>;
using DualB = Dual<Ball, 3>;

template <class T>
struct LegGram {
  std::array<T, 3> clearance;  // L_i^2 - |q_i perp|^2
  std::array<T, 3> gram;       // u_0.u_1, u_0.u_2, u_1.u_2
};

class Mechanism {
 public:
  virtual ~Mechanism() = default;

  virtual std::string name() const = 0;
  // 3, or 2 when all actuators are parallel to z and nothing depends on z.
  virtual int dimension() const = 0;
  // A box enclosing the geometric workspace (the intersection of the
  // cylinders); for dimension 2 its z is thin [0, 0].
  virtual Box workspace_bounds() const = 0;
  // L_i^2, enclosed.
  virtual std::array<Interval, 3> length_squared() const = 0;

  virtual LegGram<double> legs(const Vec3<double>& p) const = 0;
  virtual LegGram<Interval> legs(const Vec3<Interval>& p) const = 0;
  virtual LegGram<DualD> legs(const Vec3<DualD>& p) const = 0;
  virtual LegGram<DualI> legs(const Vec3<DualI>& p) const = 0;
  // The same enclosures in midpoint-radius arithmetic: faster, and as tight
  // on thin or narrow arguments (ball.hpp).
  virtual LegGram<Ball> legs(const Vec3<Ball>& p) const = 0;
  virtual LegGram<DualB> legs(const Vec3<DualB>& p) const = 0;

  // Inverse kinematics: actuator coordinates rho_i (NaN / empty outside).
  virtual Vec3<double> joints(const Vec3<double>& p) const = 0;
  virtual Vec3<Interval> joints(const Vec3<Interval>& p) const = 0;
  virtual Vec3<DualI> joints(const Vec3<DualI>& p) const = 0;

  // cos of each leg's passive joint angle, which the model defines (the
  // angle between a linear machine's leg and its actuator axis, the
  // Delta's forearm and the platform normal), for passive joint limits:
  // angle <= max iff cosine >= cos(max). NaN / empty where the leg cannot
  // reach p.
  virtual Vec3<double> passive_cosines(const Vec3<double>& p) const = 0;
  virtual Vec3<Interval> passive_cosines(const Vec3<Interval>& p) const = 0;
  virtual Vec3<DualI> passive_cosines(const Vec3<DualI>& p) const = 0;
};

}  // namespace dexcube
