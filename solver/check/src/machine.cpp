#include "machine.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace check {

bool operator==(const Box& a, const Box& b) { return a.lo == b.lo && a.hi == b.hi; }

bool finish_machine(Machine& m, std::string& why) {
  if (m.tsai) {
    m.dim = 3;
    return true;
  }
  if (m.delta) {
    const DeltaGeometry& g = *m.delta;
    if (!g.a.certainly_positive() || !g.f.certainly_positive()) {
      why = "the arm and forearm lengths must be > 0";
      return false;
    }
    m.dim = 3;
    return true;
  }
  bool all_z = true;
  for (int i = 0; i < 3; ++i) {
    Leg& leg = m.legs[static_cast<std::size_t>(i)];
    // The actuator's unit vector is the written direction normalised,
    // enclosed: a direction of 13 decimals, or (60/61, 0, 11/61), is a unit
    // vector only to within its rounding, and the model's projections need
    // |e| = 1 exactly. An exact unit vector such as (0, 0, 1) stays exact.
    const I norm = sqr(leg.e[0]) + sqr(leg.e[1]) + sqr(leg.e[2]);
    if (!(norm - I(0.5)).certainly_positive() || !(I(2.0) - norm).certainly_positive()) {
      why = "leg " + std::to_string(i + 1) + ": the direction is not a unit vector (|e|^2 not near 1)";
      return false;
    }
    const I length = sqrt(norm);
    for (I& x : leg.e) x = x / length;
    if (!leg.length.certainly_positive()) {
      why = "leg " + std::to_string(i + 1) + ": the length is not > 0";
      return false;
    }
    leg.axis = -1;
    for (int k = 0; k < 3; ++k) {
      const I& a = leg.e[static_cast<std::size_t>(k)];
      const I& b = leg.e[static_cast<std::size_t>((k + 1) % 3)];
      const I& c = leg.e[static_cast<std::size_t>((k + 2) % 3)];
      const bool unit = a.inf_down() == a.sup_up() && std::fabs(a.inf_down()) == 1.0;
      const bool zero = b.inf_down() == 0.0 && b.sup_up() == 0.0 && c.inf_down() == 0.0 && c.sup_up() == 0.0;
      if (unit && zero) {
        leg.axis = k;
        leg.axis_sign = a.inf_down();
      }
    }
    all_z = all_z && leg.axis == 2;
  }
  m.dim = all_z ? 2 : 3;
  return true;
}

namespace {

using Sym = std::array<std::array<D, 3>, 3>;

I box_interval(const Box& x, int k) { return I(x.lo[static_cast<std::size_t>(k)], x.hi[static_cast<std::size_t>(k)]); }

I times(const I& a, const I& b) { return a * b; }
D times(const D& a, const I& b) { return b * a; }

// q_i perp as three components (two coordinates for an axis-aligned leg).
template <class T>
std::array<T, 3> perp(const Leg& leg, const std::array<T, 3>& q) {
  if (leg.axis >= 0) {
    std::array<T, 3> r = q;
    r[static_cast<std::size_t>(leg.axis)] = T{};
    return r;
  }
  // q - (q . e) e, e a unit vector
  T t = times(q[0], leg.e[0]) + times(q[1], leg.e[1]);
  t = t + times(q[2], leg.e[2]);
  return {q[0] - times(t, leg.e[0]), q[1] - times(t, leg.e[1]), q[2] - times(t, leg.e[2])};
}

I plus_constant(const I& a, const I& c) { return a + c; }
D plus_constant(const D& a, const I& c) { return {a.v + c, a.d}; }
D minus_from_constant(const I& c, const D& a) { return {c - a.v, {-a.d[0], -a.d[1], -a.d[2]}}; }
I minus_from_constant(const I& c, const I& a) { return c - a; }

// The legs at p: the rows u_i of A, the clearances c_i (B_ii^2) and
// |u_i|^2 = L_i^2 (f^2 for the Delta). u_i needs every c_i > 0 on p.
template <class T>
struct Legs {
  std::array<std::array<T, 3>, 3> u;
  std::array<T, 3> c;
  std::array<I, 3> length_sq;
};

// The clearances c_i over p.
template <class T>
std::array<T, 3> clearances(const Machine& m, const std::array<T, 3>& p) {
  std::array<T, 3> c;
  for (std::size_t i = 0; i < 3; ++i) {
    if (m.delta) {
      c[i] = delta_leg(*m.delta, i, p).clearance;
      continue;
    }
    if (m.tsai) {
      c[i] = tsai_rho_sq(tsai_leg(*m.tsai, i, p));
      continue;
    }
    const Leg& leg = m.legs[i];
    std::array<T, 3> q{plus_constant(p[0], leg.offset[0]), plus_constant(p[1], leg.offset[1]),
                       plus_constant(p[2], leg.offset[2])};
    const std::array<T, 3> w = perp(leg, q);
    T n2 = sqr(w[0]) + sqr(w[1]);  // sqr, not w * w: |q perp|^2 >= 0
    n2 = n2 + sqr(w[2]);
    c[i] = minus_from_constant(sqr(leg.length), n2);
  }
  return c;
}

template <class T>
Legs<T> legs_at(const Machine& m, const std::array<T, 3>& p) {
  Legs<T> out;
  for (std::size_t i = 0; i < 3; ++i) {
    if (m.delta) {
      const DeltaLeg<T> l = delta_leg(*m.delta, i, p);
      out.c[i] = l.clearance;
      out.u[i] = delta_forearm(*m.delta, i, l);
      out.length_sq[i] = sqr(m.delta->f);
      continue;
    }
    if (m.tsai) {
      // the unscaled rows w_i, B_ii^2 = rho_i^2 = |w_i|^2 (tsai.hpp)
      out.u[i] = tsai_leg(*m.tsai, i, p);
      out.c[i] = tsai_rho_sq(out.u[i]);
      continue;
    }
    const Leg& leg = m.legs[i];
    std::array<T, 3> q{plus_constant(p[0], leg.offset[0]), plus_constant(p[1], leg.offset[1]),
                       plus_constant(p[2], leg.offset[2])};
    const std::array<T, 3> w = perp(leg, q);
    T n2 = sqr(w[0]) + sqr(w[1]);  // sqr, not w * w: |q perp|^2 >= 0
    n2 = n2 + sqr(w[2]);
    out.c[i] = minus_from_constant(sqr(leg.length), n2);
    T eta = sqrt(out.c[i]);
    if (leg.branch < 0) eta = -eta;
    for (std::size_t k = 0; k < 3; ++k) out.u[i][k] = w[k] + times(eta, leg.e[k]);  // u_i = q_i perp + eta_i e_i
    out.length_sq[i] = sqr(leg.length);
  }
  return out;
}

// P_lo (which 0) or P_hi (1); every c_i must be > 0 on p.
template <class T>
std::array<std::array<T, 3>, 3> pencil_of(const Machine& m, const Legs<T>& legs, int which) {
  const auto& u = legs.u;
  const auto& c = legs.c;
  std::array<std::array<T, 3>, 3> P;
  for (std::size_t i = 0; i < 3; ++i) {
    const I& L2 = legs.length_sq[i];
    if (m.tsai) {
      // diagonal: |w_i|^2 = c_i, so c_i (1 - lo) and c_i (hi - 1)
      P[i][i] = which == 0 ? times(c[i], I(1.0) - m.lo) : times(c[i], m.hi - I(1.0));
    } else {
      // diagonal: |u_i|^2 = L_i^2 exactly
      P[i][i] = which == 0 ? minus_from_constant(L2, times(c[i], m.lo)) : plus_constant(times(c[i], m.hi), -L2);
    }
    for (std::size_t j = i + 1; j < 3; ++j) {
      T g = u[i][0] * u[j][0] + u[i][1] * u[j][1];
      g = g + u[i][2] * u[j][2];
      P[i][j] = which == 0 ? g : -g;
      P[j][i] = P[i][j];
    }
  }
  return P;
}

template <class T>
std::array<std::array<T, 3>, 3> pencil(const Machine& m, const std::array<T, 3>& p, int which) {
  return pencil_of(m, legs_at(m, p), which);
}

template <class T>
T det3(const std::array<std::array<T, 3>, 3>& a) {
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[1][2]) - a[0][1] * (a[0][1] * a[2][2] - a[1][2] * a[0][2]) +
         a[0][2] * (a[0][1] * a[1][2] - a[1][1] * a[0][2]);
}

std::array<I, 3> interval_point(const Box& x) {
  return {box_interval(x, 0), box_interval(x, 1), box_interval(x, 2)};
}
std::array<D, 3> dual_point(const Box& x) {
  return {variable(box_interval(x, 0), 0), variable(box_interval(x, 1), 1), variable(box_interval(x, 2), 2)};
}
std::array<double, 3> midpoint(const Box& x) {
  return {0.5 * (x.lo[0] + x.hi[0]), 0.5 * (x.lo[1] + x.hi[1]), 0.5 * (x.lo[2] + x.hi[2])};
}
Box thin(const std::array<double, 3>& p) { return {p, p}; }

bool all_clear(const std::array<I, 3>& c) {
  return c[0].certainly_positive() && c[1].certainly_positive() && c[2].certainly_positive();
}

// det P over the box: natural extension intersected with the mean-value
// form f(mid) + grad f(X) . (X - mid).
// The same from the pencil over the box (duals) and at its midpoint.
I det_enclosure_of(const Box& x, const std::array<std::array<D, 3>, 3>& P,
                   const std::array<std::array<I, 3>, 3>& Pc) {
  const D d = det3(P);
  const std::array<double, 3> c = midpoint(x);
  I mv = det3(Pc);
  for (int k = 0; k < 3; ++k) {
    mv = mv + d.d[static_cast<std::size_t>(k)] * (box_interval(x, k) - I(c[static_cast<std::size_t>(k)]));
  }
  return intersect(d.v, mv);
}

I det_enclosure(const Machine& m, const Box& x, int which) {
  return det_enclosure_of(x, pencil(m, dual_point(x), which), pencil(m, interval_point(thin(midpoint(x))), which));
}

bool positive_definite(const std::array<std::array<I, 3>, 3>& a) {
  // Sylvester: every leading principal minor positive.
  return a[0][0].certainly_positive() && (a[0][0] * a[1][1] - a[0][1] * a[0][1]).certainly_positive() &&
         det3(a).certainly_positive();
}

// Diagonalises the symmetric matrix a in place (double precision, cyclic
// Jacobi rotations): a's diagonal becomes the eigenvalues, and the result's
// columns the unit eigenvectors.
std::array<std::array<double, 3>, 3> jacobi_eigen(std::array<std::array<double, 3>, 3>& a) {
  std::array<std::array<double, 3>, 3> v{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (int sweep = 0; sweep < 30; ++sweep) {
    for (std::size_t p = 0; p < 2; ++p) {
      for (std::size_t q = p + 1; q < 3; ++q) {
        if (std::fabs(a[p][q]) < 1e-300) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (std::size_t k = 0; k < 3; ++k) {  // a = J^T a J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (std::size_t k = 0; k < 3; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (std::size_t k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  return v;
}

// A unit eigenvector of the least eigenvalue of the symmetric matrix a.
// Any vector would do for the test below; a good one makes it succeed.
std::array<double, 3> least_eigenvector(std::array<std::array<double, 3>, 3> a) {
  const std::array<std::array<double, 3>, 3> v = jacobi_eigen(a);
  std::size_t least = 0;
  for (std::size_t k = 1; k < 3; ++k) {
    if (a[k][k] < a[least][least]) least = k;
  }
  return {v[0][least], v[1][least], v[2][least]};
}

// v^T P v over the box for a fixed v, natural extension intersected with
// the mean-value form: certainly negative means P is not semidefinite
// anywhere in the box.
bool quadratic_form_negative(const Box& x, const std::array<std::array<D, 3>, 3>& P,
                             const std::array<std::array<I, 3>, 3>& Pc) {
  const std::array<double, 3> c = midpoint(x);
  std::array<std::array<double, 3>, 3> a;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) a[i][j] = 0.5 * (Pc[i][j].inf_down() + Pc[i][j].sup_up());
  }
  const std::array<double, 3> v = least_eigenvector(a);
  D q = constant(I(0.0));
  I qc(0.0);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const I w = I(v[i]) * I(v[j]);
      q = q + w * P[i][j];
      qc = qc + w * Pc[i][j];
    }
  }
  for (int k = 0; k < 3; ++k) {
    qc = qc + q.d[static_cast<std::size_t>(k)] * (box_interval(x, k) - I(c[static_cast<std::size_t>(k)]));
  }
  return intersect(q.v, qc).certainly_negative();
}

// q_i . e_i - eta_i for the given eta_i (docs/method.md §1, inverse kinematics)
template <class T>
T rho_from(const Leg& leg, const std::array<T, 3>& p, const T& eta) {
  T t = times(plus_constant(p[0], leg.offset[0]), leg.e[0]) + times(plus_constant(p[1], leg.offset[1]), leg.e[1]);
  t = t + times(plus_constant(p[2], leg.offset[2]), leg.e[2]);
  return t - eta;
}

// Every rho_i certainly within its limits on the box (true without limits).
bool rho_within(const Machine& m, const Box& x) {
  if (!m.rho) return true;
  const std::array<I, 3> r = rho_enclosure(m, x);
  for (std::size_t i = 0; i < 3; ++i) {
    if (r[i].is_empty() || !r[i].certainly_at_least(m.rho->lo[i]) || !r[i].certainly_at_most(m.rho->hi[i])) {
      return false;
    }
  }
  return true;
}

// Some rho_i certainly beyond a limit wherever it is defined on the box:
// no point of the box is in W (a point outside cylinder i is not either).
bool rho_beyond(const Machine& m, const Box& x) {
  if (!m.rho) return false;
  const std::array<I, 3> r = rho_enclosure(m, x);
  for (std::size_t i = 0; i < 3; ++i) {
    if (r[i].is_empty()) continue;  // no point inside cylinder i: the tests below say outside
    if (r[i].certainly_below(m.rho->lo[i]) || r[i].certainly_above(m.rho->hi[i])) return true;
  }
  return false;
}

// Every t_i certainly within its limits on the box (true without limits).
bool theta_within(const Machine& m, const Box& x) {
  if (!m.theta) return true;
  const std::array<I, 3> t = half_angle_enclosure(m, x);
  for (std::size_t i = 0; i < 3; ++i) {
    if (t[i].is_empty() || !t[i].certainly_at_least(m.theta->lo[i]) ||
        !t[i].certainly_at_most(m.theta->hi[i])) {
      return false;
    }
  }
  return true;
}

// Some t_i certainly beyond a limit wherever leg i reaches the box: no
// point of the box is in W (a point leg i cannot reach is not either).
bool theta_beyond(const Machine& m, const Box& x) {
  if (!m.theta) return false;
  const std::array<I, 3> t = half_angle_enclosure(m, x);
  for (std::size_t i = 0; i < 3; ++i) {
    if (t[i].is_empty()) continue;
    if (t[i].certainly_below(m.theta->lo[i]) || t[i].certainly_above(m.theta->hi[i])) return true;
  }
  return false;
}

// Every passive angle certainly within the limit on the box (true without).
bool passive_within(const Machine& m, const Box& x) {
  if (!m.passive_cos) return true;
  const std::array<I, 3> margin = passive_margin_enclosure(m, x);
  for (const I& g : margin) {
    if (g.is_empty() || !g.certainly_at_least(I(0.0))) return false;
  }
  return true;
}

// Some passive angle certainly beyond the limit wherever its leg reaches.
bool passive_beyond(const Machine& m, const Box& x) {
  if (!m.passive_cos) return false;
  const std::array<I, 3> margin = passive_margin_enclosure(m, x);
  for (const I& g : margin) {
    if (!g.is_empty() && g.certainly_negative()) return true;
  }
  return false;
}

// [criteria] kappa (docs/method.md §3, "Conditioning"): with lambda_i the
// eigenvalues of M = C^-1/2 G C^-1/2 (G = (u_i . u_j), C = diag(c)),
// kappa^2 = lambda_max / lambda_min. Below, the spectrum of M at the box's
// midpoint in double precision (cyclic Jacobi): any value gives valid
// tests, a good one makes them succeed. Empty outside the cylinders.
struct MidSpectrum {
  bool defined = false;
  std::array<double, 3> lambda{};                 // unsorted
  std::array<std::array<double, 3>, 3> vectors{}; // columns
  std::array<double, 3> inv_sqrt_c{};
  std::size_t least = 0, largest = 0;
};

MidSpectrum mid_spectrum(const Machine& m, const Box& x) {
  MidSpectrum s;
  const Legs<I> legs = legs_at(m, interval_point(thin(midpoint(x))));
  const auto mid_of = [](const I& v) { return 0.5 * (v.inf_down() + v.sup_up()); };
  for (std::size_t i = 0; i < 3; ++i) {
    const double ci = mid_of(legs.c[i]);
    if (!(ci > 0.0)) return s;
    s.inv_sqrt_c[i] = 1.0 / std::sqrt(ci);
  }
  std::array<std::array<double, 3>, 3> a;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      // G_ii = |u_i|^2: L_i^2, or the 3-UPU's c_i = |w_i|^2 (tsai.hpp)
      const double g = i == j ? mid_of(m.tsai ? legs.c[i] : legs.length_sq[i])
                              : mid_of(legs.u[i][0] * legs.u[j][0] + legs.u[i][1] * legs.u[j][1] +
                                       legs.u[i][2] * legs.u[j][2]);
      a[i][j] = g * s.inv_sqrt_c[i] * s.inv_sqrt_c[j];
    }
  }
  s.vectors = jacobi_eigen(a);
  for (std::size_t k = 0; k < 3; ++k) s.lambda[k] = a[k][k];
  for (std::size_t k = 1; k < 3; ++k) {
    if (s.lambda[k] < s.lambda[s.least]) s.least = k;
    if (s.lambda[k] > s.lambda[s.largest]) s.largest = k;
  }
  s.defined = s.lambda[s.least] > 0.0 && std::isfinite(s.lambda[s.largest]);
  return s;
}

// kappa certainly at most kappa_max on the box (true without): for
// mu = sqrt(lambda_min lambda_max) / kappa_max at the midpoint, every
// eigenvalue of M lies in [mu, kappa_max^2 mu], i.e. the pencils
// P_lo = G - mu C and P_hi = kappa_max^2 mu C - G are positive definite on
// the whole box, proven as for psi: both determinants certainly positive
// on the (connected) box and both pencils positive definite at its
// midpoint.
bool kappa_within(const Machine& m, const Box& x) {
  if (!m.kappa_sq) return true;
  const MidSpectrum s = mid_spectrum(m, x);
  if (!s.defined) return false;
  const double kappa_sq_mid = 0.5 * (m.kappa_sq->inf_down() + m.kappa_sq->sup_up());
  const double mu = std::sqrt(s.lambda[s.least] * s.lambda[s.largest] / kappa_sq_mid);
  if (!(mu > 0.0) || !std::isfinite(mu)) return false;
  Machine mk = m;
  mk.lo = I(mu);
  mk.hi = *m.kappa_sq * I(mu);
  const Box c = thin(midpoint(x));
  return all_clear(clearances(m, interval_point(x))) && det_enclosure(mk, x, 0).certainly_positive() &&
         det_enclosure(mk, x, 1).certainly_positive() && positive_definite(pencil(mk, interval_point(c), 0)) &&
         positive_definite(pencil(mk, interval_point(c), 1));
}

// kappa certainly above kappa_max at every point of the box inside the
// cylinders: for the fixed v_j = C^-1/2 w_j (w_1, w_3 the extreme
// eigenvectors of M at the midpoint), the Rayleigh quotients
// R(v) = v^T G v / v^T C v lie in [lambda_min, lambda_max] wherever C is
// positive definite, so R(v_3) - kappa_max^2 R(v_1) > 0 on the box proves
// lambda_max / lambda_min > kappa_max^2 there. Each quadratic form is the
// natural extension intersected with the mean-value form.
bool kappa_beyond(const Machine& m, const Box& x) {
  if (!m.kappa_sq) return false;
  const MidSpectrum s = mid_spectrum(m, x);
  if (!s.defined) return false;
  const std::array<double, 3> mid = midpoint(x);
  const Legs<D> over = legs_at(m, dual_point(x));
  const Legs<I> at = legs_at(m, interval_point(thin(mid)));
  I ratio[2];
  for (int j = 0; j < 2; ++j) {
    const std::size_t col = j == 0 ? s.least : s.largest;
    std::array<double, 3> v;
    for (std::size_t i = 0; i < 3; ++i) v[i] = s.vectors[i][col] * s.inv_sqrt_c[i];
    D num = constant(I(0.0)), den = constant(I(0.0));
    I num_c(0.0), den_c(0.0);
    for (std::size_t i = 0; i < 3; ++i) {
      const I vi2 = I(v[i]) * I(v[i]);
      // G_ii = |u_i|^2: L_i^2, or the 3-UPU's c_i = |w_i|^2 (tsai.hpp)
      num = num + (m.tsai ? vi2 * over.c[i] : constant(vi2 * over.length_sq[i]));
      num_c = num_c + vi2 * (m.tsai ? at.c[i] : at.length_sq[i]);
      den = den + vi2 * over.c[i];
      den_c = den_c + vi2 * at.c[i];
      for (std::size_t k = i + 1; k < 3; ++k) {
        const I w = I(2.0) * I(v[i]) * I(v[k]);
        num = num + w * (over.u[i][0] * over.u[k][0] + over.u[i][1] * over.u[k][1] + over.u[i][2] * over.u[k][2]);
        num_c = num_c + w * (at.u[i][0] * at.u[k][0] + at.u[i][1] * at.u[k][1] + at.u[i][2] * at.u[k][2]);
      }
    }
    for (int k = 0; k < 3; ++k) {
      const I dx = box_interval(x, k) - I(mid[static_cast<std::size_t>(k)]);
      num_c = num_c + num.d[static_cast<std::size_t>(k)] * dx;
      den_c = den_c + den.d[static_cast<std::size_t>(k)] * dx;
    }
    const I n = intersect(num.v, num_c), d = intersect(den.v, den_c);
    if (n.is_empty() || d.is_empty() || !d.certainly_positive()) return false;
    ratio[j] = n / d;
  }
  return (ratio[1] - *m.kappa_sq * ratio[0]).certainly_positive();
}

// The Delta's working mode on the whole box: at or below the base plane,
// and rho_i^2 > 0 for every leg, so that the elbow-out solution's
// divisions are defined (implied by B_ii^2 > 0, checked all the same).
bool delta_mode_holds(const DeltaGeometry& g, const Box& x) {
  if (!(x.hi[2] <= 0.0)) return false;
  const std::array<I, 3> p = interval_point(x);
  for (std::size_t i = 0; i < 3; ++i) {
    if (!delta_leg(g, i, p).rho_sq.certainly_positive()) return false;
  }
  return true;
}

}  // namespace

std::array<I, 3> rho_enclosure(const Machine& m, const Box& x) {
  const std::array<I, 3> p = interval_point(x);
  const std::array<I, 3> c = clearances(m, p);
  const I nonnegative(0.0, std::numeric_limits<double>::infinity());
  std::array<I, 3> out;
  if (m.tsai) {
    // rho_i = sqrt(c_i), c_i = |w_i|^2 enclosed exactly (tsai.hpp)
    for (std::size_t i = 0; i < 3; ++i) out[i] = sqrt(intersect(c[i], nonnegative));
    return out;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const Leg& leg = m.legs[i];
    // rho_i is defined where c_i >= 0: enclose it over that part only
    const I ci = intersect(c[i], nonnegative);
    if (ci.is_empty()) {
      out[i] = ci;
      continue;
    }
    const I root = sqrt(ci);
    out[i] = rho_from(leg, p, leg.branch < 0 ? -root : root);
    if (!c[i].certainly_positive()) continue;  // the gradient 1 / sqrt(c_i) is unbounded
    // mean-value form rho(mid) + grad rho(X) . (X - mid)
    const std::array<D, 3> pd = dual_point(x);
    const D root_d = sqrt(clearances(m, pd)[i]);
    const D r = rho_from(leg, pd, leg.branch < 0 ? -root_d : root_d);
    const std::array<double, 3> mid = midpoint(x);
    const std::array<I, 3> pm = interval_point(thin(mid));
    const I root_m = sqrt(clearances(m, pm)[i]);
    I mv = rho_from(leg, pm, leg.branch < 0 ? -root_m : root_m);
    for (std::size_t k = 0; k < 3; ++k) mv = mv + r.d[k] * (box_interval(x, static_cast<int>(k)) - I(mid[k]));
    out[i] = intersect(out[i], mv);
  }
  return out;
}

std::array<I, 3> half_angle_enclosure(const Machine& m, const Box& x) {
  const DeltaGeometry& g = *m.delta;
  const std::array<I, 3> p = interval_point(x);
  const I nonnegative(0.0, std::numeric_limits<double>::infinity());
  std::array<I, 3> out;
  for (std::size_t i = 0; i < 3; ++i) {
    const DeltaLeg<I> l = delta_leg(g, i, p);
    // t_i is defined where B_ii^2 >= 0: enclose it over that part only
    const I b2 = intersect(l.clearance, nonnegative);
    if (b2.is_empty()) {
      out[i] = b2;
      continue;
    }
    out[i] = delta_half_angle_tan(g, l, sqrt(b2));
    if (!l.clearance.certainly_positive()) continue;  // d s = d B^2 / (2 s) is unbounded
    // mean-value form t(mid) + grad t(X) . (X - mid)
    const DeltaLeg<D> ld = delta_leg(g, i, dual_point(x));
    const D td = delta_half_angle_tan(g, ld, sqrt(ld.clearance));
    const std::array<double, 3> mid = midpoint(x);
    const DeltaLeg<I> lm = delta_leg(g, i, interval_point(thin(mid)));
    I mv = delta_half_angle_tan(g, lm, sqrt(lm.clearance));
    for (std::size_t k = 0; k < 3; ++k) mv = mv + td.d[k] * (box_interval(x, static_cast<int>(k)) - I(mid[k]));
    out[i] = intersect(out[i], mv);
  }
  return out;
}

namespace {

// The margin of passive_margin_enclosure for leg i; `root` is sqrt(c_i)
// (the Delta's s), used by the Delta only.
template <class T>
T passive_margin(const Machine& m, std::size_t i, const std::array<T, 3>& p, const T& clearance, const T& root) {
  const I& k = *m.passive_cos;
  if (m.delta) return -delta_forearm_z(delta_leg(*m.delta, i, p), root) - lift(m.delta->f * k, root);
  // the 3-UPU's leg against the downward vertical: cos = -w_i[2] / rho_i,
  // root = rho_i (tsai.hpp)
  if (m.tsai) return -p[2] - times(root, k);
  return clearance - lift(sqr(m.legs[i].length) * sqr(k), root);
}

}  // namespace

std::array<I, 3> passive_margin_enclosure(const Machine& m, const Box& x) {
  const std::array<I, 3> p = interval_point(x);
  const std::array<I, 3> c = clearances(m, p);
  const I nonnegative(0.0, std::numeric_limits<double>::infinity());
  std::array<I, 3> out;
  for (std::size_t i = 0; i < 3; ++i) {
    // the passive angle is defined where leg i reaches: c_i >= 0
    const I ci = intersect(c[i], nonnegative);
    if (ci.is_empty()) {
      out[i] = ci;
      continue;
    }
    out[i] = passive_margin(m, i, p, ci, sqrt(ci));
    if (!c[i].certainly_positive()) continue;  // d sqrt(c_i) is unbounded
    // mean-value form g(mid) + grad g(X) . (X - mid)
    const std::array<D, 3> pd = dual_point(x);
    const D cd = clearances(m, pd)[i];
    const D gd = passive_margin(m, i, pd, cd, sqrt(cd));
    const std::array<double, 3> mid = midpoint(x);
    const std::array<I, 3> pm = interval_point(thin(mid));
    const I cm = clearances(m, pm)[i];
    I mv = passive_margin(m, i, pm, cm, sqrt(cm));
    for (std::size_t k = 0; k < 3; ++k) mv = mv + gd.d[k] * (box_interval(x, static_cast<int>(k)) - I(mid[k]));
    out[i] = intersect(out[i], mv);
  }
  return out;
}

std::array<I, 3> clearance_enclosure(const Machine& m, const Box& x) { return clearances(m, interval_point(x)); }
std::array<std::array<I, 3>, 3> pencil_enclosure(const Machine& m, const Box& x, int which) {
  return pencil(m, interval_point(x), which);
}
I det_pencil_enclosure(const Machine& m, const Box& x, int which) { return det_enclosure(m, x, which); }

// Every symmetric matrix A with |A_ij - a_ij| <= r_ij, for the entries'
// enclosures [a_ij - r_ij, a_ij + r_ij] (a the midpoints), is positive
// definite when a - r I is, r >= max_i sum_j r_ij: by Weyl's inequality
// lambda_min(A) >= lambda_min(a) - |A - a|_2, and for the symmetric A - a,
// |A - a|_2 = its spectral radius <= its largest row sum <= r. a - r I is
// tested by Sylvester on its enclosure. Unlike the determinant of the
// enclosures, this keeps the entries' dependency on the parameters out of
// the cancellation in det P near a contact (docs/certificate.md).
bool positive_definite_entrywise(const std::array<std::array<I, 3>, 3>& a) {
  std::array<double, 3> mid_row{};
  std::array<std::array<double, 3>, 3> mid{};
  double r = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    I row(0.0);
    for (std::size_t j = 0; j < 3; ++j) {
      if (!a[i][j].is_bounded()) return false;
      const double c = 0.5 * (a[i][j].inf_down() + a[i][j].sup_up());
      mid[i][j] = c;
      // the radius about c, rounded up: max(sup - c, c - inf)
      const I up = I(a[i][j].sup_up()) - I(c), down = I(c) - I(a[i][j].inf_down());
      row = row + I(std::max(up.sup_up(), down.sup_up()));
    }
    mid_row[i] = row.sup_up();
    r = std::max(r, mid_row[i]);
  }
  std::array<std::array<I, 3>, 3> shifted_a;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) shifted_a[i][j] = i == j ? I(mid[i][j]) - I(r) : I(mid[i][j]);
  }
  // mid is symmetric: a[i][j] and a[j][i] are the same enclosure
  return positive_definite(shifted_a);
}

bool inside_entrywise(const Machine& m, const Box& x) {
  if (m.delta && !delta_mode_holds(*m.delta, x)) return false;
  if (m.tsai && !(x.hi[2] <= 0.0)) return false;  // the working mode (machine.hpp)
  if (!all_clear(clearances(m, interval_point(x)))) return false;
  // each entry by its natural extension intersected with its mean-value
  // form in x, f(mid) + grad f(X) . (X - mid)
  const Legs<D> over = legs_at(m, dual_point(x));
  const Legs<I> center = legs_at(m, interval_point(thin(midpoint(x))));
  const std::array<double, 3> c = midpoint(x);
  for (int which = 0; which < 2; ++which) {
    const auto P = pencil_of(m, over, which);
    auto a = pencil_of(m, center, which);
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        I mv = a[i][j];
        for (int k = 0; k < 3; ++k) {
          mv = mv + P[i][j].d[static_cast<std::size_t>(k)] * (box_interval(x, k) - I(c[static_cast<std::size_t>(k)]));
        }
        a[i][j] = intersect(P[i][j].v, mv);
      }
    }
    if (!positive_definite_entrywise(a)) return false;
  }
  return rho_within(m, x) && theta_within(m, x) && passive_within(m, x) && kappa_within(m, x);
}

bool inside(const Machine& m, const Box& x) {
  if (m.delta && !delta_mode_holds(*m.delta, x)) return false;
  if (m.tsai && !(x.hi[2] <= 0.0)) return false;  // the working mode (machine.hpp)
  if (!all_clear(clearances(m, interval_point(x)))) return false;
  // The legs over the box (duals) and at its midpoint, once for both pencils.
  const Legs<D> over = legs_at(m, dual_point(x));
  const Legs<I> center = legs_at(m, interval_point(thin(midpoint(x))));
  std::array<std::array<std::array<I, 3>, 3>, 2> at_center;
  for (int which = 0; which < 2; ++which) {
    at_center[static_cast<std::size_t>(which)] = pencil_of(m, center, which);
    if (!det_enclosure_of(x, pencil_of(m, over, which), at_center[static_cast<std::size_t>(which)])
             .certainly_positive()) {
      return false;
    }
  }
  return positive_definite(at_center[0]) && positive_definite(at_center[1]) && rho_within(m, x) &&
         theta_within(m, x) && passive_within(m, x) && kappa_within(m, x);
}

bool outside(const Machine& m, const Box& x) {
  if ((m.delta || m.tsai) && x.lo[2] > 0.0) return true;  // above the base: not the working mode
  if (rho_beyond(m, x) || theta_beyond(m, x) || passive_beyond(m, x) || kappa_beyond(m, x)) return true;
  const std::array<I, 3> c = clearances(m, interval_point(x));
  for (std::size_t i = 0; i < 3; ++i) {
    if (c[i].certainly_negative()) return true;  // outside cylinder i
    // P_hi's diagonal entry: negative means P_hi is not semidefinite (and
    // holds outside the cylinder as well)
    if (m.tsai) {
      // P_hi's diagonal c_i (hi - 1): psi_min > 1 leaves no dextrous point
      if ((c[i] * (m.hi - I(1.0))).certainly_negative()) return true;
      continue;
    }
    const I L2 = m.delta ? sqr(m.delta->f) : sqr(m.legs[i].length);
    if ((c[i] * m.hi - L2).certainly_negative()) return true;
  }
  if (!all_clear(c)) return false;
  // A symmetric matrix with a negative principal minor is not semidefinite.
  const Legs<I> natural = legs_at(m, interval_point(x));
  for (int which = 0; which < 2; ++which) {
    const auto P = pencil_of(m, natural, which);
    for (std::size_t i = 0; i < 3; ++i) {
      if (P[i][i].certainly_negative()) return true;
      for (std::size_t j = i + 1; j < 3; ++j) {
        if ((P[i][i] * P[j][j] - P[i][j] * P[i][j]).certainly_negative()) return true;
      }
    }
  }
  // The legs over the box (duals) and at its midpoint, once for both
  // pencils and both remaining tests.
  const Legs<D> over = legs_at(m, dual_point(x));
  const Legs<I> center = legs_at(m, interval_point(thin(midpoint(x))));
  for (int which = 0; which < 2; ++which) {
    const auto PD = pencil_of(m, over, which);
    const auto Pc = pencil_of(m, center, which);
    if (det_enclosure_of(x, PD, Pc).certainly_negative()) return true;
    if (quadratic_form_negative(x, PD, Pc)) return true;
  }
  return false;
}

int widest(const Box& x, int dim) {
  int best = 0;
  for (int k = 1; k < dim; ++k) {
    if (x.hi[static_cast<std::size_t>(k)] - x.lo[static_cast<std::size_t>(k)] >
        x.hi[static_cast<std::size_t>(best)] - x.lo[static_cast<std::size_t>(best)]) {
      best = k;
    }
  }
  return best;
}

std::array<Box, 2> bisect(const Box& x, int k) {
  const auto kk = static_cast<std::size_t>(k);
  const double mid = 0.5 * (x.lo[kk] + x.hi[kk]);
  Box a = x, b = x;
  a.hi[kk] = mid;
  b.lo[kk] = mid;
  return {a, b};
}

bool inside_by_bisection(const Machine& m, const Box& x, int depth) {
  if (inside(m, x)) return true;
  if (depth == 0) return false;
  const auto halves = bisect(x, widest(x, m.dim));
  return inside_by_bisection(m, halves[0], depth - 1) && inside_by_bisection(m, halves[1], depth - 1);
}

bool outside_by_bisection(const Machine& m, const Box& x, int depth) {
  if (outside(m, x)) return true;
  if (depth == 0) return false;
  const auto halves = bisect(x, widest(x, m.dim));
  return outside_by_bisection(m, halves[0], depth - 1) && outside_by_bisection(m, halves[1], depth - 1);
}

Box shifted(const Box& c, double h, const std::array<double, 3>& s, int dim) {
  Box o = c;
  for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
    const I hs = I(h) * I(s[k]);
    o.lo[k] = (I(c.lo[k]) + hs).inf_down();
    o.hi[k] = (I(c.hi[k]) + hs).sup_up();
  }
  return o;
}

bool pair_holds(const Machine& m, const Box& c, const std::array<std::array<double, 3>, 2>& s, double h,
                const std::array<int, 2>& pencils, const std::array<double, 2>& weights, int depth) {
  const std::array<double, 3> mid = midpoint(c);
  I total = I(0.0);
  bool ok = true;
  std::array<I, 3> slope{I(0.0), I(0.0), I(0.0)};
  for (std::size_t j = 0; j < 2 && ok; ++j) {
    const Box x = shifted(c, h, s[j], m.dim);  // where c + h s_j lies
    if (!all_clear(clearances(m, interval_point(x)))) {
      ok = false;
      break;
    }
    // f_j at the midpoint centre: det P_j(mid + h s_j), mid + h s_j enclosed
    std::array<I, 3> y;
    for (std::size_t k = 0; k < 3; ++k) y[k] = k < static_cast<std::size_t>(m.dim) ? I(mid[k]) + I(h) * I(s[j][k]) : I(mid[k]);
    const I w(weights[j]);
    total = total + w * det3(pencil(m, y, pencils[j]));
    // d f_j / d c = grad det P_j at c + h s_j, enclosed over x
    const D d = det3(pencil(m, dual_point(x), pencils[j]));
    for (std::size_t k = 0; k < 3; ++k) slope[k] = slope[k] + w * d.d[k];
  }
  if (ok) {
    for (std::size_t k = 0; k < static_cast<std::size_t>(m.dim); ++k) {
      total = total + slope[k] * (box_interval(c, static_cast<int>(k)) - I(mid[k]));
    }
    if (total.certainly_negative()) return true;
  }
  if (depth == 0) return false;
  const auto halves = bisect(c, widest(c, m.dim));
  return pair_holds(m, halves[0], s, h, pencils, weights, depth - 1) &&
         pair_holds(m, halves[1], s, h, pencils, weights, depth - 1);
}

namespace {

using Vec = std::array<I, 3>;
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
I dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// A box holding the intersection of the cylinders whatever the rails'
// directions (written from docs/method.md, "workspace bounds"): a point p
// of cylinder n has |f . (p + o_n)| <= |f| L_n for every f perpendicular to
// e_n. For a basis b_m (the three directions, or two of them and their
// cross product) with dual basis f_m (f_m . b_n = 1 if m = n, else 0),
// f_m is perpendicular to every b_n, n != m, so f_m . p is bounded by
// those b_n that are directions; and p = sum_m (f_m . p) b_m. All of it in
// MPFI with the enclosed unit directions, so the box holds W of the real
// machine; the bases' boxes are intersected. A basis that is not
// certainly one (its determinant not certainly away from 0) is skipped.
Box dual_basis_bounds(const Machine& m) {
  const double inf = std::numeric_limits<double>::infinity();
  Box out{{-inf, -inf, -inf}, {inf, inf, inf}};
  struct Basis {
    std::array<Vec, 3> b;
    std::array<int, 3> leg;  // the leg whose direction b_m is, -1 for the cross product
  };
  std::vector<Basis> bases;
  bases.push_back({{m.legs[0].e, m.legs[1].e, m.legs[2].e}, {0, 1, 2}});
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      const Vec& a = m.legs[static_cast<std::size_t>(i)].e;
      const Vec& c = m.legs[static_cast<std::size_t>(j)].e;
      bases.push_back({{a, c, cross(a, c)}, {i, j, -1}});
    }
  }
  for (const Basis& basis : bases) {
    const auto& b = basis.b;
    const std::array<Vec, 3> c{cross(b[1], b[2]), cross(b[2], b[0]), cross(b[0], b[1])};
    const I det = dot(b[0], c[0]);
    if (!det.certainly_positive() && !det.certainly_negative()) continue;
    std::array<I, 3> range;
    std::array<bool, 3> bounded{false, false, false};
    for (std::size_t mm = 0; mm < 3; ++mm) {
      const Vec f{c[mm][0] / det, c[mm][1] / det, c[mm][2] / det};
      const I norm = sqrt(dot(f, f));
      for (std::size_t n = 0; n < 3; ++n) {
        const int leg = basis.leg[n];
        if (n == mm || leg < 0) continue;
        const Leg& l = m.legs[static_cast<std::size_t>(leg)];
        const I reach = norm * l.length;
        const I r = I(-reach.sup_up(), reach.sup_up()) - dot(f, l.offset);
        range[mm] = bounded[mm] ? intersect(range[mm], r) : r;
        bounded[mm] = true;
      }
    }
    if (!bounded[0] || !bounded[1] || !bounded[2]) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      const I x = b[0][k] * range[0] + b[1][k] * range[1] + b[2][k] * range[2];
      if (x.is_empty()) continue;
      out.lo[k] = std::max(out.lo[k], x.inf_down());
      out.hi[k] = std::min(out.hi[k], x.sup_up());
    }
  }
  return out;
}

}  // namespace

Box workspace_bounds(const Machine& m) {
  const double inf = std::numeric_limits<double>::infinity();
  Box b{{-inf, -inf, -inf}, {inf, inf, inf}};
  if (m.delta) {
    // B_ii^2 >= 0 means a rho >= |Q| >= Q, and with rho <= |d_i| that gives
    // (|d_i| - a)^2 <= f^2: p lies in the ball of radius a + f about
    // (R - r) u_i. The working mode adds z <= 0.
    const DeltaGeometry& g = *m.delta;
    const I reach = g.a + g.f;
    for (std::size_t i = 0; i < 3; ++i) {
      const std::array<I, 2> center{-g.rr * g.cu[i], -g.rr * g.su[i]};
      for (std::size_t k = 0; k < 2; ++k) {
        b.lo[k] = std::max(b.lo[k], (center[k] - reach).inf_down());
        b.hi[k] = std::min(b.hi[k], (center[k] + reach).sup_up());
      }
    }
    b.lo[2] = (-reach).inf_down();
    b.hi[2] = 0.0;
    return b;
  }
  if (m.tsai) {
    // rho_i <= rho_max_i: p lies in the ball of that radius about
    // -(r - R) u_i; the working mode adds z <= 0.
    const TsaiGeometry& g = *m.tsai;
    for (std::size_t i = 0; i < 3 && m.rho; ++i) {
      const I& reach = m.rho->hi[i];
      const std::array<I, 2> center{-g.rr * g.cu[i], -g.rr * g.su[i]};
      for (std::size_t k = 0; k < 2; ++k) {
        b.lo[k] = std::max(b.lo[k], (center[k] - reach).inf_down());
        b.hi[k] = std::min(b.hi[k], (center[k] + reach).sup_up());
      }
      b.lo[2] = std::max(b.lo[2], (-reach).inf_down());
    }
    b.hi[2] = 0.0;
    return b;
  }
  for (const Leg& leg : m.legs) {
    if (leg.axis < 0) continue;
    // cylinder: |q_k| <= L for the two coordinates k other than the axis,
    // q = p + offset
    for (std::size_t k = 0; k < 3; ++k) {
      if (static_cast<int>(k) == leg.axis) continue;
      b.lo[k] = std::max(b.lo[k], (-leg.length - leg.offset[k]).inf_down());
      b.hi[k] = std::min(b.hi[k], (leg.length - leg.offset[k]).sup_up());
    }
  }
  if (m.dim == 3) {
    const Box d = dual_basis_bounds(m);
    for (std::size_t k = 0; k < 3; ++k) {
      b.lo[k] = std::max(b.lo[k], d.lo[k]);
      b.hi[k] = std::min(b.hi[k], d.hi[k]);
    }
  }
  if (m.dim == 2) b.lo[2] = b.hi[2] = 0.0;
  return b;
}

}  // namespace check
