// dexcube verify: one cube, one verdict (the paper's module M(B), §4.1).
#include <fmt/core.h>

#include <chrono>
#include <string>

#include "dexcube/scenarios/output.hpp"
#include "dexcube/verify.hpp"
#include "task.hpp"

namespace dexcube::scenarios {
namespace {

const char* verdict_meaning(Verdict v) {
  switch (v) {
    case Verdict::Inside: return "every point of the cube is dextrous";
    case Verdict::Outside: return "no point of the cube is dextrous";
    case Verdict::Unknown: return "neither could be proven";
  }
  return "";
}

std::string literal_list(const std::vector<Real>& xs) {
  std::string out;
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + xs[i].literal;
  return out;
}

}  // namespace

nlohmann::json run_verify(const TaskContext& ctx) {
  const Scenario& s = ctx.scenario;
  const Box box = task_cube(s);
  const Criteria criteria = solver_criteria(s);

  const auto t0 = std::chrono::steady_clock::now();
  Verdict verdict = Verdict::Unknown;
  std::size_t verifications = 1;
  if (ctx.flags.bisect) {
    CertifyOptions options;
    if (s.task.max_boxes) options.max_boxes = *s.task.max_boxes;
    const CertifyResult r = certify_inside(*s.model, box, criteria, options);
    verdict = r.verdict;
    verifications = r.boxes;
  } else {
    verdict = verify(*s.model, box, criteria);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  fmt::print(ctx.report, "dexcube verify: {} ({}D), psi in [{}, {}]\n", s.model->name(),
             s.dimension, s.criteria.psi_min.literal, s.criteria.psi_max.literal);
  fmt::print(ctx.report, "  {} centred at ({}), edge {}\n", s.dimension == 2 ? "square" : "cube",
             literal_list(s.task.center), s.task.edge->literal);
  fmt::print(ctx.report, "  verdict: {} ({})\n", to_string(verdict), verdict_meaning(verdict));
  fmt::print(ctx.report, "  {} verification{} in {:.3g} s{}\n", verifications,
             verifications == 1 ? "" : "s", seconds, ctx.flags.bisect ? " (bisecting)" : "");
  if (verdict == Verdict::Unknown && !ctx.flags.bisect) {
    fmt::print(ctx.report, "  one verification of the whole {} decides only small or clear cases; "
               "--bisect proves it piece by piece\n", s.dimension == 2 ? "square" : "cube");
  }

  nlohmann::json out = result_header(s, "verify");
  nlohmann::json center = nlohmann::json::array();
  nlohmann::json center_literal = nlohmann::json::array();
  for (const Real& c : s.task.center) {
    center.push_back(nearest_double(c));
    center_literal.push_back(c.literal);
  }
  nlohmann::json rows = nlohmann::json::array();
  for (int k = 0; k < s.dimension; ++k) rows.push_back(to_json(box[static_cast<std::size_t>(k)]));
  out["center"] = center;
  out["center_literal"] = center_literal;
  out["edge"] = nearest_double(*s.task.edge);
  out["edge_literal"] = s.task.edge->literal;
  out["box"] = rows;
  out["method"] = ctx.flags.bisect ? "certify_inside" : "verify";
  out["verdict"] = to_string(verdict);
  out["stats"] = {{"seconds", seconds}, {"verifications", verifications}};
  return out;
}

}  // namespace dexcube::scenarios
