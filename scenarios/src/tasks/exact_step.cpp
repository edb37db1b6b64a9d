#include "exact_step.hpp"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace dexcube::scenarios {

std::optional<ExactStep> exact_cylinder_step(const Scenario& s, const LargestCubeResult& r) {
  if (!s.machine.exact || !r.center) return std::nullopt;
  const int dim = r.dimension;
  ExactStep step{exact_box_in_cylinders(*s.machine.exact, cube_box(*r.center, r.edge / 2, dim), dim),
                 s.machine.exact_is_nominal};
  if (!step.result.inside) {
    throw std::runtime_error("CGAL exact check: the certified cube leaves cylinder " +
                             std::to_string(step.result.failing_cylinder + 1));
  }
  return step;
}

nlohmann::json to_json(const ExactStep& step) {
  return {{"inside", step.result.inside},
          {"min_clearance", step.result.min_clearance},
          {"corners_checked", step.result.corners_checked},
          {"machine", step.nominal ? "nominal" : "this"}};
}

std::string exact_step_text(const ExactStep& step, const std::string& unit) {
  return fmt::format("exact cylinder check (CGAL{}): all {} corners inside every leg cylinder, smallest clearance "
                     "L² - d² = {:.6g}{}",
                     step.nominal ? ", at the nominal machine" : "", step.result.corners_checked,
                     step.result.min_clearance, unit.empty() ? "" : unit + "²");
}

}  // namespace dexcube::scenarios
