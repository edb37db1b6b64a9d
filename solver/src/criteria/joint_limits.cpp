// The actuator limits joint_lo[i] <= q_i <= joint_hi[i] on the mechanism's
// joints() coordinates (rho_i for linear actuators, t_i = tan(theta_i / 2)
// for revolute ones), each bound an enclosure of the scenario's literal.
#include <cmath>
#include <limits>

#include "criteria.hpp"

namespace dexcube {
namespace {

class JointLimits final : public Constraint {
 public:
  ConstraintKind kind() const override { return ConstraintKind::JointLimit; }
  std::string_view name() const override { return "joint_limit"; }

  bool active(const Criteria& criteria) const override { return criteria.joint_lo || criteria.joint_hi; }

  // min over i of q_i - lo_i and hi_i - q_i, in the joints' unit.
  double margin(const Mechanism& mech, const Criteria& criteria, const Point& p) const override {
    double m = std::numeric_limits<double>::infinity();
    const Vec3<double> q = mech.joints(p);
    for (std::size_t i = 0; i < 3; ++i) {
      if (criteria.joint_lo) m = std::min(m, q[i] - mid((*criteria.joint_lo)[i]));
      if (criteria.joint_hi) m = std::min(m, mid((*criteria.joint_hi)[i]) - q[i]);
    }
    return m;
  }

  // (q_i - lo_i) / L and (hi_i - q_i) / L, L the first leg's length; -1
  // where a leg cannot reach p. Derivatives by the dual arithmetic over a
  // thin box: the midpoints are the double-precision values (nothing here
  // is trusted).
  void rows(const Mechanism& mech, const Criteria& criteria, const Point& p, MarginRows& out) const override {
    const Vec3<DualI> q = mech.joints(thin_variables(p));
    const double scale = 1.0 / std::sqrt(mid(mech.length_squared()[0]));
    for (std::size_t i = 0; i < 3; ++i) {
      const double qi = is_empty(q[i].v) ? std::numeric_limits<double>::quiet_NaN() : mid(q[i].v);
      if (criteria.joint_lo) add_row(out, qi - mid((*criteria.joint_lo)[i]), q[i], 1.0, scale, mech.dimension());
      if (criteria.joint_hi) add_row(out, mid((*criteria.joint_hi)[i]) - qi, q[i], -1.0, scale, mech.dimension());
    }
  }

  // Interval arithmetic on joints() over the box, which encloses q over
  // the part of the box inside the cylinders (the other points are not
  // dextrous anyway), so both answers are sound.
  Verdict verdict(const Mechanism& mech, const Criteria& criteria, const Box& box) const override {
    const Vec3<Interval> q = mech.joints(box);
    bool within = true;
    for (std::size_t i = 0; i < 3; ++i) {
      // no point of the box inside the cylinders: the pencils decide
      if (is_empty(q[i])) return Verdict::Unknown;
      if (criteria.joint_lo) {
        const Interval& lo = (*criteria.joint_lo)[i];
        if (q[i].sup() < lo.inf()) return Verdict::Outside;
        within = within && q[i].inf() >= lo.sup();
      }
      if (criteria.joint_hi) {
        const Interval& hi = (*criteria.joint_hi)[i];
        if (q[i].inf() > hi.sup()) return Verdict::Outside;
        within = within && q[i].sup() <= hi.inf();
      }
    }
    return within ? Verdict::Inside : Verdict::Unknown;
  }
};

}  // namespace

const Constraint& joint_limits() {
  static const JointLimits instance;
  return instance;
}

}  // namespace dexcube
