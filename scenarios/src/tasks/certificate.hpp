// Proof certificates (docs/certificate.md): the problem as the user wrote
// it, the claims, and the evidence behind them, as JSON that the
// independent checker (solver/check/, dexcube-check) replays.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dexcube/largest_cube.hpp"
#include "dexcube/optimize_design.hpp"
#include "dexcube/pave.hpp"
#include "dexcube/prove_cube.hpp"
#include "dexcube/scenarios/scenario.hpp"
#include "dexcube/scenarios/tasks.hpp"

namespace dexcube::scenarios {

// The format's name and version, written as "format".
inline constexpr const char* kCertificateFormat = "dexcube-certificate";
inline constexpr int kCertificateVersion = 1;
// Version 2 adds problem.limits (rho limits), written only with [limits].
inline constexpr int kCertificateVersionLimits = 2;

// claims.tolerances: the parameter box, a row {"key", "lower", "upper"}
// a toleranced parameter of `s` (its exact ends as literals).
nlohmann::json tolerances_json(const Scenario& s);

// A largest-cube certificate; `r` must carry evidence (record_evidence).
nlohmann::json largest_cube_certificate(const Scenario& s, const LargestCubeResult& r);

// The machine whose search gave a tolerance certificate's edge_upper:
// one machine of the parameter box (the nominal machine or a corner), each
// toleranced parameter's literal, or (empty) every machine of the box, the
// robust search's own bound.
struct UpperMachine {
  std::vector<std::pair<std::string, std::string>> parameters;  // key, literal
};

// A tolerance certificate (docs/certificate.md): the lower bound is the
// robust search's cube (`robust`, proven for every machine of the box),
// the upper bound `edge_upper` that of the search `upper` of the machine
// `machine`; both must carry evidence. `termination` is the run's.
nlohmann::json robust_cube_certificate(const Scenario& s, const LargestCubeResult& robust, double edge_upper,
                                       const std::string& termination, const LargestCubeResult& upper,
                                       const std::optional<UpperMachine>& machine);

// An optimize certificate (docs/certificate.md): the best design's cube
// (the point search's evidence at mid(edge_piece), its parameter written as
// the double's exact decimal) and the proofs of every piece's bound, whose
// intervals cover the range; `r` must carry them (search.record_evidence).
nlohmann::json optimize_certificate(const Scenario& s, const OptimizeDesignResult& r);

// A verify certificate of the cube `cube` (task_cube: the real cube of the
// literals, outward rounded); `r` must carry its leaves (record_leaves)
// for an inside or outside verdict, and a witness for not_inside. With
// tolerances it carries claims.tolerances (the verdict holds for every
// machine of the box).
nlohmann::json verify_certificate(const Scenario& s, const Box& cube, const ProveResult& r);

// A pave certificate of the paving `r` of `region` (with tolerances,
// claims.tolerances: inner and outer for every machine of the box).
nlohmann::json pave_certificate(const Scenario& s, const Box& region, const PaveResult& r);

// A sweep's or a design map's certificate: one largest-cube certificate a
// row (the point's scenario and its search's evidence), bundled in one
// file so that one check covers the run; `results` are the rows run, in
// grid order (fewer than the points after an interrupt), each carrying
// evidence.
nlohmann::json sweep_certificate(const Scenario& s, const std::vector<Scenario>& points,
                                 const std::vector<LargestCubeResult>& results);

// The same bundle for `task` ("sweep", or "compare": one row a machine of
// the comparison, its scenario and its cube's evidence).
nlohmann::json bundle_certificate(const Scenario& s, const std::string& task, const std::vector<Scenario>& points,
                                  const std::vector<LargestCubeResult>& results);

// certificate_bytes() is declared in dexcube/scenarios/tasks.hpp.

}  // namespace dexcube::scenarios
