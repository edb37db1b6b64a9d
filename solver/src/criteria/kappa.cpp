// Conditioning: kappa(J) = psi_max / psi_min <= kappa_max at every point,
// the isotropy criterion (issue 20). kappa needs no absolute scale.
//
// With M = B^-1 A A^T B^-1, whose eigenvalues are lambda_i = 1/psi_i^2
// (criterion.hpp), kappa^2 = lambda_max / lambda_min. In the pencil form
// (G, C) = (A A^T, B^2), C = diag(clearance), the lambda_i are the
// generalised eigenvalues of G v = lambda C v, so for any v with
// v^T C v > 0 (inside the cylinders C is positive definite)
//   lambda_min <= R(v) = v^T G v / v^T C v <= lambda_max.
// Over a box X:
//   Inside  when, for one m > 0, G - m C and kappa_max^2 m C - G are
//           positive definite at every point (every lambda in
//           [m, kappa_max^2 m]): their leading minors certainly positive
//           over X (Sylvester at each point), each enclosed by the natural
//           extension intersected with the mean-value form. m is the
//           geometric centre of the spectrum at the box centre.
//   Outside when, for fixed v1, v3 (the extreme eigenvectors at the box
//           centre), R(v3) > kappa_max^2 R(v1) at every point of X where
//           v^T C v > 0: then lambda_max / lambda_min >= R(v3) / R(v1) >
//           kappa_max^2. Points outside a cylinder are not in W anyway.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "criteria.hpp"
#include "dexcube/eigenvalues.hpp"

namespace dexcube {
namespace {

// Outside a cylinder or at a singularity (lambda_min = 0, kappa infinite).
constexpr double kUndefined = -50.0;

// Where kappa is defined: lambda_min > 0 (and the spectrum finite).
bool defined(const std::array<double, 3>& lambda) { return lambda[0] > 0.0 && std::isfinite(lambda[2]); }

// 2 log kappa_max - log(lambda_max / lambda_min) = 2 log(kappa_max / kappa).
double margin_of(const Criteria& criteria, const std::array<double, 3>& lambda) {
  if (!defined(lambda)) return kUndefined;
  return 2.0 * std::log(mid(*criteria.kappa_max)) - std::log(lambda[2] / lambda[0]);
}

// The spectrum of M (transmission_matrix, criterion.hpp) in double
// precision: the eigenvalues point_margins finds (eigenvalues(), so that
// the rows' values are margin()'s to the bit), the eigenvectors by Eigen's
// iterative solver.
struct Spectrum {
  bool defined = false;  // inside every cylinder, lambda_min > 0
  std::array<double, 3> lambda{};  // ascending
  Eigen::Matrix3d vectors;   // of M, columns
  Eigen::Vector3d inv_sqrt_c;
};

Spectrum spectrum(const Mechanism& mech, const Point& p) {
  Spectrum s;
  const TransmissionMatrix t = transmission_matrix(mech, p);  // criterion.hpp
  if (!t.in_cylinders) return s;
  for (int i = 0; i < 3; ++i) s.inv_sqrt_c[i] = t.inv_sqrt_clearance[static_cast<std::size_t>(i)];
  Eigen::Matrix3d M;
  M << t.m.a00, t.m.a01, t.m.a02, t.m.a01, t.m.a11, t.m.a12, t.m.a02, t.m.a12, t.m.a22;
  s.vectors = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(M).eigenvectors();
  s.lambda = eigenvalues(t.m);
  s.defined = defined(s.lambda);
  return s;
}

// f(c) + sum_k f'_k(X) (X_k - c_k) intersected with the natural f(X).
Interval mean_value(const DualI& over_box, const Interval& at_center, const Box& box, const Point& c) {
  Interval r = at_center;
  for (int k = 0; k < 3; ++k) r += over_box.d[k] * (box[k] - Interval(c[k]));
  const Interval both = intersect(over_box.v, r);
  return is_empty(both) ? over_box.v : both;
}

// The constant x as T (Interval, or a dual over one, whose constructor
// from an int must not be reached by converting x).
template <class T>
T constant(double x) {
  return T(Interval(x));
}

template <class T>
T quadratic(const LegGram<T>& g, const std::array<T, 3>& lsq, const Eigen::Vector3d& v) {
  const T v0 = constant<T>(v[0]), v1 = constant<T>(v[1]), v2 = constant<T>(v[2]), two = constant<T>(2.0);
  return (v0 * v0) * lsq[0] + (v1 * v1) * lsq[1] + (v2 * v2) * lsq[2] + (two * v0 * v1) * g.gram[0] +
         (two * v0 * v2) * g.gram[1] + (two * v1 * v2) * g.gram[2];
}
template <class T>
T clearance_form(const LegGram<T>& g, const Eigen::Vector3d& v) {
  const T v0 = constant<T>(v[0]), v1 = constant<T>(v[1]), v2 = constant<T>(v[2]);
  return (v0 * v0) * g.clearance[0] + (v1 * v1) * g.clearance[1] + (v2 * v2) * g.clearance[2];
}

class Kappa final : public Constraint {
 public:
  ConstraintKind kind() const override { return ConstraintKind::Kappa; }
  std::string_view name() const override { return "kappa"; }

  bool active(const Criteria& criteria) const override { return criteria.kappa_max.has_value(); }

  double margin(const Mechanism& mech, const Criteria& criteria, const Point& p) const override {
    const TransmissionMatrix t = transmission_matrix(mech, p);
    if (!t.in_cylinders) return kUndefined;
    return margin_of(criteria, eigenvalues(t.m));
  }

  double margin_given(const Mechanism&, const Criteria& criteria, const Point&,
                      const std::array<double, 3>& lambda) const override {
    return margin_of(criteria, lambda);
  }

  // The same, with d lambda_k = w_k^T dM w_k for the unit eigenvectors w_k
  // of M (simple eigenvalues; elsewhere a subgradient).
  void rows(const Mechanism& mech, const Criteria& criteria, const Point& p, MarginRows& out) const override {
    const Spectrum s = spectrum(mech, p);
    if (!s.defined) {
      out.add(kUndefined, Point{});
      return;
    }
    const Vec3<DualD> x{DualD::variable(p[0], 0), DualD::variable(p[1], 1), DualD::variable(p[2], 2)};
    const LegGram<DualD> g = mech.legs(x);
    const auto lsq = mech.length_squared();
    DualD m[3][3];
    const DualD r[3] = {DualD(1.0) / sqrt(g.clearance[0]), DualD(1.0) / sqrt(g.clearance[1]),
                        DualD(1.0) / sqrt(g.clearance[2])};
    const DualD off[3] = {g.gram[0], g.gram[1], g.gram[2]};  // (0,1), (0,2), (1,2)
    for (int i = 0; i < 3; ++i) m[i][i] = DualD(mid(lsq[static_cast<std::size_t>(i)])) * r[i] * r[i];
    m[0][1] = m[1][0] = off[0] * r[0] * r[1];
    m[0][2] = m[2][0] = off[1] * r[0] * r[2];
    m[1][2] = m[2][1] = off[2] * r[1] * r[2];
    Point grad{};
    for (int k = 0; k < mech.dimension(); ++k) {
      double dmin = 0.0, dmax = 0.0;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          dmin += s.vectors(i, 0) * s.vectors(j, 0) * m[i][j].d[k];
          dmax += s.vectors(i, 2) * s.vectors(j, 2) * m[i][j].d[k];
        }
      }
      grad[static_cast<std::size_t>(k)] = dmin / s.lambda[0] - dmax / s.lambda[2];
    }
    out.add(margin_of(criteria, s.lambda), grad);
  }

  Verdict verdict(const Mechanism& mech, const Criteria& criteria, const Box& box) const override {
    const Point c = mid(box);
    const Spectrum s = spectrum(mech, c);
    if (!s.defined) return Verdict::Unknown;
    const Interval kappa_sq = sqr(*criteria.kappa_max);
    const Vec3<DualI> x{DualI::variable(box[0], 0), DualI::variable(box[1], 1), DualI::variable(box[2], 2)};
    const LegGram<DualI> gx = mech.legs(x);
    const LegGram<Interval> gc = mech.legs(thin_box(c));
    const std::array<Interval, 3> lsq = mech.length_squared();
    if (s.lambda[2] / s.lambda[0] <= mid(kappa_sq)) return inside(gx, gc, lsq, s, kappa_sq, box, c);
    return outside(gx, gc, lsq, s, kappa_sq, box, c);
  }

 private:
  static Verdict inside(const LegGram<DualI>& gx, const LegGram<Interval>& gc, const std::array<Interval, 3>& lsq,
                        const Spectrum& s, const Interval& kappa_sq, const Box& box, const Point& c) {
    const double m = std::sqrt(s.lambda[0] * s.lambda[2] / mid(kappa_sq));
    if (!(m > 0.0) || !std::isfinite(m)) return Verdict::Unknown;
    const Interval lo(m);
    const Interval hi = kappa_sq * lo;
    const std::array<DualI, 3> lsq_d{DualI(lsq[0]), DualI(lsq[1]), DualI(lsq[2])};
    const Sym3<DualI> pencils[2] = {lower_pencil(gx, lsq_d, DualI(lo)), upper_pencil(gx, lsq_d, DualI(hi))};
    const Sym3<Interval> centers[2] = {lower_pencil(gc, lsq, lo), upper_pencil(gc, lsq, hi)};
    for (int j = 0; j < 2; ++j) {
      if (!certainly_positive(mean_value(minor1(pencils[j]), minor1(centers[j]), box, c)) ||
          !certainly_positive(mean_value(minor2(pencils[j]), minor2(centers[j]), box, c)) ||
          !certainly_positive(mean_value(det(pencils[j]), det(centers[j]), box, c))) {
        return Verdict::Unknown;
      }
    }
    return Verdict::Inside;
  }

  static Verdict outside(const LegGram<DualI>& gx, const LegGram<Interval>& gc, const std::array<Interval, 3>& lsq,
                         const Spectrum& s, const Interval& kappa_sq, const Box& box, const Point& c) {
    const std::array<DualI, 3> lsq_d{DualI(lsq[0]), DualI(lsq[1]), DualI(lsq[2])};
    Interval ratio[2];
    for (int j = 0; j < 2; ++j) {
      // v = D w: the eigenvector of M as one of the pencil (G, C)
      const Eigen::Vector3d v = s.inv_sqrt_c.asDiagonal() * s.vectors.col(j == 0 ? 0 : 2);
      const Interval num = mean_value(quadratic(gx, lsq_d, v), quadratic(gc, lsq, v), box, c);
      const Interval den = mean_value(clearance_form(gx, v), clearance_form(gc, v), box, c);
      if (!certainly_positive(den)) return Verdict::Unknown;
      ratio[j] = num / den;
    }
    // lambda_max / lambda_min >= R(v3) / R(v1) > kappa_max^2 where R(v1) >= 0
    return certainly_positive(ratio[1] - kappa_sq * ratio[0]) ? Verdict::Outside : Verdict::Unknown;
  }
};

}  // namespace

const Constraint& kappa_limit() {
  static const Kappa instance;
  return instance;
}

}  // namespace dexcube
