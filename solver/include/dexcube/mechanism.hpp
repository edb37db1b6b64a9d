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
#include <optional>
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

// A family of machines over a box of design parameters theta (up to three;
// a tolerance makes L, R or r an interval), at one platform position p:
// what a mean-value form in theta needs (docs/method.md §7). A quantity f
// of the pencils then satisfies, for every machine theta of the family,
//   f(p, theta) in f(p, theta_c) + sum_j df/dtheta_j(p, Theta) (theta_j - theta_c_j),
// which keeps the correlation between the entries that the natural
// enclosure over the family loses (each occurrence of L varies on its own).
struct ParameterSlopes {
  LegGram<DualI> legs;                       // over the family; d[j] encloses d/dtheta_j
  std::array<DualI, 3> length_sq;            // L_i^2 over the family, with d/dtheta_j
  LegGram<Interval> center_legs;             // the machine at theta_c, a point of the box
  std::array<Interval, 3> center_length_sq;  // its L_i^2
  std::array<Interval, 3> deviation;         // theta_j - theta_c_j lies in deviation[j]
};

// A second-order form in theta at one platform position p, for where the
// first-order one of ParameterSlopes is too wide (its slopes, enclosed
// over the family, carry the dependency of the parameter's occurrences):
//   f(p, theta) in f(p, theta_c) + grad f(p, theta_c) . delta
//                  + 1/2 delta^T H f(p, Theta) delta,  delta = theta - theta_c,
// Taylor's theorem with the Lagrange remainder on the segment from theta_c.
// `over_family`: dual numbers in theta whose parts are dual numbers in
// theta (the outer d[i]'s d[j] encloses the second derivative).
struct ParameterTaylor {
  LegGram<Dual<DualI, 3>> over_family;
  std::array<Dual<DualI, 3>, 3> length_sq;
  LegGram<DualI> at_center;            // the machine theta_c, with d/dtheta_j there
  std::array<DualI, 3> center_length_sq;
  std::array<Interval, 3> deviation;
};

// The same over a box of platform positions X, for the gradients in p
// that the mean-value form over X takes (docs/method.md §7): the legs as
// dual numbers in p whose parts are themselves dual numbers in theta, so
// that for every x in X and every machine theta of the family
//   grad_p f(x, theta) in grad_p f(X, theta_c) + sum_j d(grad_p f)/dtheta_j(X, Theta) (theta_j - theta_c_j).
// The natural enclosure of grad_p f over X and the family lets each
// occurrence of a parameter vary on its own, which widens it by about the
// tolerance however small X is.
using DualDI = Dual<DualI, 3>;
struct ParameterGradientSlopes {
  LegGram<DualDI> legs;                 // over X and the family: d[k] in p_k, its d[j] in theta_j
  std::array<DualI, 3> length_sq;       // L_i^2 over the family, with d/dtheta_j
  LegGram<DualI> center_legs;           // the machine at theta_c over X, with d/dp_k
  std::array<Interval, 3> center_length_sq;
  std::array<Interval, 3> deviation;    // theta_j - theta_c_j lies in deviation[j]
};

// A box of positions as the variables of ParameterGradientSlopes: seeded in
// p_k over the family (`family`, whose parts are dual in theta) and for the
// centre machine (`centre`).
struct BoxVariables {
  Vec3<DualDI> family;
  Vec3<DualI> center;
};
inline BoxVariables box_variables(const Box& box) {
  BoxVariables v;
  for (int k = 0; k < 3; ++k) {
    v.family[k] = DualDI::variable(DualI(box[k]), k);
    v.center[k] = DualI::variable(box[k], k);
  }
  return v;
}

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

  // For a family whose parameters are wide intervals and whose legs the
  // model can differentiate in them: the slopes at p (every clearance at p
  // certainly positive for every machine, so that the legs are smooth in
  // theta). Empty otherwise; the verifier then uses the natural enclosure.
  virtual std::optional<ParameterSlopes> parameter_slopes(const Vec3<Interval>& p) const {
    (void)p;
    return std::nullopt;
  }
  // The second-order form at p, under the same condition as
  // parameter_slopes; empty otherwise.
  virtual std::optional<ParameterTaylor> parameter_taylor(const Vec3<Interval>& p) const {
    (void)p;
    return std::nullopt;
  }
  // The same over a box (every clearance over it certainly positive for
  // every machine); empty otherwise.
  virtual std::optional<ParameterGradientSlopes> parameter_gradient_slopes(const Box& box) const {
    (void)box;
    return std::nullopt;
  }
};

}  // namespace dexcube
