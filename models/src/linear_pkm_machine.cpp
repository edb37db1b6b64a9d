// The description of a linear machine (machine.hpp), from its spec.
#include <array>
#include <cmath>

#include "dexcube/models/linear_pkm.hpp"

namespace dexcube {
namespace {

// A leg's constants in double precision (the midpoints of its enclosures),
// taken once rather than at every point.
struct LegPoint {
  std::array<double, 3> direction{};
  std::array<double, 3> offset{};
  double length_sq = 0.0;
  int branch = +1;
};

std::array<LegPoint, 3> leg_points(const std::array<LegSpec, 3>& legs) {
  std::array<LegPoint, 3> out;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      out[i].direction[k] = mid(legs[i].direction[k]);
      out[i].offset[k] = mid(legs[i].offset[k]);
    }
    out[i].length_sq = mid(legs[i].length) * mid(legs[i].length);
    out[i].branch = legs[i].branch;
  }
  return out;
}

// eq. (2)-(3): A has rows u_i = q_i perp + eta_i e_i, B = diag(eta_i), with
// q_i = p + offset_i and eta_i = branch_i sqrt(L_i^2 - |q_i perp|^2), in
// double precision; nothing when p is outside a cylinder (eta_i is not real).
std::optional<VelocityDeterminants> determinants(const std::array<LegPoint, 3>& legs, const Point& p) {
  double a[3][3];
  double det_b = 1.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const LegPoint& leg = legs[i];
    const std::array<double, 3>& e = leg.direction;
    const double q[3] = {p[0] + leg.offset[0], p[1] + leg.offset[1], p[2] + leg.offset[2]};
    const double along = q[0] * e[0] + q[1] * e[1] + q[2] * e[2];
    const double perp[3] = {q[0] - along * e[0], q[1] - along * e[1], q[2] - along * e[2]};
    const double clearance = leg.length_sq - (perp[0] * perp[0] + perp[1] * perp[1] + perp[2] * perp[2]);
    if (!(clearance > 0.0)) return std::nullopt;
    const double eta = leg.branch * std::sqrt(clearance);
    for (std::size_t k = 0; k < 3; ++k) a[i][k] = perp[k] + eta * e[k];
    det_b *= eta;
  }
  // cofactor expansion along the first row
  const double det_a = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                       a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  return VelocityDeterminants{det_a, det_b};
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
  d.determinants = [legs = leg_points(spec.legs)](const Point& p) { return determinants(legs, p); };
  return m;
}

}  // namespace dexcube
