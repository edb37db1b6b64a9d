// The description of a linear machine (machine.hpp), from its spec.
#include <Eigen/Dense>
#include <cmath>

#include "dexcube/models/linear_pkm.hpp"

namespace dexcube {
namespace {

// eq. (2)-(3): A has rows u_i = q_i perp + eta_i e_i, B = diag(eta_i), with
// q_i = p + offset_i and eta_i = branch_i sqrt(L_i^2 - |q_i perp|^2), in
// double precision; nothing when p is outside a cylinder (eta_i is not real).
std::optional<VelocityDeterminants> determinants(const std::array<LegSpec, 3>& legs, const Point& p) {
  Eigen::Matrix3d a;
  double det_b = 1.0;
  for (int i = 0; i < 3; ++i) {
    const LegSpec& leg = legs[static_cast<std::size_t>(i)];
    Eigen::Vector3d e, q;
    for (int k = 0; k < 3; ++k) {
      e[k] = mid(leg.direction[static_cast<std::size_t>(k)]);
      q[k] = p[static_cast<std::size_t>(k)] + mid(leg.offset[static_cast<std::size_t>(k)]);
    }
    const Eigen::Vector3d perp = q - q.dot(e) * e;
    const double clearance = mid(leg.length) * mid(leg.length) - perp.squaredNorm();
    if (!(clearance > 0.0)) return std::nullopt;
    const double eta = leg.branch * std::sqrt(clearance);
    a.row(i) = (perp + eta * e).transpose();
    det_b *= eta;
  }
  return VelocityDeterminants{a.determinant(), det_b};
}

}  // namespace

Machine make_machine(const PkmSpec& spec) {
  Machine m;
  m.mechanism = make_mechanism(spec);
  MachineDescription& d = m.description;
  d.actuation = Actuation::Linear;
  for (const LegSpec& leg : spec.legs) {
    // q_i perp = 0 on the axis, so the axis passes through -offset_i
    LegCylinder c;
    for (std::size_t k = 0; k < 3; ++k) {
      c.axis_point[k] = -mid(leg.offset[k]);
      c.direction[k] = mid(leg.direction[k]);
    }
    c.radius = mid(leg.length);
    d.cylinders.push_back(c);
  }
  if (spec.has_exact) d.exact = spec.exact;
  d.exact_is_nominal = spec.exact_is_nominal;
  d.determinants = [legs = spec.legs](const Point& p) { return determinants(legs, p); };
  return m;
}

}  // namespace dexcube
