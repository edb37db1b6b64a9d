#include "dexcube/criterion.hpp"

#include "dexcube/constraint.hpp"

#include <Eigen/Eigenvalues>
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
  Eigen::Matrix3d G;
  G << mid(lsq[0]), g.gram[0], g.gram[1],  //
      g.gram[0], mid(lsq[1]), g.gram[2],   //
      g.gram[1], g.gram[2], mid(lsq[2]);
  const Eigen::Vector3d inv_eta(1.0 / std::sqrt(g.clearance[0]), 1.0 / std::sqrt(g.clearance[1]),
                                1.0 / std::sqrt(g.clearance[2]));
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(t.m.data()) =
      inv_eta.asDiagonal() * G * inv_eta.asDiagonal();
  for (int i = 0; i < 3; ++i) t.inv_sqrt_clearance[static_cast<std::size_t>(i)] = inv_eta[i];
  return t;
}

PointMargins point_margins(const Mechanism& mech, const Point& p, const Criteria& criteria) {
  PointMargins m;
  const TransmissionMatrix t = transmission_matrix(mech, p);
  m.clearance = t.clearance;
  m.in_cylinders = t.in_cylinders;
  if (!m.in_cylinders) {
    m.psi.fill(std::numeric_limits<double>::quiet_NaN());
    m.lower = m.upper = -std::numeric_limits<double>::infinity();
    return m;
  }
  const Eigen::Matrix3d M = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(t.m.data());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  for (int i = 0; i < 3; ++i) m.psi[i] = 1.0 / std::sqrt(std::max(lambda[2 - i], 0.0));
  m.lower = m.psi[0] - mid(criteria.psi_min);
  m.upper = mid(criteria.psi_max) - m.psi[2];
  // Every other criterion through its type (constraint.hpp); kappa apart,
  // for the reader of the joint limits' margin.
  for_each_constraint(criteria, [&](const Constraint& c) {
    const double v = c.margin(mech, criteria, p);
    if (c.name() == "kappa") {
      m.kappa = v;
    } else {
      m.joints = std::min(m.joints, v);
    }
  });
  return m;
}

}  // namespace dexcube
