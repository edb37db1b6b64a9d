#include "dexcube/criterion.hpp"

#include "dexcube/constraint.hpp"
#include "dexcube/eigenvalues.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

// What point_margins finds from M = t.m and its eigenvalues lambda
// (ascending), both at p.
PointMargins margins_given(const Mechanism& mech, const Point& p, const Criteria& criteria,
                           const TransmissionMatrix& t, const std::array<double, 3>& lambda) {
  PointMargins m;
  m.clearance = t.clearance;
  m.in_cylinders = t.in_cylinders;
  if (!m.in_cylinders) {
    m.psi.fill(std::numeric_limits<double>::quiet_NaN());
    m.lower = m.upper = -std::numeric_limits<double>::infinity();
    return m;
  }
  for (std::size_t i = 0; i < 3; ++i) m.psi[i] = 1.0 / std::sqrt(std::max(lambda[2 - i], 0.0));
  m.lower = m.psi[0] - mid(criteria.psi_min);
  m.upper = mid(criteria.psi_max) - m.psi[2];
  // Every other criterion through its type (constraint.hpp), given the
  // eigenvalues already found here; its kind says which margin it is.
  for_each_constraint(criteria, [&](const Constraint& c) {
    const double v = c.margin_given(mech, criteria, p, lambda);
    if (c.kind() == ConstraintKind::Kappa) {
      m.kappa = std::min(m.kappa, v);
    } else {
      m.joints = std::min(m.joints, v);
    }
  });
  return m;
}

}  // namespace

PointMargins point_margins(const Mechanism& mech, const Point& p, const Criteria& criteria) {
  const TransmissionMatrix t = transmission_matrix(mech, p);
  return margins_given(mech, p, criteria, t, t.in_cylinders ? eigenvalues(t.m) : std::array<double, 3>{});
}

void point_margins(const Mechanism& mech, std::span<const Point> p, const Criteria& criteria,
                   std::span<PointMargins> out) {
  const std::size_t n = std::min(p.size(), out.size());
  constexpr std::size_t kBlock = 64;
  std::array<TransmissionMatrix, kBlock> t;
  std::array<Sym3<double>, kBlock> m;
  std::array<std::array<double, 3>, kBlock> lambda;
  for (std::size_t first = 0; first < n; first += kBlock) {
    const std::size_t count = std::min(kBlock, n - first);
    for (std::size_t i = 0; i < count; ++i) {
      t[i] = transmission_matrix(mech, p[first + i]);
      // outside the cylinders there is no M; any matrix keeps the pass uniform
      m[i] = t[i].in_cylinders ? t[i].m : Sym3<double>{1, 0, 0, 1, 0, 1};
    }
    eigenvalues(std::span<const Sym3<double>>(m.data(), count), std::span<std::array<double, 3>>(lambda.data(), count));
    for (std::size_t i = 0; i < count; ++i) out[first + i] = margins_given(mech, p[first + i], criteria, t[i], lambda[i]);
  }
}

}  // namespace dexcube
