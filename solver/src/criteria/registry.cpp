// The registered constraints of W besides the psi pencils (constraint.hpp):
// a new criterion is its file in this directory plus one line here.
#include "dexcube/constraint.hpp"

#include "criteria.hpp"

namespace dexcube {

ConstraintList registered_constraints() {
  // The passive limits first: the verifier has always tried them before
  // the actuator limits, and an Outside from either ends the test.
  static const Constraint* const list[] = {&passive_limit(), &joint_limits(), &kappa_limit()};
  return {std::begin(list), std::end(list)};
}

const Constraint* most_violated(const Mechanism& mech, const Criteria& criteria, const Point& p) {
  const Constraint* worst = nullptr;
  double lowest = 0.0;
  for_each_constraint(criteria, [&](const Constraint& c) {
    const double m = c.margin(mech, criteria, p);
    if (worst == nullptr || m < lowest) {
      worst = &c;
      lowest = m;
    }
  });
  return worst;
}

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Inside: return "inside";
    case Verdict::Outside: return "outside";
    case Verdict::Unknown: return "unknown";
  }
  return "unknown";
}

}  // namespace dexcube
