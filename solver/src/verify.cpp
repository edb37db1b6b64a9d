#include "dexcube/verify.hpp"

#include <vector>

namespace dexcube {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Inside: return "inside";
    case Verdict::Outside: return "outside";
    case Verdict::Unknown: return "unknown";
  }
  return "unknown";
}

namespace {

// Number of negative eigenvalues of a symmetric matrix known only as an
// enclosure at one point: by Jacobi's rule, the sign changes along
// 1, m1, m2, m3 when every leading minor is certainly nonzero; -1 otherwise.
int negative_eigenvalues(const Sym3<Interval>& p) {
  const Interval m[3] = {minor1(p), minor2(p), det(p)};
  int changes = 0;
  bool previous_positive = true;
  for (const Interval& mk : m) {
    if (possibly_zero(mk)) return -1;
    const bool positive = certainly_positive(mk);
    if (positive != previous_positive) ++changes;
    previous_positive = positive;
  }
  return changes;
}

// Mean-value form f(c) + sum_k f'_k(X) (X_k - c_k), intersected with the
// natural extension f(X) carried in the dual's value.
Interval mean_value(const DualI& fx, const Interval& fc, const Box& x, const Point& c) {
  Interval r = fc;
  for (int k = 0; k < 3; ++k) {
    if (is_thin(x[k])) continue;
    r = r + fx.d[k] * (x[k] - Interval(c[k]));
  }
  return intersect(r, fx.v);
}

template <class T>
std::array<T, 3> lift(const std::array<Interval, 3>& v) {
  return {T(v[0]), T(v[1]), T(v[2])};
}

}  // namespace

Verdict verify(const Mechanism& mech, const Box& box, const Criteria& criteria) {
  const Interval lo = criteria.lambda_lo();
  const Interval hi = criteria.lambda_hi();
  const std::array<Interval, 3> lsq = mech.length_squared();

  const Vec3<DualI> p{DualI::variable(box[0], 0), DualI::variable(box[1], 1),
                      DualI::variable(box[2], 2)};
  const LegGram<DualI> g = mech.legs(p);

  bool in_cylinders = true;
  for (int i = 0; i < 3; ++i) {
    const Interval& c = g.clearance[i].v;
    if (certainly_negative(c)) return Verdict::Outside;  // outside cylinder i
    // Diagonal of P_hi: hi c_i - L_i^2 < 0 means psi_max is exceeded (and
    // holds for points outside the cylinder too, which are not dextrous).
    if (certainly_negative(hi * c - lsq[i])) return Verdict::Outside;
    if (!certainly_positive(c)) in_cylinders = false;
  }

  const std::array<DualI, 3> lsq_d = lift<DualI>(lsq);
  const DualI det_lo = det(lower_pencil(g, lsq_d, DualI(lo)));
  const DualI det_hi = det(upper_pencil(g, lsq_d, DualI(hi)));

  if (!in_cylinders) {
    // Natural enclosures over the part of the box inside the cylinders.
    if (certainly_negative(det_lo.v) || certainly_negative(det_hi.v)) return Verdict::Outside;
    return Verdict::Unknown;
  }

  const Point c = mid(box);
  const LegGram<Interval> gc = mech.legs(thin_box(c));
  const Sym3<Interval> plo_c = lower_pencil(gc, lsq, lo);
  const Sym3<Interval> phi_c = upper_pencil(gc, lsq, hi);

  const Interval dlo = mean_value(det_lo, det(plo_c), box, c);
  const Interval dhi = mean_value(det_hi, det(phi_c), box, c);
  // An odd number of eigenvalues of a pencil is negative at every point.
  if (certainly_negative(dlo) || certainly_negative(dhi)) return Verdict::Outside;
  if (possibly_zero(dlo) || possibly_zero(dhi)) return Verdict::Unknown;

  // Neither determinant vanishes on the connected box, so no eigenvalue
  // crosses zero: the inertia everywhere is the inertia at the centre.
  const int nlo = negative_eigenvalues(plo_c);
  const int nhi = negative_eigenvalues(phi_c);
  if (nlo == 0 && nhi == 0) return Verdict::Inside;
  if (nlo > 0 || nhi > 0) return Verdict::Outside;
  return Verdict::Unknown;
}

CertifyResult certify_inside(const Mechanism& mech, const Box& box, const Criteria& criteria,
                             const CertifyOptions& options) {
  CertifyResult result;
  const int dim = mech.dimension();
  std::vector<Box> stack{box};
  while (!stack.empty()) {
    const Box b = stack.back();
    stack.pop_back();
    if (result.boxes >= options.max_boxes) {
      result.verdict = Verdict::Unknown;
      return result;
    }
    ++result.boxes;
    const Verdict v = verify(mech, b, criteria);
    if (v == Verdict::Inside) continue;
    if (v == Verdict::Outside) {
      result.verdict = Verdict::Outside;
      return result;
    }
    const int k = widest_coordinate(b, dim);
    if (width(b[k]) < options.min_width) {
      result.verdict = Verdict::Unknown;
      return result;
    }
    const auto halves = bisect(b, k);
    stack.push_back(halves[1]);
    stack.push_back(halves[0]);
  }
  result.verdict = Verdict::Inside;
  return result;
}

}  // namespace dexcube
