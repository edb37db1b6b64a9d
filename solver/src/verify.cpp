#include "dexcube/verify.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

namespace dexcube {

namespace {

// Number of negative eigenvalues of a symmetric matrix known only as an
// enclosure at one point: by Jacobi's rule, the sign changes along
// 1, m1, m2, m3 when every leading minor is certainly nonzero; -1 otherwise.
int negative_eigenvalues(const Interval& m1, const Interval& m2, const Interval& m3) {
  const Interval m[3] = {m1, m2, m3};
  int changes = 0;
  bool previous_positive = true;
  for (const Interval& mk : m) {
    if (possibly_zero(mk) || is_empty(mk)) return -1;  // an empty enclosure has no sign
    const bool positive = certainly_positive(mk);
    if (positive != previous_positive) ++changes;
    previous_positive = positive;
  }
  return changes;
}

}  // namespace

BoxVerifier::BoxVerifier(const Mechanism& mech, const Criteria& criteria)
    : mech_(mech),
      criteria_(criteria),
      lo_(criteria.lambda_lo()),
      hi_(criteria.lambda_hi()),
      lsq_(mech.length_squared()),
      lo_d_(mid(lo_)),
      hi_d_(mid(hi_)),
      lsq_d_{mid(lsq_[0]), mid(lsq_[1]), mid(lsq_[2])},
      lo_b_(Ball::enclose(lo_)),
      hi_b_(Ball::enclose(hi_)),
      lsq_b_{Ball::enclose(lsq_[0]), Ball::enclose(lsq_[1]), Ball::enclose(lsq_[2])} {}

template <>
BoxVerifier::Constants<Interval> BoxVerifier::constants<Interval>() const {
  return {lsq_, lo_, hi_};
}
template <>
BoxVerifier::Constants<Ball> BoxVerifier::constants<Ball>() const {
  return {lsq_b_, lo_b_, hi_b_};
}

Verdict BoxVerifier::operator()(const Box& box) const {
  BoxKnowledge scratch;
  return apply_constraints(mech_, box, criteria_, full(box, scratch, nullptr, Mode::Decide));
}

Verdict BoxVerifier::operator()(const Box& box, BoxKnowledge& known, int max_age, bool final) const {
  return apply_constraints(mech_, box, criteria_, pencils(box, known, max_age, final));
}

Verdict apply_constraints(const Mechanism& mech, const Box& box, const Criteria& criteria, Verdict v) {
  if (v == Verdict::Outside || !criteria.has_constraints()) return v;
  bool within = true;
  for (const Constraint* c : registered_constraints()) {
    if (!c->active(criteria)) continue;
    const Verdict cv = c->verdict(mech, criteria, box);
    if (cv == Verdict::Outside) return Verdict::Outside;
    within = within && cv == Verdict::Inside;
  }
  return v == Verdict::Inside && !within ? Verdict::Unknown : v;
}

// The pencils at a box centre, enclosed, with their determinants and the
// number of negative eigenvalues of each (-1: not known).
struct CenterValues {
  Sym3<Ball> plo, phi;
  Interval det_lo, det_hi;
  int neg_lo, neg_hi;
};

namespace {

// The arithmetic the verifier evaluates in, and its way back to Interval.
const Interval& as_interval(const Interval& x) { return x; }
Interval as_interval(const Ball& x) { return to_interval(x); }
template <class S>
std::array<Interval, 3> as_interval(const std::array<S, 3>& x) {
  return {as_interval(x[0]), as_interval(x[1]), as_interval(x[2])};
}
template <class S>
Sym3<Interval> as_interval(const Sym3<S>& p) {
  return {as_interval(p.a00), as_interval(p.a01), as_interval(p.a02),
          as_interval(p.a11), as_interval(p.a12), as_interval(p.a22)};
}
template <class S>
S from_interval(const Interval& x);
template <>
Interval from_interval<Interval>(const Interval& x) { return x; }
template <>
Ball from_interval<Ball>(const Interval& x) { return Ball::enclose(x); }

// f(theta_c) + sum_j f'_j (theta_j - theta_c_j), intersected with the
// natural enclosure over the family (mechanism.hpp, ParameterSlopes).
Interval parameter_mean_value(const Interval& natural, const Interval& at_center, const DualI& slopes,
                              const std::array<Interval, 3>& deviation) {
  Interval r = at_center;
  for (int j = 0; j < 3; ++j) r += slopes.d[j] * deviation[j];
  // Both contain the true values, so they meet; an empty meet could only
  // come from an empty operand, and the verdicts must not read it as a sign.
  const Interval both = intersect(natural, r);
  return is_empty(both) ? natural : both;
}

// f(theta_c) + grad f(theta_c) delta + 1/2 delta^T H(Theta) delta, the
// second-order form (mechanism.hpp, ParameterTaylor), intersected with
// the enclosure already found. delta_i^2 is enclosed by sqr, which knows
// it is not negative.
Interval parameter_taylor_form(const Interval& known, const DualI& at_center, const DualDI& over_family,
                               const std::array<Interval, 3>& deviation) {
  Interval r = at_center.v;
  Interval q(0.0);
  for (int i = 0; i < 3; ++i) {
    r += at_center.d[i] * deviation[i];
    for (int j = 0; j < 3; ++j) {
      q += over_family.d[i].d[j] * (i == j ? sqr(deviation[i]) : deviation[i] * deviation[j]);
    }
  }
  const Interval both = intersect(known, r + Interval(0.5) * q);
  return is_empty(both) ? known : both;
}

std::array<Interval, 3> taylor_minors(const Sym3<DualDI>& over_family, const Sym3<DualI>& at_center,
                                      const std::array<Interval, 3>& known,
                                      const std::array<Interval, 3>& deviation) {
  return {parameter_taylor_form(known[0], minor1(at_center), minor1(over_family), deviation),
          parameter_taylor_form(known[1], minor2(at_center), minor2(over_family), deviation),
          parameter_taylor_form(known[2], det(at_center), det(over_family), deviation)};
}

// An enclosure whose sign is unknown, or known by less than its width: a
// mean-value form over a box about this centre will add some width, so a
// tighter centre value may decide what this one cannot.
bool sign_doubtful(const Interval& x) {
  if (possibly_zero(x) || is_empty(x)) return true;
  return std::min(std::fabs(x.inf()), std::fabs(x.sup())) < width(x);
}

bool some_sign_doubtful(const std::array<Interval, 3>& m) {
  return sign_doubtful(m[0]) || sign_doubtful(m[1]) || sign_doubtful(m[2]);
}

// The leading minors m1, m2 and det of a pencil at the centre over a family
// of machines, each by the mean-value form in the parameters.
std::array<Interval, 3> family_minors(const Sym3<DualI>& over_family, const Sym3<Interval>& at_center,
                                      const std::array<Interval, 3>& natural,
                                      const std::array<Interval, 3>& deviation) {
  return {parameter_mean_value(natural[0], minor1(at_center), minor1(over_family), deviation),
          parameter_mean_value(natural[1], minor2(at_center), minor2(over_family), deviation),
          parameter_mean_value(natural[2], det(at_center), det(over_family), deviation)};
}

// Over a family of machines: the gradients of both determinants over the
// box, and their values, also by the mean-value form in the parameters
// (mechanism.hpp, ParameterGradientSlopes), each intersected with the
// natural enclosure. The natural gradient over the box and the family is
// wider than the family's spread by about the tolerance times the number
// of occurrences of each parameter, however narrow the box; near a contact
// where a determinant is small and flat, that width alone kept every box
// undecided. Nothing changes for a machine without parameter slopes.
// False (nothing changed) without parameter slopes. It costs several times
// the natural gradients, so the verifier asks for it only when those leave
// the box undecided.
bool refine_in_parameters(const Mechanism& mech, const Box& box, const Interval& lo, const Interval& hi,
                          Interval& det_lo, Interval& det_hi, BoxKnowledge& known) {
  const auto s = mech.parameter_gradient_slopes(box);
  if (!s) return false;
  const DualI lo_d(lo), hi_d(hi);
  const DualDI flo = det(lower_pencil(s->legs, s->length_sq, lo_d));
  const DualDI fhi = det(upper_pencil(s->legs, s->length_sq, hi_d));
  const DualI clo = det(lower_pencil(s->center_legs, s->center_length_sq, lo));
  const DualI chi = det(upper_pencil(s->center_legs, s->center_length_sq, hi));
  det_lo = parameter_mean_value(det_lo, clo.v, flo.v, s->deviation);
  det_hi = parameter_mean_value(det_hi, chi.v, fhi.v, s->deviation);
  for (int k = 0; k < 3; ++k) {
    known.grad_lo[k] = parameter_mean_value(known.grad_lo[k], clo.d[k], flo.d[k], s->deviation);
    known.grad_hi[k] = parameter_mean_value(known.grad_hi[k], chi.d[k], fhi.d[k], s->deviation);
  }
  return true;
}

// At a point, in ball arithmetic: a few ulps wide like the thin Interval
// evaluation, in a fraction of the time. Over a family of machines
// (tolerances) the natural enclosure of the minors and determinants loses
// the correlation between the pencil's entries (at the UraneSX's centre
// with 1e-3 on L, R and r, det P_lo is 0.059 wide for a true spread of
// 0.0018), so they are then also enclosed by a mean-value form in the
// parameters.
CenterValues center_values(const Mechanism& mech, const Point& c, const std::array<Ball, 3>& lsq,
                           const Ball& lo, const Ball& hi, const Interval& lo_i, const Interval& hi_i) {
  const LegGram<Ball> gc = mech.legs(Vec3<Ball>{Ball(c[0]), Ball(c[1]), Ball(c[2])});
  CenterValues v{lower_pencil(gc, lsq, lo), upper_pencil(gc, lsq, hi), {}, {}, -1, -1};
  std::array<Interval, 3> mlo{as_interval(minor1(v.plo)), as_interval(minor2(v.plo)), as_interval(det(v.plo))};
  std::array<Interval, 3> mhi{as_interval(minor1(v.phi)), as_interval(minor2(v.phi)), as_interval(det(v.phi))};
  if (const auto s = mech.parameter_slopes(Vec3<Interval>{Interval(c[0]), Interval(c[1]), Interval(c[2])})) {
    const DualI lo_d(lo_i), hi_d(hi_i);
    mlo = family_minors(lower_pencil(s->legs, s->length_sq, lo_d),
                        lower_pencil(s->center_legs, s->center_length_sq, lo_i), mlo, s->deviation);
    mhi = family_minors(upper_pencil(s->legs, s->length_sq, hi_d),
                        upper_pencil(s->center_legs, s->center_length_sq, hi_i), mhi, s->deviation);
    // Near a contact the first-order form is often still too wide: its
    // slopes are natural enclosures over the family. The second-order one
    // costs several times as much, so only where a sign is doubtful.
    if (some_sign_doubtful(mlo) || some_sign_doubtful(mhi)) {
      if (const auto t = mech.parameter_taylor(Vec3<Interval>{Interval(c[0]), Interval(c[1]), Interval(c[2])})) {
        const DualDI lo_t(lo_d), hi_t(hi_d);
        mlo = taylor_minors(lower_pencil(t->over_family, t->length_sq, lo_t),
                            lower_pencil(t->at_center, t->center_length_sq, lo_d), mlo, t->deviation);
        mhi = taylor_minors(upper_pencil(t->over_family, t->length_sq, hi_t),
                            upper_pencil(t->at_center, t->center_length_sq, hi_d), mhi, t->deviation);
      }
    }
  }
  v.det_lo = mlo[2];
  v.det_hi = mhi[2];
  v.neg_lo = negative_eigenvalues(mlo[0], mlo[1], mlo[2]);
  v.neg_hi = negative_eigenvalues(mhi[0], mhi[1], mhi[2]);
  return v;
}

// Both determinants certainly nonzero on the connected box: no eigenvalue of
// either pencil crosses zero, so the inertia everywhere is the centre's.
Verdict decide(const Interval& dlo, const Interval& dhi, const CenterValues& cv) {
  // An empty enclosure tells no sign (it is neither negative nor does it
  // contain zero), so it must not fall through to the centre's counts.
  if (is_empty(dlo) || is_empty(dhi)) return Verdict::Unknown;
  // An odd number of eigenvalues of a pencil is negative at every point.
  if (certainly_negative(dlo) || certainly_negative(dhi)) return Verdict::Outside;
  if (possibly_zero(dlo) || possibly_zero(dhi)) return Verdict::Unknown;
  const int nlo = cv.neg_lo;
  const int nhi = cv.neg_hi;
  if (nlo == 0 && nhi == 0) return Verdict::Inside;
  if (nlo > 0 || nhi > 0) return Verdict::Outside;
  return Verdict::Unknown;
}

// The larger distance d_k from c_k to an end of X_k, for each k (0 where
// X_k is thin), in round to nearest: within a factor (1 + u) of the exact
// distance (u = 2^-53).
std::array<double, 3> half_widths(const Box& x, const Point& c) {
  std::array<double, 3> d{};
  for (int k = 0; k < 3; ++k) {
    if (!is_thin(x[k])) d[k] = std::max(c[k] - x[k].inf(), x[k].sup() - c[k]);
  }
  return d;
}

// An upper bound of sum_k mag(g_k) d_k for the exact distances d_k:
// g (X - c) lies in [-spread, spread]. In round to nearest, a non-negative
// result y = fl(x) in the normal range satisfies x <= y (1 + u). A term
// passes through at most five operations (distance, product, two sums, the
// final product by F = 1 + 2^-50), so the exact sum is at most the result
// when F >= (1 + u)^5; the slack F - (1 + u)^5 > 2u absorbs the absolute
// errors (<= 2^-1075 each) of products below the normal range, and adding
// the smallest normal number covers a result that is itself that small.
// An empty or unbounded g gives +inf.
double spread(const std::array<Interval, 3>& g, const std::array<double, 3>& d) {
  double s = 0.0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) continue;
    if (is_empty(g[k])) return rounding::kInf;
    s += mag(g[k]) * d[k];
  }
  return s * (1.0 + 0x1p-50) + 0x1p-1022;
}

// f(c) + sum_k g_k (X_k - c_k) with an enclosure g of grad f over X.
// X_k - c_k lies in [-d_k, d_k] (see spread) and g_k [-d_k, d_k] =
// mag(g_k) [-d_k, d_k], so the sum is one symmetric interval.
Interval mean_value(const Interval& fc, const std::array<Interval, 3>& g, const std::array<double, 3>& d) {
  const double s = spread(g, d);
  return fc + Interval(-s, s);
}

// The coordinate along which an undecided determinant varies most over the
// box: roughly the normal of the boundary surface crossing it.
int normal_axis(bool lower_undecided, const BoxKnowledge& known, const Box& box) {
  const std::array<Interval, 3>& g = lower_undecided ? known.grad_lo : known.grad_hi;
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
Vec3<double> most_negative_direction(const Sym3<Ball>& p) {
  Eigen::Matrix3d m;
  m << p.a00.mid(), p.a01.mid(), p.a02.mid(),  //
      p.a01.mid(), p.a11.mid(), p.a12.mid(),   //
      p.a02.mid(), p.a12.mid(), p.a22.mid();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(m);  // closed form: less accurate, and any v would do
  const Eigen::Vector3d v = eig.eigenvectors().col(0);  // smallest eigenvalue
  return {v[0], v[1], v[2]};
}

// v^T P v for a fixed vector v, with P's entries T over the scalar S.
template <class S, class T>
T quadratic_form(const Sym3<T>& p, const Vec3<double>& v) {
  const S v0(v[0]), v1(v[1]), v2(v[2]);
  const S two(2.0);
  return (v0 * v0) * p.a00 + (v1 * v1) * p.a11 + (v2 * v2) * p.a22 + (two * v0 * v1) * p.a01 +
         (two * v0 * v2) * p.a02 + (two * v1 * v2) * p.a12;
}

// A pencil that is certainly not semidefinite anywhere on the box: some
// fixed direction v has v^T P v < 0 at every point. This proves Outside
// even where a second eigenvalue changes sign inside the box (where the
// determinant vanishes and the inertia argument cannot be used).
template <class S>
bool certainly_indefinite(const Sym3<Dual<S, 3>>& over_box, const Sym3<Ball>& at_center, const Box& box,
                          const Point& c) {
  const Vec3<double> v = most_negative_direction(at_center);
  const Dual<S, 3> q = quadratic_form<S>(over_box, v);
  const Interval qc = as_interval(quadratic_form<Ball>(at_center, v));
  return certainly_negative(
      intersect(mean_value(qc, as_interval(q.d), half_widths(box, c)), as_interval(q.v)));
}

// Jacobi's rule in double precision; -1 when a minor is zero.
int negative_eigenvalues(const Sym3<double>& p) {
  const double m[3] = {minor1(p), minor2(p), det(p)};
  int changes = 0;
  bool previous_positive = true;
  for (double mk : m) {
    if (mk == 0.0 || mk != mk) return -1;
    if ((mk > 0.0) != previous_positive) ++changes;
    previous_positive = mk > 0.0;
  }
  return changes;
}

// sum_k |mid g_k| d_k: the half range over the box of the linear function
// with the gradients' midpoints, in double precision.
double linear_half_range(const std::array<Interval, 3>& g, const Box& x) {
  double s = 0.0;
  for (int k = 0; k < 3; ++k) s += std::fabs(mid(g[k])) * (0.5 * (x[k].sup() - x[k].inf()));
  return s;
}

}  // namespace

// The pencils at a point in double precision: a forecast of the rigorous
// evaluation, used only to skip work whose verdict would be Unknown anyway.
BoxVerifier::Forecast BoxVerifier::forecast(const Point& c) const {
  const LegGram<double> g = mech_.legs(c);
  const Sym3<double> plo = lower_pencil(g, lsq_d_, lo_d_);
  const Sym3<double> phi = upper_pencil(g, lsq_d_, hi_d_);
  return {det(plo), det(phi), plo, phi};
}

Verdict BoxVerifier::pencils(const Box& box, BoxKnowledge& known, int max_age, bool final) const {
  known.work = {};
  if (!known.has_gradient || !known.in_cylinders) return full(box, known, nullptr, Mode::Decide);
  // The inherited gradients enclose those over this sub-box.
  const Point c = mid(box);
  const std::array<double, 3> d = half_widths(box, c);
  if (forecasting_) {
    // The test below encloses det P on the box by det P(c) + [-w, w]; it
    // cannot decide when that contains zero for either pencil and neither
    // is negative. Forecast det P(c) in double precision and skip it then.
    const Forecast f = forecast(c);
    const double w_lo = spread(known.grad_lo, d), w_hi = spread(known.grad_hi, d);
    const bool lo_open = std::fabs(f.det_lo) < w_lo, hi_open = std::fabs(f.det_hi) < w_hi;
    const bool negative = f.det_lo + w_lo < 0.0 || f.det_hi + w_hi < 0.0;
    if ((lo_open || hi_open) && !negative) {
      known.normal_axis = normal_axis(lo_open, known, box);
      if (known.age < max_age) return Verdict::Unknown;
      // Fresh gradients cannot decide a box that the zero set of a
      // determinant crosses. The forecast says it crosses when the zero of
      // the linear forecast lies in the box's core and that zero set bounds
      // the dextrous set there (the other pencil definite, this one with at
      // most one negative eigenvalue), where no other test could prove the
      // box outside. Then a final box is left undecided, and another one
      // only gets fresh gradients for its sub-boxes.
      const int neg_lo = negative_eigenvalues(f.plo), neg_hi = negative_eigenvalues(f.phi);
      const bool lo_cross = std::fabs(f.det_lo) < kCore * linear_half_range(known.grad_lo, box) &&
                            neg_hi == 0 && (neg_lo == 0 || neg_lo == 1);
      const bool hi_cross = std::fabs(f.det_hi) < kCore * linear_half_range(known.grad_hi, box) &&
                            neg_lo == 0 && (neg_hi == 0 || neg_hi == 1);
      if (lo_cross || hi_cross) {
        if (final) return Verdict::Unknown;
        const int axis = known.normal_axis;
        const Verdict v = full(box, known, nullptr, Mode::GradientsOnly);
        if (v == Verdict::Unknown) known.normal_axis = axis;
        return v;
      }
    }
  }
  const CenterValues cv = center_values(mech_, c, lsq_b_, lo_b_, hi_b_, lo_, hi_);
  known.work.center = true;
  const Interval dlo = mean_value(cv.det_lo, known.grad_lo, d);
  const Interval dhi = mean_value(cv.det_hi, known.grad_hi, d);
  const Verdict v = decide(dlo, dhi, cv);
  if (v == Verdict::Unknown) known.normal_axis = normal_axis(possibly_zero(dlo), known, box);
  if (v != Verdict::Unknown || known.age < max_age) return v;
  return full(box, known, &cv, Mode::Decide);
}

Verdict BoxVerifier::full(const Box& box, BoxKnowledge& known, const CenterValues* center, Mode mode) const {
  // Ball arithmetic is as tight as Interval on narrow boxes and several
  // times faster; on wide ones, or where a leg may leave its cylinder (ball
  // square roots need a positive argument), Interval is tighter.
  if (known.in_cylinders && max_width(box, 3) <= kBallWidth) return full_in<Ball>(box, known, center, mode);
  return full_in<Interval>(box, known, center, mode);
}

template <class S>
Verdict BoxVerifier::full_in(const Box& box, BoxKnowledge& known, const CenterValues* center,
                             Mode mode) const {
  using D = Dual<S, 3>;
  const BoxKnowledge::Work work = known.work;
  known = BoxKnowledge{};
  known.work = work;
  known.work.gradients = true;
  const Vec3<D> p{D::variable(from_interval<S>(box[0]), 0), D::variable(from_interval<S>(box[1]), 1),
                  D::variable(from_interval<S>(box[2]), 2)};
  const LegGram<D> g = mech_.legs(p);

  bool in_cylinders = true;
  for (int i = 0; i < 3; ++i) {
    const Interval c = as_interval(g.clearance[i].v);
    if (certainly_negative(c)) return Verdict::Outside;  // outside cylinder i
    // Diagonal of P_hi: hi c_i - L_i^2 < 0 means psi_max is exceeded (and
    // holds for points outside the cylinder too, which are not dextrous).
    if (certainly_negative(hi_ * c - lsq_[i])) return Verdict::Outside;
    if (!certainly_positive(c)) in_cylinders = false;
  }

  const Sym3<D> plo = lower_pencil(g, constants<S>().lsq, constants<S>().lo);
  const Sym3<D> phi = upper_pencil(g, constants<S>().lsq, constants<S>().hi);
  const D det_lo = det(plo);
  const D det_hi = det(phi);
  Interval det_lo_v = as_interval(det_lo.v), det_hi_v = as_interval(det_hi.v);

  // Natural enclosures (over the part of the box inside the cylinders).
  if (certainly_negative(det_lo_v) || certainly_negative(det_hi_v)) return Verdict::Outside;
  if (!in_cylinders) return Verdict::Unknown;
  known.has_gradient = known.in_cylinders = true;
  known.grad_lo = as_interval(det_lo.d);
  known.grad_hi = as_interval(det_hi.d);
  if (mode == Mode::GradientsOnly) {
    // only for sub-boxes that will need them
    refine_in_parameters(mech_, box, lo_, hi_, det_lo_v, det_hi_v, known);
    return certainly_negative(det_lo_v) || certainly_negative(det_hi_v) ? Verdict::Outside : Verdict::Unknown;
  }

  const Point c = mid(box);
  const CenterValues cv = center ? *center : center_values(mech_, c, lsq_b_, lo_b_, hi_b_, lo_, hi_);
  known.work.center = true;
  const std::array<double, 3> d = half_widths(box, c);
  Interval dlo = intersect(mean_value(cv.det_lo, known.grad_lo, d), det_lo_v);
  Interval dhi = intersect(mean_value(cv.det_hi, known.grad_hi, d), det_hi_v);
  Verdict v = decide(dlo, dhi, cv);
  if (v == Verdict::Unknown && refine_in_parameters(mech_, box, lo_, hi_, det_lo_v, det_hi_v, known)) {
    dlo = intersect(mean_value(cv.det_lo, known.grad_lo, d), det_lo_v);
    dhi = intersect(mean_value(cv.det_hi, known.grad_hi, d), det_hi_v);
    v = decide(dlo, dhi, cv);
  }
  if (v == Verdict::Unknown) {
    if ((cv.neg_lo > 0 && certainly_indefinite(plo, cv.plo, box, c)) ||
        (cv.neg_hi > 0 && certainly_indefinite(phi, cv.phi, box, c))) {
      v = Verdict::Outside;
    }
  }
  if (v == Verdict::Unknown) known.normal_axis = normal_axis(possibly_zero(dlo), known, box);
  return v;
}

Verdict verify(const Mechanism& mech, const Box& box, const Criteria& criteria) {
  return BoxVerifier(mech, criteria)(box);
}

CertifyResult certify_inside(const Mechanism& mech, const Box& box, const Criteria& criteria,
                             const CertifyOptions& options) {
  constexpr std::size_t kDeadlineEvery = 64;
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
    // A verification takes microseconds: a clock read every 64 costs
    // nothing and stops within a millisecond.
    if (result.boxes % kDeadlineEvery == 0 && options.deadline.passed()) {
      result.verdict = Verdict::Unknown;
      result.stopped = true;
      return result;
    }
    ++result.boxes;
    const Verdict v = verifier(b, known);
    if (v == Verdict::Inside) {
      if (options.record_leaves) result.leaves.push_back(b);
      continue;
    }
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

Criteria CriterionVerifier::relaxed(const Criteria& criteria, bool keep_min) {
  // Only the pencils: the constraints are judged one by one.
  Criteria r{.psi_min = criteria.psi_min, .psi_max = criteria.psi_max};
  // Any wider bounds would do: a relaxed verdict only claims its own set.
  if (keep_min) {
    r.psi_max = criteria.psi_max * Interval(kRelax);
  } else {
    r.psi_min = criteria.psi_min / Interval(kRelax);
  }
  return r;
}

CriterionVerifier::CriterionVerifier(const Mechanism& mech, const Criteria& criteria)
    : mech_(mech),
      criteria_(criteria),
      psi_min_(mech, relaxed(criteria, true)),
      psi_max_(mech, relaxed(criteria, false)) {}

std::vector<CriterionVerdict> CriterionVerifier::operator()(const Box& box) const {
  std::vector<CriterionVerdict> out;
  out.push_back({"psi_min", psi_min_(box)});
  out.push_back({"psi_max", psi_max_(box)});
  const LegGram<Interval> g = mech_.legs(box);
  Verdict reach = Verdict::Inside;
  for (const Interval& c : g.clearance) {
    // an empty enclosure has no sign
    if (!is_empty(c) && c.sup() < 0.0) {
      reach = Verdict::Outside;
      break;
    }
    if (!certainly_positive(c)) reach = Verdict::Unknown;
  }
  out.push_back({"reach", reach});
  for_each_constraint(criteria_, [&](const Constraint& c) { out.push_back({c.name(), c.verdict(mech_, criteria_, box)}); });
  return out;
}

}  // namespace dexcube
