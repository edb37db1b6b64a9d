#include "dexcube/verify.hpp"

#include <Eigen/Eigenvalues>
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


}  // namespace

BoxVerifier::BoxVerifier(const Mechanism& mech, const Criteria& criteria)
    : mech_(mech),
      lo_(criteria.lambda_lo()),
      hi_(criteria.lambda_hi()),
      lsq_(mech.length_squared()) {}

Verdict BoxVerifier::operator()(const Box& box) const { return full(box, nullptr, nullptr); }


// The pencils at a box centre, evaluated on the thin centre box.
struct CentreValues {
  Sym3<Interval> plo, phi;
  Interval det_lo, det_hi;
};

namespace {

CentreValues centre_values(const Mechanism& mech, const Point& c, const std::array<Interval, 3>& lsq,
                           const Interval& lo, const Interval& hi) {
  const LegGram<Interval> gc = mech.legs(thin_box(c));
  CentreValues v{lower_pencil(gc, lsq, lo), upper_pencil(gc, lsq, hi), {}, {}};
  v.det_lo = det(v.plo);
  v.det_hi = det(v.phi);
  return v;
}

// Both determinants certainly nonzero on the connected box: no eigenvalue of
// either pencil crosses zero, so the inertia everywhere is the centre's.
Verdict decide(const Interval& dlo, const Interval& dhi, const CentreValues& cv) {
  // An odd number of eigenvalues of a pencil is negative at every point.
  if (certainly_negative(dlo) || certainly_negative(dhi)) return Verdict::Outside;
  if (possibly_zero(dlo) || possibly_zero(dhi)) return Verdict::Unknown;
  const int nlo = negative_eigenvalues(cv.plo);
  const int nhi = negative_eigenvalues(cv.phi);
  if (nlo == 0 && nhi == 0) return Verdict::Inside;
  if (nlo > 0 || nhi > 0) return Verdict::Outside;
  return Verdict::Unknown;
}

// f(c) + sum_k g_k (X_k - c_k) with an enclosure g of grad f over X.
Interval mean_value(const Interval& fc, const std::array<Interval, 3>& g, const Box& x, const Point& c) {
  Interval r = fc;
  for (int k = 0; k < 3; ++k) {
    if (is_thin(x[k])) continue;
    r = r + g[k] * (x[k] - Interval(c[k]));
  }
  return r;
}

// The coordinate along which an undecided determinant varies most over the
// box: roughly the normal of the boundary surface crossing it.
int normal_axis(const Interval& dlo, const BoxKnowledge& known, const Box& box) {
  const std::array<Interval, 3>& g = possibly_zero(dlo) ? known.grad_lo : known.grad_hi;
  int best = 0;
  double best_spread = -1.0;
  for (int k = 0; k < 3; ++k) {
    const double spread = mag(g[k]) * (box[k].sup() - box[k].inf());
    if (spread > best_spread) {
      best = k;
      best_spread = spread;
    }
  }
  return best;
}

// A direction v along which the pencil at the centre is most negative
// (double precision: any fixed v gives a valid test below).
Vec3<double> most_negative_direction(const Sym3<Interval>& p) {
  Eigen::Matrix3d m;
  m << mid(p.a00), mid(p.a01), mid(p.a02),  //
      mid(p.a01), mid(p.a11), mid(p.a12),   //
      mid(p.a02), mid(p.a12), mid(p.a22);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m);
  const Eigen::Vector3d v = eig.eigenvectors().col(0);  // smallest eigenvalue
  return {v[0], v[1], v[2]};
}

// v^T P v for a fixed vector v, over any scalar.
template <class T>
T quadratic_form(const Sym3<T>& p, const Vec3<double>& v) {
  const Interval v0(v[0]), v1(v[1]), v2(v[2]);
  const Interval two(2.0);
  return (v0 * v0) * p.a00 + (v1 * v1) * p.a11 + (v2 * v2) * p.a22 + (two * v0 * v1) * p.a01 +
         (two * v0 * v2) * p.a02 + (two * v1 * v2) * p.a12;
}

// A pencil that is certainly not semidefinite anywhere on the box: some
// fixed direction v has v^T P v < 0 at every point. This proves Outside
// even where a second eigenvalue changes sign inside the box (where the
// determinant vanishes and the inertia argument cannot be used).
bool certainly_indefinite(const Sym3<DualI>& over_box, const Sym3<Interval>& at_centre, const Box& box,
                          const Point& c) {
  const Vec3<double> v = most_negative_direction(at_centre);
  const DualI q = quadratic_form(over_box, v);
  const Interval qc = quadratic_form(at_centre, v);
  return certainly_negative(intersect(mean_value(qc, q.d, box, c), q.v));
}

}  // namespace

Verdict BoxVerifier::operator()(const Box& box, BoxKnowledge& known, int max_age) const {
  if (!known.has_gradient || !known.in_cylinders) return full(box, &known, nullptr);
  // The inherited gradients enclose those over this sub-box.
  const Point c = mid(box);
  const CentreValues cv = centre_values(mech_, c, lsq_, lo_, hi_);
  const Interval dlo = mean_value(cv.det_lo, known.grad_lo, box, c);
  const Interval dhi = mean_value(cv.det_hi, known.grad_hi, box, c);
  const Verdict v = decide(dlo, dhi, cv);
  if (v == Verdict::Unknown) known.normal_axis = normal_axis(dlo, known, box);
  if (v != Verdict::Unknown || known.age < max_age) return v;
  return full(box, &known, &cv);
}

Verdict BoxVerifier::full(const Box& box, BoxKnowledge* known, const CentreValues* centre) const {
  if (known) *known = BoxKnowledge{};
  const Vec3<DualI> p{DualI::variable(box[0], 0), DualI::variable(box[1], 1),
                      DualI::variable(box[2], 2)};
  const LegGram<DualI> g = mech_.legs(p);

  bool in_cylinders = true;
  for (int i = 0; i < 3; ++i) {
    const Interval& c = g.clearance[i].v;
    if (certainly_negative(c)) return Verdict::Outside;  // outside cylinder i
    // Diagonal of P_hi: hi c_i - L_i^2 < 0 means psi_max is exceeded (and
    // holds for points outside the cylinder too, which are not dextrous).
    if (certainly_negative(hi_ * c - lsq_[i])) return Verdict::Outside;
    if (!certainly_positive(c)) in_cylinders = false;
  }

  const Sym3<DualI> plo = lower_pencil(g, lsq_, lo_);
  const Sym3<DualI> phi = upper_pencil(g, lsq_, hi_);
  const DualI det_lo = det(plo);
  const DualI det_hi = det(phi);

  if (!in_cylinders) {
    // Natural enclosures over the part of the box inside the cylinders.
    if (certainly_negative(det_lo.v) || certainly_negative(det_hi.v)) return Verdict::Outside;
    return Verdict::Unknown;
  }
  const Point c = mid(box);
  const CentreValues cv = centre ? *centre : centre_values(mech_, c, lsq_, lo_, hi_);
  const Interval dlo = intersect(mean_value(cv.det_lo, det_lo.d, box, c), det_lo.v);
  const Interval dhi = intersect(mean_value(cv.det_hi, det_hi.d, box, c), det_hi.v);
  Verdict v = decide(dlo, dhi, cv);
  if (v == Verdict::Unknown) {
    const int nlo = negative_eigenvalues(cv.plo), nhi = negative_eigenvalues(cv.phi);
    if ((nlo > 0 && certainly_indefinite(plo, cv.plo, box, c)) ||
        (nhi > 0 && certainly_indefinite(phi, cv.phi, box, c))) {
      v = Verdict::Outside;
    }
  }
  if (known) {
    *known = BoxKnowledge{true, true, det_lo.d, det_hi.d, 0, 0};
    if (v == Verdict::Unknown) known->normal_axis = normal_axis(dlo, *known, box);
  }
  return v;
}

Verdict verify(const Mechanism& mech, const Box& box, const Criteria& criteria) {
  return BoxVerifier(mech, criteria)(box);
}

CertifyResult certify_inside(const Mechanism& mech, const Box& box, const Criteria& criteria,
                             const CertifyOptions& options) {
  CertifyResult result;
  const int dim = mech.dimension();
  const BoxVerifier verifier(mech, criteria);
  std::vector<std::pair<Box, BoxKnowledge>> stack{{box, BoxKnowledge{}}};
  while (!stack.empty()) {
    auto [b, known] = stack.back();
    stack.pop_back();
    if (result.boxes >= options.max_boxes) {
      result.verdict = Verdict::Unknown;
      return result;
    }
    ++result.boxes;
    const Verdict v = verifier(b, known);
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
    ++known.age;
    stack.push_back({halves[1], known});
    stack.push_back({halves[0], known});
  }
  result.verdict = Verdict::Inside;
  return result;
}

}  // namespace dexcube
