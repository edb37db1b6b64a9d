// The criteria of the dextrous workspace W besides the psi pencils, one
// type each.
//
// W is where every criterion holds. The psi bounds are the verifier's core
// (criterion.hpp, verify.hpp): their pencils also carry W's geometry (the
// cylinders, or the Delta's reach), and the verifier's inherited gradients
// and forecasts are built around them. Every other criterion is a
// Constraint: the actuator limits (joint_limits.cpp), the passive joint
// limits (passive_limit.cpp) and the conditioning number kappa (kappa.cpp),
// each in its own file under solver/src/criteria/, listed once in
// registry.cpp. Its data is a field of Criteria, read by the scenario
// loader.
//
// A constraint gives what each consumer needs, and the consumers iterate
// the list (for_each_constraint) instead of knowing the criteria:
//   kind()    which criterion it is (which field of PointMargins its
//             margin is);
//   margin()  at a point in double precision, >= 0 iff it holds there, of
//             order one (for proposals, witnesses, sampling and which
//             criterion binds); margin_given() the same from the
//             eigenvalues point_margins has already found there;
//   rows()    the same as smooth functions with their gradients, for the
//             local max-min solve (their minimum is margin());
//   verdict() over a box: Inside when every point of the box meets it,
//             Outside when none does, Unknown otherwise; rigorous
//             (outward-rounded interval arithmetic).
// A box is Inside W when the pencils and every active constraint say
// Inside, Outside when any says Outside (apply_constraints, verify.hpp).
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include "dexcube/box.hpp"
#include "dexcube/criterion.hpp"
#include "dexcube/mechanism.hpp"

namespace dexcube {

// Three-valued answer; deliberately not convertible to bool.
enum class Verdict {
  Inside,   // every point of the box meets the criterion (is dextrous)
  Outside,  // no point of the box does
  Unknown,  // neither could be proven
};

const char* to_string(Verdict v);

// Smooth margins with their gradients, at most kCapacity (six actuator
// limits, three passive limits, kappa, and room to spare).
struct MarginRows {
  static constexpr int kCapacity = 12;
  int count = 0;
  std::array<double, kCapacity> g{};
  std::array<Point, kCapacity> gradient{};
  void add(double value, const Point& grad) {
    if (count == kCapacity) return;  // never reached by the registered criteria
    g[static_cast<std::size_t>(count)] = value;
    gradient[static_cast<std::size_t>(count)] = grad;
    ++count;
  }
};

// The registered criteria (registry.cpp), for what a consumer keeps apart:
// point_margins puts kappa's margin in PointMargins::kappa and the limits'
// in PointMargins::joints.
enum class ConstraintKind {
  PassiveLimit,  // passive_limit.cpp
  JointLimit,    // joint_limits.cpp
  Kappa,         // kappa.cpp
};

class Constraint {
 public:
  virtual ~Constraint() = default;
  virtual ConstraintKind kind() const = 0;
  // Its name for the binding constraint and the JSON: "joint_limit",
  // "passive_limit", "kappa".
  virtual std::string_view name() const = 0;
  // Whether `criteria` asks for it at all.
  virtual bool active(const Criteria& criteria) const = 0;
  // At p, >= 0 iff it holds (double precision, relative scale); -1 or
  // below where it is not defined (a leg cannot reach p).
  virtual double margin(const Mechanism& mech, const Criteria& criteria, const Point& p) const = 0;
  // margin() at p inside the cylinders, given the eigenvalues `lambda`
  // (ascending) of M = transmission_matrix(mech, p).m there, which a
  // criterion of the spectrum (kappa) then does not compute again. The
  // same number as margin(); by default margin() itself.
  virtual double margin_given(const Mechanism& mech, const Criteria& criteria, const Point& p,
                              const std::array<double, 3>& /*lambda*/) const {
    return margin(mech, criteria, p);
  }
  // Its smooth pieces at p with their gradients (z part 0 for dimension 2).
  virtual void rows(const Mechanism& mech, const Criteria& criteria, const Point& p, MarginRows& out) const = 0;
  // Over `box`, rigorous.
  virtual Verdict verdict(const Mechanism& mech, const Criteria& criteria, const Box& box) const = 0;
};

// The registered constraints, in a fixed order (registry.cpp).
struct ConstraintList {
  const Constraint* const* first;
  const Constraint* const* last;
  const Constraint* const* begin() const { return first; }
  const Constraint* const* end() const { return last; }
};
ConstraintList registered_constraints();

// Calls f(constraint) for each registered constraint `criteria` asks for.
template <class F>
void for_each_constraint(const Criteria& criteria, F&& f) {
  for (const Constraint* c : registered_constraints()) {
    if (c->active(criteria)) f(*c);
  }
}

// The smallest margin of the active constraints at p (+inf when none is).
inline double constraint_margin(const Mechanism& mech, const Criteria& criteria, const Point& p) {
  double m = std::numeric_limits<double>::infinity();
  for_each_constraint(criteria, [&](const Constraint& c) { m = std::min(m, c.margin(mech, criteria, p)); });
  return m;
}

// The active constraint with the smallest margin at p, or nullptr when
// none is active.
const Constraint* most_violated(const Mechanism& mech, const Criteria& criteria, const Point& p);

}  // namespace dexcube
