// [criteria] and [limits] (loader.hpp).
#include <toml++/toml.h>

#include <array>
#include <stdexcept>

#include "dexcube/scenarios/format.hpp"
#include "dexcube/trig.hpp"
#include "loader.hpp"

namespace dexcube::scenarios::detail {

CriteriaParams read_criteria(const Reader& r, const toml::table& root) {
  const toml::table& t = required_table(r, root, "", "criteria");
  check_keys(r, t, "criteria", "criteria");
  const toml::node* psi = t.get("psi");
  const std::string what = "[psi_min, psi_max]";
  if (psi == nullptr && t.get("kappa") == nullptr) r.fail("criteria.psi", "missing; expected " + what + " (or kappa)");
  // kappa alone: psi in the wide range kKappaAlonePsi, stated wherever the
  // criteria are (the verifier's pencils need finite bounds).
  const std::vector<Real> bounds =
      psi != nullptr ? read_reals(r, *psi, "criteria.psi", 2, what)
                     : std::vector<Real>{enclose_literal(r, kKappaAlonePsi[0], "criteria.psi[0]"),
                                         enclose_literal(r, kKappaAlonePsi[1], "criteria.psi[1]")};
  CriteriaParams c{bounds[0], bounds[1]};
  c.psi_defaulted = psi == nullptr;
  if (!certainly_positive(c.psi_min.value)) {
    r.fail("criteria.psi", "expected psi_min > 0, got " + short_text(c.psi_min.literal));
  }
  // Compared as the exact values the literals denote, not as doubles:
  // ["0.5", "0.50000000000000000000000001"] is ordered although both
  // enclosures hold 0.5. Such a criterion is accepted; the certifier works
  // with the enclosures and so proves nothing inside where they overlap.
  if (!exactly_less(c.psi_min, c.psi_max)) {
    r.fail("criteria.psi", "expected psi_min < psi_max, got [" + short_text(c.psi_min.literal) + ", " +
                               short_text(c.psi_max.literal) + "]");
  }
  if (const toml::node* kappa = t.get("kappa")) {
    c.kappa = read_real(r, *kappa, "criteria.kappa");
    // kappa >= 1 always; kappa_max = 1 asks for isotropy alone, a set with
    // no interior the certifier can prove nothing inside.
    if (!certainly_less(Interval(1.0), c.kappa->value)) {
      r.fail("criteria.kappa", "expected a condition number bound > 1 (kappa = psi_3 / psi_1 >= 1), got " +
                                   short_text(c.kappa->literal));
    }
  }
  return c;
}

namespace {

// rho's rows are lengths (read_length); theta's are angles.
LimitsParams::Rows read_limit_rows(const Reader& r, const toml::node& n, const std::string& key, bool lengths) {
  const std::string what = "[min, max] for every actuator, or three rows [[min, max], [min, max], [min, max]]";
  const toml::array& a = read_array(r, n, key, what);
  const bool one_row = !a.empty() && !a[0].is_array();
  if (!one_row && a.size() != 3) r.fail(key, "expected " + what + ", got " + count_of(a.size(), "row"));
  LimitsParams::Rows rows;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string row_key = one_row ? key : indexed(key, i);
    const toml::node& given = one_row ? n : a[i];
    const std::vector<Real> row = lengths ? read_lengths(r, given, row_key, 2, "a row [min, max]")
                                          : read_reals(r, given, row_key, 2, "a row [min, max]");
    if (!exactly_less(row[0], row[1])) {
      r.fail(row_key, "expected min < max, got [" + short_text(row[0].literal) + ", " + short_text(row[1].literal) + "]");
    }
    rows[i] = {row[0], row[1]};
  }
  return rows;
}

}  // namespace

std::optional<LimitsParams> read_limits(const Reader& r, const toml::table& root, const MechanismParams& m) {
  const toml::table* t = optional_table(r, root, "", "limits");
  if (t == nullptr) return std::nullopt;
  check_keys(r, *t, "limits", "limits");
  const bool revolute = m.preset == "delta";
  LimitsParams limits;
  if (const toml::node* units = t->get("angle_units")) {
    limits.angle_units = choose(r, *units, "limits.angle_units", {"rad", "deg"});
  }
  const std::string half_turn = limits.angle_units == "deg" ? "180" : "pi";
  if (const toml::node* rho = t->get("rho")) {
    if (revolute) r.fail("limits.rho", "only for linear actuators; preset \"delta\" takes limits.theta (arm angles)");
    limits.rho = read_limit_rows(r, *rho, "limits.rho", true);
    std::array<std::array<Interval, 2>, 3> bounds;
    for (std::size_t i = 0; i < 3; ++i) bounds[i] = {(*limits.rho)[i][0].value, (*limits.rho)[i][1].value};
    limits.joint_bounds = bounds;
  }
  if (const toml::node* theta = t->get("theta")) {
    if (!revolute) r.fail("limits.theta", "only for revolute actuators (preset \"delta\"); linear actuators take limits.rho");
    limits.theta = read_limit_rows(r, *theta, "limits.theta", false);
    const bool one_row = !theta->as_array()->empty() && !(*theta->as_array())[0].is_array();
    // The Delta's joints are t = tan(theta / 2), increasing on (-pi, pi).
    std::array<std::array<Interval, 2>, 3> bounds;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 2; ++j) {
        const Real& angle = (*limits.theta)[i][j];
        try {
          bounds[i][j] = tan_half_enclosure(radians(angle, limits.angle_units));
        } catch (const std::domain_error&) {
          r.fail(indexed(one_row ? std::string("limits.theta") : indexed("limits.theta", i), j),
                 "expected an angle within (-" + half_turn + ", " + half_turn + ") (limits.angle_units = \"" +
                     limits.angle_units + "\"), got " + short_text(angle.literal));
        }
      }
    }
    limits.joint_bounds = bounds;
  }
  if (const toml::node* passive = t->get("passive")) {
    limits.passive = read_real(r, *passive, "limits.passive");
    const Interval angle = radians(*limits.passive, limits.angle_units);
    const Interval right = pi_enclosure() / Interval(2.0);
    // A linear machine's passive angle lies in [0, pi/2] (cos = |eta| / L),
    // so a right angle or more would limit nothing.
    if (!certainly_positive(angle) || !certainly_less(angle, right)) {
      r.fail("limits.passive", "expected an angle > 0 and below a right angle (" +
                                   std::string(limits.angle_units == "deg" ? "90" : "pi/2") + "), got " +
                                   short_text(limits.passive->literal));
    }
    limits.passive_cos = cos_enclosure(angle);
  }
  if (!limits.rho && !limits.theta && !limits.passive) {
    r.fail("limits", std::string("expected ") + (revolute ? "theta" : "rho") + " or passive");
  }
  if (t->get("angle_units") != nullptr && !limits.theta && !limits.passive) {
    r.fail("limits.angle_units", "only used with limits.theta or limits.passive (limits.rho is a length)");
  }
  return limits;
}

}  // namespace dexcube::scenarios::detail
