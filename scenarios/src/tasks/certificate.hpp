// Proof certificates (docs/certificate.md): the problem as the user wrote
// it, the claims, and the evidence behind them, as JSON that the
// independent checker (solver/check/, dexcube-check) replays.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "dexcube/largest_cube.hpp"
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

// A largest-cube certificate; `r` must carry evidence (record_evidence).
nlohmann::json largest_cube_certificate(const Scenario& s, const LargestCubeResult& r);

// A verify certificate of the cube `cube` (task_cube: the real cube of the
// literals, outward rounded); `r` must carry its leaves (record_leaves)
// for an inside or outside verdict, and a witness for not_inside.
nlohmann::json verify_certificate(const Scenario& s, const Box& cube, const ProveResult& r);

// A pave certificate of the paving `r` of `region`.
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
