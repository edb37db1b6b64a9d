// The passive joint limits: every leg's passive angle at most the limit,
// i.e. its cosine (Mechanism::passive_cosines) at least passive_cos_min, an
// enclosure of the cosine of the scenario's limit.
#include <cmath>
#include <limits>

#include "criteria.hpp"

namespace dexcube {
namespace {

// The passive cosines over a box: the natural extension, intersected with
// the mean-value form c(m) + grad c(X) (X - m) where every leg reaches
// the whole box (then c is smooth on the convex box and the form holds).
// The Delta's cosine, a quotient of square roots, is enclosed far too
// widely by the natural extension alone for a cube's faces to be proven.
Vec3<Interval> passive_enclosure(const Mechanism& mech, const Box& box, const Interval& lo) {
  Vec3<Interval> out = mech.passive_cosines(box);
  // The mean-value form costs several times the pencils' whole test (a dual
  // quotient of square roots). It only narrows the natural enclosure, so
  // when that already decides every leg against the limit `lo` it would
  // decide each the same way: skip it.
  bool decided = true;
  for (const Interval& c : out) {
    decided = decided && !is_empty(c) && (c.sup() < lo.inf() || c.inf() >= lo.sup());
  }
  if (decided) return out;
  const LegGram<Interval> legs = mech.legs(box);
  for (const Interval& c : legs.clearance) {
    if (!certainly_positive(c)) return out;
  }
  const Point m = mid(box);
  const Vec3<Interval> at_m = mech.passive_cosines(thin_box(m));
  const Vec3<DualI> d = mech.passive_cosines(
      Vec3<DualI>{DualI::variable(box[0], 0), DualI::variable(box[1], 1), DualI::variable(box[2], 2)});
  for (std::size_t i = 0; i < 3; ++i) {
    Interval mv = at_m[i];
    for (int k = 0; k < 3; ++k) mv = mv + d[i].d[k] * (box[k] - Interval(m[k]));
    // an empty or disjoint form would mean an evaluation failed: keep the natural one
    const Interval both = intersect(out[i], mv);
    if (!is_empty(both)) out[i] = both;
  }
  return out;
}

class PassiveLimit final : public Constraint {
 public:
  ConstraintKind kind() const override { return ConstraintKind::PassiveLimit; }
  std::string_view name() const override { return "passive_limit"; }

  bool active(const Criteria& criteria) const override { return criteria.passive_cos_min.has_value(); }

  // min over the legs of cos_i - cos(max) (dimensionless).
  double margin(const Mechanism& mech, const Criteria& criteria, const Point& p) const override {
    double m = std::numeric_limits<double>::infinity();
    const Vec3<double> c = mech.passive_cosines(p);
    for (std::size_t i = 0; i < 3; ++i) m = std::min(m, c[i] - mid(*criteria.passive_cos_min));
    return m;
  }

  // The same per leg; cosines are dimensionless already, like rho / L.
  void rows(const Mechanism& mech, const Criteria& criteria, const Point& p, MarginRows& out) const override {
    const Vec3<DualI> c = mech.passive_cosines(thin_variables(p));
    for (std::size_t i = 0; i < 3; ++i) {
      const double ci = is_empty(c[i].v) ? std::numeric_limits<double>::quiet_NaN() : mid(c[i].v);
      add_row(out, ci - mid(*criteria.passive_cos_min), c[i], 1.0, 1.0, mech.dimension());
    }
  }

  Verdict verdict(const Mechanism& mech, const Criteria& criteria, const Box& box) const override {
    const Interval& lo = *criteria.passive_cos_min;
    const Vec3<Interval> c = passive_enclosure(mech, box, lo);
    bool within = true;
    for (std::size_t i = 0; i < 3; ++i) {
      // no point of the box reachable: the pencils decide (and cannot have
      // said Inside, which needs every clearance certainly positive)
      if (is_empty(c[i])) return Verdict::Unknown;
      if (c[i].sup() < lo.inf()) return Verdict::Outside;
      within = within && c[i].inf() >= lo.sup();
    }
    return within ? Verdict::Inside : Verdict::Unknown;
  }
};

}  // namespace

const Constraint& passive_limit() {
  static const PassiveLimit instance;
  return instance;
}

}  // namespace dexcube
