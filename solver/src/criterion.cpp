#include "dexcube/criterion.hpp"

#include "dexcube/constraint.hpp"
#include "dexcube/eigenvalues.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dexcube {

double PointMargins::margin() const {
  if (!in_cylinders) return std::min({clearance[0], clearance[1], clearance[2]});
  return std::min({lower, upper, joints, kappa});
}

TransmissionMatrix transmission_matrix(const Mechanism& mech, const Point& p) {
  TransmissionMatrix t;
  const LegGram<double> g = mech.legs(p);
  t.clearance = g.clearance;
  t.in_cylinders = g.clearance[0] > 0.0 && g.clearance[1] > 0.0 && g.clearance[2] > 0.0;
  if (!t.in_cylinders) return t;
  const auto lsq = mech.length_squared();
  std::array<double, 3>& r = t.inv_sqrt_clearance;
  for (std::size_t i = 0; i < 3; ++i) r[i] = 1.0 / std::sqrt(g.clearance[i]);
  // M_ij = G_ij / (eta_i eta_j), G = A A^T with G_ii = L_i^2
  t.m = {mid(lsq[0]) * r[0] * r[0], g.gram[0] * r[0] * r[1], g.gram[1] * r[0] * r[2],
         mid(lsq[1]) * r[1] * r[1], g.gram[2] * r[1] * r[2], mid(lsq[2]) * r[2] * r[2]};
  return t;
}

namespace {

// The constraints `criteria` asks for (for_each_constraint's), listed
// once for a batch of points rather than asked at every point; room for
// more than registry.cpp lists.
struct ActiveConstraints {
  std::array<const Constraint*, 8> list{};
  std::size_t count = 0;
  explicit ActiveConstraints(const Criteria& criteria) {
    for_each_constraint(criteria, [&](const Constraint& c) {
      if (count == list.size()) throw std::logic_error("point_margins: more active constraints than ActiveConstraints holds");
      list[count++] = &c;
    });
  }
};

// psi_i from M's eigenvalue: 1 / sqrt(max(lambda, 0)), the max by a
// quiet comparison so that point_margins' batch loop of it is vectorised
// (the same value as std::max(lambda, 0.0) for every lambda, NaN included).
[[gnu::always_inline]] inline double psi_of(double lambda) { return 1.0 / std::sqrt(std::isless(lambda, 0.0) ? 0.0 : lambda); }

// What point_margins finds at p from the clearances, M's eigenvalues
// lambda (ascending) and psi_of() of them (descending, so psi ascending).
PointMargins margins_given(const Mechanism& mech, const Point& p, const Criteria& criteria,
                           const ActiveConstraints& active, const std::array<double, 3>& clearance,
                           bool in_cylinders, const std::array<double, 3>& lambda, const std::array<double, 3>& psi) {
  PointMargins m;
  m.clearance = clearance;
  m.in_cylinders = in_cylinders;
  if (!m.in_cylinders) {
    m.psi.fill(std::numeric_limits<double>::quiet_NaN());
    m.lower = m.upper = -std::numeric_limits<double>::infinity();
    return m;
  }
  m.psi = psi;
  m.lower = m.psi[0] - mid(criteria.psi_min);
  m.upper = mid(criteria.psi_max) - m.psi[2];
  // Every other criterion through its type (constraint.hpp), given the
  // eigenvalues already found here; its kind says which margin it is.
  for (std::size_t k = 0; k < active.count; ++k) {
    const Constraint& c = *active.list[k];
    const double v = c.margin_given(mech, criteria, p, lambda);
    if (c.kind() == ConstraintKind::Kappa) {
      m.kappa = std::min(m.kappa, v);
    } else {
      m.joints = std::min(m.joints, v);
    }
  }
  return m;
}

}  // namespace

PointMargins point_margins(const Mechanism& mech, const Point& p, const Criteria& criteria) {
  const TransmissionMatrix t = transmission_matrix(mech, p);
  const std::array<double, 3> lambda = t.in_cylinders ? eigenvalues(t.m) : std::array<double, 3>{};
  return margins_given(mech, p, criteria, ActiveConstraints(criteria), t.clearance, t.in_cylinders, lambda,
                       {psi_of(lambda[2]), psi_of(lambda[1]), psi_of(lambda[0])});
}

void point_margins(const Mechanism& mech, std::span<const Point> p, const Criteria& criteria,
                   std::span<PointMargins> out) {
  const std::size_t n = std::min(p.size(), out.size());
  const ActiveConstraints active(criteria);
  const std::array<Interval, 3> lsq = mech.length_squared();
  const double l0 = mid(lsq[0]), l1 = mid(lsq[1]), l2 = mid(lsq[2]);
  // A block of points' numbers one array each, the layout the compiler
  // vectorises; every value is formed by the same operations as
  // transmission_matrix's and point_margins(p)'s.
  constexpr std::size_t kBlock = 64;
  double c0[kBlock], c1[kBlock], c2[kBlock], g0[kBlock], g1[kBlock], g2[kBlock];
  double a00[kBlock], a01[kBlock], a02[kBlock], a11[kBlock], a12[kBlock], a22[kBlock];
  double lo[kBlock], mid_[kBlock], hi[kBlock], psi0[kBlock], psi1[kBlock], psi2[kBlock];
  bool inside[kBlock];
  for (std::size_t first = 0; first < n; first += kBlock) {
    const std::size_t count = std::min(kBlock, n - first);
    for (std::size_t i = 0; i < count; ++i) {
      const LegGram<double> g = mech.legs(p[first + i]);
      c0[i] = g.clearance[0], c1[i] = g.clearance[1], c2[i] = g.clearance[2];
      g0[i] = g.gram[0], g1[i] = g.gram[1], g2[i] = g.gram[2];
    }
    for (std::size_t i = 0; i < count; ++i) {
      const bool in = (c0[i] > 0.0) & (c1[i] > 0.0) & (c2[i] > 0.0);
      const double r0 = 1.0 / std::sqrt(c0[i]), r1 = 1.0 / std::sqrt(c1[i]), r2 = 1.0 / std::sqrt(c2[i]);
      // Outside the cylinders there is no M: a matrix with distinct
      // eigenvalues in its place keeps the pass uniform (the identity
      // would leave it for the scalar path), and its eigenvalues are unused.
      a00[i] = in ? l0 * r0 * r0 : 1.0;
      a01[i] = in ? g0[i] * r0 * r1 : 0.0;
      a02[i] = in ? g1[i] * r0 * r2 : 0.0;
      a11[i] = in ? l1 * r1 * r1 : 2.0;
      a12[i] = in ? g2[i] * r1 * r2 : 0.0;
      a22[i] = in ? l2 * r2 * r2 : 3.0;
      inside[i] = in;
    }
    eigenvalues(Sym3Columns{a00, a01, a02, a11, a12, a22}, count, Ascending3Columns{lo, mid_, hi});
    for (std::size_t i = 0; i < count; ++i) {
      psi0[i] = psi_of(hi[i]), psi1[i] = psi_of(mid_[i]), psi2[i] = psi_of(lo[i]);
    }
    for (std::size_t i = 0; i < count; ++i) {
      out[first + i] = margins_given(mech, p[first + i], criteria, active, {c0[i], c1[i], c2[i]}, inside[i],
                                     {lo[i], mid_[i], hi[i]}, {psi0[i], psi1[i], psi2[i]});
    }
  }
}

}  // namespace dexcube
