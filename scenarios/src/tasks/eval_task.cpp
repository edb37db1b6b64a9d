// dexcube eval: everything about one platform position that a designer
// asks first: the transmission factors psi_i and the condition number, the
// actuator coordinates rho_i, det A and det B of eq. (2), the margins to
// the criterion, the leg cylinders, and the certified verdict of the thin
// box at the point.
#include <fmt/core.h>


#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "dexcube/scenarios/output.hpp"
#include "dexcube/scenarios/parameters.hpp"
#include "dexcube/verify.hpp"
#include "task.hpp"

namespace dexcube::scenarios {
namespace {

// The double nearest each literal, and a box holding the real point.
struct EvalPoint {
  std::vector<Real> literals;
  Point at{0.0, 0.0, 0.0};
  Box box{Interval(0.0), Interval(0.0), Interval(0.0)};
};

EvalPoint read_point(const Scenario& s, const std::vector<std::string>& coordinates) {
  EvalPoint p;
  if (coordinates.size() != static_cast<std::size_t>(s.dimension)) {
    throw ScenarioError(s.file, "--at",
                        fmt::format("expected {} coordinates {}{}, got {}", s.dimension,
                                    s.dimension == 2 ? "X,Y" : "X,Y,Z",
                                    s.dimension == 2 ? " for the planar " + s.model->name() : "",
                                    coordinates.size()));
  }
  for (std::size_t k = 0; k < coordinates.size(); ++k) {
    p.literals.push_back(parse_real(coordinates[k], "--at"));
    p.at[k] = nearest_double(p.literals[k]);
    p.box[k] = p.literals[k].value;
  }
  return p;
}

const char* verdict_meaning(Verdict v) {
  switch (v) {
    case Verdict::Inside: return "proven: the point is dextrous";
    case Verdict::Outside: return "proven: the point is not dextrous";
    case Verdict::Unknown: return "not decided: the point is on or very near the boundary of W";
  }
  return "";
}

nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

// A margin's sign decides "dextrous" below, so one that rounds to zero at
// six decimals keeps its sign in three significant digits (-1.2e-07), not
// "0.000000" beside "one < 0".
std::string margin_text(double x) {
  const std::string six = fixed(x, 6);
  return x != 0.0 && six == fixed(0.0, 6) ? fmt::format("{:.3g}", x) : six;
}

// The joint limits' margins at one point, each in its own unit (the
// solver's single margin mixes ρ, t = tan(θ/2) and passive cosines, whose
// sign alone means something): >= 0 when every such joint is within.
struct LimitMargins {
  std::optional<double> actuators;  // min over i of ρᵢ − min, max − ρᵢ (lengths), or of θ (angle unit)
  int actuator_leg = 0;             // the leg of that minimum, from 1
  std::optional<double> passive;    // the limit − the largest passive angle (angle unit)
  double passive_angle = 0.0;       // that largest angle (angle unit)
  int passive_leg = 0;
};

LimitMargins limit_margins(const Scenario& s, const Point& at) {
  LimitMargins out;
  const LimitsParams& limits = *s.limits;
  const double per_radian = limits.angle_units == "deg" ? 180.0 / M_PI : 1.0;
  const std::optional<LimitsParams::Rows>& rows = limits.rho ? limits.rho : limits.theta;
  if (rows) {
    const Vec3<double> q = s.model->joints(at);
    for (std::size_t i = 0; i < 3; ++i) {
      // theta = 2 atan t (models/delta.hpp), in the limits' angle unit
      const double v = limits.rho ? q[i] : per_radian * 2.0 * std::atan(q[i]);
      const double m = std::min(v - nearest_double((*rows)[i][0]), nearest_double((*rows)[i][1]) - v);
      if (!out.actuators || m < *out.actuators) {
        out.actuators = m;
        out.actuator_leg = static_cast<int>(i) + 1;
      }
    }
  }
  if (limits.passive) {
    const Vec3<double> c = s.model->passive_cosines(at);
    for (std::size_t i = 0; i < 3; ++i) {
      const double angle = per_radian * std::acos(std::clamp(c[i], -1.0, 1.0));
      if (!out.passive || angle > out.passive_angle) {
        out.passive_angle = angle;
        out.passive_leg = static_cast<int>(i) + 1;
        out.passive = nearest_double(*limits.passive) - angle;
      }
    }
  }
  return out;
}

const char* within(double margin) { return margin >= 0.0 ? ">= 0: within its limits" : "< 0: beyond its limits"; }

}  // namespace

nlohmann::json run_eval(const TaskContext& ctx) {
  const Scenario& s = ctx.scenario;
  const EvalPoint p = read_point(s, ctx.flags.at);
  const Criteria criteria = solver_criteria(s);
  const PointMargins m = point_margins(*s.model, p.at, criteria);
  const Vec3<double> rho = s.model->joints(p.at);
  // A and B where the model gives them (the linear machines' legs).
  const std::optional<VelocityDeterminants> jac =
      m.in_cylinders && s.machine.determinants ? s.machine.determinants(p.at) : std::nullopt;
  const Verdict verdict = verify(*s.model, p.box, criteria);
  const LimitMargins lm = s.limits && m.in_cylinders ? limit_margins(s, p.at) : LimitMargins{};

  std::string at;
  for (const Real& x : p.literals) at += (at.empty() ? "" : ", ") + x.literal;
  std::FILE* out = ctx.report;
  fmt::print(out, "dexcube eval: {}, {}, at ({})\n", machine_text(s), psi_range_text(s, {}), at);
  fmt::print(out, "  thin box at the point: {} ({})\n", to_string(verdict), verdict_meaning(verdict));
  const bool revolute = s.machine.actuation == Actuation::Revolute;
  if (revolute) {
    fmt::print(out, "  reachable by every leg: {} (B_ii^2 = a^2 rho^2 - Q^2: {:.6g}, {:.6g}, {:.6g})\n",
               m.in_cylinders ? "yes" : "no", m.clearance[0], m.clearance[1], m.clearance[2]);
  } else if (s.machine.cylinders.empty()) {
    // legs of variable length (the 3-UPU): no cylinders, each leg's
    // direction defined wherever its length is not 0
    fmt::print(out, "  every leg's direction defined: {} (clearances {:.6g}, {:.6g}, {:.6g})\n",
               m.in_cylinders ? "yes" : "no", m.clearance[0], m.clearance[1], m.clearance[2]);
  } else {
    fmt::print(out, "  in every leg cylinder: {} (clearances L_i^2 - |q_i perp|^2: {:.6g}, {:.6g}, {:.6g})\n",
               m.in_cylinders ? "yes" : "no", m.clearance[0], m.clearance[1], m.clearance[2]);
  }
  if (m.in_cylinders) {
    fmt::print(out, "  in double precision (not proven):\n");
    fmt::print(out, "    ψ₁ ≤ ψ₂ ≤ ψ₃: {:.6f} ≤ {:.6f} ≤ {:.6f}\n", m.psi[0], m.psi[1], m.psi[2]);
    fmt::print(out, "    condition number ψ₃/ψ₁: {:.6f}\n", m.psi[2] / m.psi[0]);
    // With [limits] or kappa, W also needs those: said apart.
    const bool psi_ok = m.lower >= 0.0 && m.upper >= 0.0;
    fmt::print(out, "    margins: ψ₁ − ψmin = {}, ψmax − ψ₃ = {} ({})\n", margin_text(m.lower), margin_text(m.upper),
               !s.limits && !s.criteria.kappa ? (psi_ok ? "both >= 0: dextrous" : "one < 0: not dextrous")
                                              : (psi_ok ? "both >= 0: ψ within range" : "one < 0: not dextrous"));
    if (s.criteria.kappa) {
      fmt::print(out, "    conditioning: κ = ψ₃/ψ₁ against κmax = {}: margin 2 log(κmax/κ) = {} ({})\n",
                 s.criteria.kappa->literal, margin_text(m.kappa),
                 m.kappa >= 0.0 ? ">= 0: within" : "< 0: beyond: not dextrous");
    }
    if (s.limits) {
      const std::string unit = s.limits->angle_units == "deg" ? "°" : " rad";
      if (lm.actuators && s.limits->rho) {
        fmt::print(out, "    actuator limits: margin {}{} (the smallest of ρᵢ − ρmin and ρmax − ρᵢ, at ρ{}; {})\n",
                   margin_text(*lm.actuators), length_unit(s), lm.actuator_leg, within(*lm.actuators));
      } else if (lm.actuators) {
        fmt::print(out, "    actuator limits: margin {}{} (the smallest of θᵢ − θmin and θmax − θᵢ, at θ{}; {})\n",
                   margin_text(*lm.actuators), unit, lm.actuator_leg, within(*lm.actuators));
      }
      if (s.limits->passive) {
        const Vec3<double> c = s.model->passive_cosines(p.at);
        const double per_radian = s.limits->angle_units == "deg" ? 180.0 / M_PI : 1.0;
        const auto angle = [&](double x) { return per_radian * std::acos(std::clamp(x, -1.0, 1.0)); };
        fmt::print(out, "    passive joint angles: ({:.4f}, {:.4f}, {:.4f}) {}\n", angle(c[0]), angle(c[1]),
                   angle(c[2]), s.limits->angle_units);
        fmt::print(out, "    passive joint limit: margin {}{} (the limit {}{} − the largest angle, leg {}'s; {})\n",
                   margin_text(*lm.passive), unit, s.limits->passive->literal, unit, lm.passive_leg,
                   within(*lm.passive));
      }
      fmt::print(out, "    joint limits: {}\n",
                 m.joints >= 0.0 ? "every joint within its limits" : "a joint beyond its limits: not dextrous");
    }
    if (revolute) {
      const auto degrees = [](double t) { return fixed(360.0 / M_PI * std::atan(t), 4); };
      fmt::print(out, "    actuators: θ = ({}°, {}°, {}°) (t = tan(θ/2) = {}, {}, {})\n", degrees(rho[0]),
                 degrees(rho[1]), degrees(rho[2]), fixed(rho[0], 6), fixed(rho[1], 6), fixed(rho[2], 6));
    } else {
      fmt::print(out, "    actuators: ρ = ({}, {}, {})\n", fixed(rho[0], 6), fixed(rho[1], 6), fixed(rho[2], 6));
    }
    if (jac) fmt::print(out, "    det A = {:.6g}, det B = {:.6g}\n", jac->det_a, jac->det_b);
  } else {
    fmt::print(out, "  outside a leg cylinder: no ψ, ρ, det A or det B (the legs cannot reach)\n");
  }

  nlohmann::json result = result_header(s, "eval");
  nlohmann::json point = nlohmann::json::array(), literals = nlohmann::json::array();
  for (int k = 0; k < s.dimension; ++k) {
    point.push_back(p.at[static_cast<std::size_t>(k)]);
    literals.push_back(p.literals[static_cast<std::size_t>(k)].literal);
  }
  result["point"] = point;
  result["point_literal"] = literals;
  result["verdict"] = to_string(verdict);
  result["in_cylinders"] = m.in_cylinders;
  result["clearance"] = {m.clearance[0], m.clearance[1], m.clearance[2]};
  result["precision"] = "double";  // everything below; only `verdict` is proven
  if (m.in_cylinders) {
    result["psi"] = {m.psi[0], m.psi[1], m.psi[2]};
    result["condition_number"] = m.psi[2] / m.psi[0];
    result["margin_psi_min"] = m.lower;
    result["margin_psi_max"] = m.upper;
    if (s.criteria.kappa) result["margin_kappa"] = m.kappa;
    if (s.limits) {
      // The sign of the solver's own margin (mixed units) decides; the
      // margins in units say by how much.
      result["margin_joint_limits"] = m.joints;
      if (lm.actuators) result["margin_actuator_limits"] = *lm.actuators;
      if (lm.passive) result["margin_passive_limit"] = *lm.passive;
    }
    result["rho"] = {number_or_null(rho[0]), number_or_null(rho[1]), number_or_null(rho[2])};
    if (jac) {
      result["det_a"] = jac->det_a;
      result["det_b"] = jac->det_b;
    }
  } else {
    for (const char* key : {"psi", "condition_number", "margin_psi_min", "margin_psi_max", "rho", "det_a", "det_b"}) {
      result[key] = nullptr;
    }
  }
  return result;
}

}  // namespace dexcube::scenarios
