// [sweep] (one parameter or the axes of a design map), [optimize], and
// the scenario settings of one sweep point (loader.hpp).
#include <toml++/toml.h>

#include <cstdint>
#include <stdexcept>

#include "dexcube/scenarios/format.hpp"
#include "dexcube/scenarios/parameters.hpp"
#include "literal.hpp"
#include "loader.hpp"
#include "spelling.hpp"

namespace dexcube::scenarios::detail {

namespace {

// The most points a sweep axis may have, as an explicit list of values or
// offsets or as a range's steps (docs/scenarios.md, "Limits").
constexpr std::size_t kMaxSweepPoints = 10000;

// The parameters a comparison's sweep may name: the comparing scenario's
// own (criteria.*, limits.*, every machine's), and each machine's
// mechanism parameters under its entry, compare.machines[I].mechanism.KEY.
std::vector<std::string> compare_parameter_names(const Scenario& s, const std::vector<Scenario>& machines) {
  std::vector<std::string> names;
  for (const Parameter& p : parameters(s)) {
    if (!p.machine) names.push_back(p.name);
  }
  for (std::size_t i = 0; i < machines.size(); ++i) {
    for (const Parameter& p : parameters(machines[i])) {
      if (p.machine) names.push_back(indexed("compare.machines", i) + "." + p.name);
    }
  }
  return names;
}

// In a comparison a machine's parameter is named by its entry: a bare
// mechanism.KEY would be ambiguous (which machine's, or every one that
// has KEY?), so it is refused with the names that are not.
Parameter choose_compare_parameter(const Reader& r, const std::string& name, const std::string& key, const Scenario& s,
                                   const std::vector<Scenario>& machines) {
  const std::vector<std::string> names = compare_parameter_names(s, machines);
  const std::string prefix = "compare.machines[";
  if (name.rfind("mechanism.", 0) == 0) {
    std::string holders;
    for (std::size_t i = 0; i < machines.size(); ++i) {
      const std::optional<Parameter> p = find_parameter(machines[i], name);
      if (p && p->machine) holders += (holders.empty() ? "" : ", ") + indexed("compare.machines", i) + "." + name;
    }
    r.fail(key, "\"" + shown(name) + "\" is ambiguous in a comparison (it has no [mechanism] of its own); name the "
                "machine, compare.machines[I].mechanism.KEY" +
                    (holders.empty() ? std::string("; no machine has it") : ": " + holders));
  }
  if (name.rfind(prefix, 0) == 0) {
    const std::size_t close = name.find(']');
    const std::string digits = close == std::string::npos ? "" : name.substr(prefix.size(), close - prefix.size());
    const bool number = !digits.empty() && digits.size() < 4 &&
                        digits.find_first_not_of("0123456789") == std::string::npos;
    const std::size_t i = number ? std::stoul(digits) : machines.size();
    const std::string rest = close == std::string::npos ? "" : name.substr(close + 1);
    if (i >= machines.size() || rest.rfind(".mechanism.", 0) != 0) {
      r.fail(key, "\"" + shown(name) + "\": expected compare.machines[I].mechanism.KEY with I from 0 to " +
                      std::to_string(machines.size() - 1) + "; expected " + quoted_list(names));
    }
    const std::string own = rest.substr(1);
    const std::optional<Parameter> p = find_parameter(machines[i], own);
    if (!p || !p->machine) {
      const std::string why = why_not_a_parameter(machines[i], own);
      r.fail(key, indexed("compare.machines", i) + " (" + machines[i].model->name() + "): " +
                      (why.empty() ? "no parameter \"" + shown(own) + "\"; expected " + quoted_list(names) : why));
    }
    Parameter out = *p;
    out.name = out.key = name;
    out.tolerance = false;  // a comparison takes no tolerances
    return out;
  }
  if (const std::optional<Parameter> p = find_parameter(s, name); p && !p->machine) return *p;
  const std::string hint = closest(name, names);
  r.fail(key, "unknown parameter \"" + shown(name) + "\" for a comparison; expected " + quoted_list(names) +
                  (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)"));
}

// The parameter a sweep axis, a map axis or optimize names, from the
// parameter table of the scenario read so far (parameters.hpp), or, in a
// comparison, of its machines.
Parameter choose_parameter(const Reader& r, const toml::node* n, const std::string& key, const Scenario& s,
                           const std::vector<Scenario>* machines = nullptr) {
  const std::vector<std::string> names = machines ? compare_parameter_names(s, *machines) : parameter_names(s);
  if (n == nullptr) r.fail(key, "missing; expected a parameter: " + quoted_list(names));
  const std::string name = read_string(r, *n, key);
  if (machines != nullptr) return choose_compare_parameter(r, name, key, s, *machines);
  if (auto p = find_parameter(s, name)) return *p;
  const std::string why = why_not_a_parameter(s, name);
  if (!why.empty()) r.fail(key, why);
  const std::string hint = closest(name, names);
  r.fail(key, "unknown parameter \"" + shown(name) + "\"; expected " + quoted_list(names) +
                  (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)"));
}

// The given points of a sweep axis: an array (`values = [0.9, 1.1]`) or an
// evenly spaced range (`values = {from = 0.9, to = 1.1, steps = 3}`),
// whose points are exact literals (0.9, 1, 1.1), never rounded doubles.
std::vector<Real> read_sweep_given(const Reader& r, const toml::node& n, const std::string& key,
                                   Tolerance tolerance, Quantity quantity) {
  const bool length = quantity == Quantity::Length;
  const toml::table* range = n.as_table();
  if (range == nullptr) {
    if (n.as_array() == nullptr) {
      r.fail(key, std::string("expected an array of numbers or a range {from = A, to = B, steps = N}, got ") +
                      type_name(n));
    }
    const std::string why = "values (the most a sweep axis may have, as a range's steps)";
    return length ? read_lengths_at_most(r, n, key, kMaxSweepPoints, why, tolerance)
                  : read_reals_at_most(r, n, key, kMaxSweepPoints, why, tolerance);
  }
  check_keys(r, *range, "sweep.range", key);
  for (const char* part : {"from", "to", "steps"}) {
    if (range->get(part) == nullptr) r.fail(join(key, part), "missing; a range needs from, to and steps");
  }
  const auto read_end = [&](const char* end) {
    return length ? read_length(r, *range->get(end), join(key, end)) : read_real(r, *range->get(end), join(key, end));
  };
  const Real from = read_end("from");
  const Real to = read_end("to");
  const std::int64_t steps = read_integer(r, *range->get("steps"), join(key, "steps"));
  constexpr auto kMaxSteps = static_cast<std::int64_t>(kMaxSweepPoints);
  if (steps < 2 || steps > kMaxSteps) {
    r.fail(join(key, "steps"), "expected an integer from 2 to " + std::to_string(kMaxSteps) +
                                   " (the number of points, both ends included), got " + std::to_string(steps));
  }
  if (!certainly_positive(to.value - from.value)) {
    r.fail(join(key, "to"), "expected to > from, got from = " + short_text(from.literal) + ", to = " + short_text(to.literal));
  }
  std::vector<Real> out;
  for (std::int64_t i = 0; i < steps; ++i) {
    const std::string point = range_literal(from.literal, to.literal, static_cast<unsigned long>(i),
                                            static_cast<unsigned long>(steps - 1));
    out.push_back(enclose_literal(r, point, indexed(key, static_cast<std::size_t>(i))));
  }
  return out;
}

// One swept parameter, from the [sweep] table itself or one [[sweep.axes]]
// entry (`prefix` names it in errors: "sweep" or "sweep.axes[1]").
SweepAxis read_sweep_axis(const Reader& r, const toml::table& t, const std::string& prefix, const Scenario& scenario,
                          const std::vector<Scenario>* machines) {
  SweepAxis s;
  const Parameter parameter = choose_parameter(r, t.get("parameter"), join(prefix, "parameter"), scenario, machines);
  s.parameter = parameter.name;
  s.key = parameter.key;
  const std::optional<Real> base = parameter.value;
  const toml::node* values = t.get("values");
  const toml::node* offsets = t.get("offsets");
  if ((values == nullptr) == (offsets == nullptr)) {
    r.fail(join(prefix, values ? "offsets" : "values"),
           "give exactly one of " + join(prefix, "values") + " (the parameter itself) or " +
               join(prefix, "offsets") + " (added to its scenario value)");
  }
  s.offsets = offsets != nullptr;
  const std::string key = join(prefix, s.offsets ? "offsets" : "values");
  // Values are the parameter itself, so they may carry a tolerance; offsets
  // are exact.
  s.given = read_sweep_given(r, s.offsets ? *offsets : *values, key,
                             s.offsets || !parameter.tolerance ? Tolerance::Refused : Tolerance::Allowed,
                             parameter.quantity);
  if (s.given.empty()) r.fail(key, "expected at least one value");
  for (std::size_t i = 0; i < s.given.size(); ++i) {
    Real x = s.given[i];
    if (s.offsets) {
      // R' = R + lambda, kept exact so the point is still a literal.
      // A toleranced parameter keeps its tolerance: R' = (R + lambda) ± t.
      std::string sum;
      try {
        sum = add_literals(base->nominal, s.given[i].literal);
      } catch (const std::invalid_argument& e) {
        r.fail(indexed(key, i), e.what());
      }
      if (base->has_tolerance()) sum += " \u00b1 " + base->tolerance;
      x = enclose_literal(r, sum, indexed(key, i), Tolerance::Allowed);
      x.value = intersect(x.value, base->value + s.given[i].value);
    }
    require_sign(r, parameter.sign, x, indexed(key, i));
    s.values.push_back(std::move(x));
  }
  return s;
}

// A design map: the axes of [[sweep.axes]], two or more distinct parameters.
std::vector<SweepAxis> read_sweep_axes(const Reader& r, const toml::node& n, const Scenario& scenario,
                                       const std::vector<Scenario>* machines) {
  const toml::array& a = read_array(r, n, "sweep.axes", "an array of tables ([[sweep.axes]])");
  if (a.size() < 2) {
    r.fail("sweep.axes", "expected two or more axes, got " + std::to_string(a.size()) +
                             "; a sweep of one parameter is written with sweep.parameter");
  }
  std::vector<SweepAxis> axes;
  std::size_t points = 1;
  // 100 x 100 designs is the largest map; beyond 1e5 the points
  // alone (a scenario each, checked when loaded) take minutes.
  constexpr std::size_t kMaxPoints = 100000;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string prefix = indexed("sweep.axes", i);
    const toml::table& t = as_table(r, a[i], prefix);
    check_keys(r, t, "sweep.axes", prefix);
    axes.push_back(read_sweep_axis(r, t, prefix, scenario, machines));
    for (std::size_t k = 0; k < i; ++k) {
      if (axes[k].parameter == axes[i].parameter) {
        r.fail(join(prefix, "parameter"), axes[i].parameter + " is already swept by " + indexed("sweep.axes", k));
      }
    }
    points *= axes[i].values.size();
    if (points > kMaxPoints) {
      r.fail("sweep.axes", "the grid has more than " + std::to_string(kMaxPoints) + " points");
    }
  }
  return axes;
}

}  // namespace

std::optional<SweepParams> read_sweep(const Reader& r, const toml::table& root, const Scenario& scenario,
                                      TaskKind kind, const std::vector<Scenario>* machines) {
  const toml::table* t = optional_table(r, root, "", "sweep");
  if (t == nullptr) {
    if (kind == TaskKind::Sweep) {
      r.fail("sweep", "missing; task kind \"sweep\" needs a [sweep] table");
    }
    return std::nullopt;
  }
  check_keys(r, *t, "sweep", "sweep");
  SweepParams s;
  if (const toml::node* axes = t->get("axes")) {
    for (const char* single : {"parameter", "values", "offsets"}) {
      if (t->get(single) != nullptr) {
        r.fail(join("sweep", single), "a design map gives its parameters in [[sweep.axes]]; drop sweep." +
                                          std::string(single) + " or sweep.axes");
      }
    }
    s.axes = read_sweep_axes(r, *axes, scenario, machines);
  } else {
    SweepAxis axis = read_sweep_axis(r, *t, "sweep", scenario, machines);
    s.parameter = std::move(axis.parameter);
    s.key = std::move(axis.key);
    s.offsets = axis.offsets;
    s.given = std::move(axis.given);
    s.values = std::move(axis.values);
  }
  const std::size_t n = s.point_count();
  if (machines != nullptr) {
    for (const char* key : {"paper", "paper_centers"}) {
      if (t->get(key) != nullptr) {
        r.fail(join("sweep", key), "a comparison's sweep takes no paper values; give them in each machine's own "
                                   "sweep scenario");
      }
    }
  }
  if (const toml::node* v = t->get("paper")) {
    const std::size_t given = read_array(r, *v, "sweep.paper", "an array of numbers").size();
    if (given != n) {
      r.fail("sweep.paper", "expected " + count_of(n, "value") + ", one per sweep point, got " + std::to_string(given));
    }
    s.paper = read_lengths(r, *v, "sweep.paper", n, "values, one per sweep point");
  }
  if (const toml::node* v = t->get("paper_centers")) {
    const toml::array& a = read_array(r, *v, "sweep.paper_centers", "an array of centres");
    if (a.size() != n) {
      r.fail("sweep.paper_centers", "expected " + count_of(n, "centre") + ", one per sweep point, got " +
                                        std::to_string(a.size()));
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
      s.paper_centers.push_back(read_lengths_at_most(r, a[i], indexed("sweep.paper_centers", i), kMaxCoordinates, "coordinates"));
    }
  }
  return s;
}

// [optimize]: like [sweep], with the two ends of an interval.
std::optional<OptimizeParams> read_optimize(const Reader& r, const toml::table& root, const Scenario& scenario,
                                            TaskKind kind) {
  const MechanismParams& m = scenario.mechanism;
  const toml::table* t = optional_table(r, root, "", "optimize");
  if (t == nullptr) {
    if (kind == TaskKind::Optimize) r.fail("optimize", "missing; task kind \"optimize\" needs an [optimize] table");
    return std::nullopt;
  }
  check_keys(r, *t, "optimize", "optimize");
  OptimizeParams o;
  const Parameter parameter = choose_parameter(r, t->get("parameter"), "optimize.parameter", scenario);
  o.parameter = parameter.name;
  const std::optional<Real> base = parameter.value;
  // optimize varies the machine: each piece of the interval is a family of
  // machines, whose model is built over it.
  if (kind == TaskKind::Optimize && !parameter.machine) {
    r.fail("optimize.parameter", parameter.name + " is not a parameter of the machine; optimize varies the machine "
                                 "(a criterion or a limit is swept: task.kind = \"sweep\")");
  }
  // A custom machine's legs copy leg_length when read, so a piece's model
  // would not see it (a leg's own length is a parameter: vary that); the
  // Delta's default region depends on its working mode, which a piece's
  // workspace bounds do not know, so it needs task.region. Checked only
  // when optimizing: like [sweep], the table may sit in a scenario run as
  // another kind.
  if (kind == TaskKind::Optimize && m.preset == "custom" && o.parameter == "mechanism.leg_length") {
    r.fail("optimize.parameter", "a custom machine's legs copy mechanism.leg_length when read; optimize one leg's "
                                 "length (mechanism.leg[0].length, ...) instead");
  }
  if (kind == TaskKind::Optimize && m.preset == "delta" && scenario.task.region.empty()) {
    r.fail("task.region", "missing; optimizing a Delta needs a region below the base plane (its default region "
                          "depends on the working mode, which each machine of the interval has its own)");
  }
  if (kind == TaskKind::Optimize && base->has_tolerance()) {
    r.fail(o.parameter, "an optimized parameter takes no tolerance (got " + short_text(base->literal) + ")");
  }
  const toml::node* values = t->get("values");
  const toml::node* offsets = t->get("offsets");
  if ((values == nullptr) == (offsets == nullptr)) {
    r.fail(values ? "optimize.offsets" : "optimize.values",
           "give exactly one of optimize.values = [min, max] (the parameter itself) or optimize.offsets = "
           "[min, max] (added to its scenario value)");
  }
  o.offsets = offsets != nullptr;
  const std::string key = o.offsets ? "optimize.offsets" : "optimize.values";
  const std::size_t count = read_array(r, o.offsets ? *offsets : *values, key, "an array [min, max]").size();
  if (count != 2) r.fail(key, "expected [min, max], two numbers, got " + std::to_string(count));
  const std::vector<Real> given =
      parameter.quantity == Quantity::Length
          ? read_lengths(r, o.offsets ? *offsets : *values, key, 2, "numbers [min, max]")
          : read_reals(r, o.offsets ? *offsets : *values, key, 2, "numbers [min, max]");
  for (std::size_t i = 0; i < 2; ++i) {
    o.given[i] = given[i];
    Real x = given[i];
    if (o.offsets) {
      try {
        x = enclose_literal(r, add_literals(base->nominal, given[i].literal), indexed(key, i));
      } catch (const std::invalid_argument& e) {
        r.fail(indexed(key, i), e.what());
      }
      x.value = intersect(x.value, base->value + given[i].value);
    }
    require_sign(r, parameter.sign, x, indexed(key, i));
    o.range[i] = std::move(x);
  }
  if (!(o.range[0].value.sup() < o.range[1].value.inf())) {
    r.fail(key, "expected min < max, got [" + short_text(o.given[0].literal) + ", " +
                    short_text(o.given[1].literal) + "]");
  }
  if (const toml::node* v = t->get("min_width")) {
    o.min_width = parameter.quantity == Quantity::Length ? read_length(r, *v, "optimize.min_width")
                                                         : read_real(r, *v, "optimize.min_width");
    require_positive(r, *o.min_width, "optimize.min_width");
  }
  if (const toml::node* v = t->get("max_pieces")) {
    const std::int64_t n = read_integer(r, *v, "optimize.max_pieces");
    if (n <= 0) r.fail("optimize.max_pieces", "expected an integer > 0, got " + std::to_string(n));
    o.max_pieces = static_cast<std::size_t>(n);
  }
  return o;
}

SweepPoint sweep_point(const SweepParams& sweep, std::size_t i) {
  SweepPoint p;
  if (!sweep.is_map()) {
    p.settings.push_back({sweep.key, sweep.values[i], indexed(sweep.offsets ? "sweep.offsets" : "sweep.values", i)});
  } else {
    // Grid order: the last axis fastest.
    std::vector<std::size_t> at(sweep.axes.size());
    std::size_t rest = i;
    for (std::size_t k = sweep.axes.size(); k-- > 0;) {
      at[k] = rest % sweep.axes[k].values.size();
      rest /= sweep.axes[k].values.size();
    }
    for (std::size_t k = 0; k < sweep.axes.size(); ++k) {
      const SweepAxis& axis = sweep.axes[k];
      p.settings.push_back({axis.key, axis.values[at[k]],
                            indexed(indexed("sweep.axes", k) + (axis.offsets ? ".offsets" : ".values"), at[k])});
    }
  }
  if (i < sweep.paper.size()) p.paper = sweep.paper[i];
  if (i < sweep.paper_centers.size()) p.paper_center = sweep.paper_centers[i];
  return p;
}

}  // namespace dexcube::scenarios::detail
