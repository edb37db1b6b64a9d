// Proof certificates (docs/certificate.md): the problem as the user wrote
// it, the claims, and the evidence behind them, as JSON that the
// independent checker (solver/check/, dexcube-check) replays.
#pragma once

#include <nlohmann/json.hpp>

#include "dexcube/largest_cube.hpp"
#include "dexcube/scenarios/scenario.hpp"

namespace dexcube::scenarios {

// The format's name and version, written as "format".
inline constexpr const char* kCertificateFormat = "dexcube-certificate";
inline constexpr int kCertificateVersion = 1;

// A largest-cube certificate; `r` must carry evidence (record_evidence).
nlohmann::json largest_cube_certificate(const Scenario& s, const LargestCubeResult& r);

}  // namespace dexcube::scenarios
