// What the layers above models/ (the scenario loader's results, the dexcube
// command, its figures) know of a machine besides the Mechanism concept:
// how its joints are named, what to draw, what CGAL can check, and the
// velocity equation's determinants for `eval`. Each model file's
// make_machine() fills one, so those layers never include a model's own
// header, and a new machine is one model file plus its scenario keys.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dexcube/box.hpp"
#include "dexcube/mechanism.hpp"

namespace dexcube {

// Exact description of one cylinder, for exact-arithmetic checks (CGAL):
// the points p with sum over k != axis of (p_k - centre_k)^2 <= length^2,
// where centre_k = factor * (rational[k] + sqrt3[k] * sqrt(3)) and factor is
// the signed sum of the literals in `factor` (the UraneSX's R - r). Every
// string is a decimal or "p/q" literal as written in the scenario file.
struct ExactCylinder {
  int axis = 2;  // the actuator direction is this coordinate axis
  std::vector<std::pair<int, std::string>> factor{{+1, "1"}};
  std::array<std::string, 3> rational{"0", "0", "0"};
  std::array<std::string, 3> sqrt3{"0", "0", "0"};
  std::string length = "1";
};

// Leg i's cylinder |(p - axis_point) perp direction| <= radius, the set
// where the leg can reach, at the nearest doubles: for drawing only.
struct LegCylinder {
  Point axis_point{};
  Point direction{0.0, 0.0, 1.0};  // unit
  double radius = 1.0;
};

// det A and det B of the velocity equation A p' = B q' at a point.
struct VelocityDeterminants {
  double det_a = 0.0;
  double det_b = 0.0;
};

// Linear: joints() are the carriage coordinates rho_i, lengths. Revolute:
// they are t_i = tan(theta_i / 2) of the arm angles (models/delta.hpp).
enum class Actuation { Linear, Revolute };

struct MachineDescription {
  Actuation actuation = Actuation::Linear;
  // The working mode lies at z <= 0 (the Delta, below its base): the
  // default region stops at the base plane.
  bool below_base = false;
  // The legs' reach as cylinders |q_i perp| <= L_i; empty when the model
  // has none (the Delta's legs reach a ball intersection instead).
  std::vector<LegCylinder> cylinders;
  // Exact cylinders for the CGAL check, when every direction is a
  // coordinate axis and every parameter a literal; with a tolerance they
  // describe the nominal machine only (exact_is_nominal).
  std::optional<std::array<ExactCylinder, 3>> exact;
  bool exact_is_nominal = false;
  // In double precision, nothing when a leg cannot reach p; empty when the
  // model does not provide them.
  std::function<std::optional<VelocityDeterminants>(const Point&)> determinants;
};

struct Machine {
  std::shared_ptr<const Mechanism> mechanism;
  MachineDescription description;
};

}  // namespace dexcube
