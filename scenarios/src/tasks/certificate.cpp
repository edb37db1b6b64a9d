#include "certificate.hpp"

#include <cmath>
#include <stdexcept>

#include "dexcube/scenarios/output.hpp"

namespace dexcube::scenarios {
namespace {

using nlohmann::json;

// Every number is a double written by nlohmann-json in its shortest form
// that reads back to the same double (at most 17 significant digits).

// [x_inf, x_sup, y_inf, y_sup(, z_inf, z_sup)]
json box_json(const Box& b, int dim) {
  json out = json::array();
  for (int k = 0; k < dim; ++k) {
    out.push_back(b[static_cast<std::size_t>(k)].inf());
    out.push_back(b[static_cast<std::size_t>(k)].sup());
  }
  return out;
}

json point_json(const Point& p, int dim) {
  json out = json::array();
  for (int k = 0; k < dim; ++k) out.push_back(p[static_cast<std::size_t>(k)]);
  return out;
}

json proof_json(const BoundEvidence& e, int dim) {
  json out = {{"kind", to_string(e.kind)}};
  switch (e.kind) {
    case BoundProof::Witness: out["point"] = point_json(e.point, dim); break;
    case BoundProof::MovingBox:
      out["s"] = point_json(e.s, dim);
      out["h"] = e.h;
      break;
    case BoundProof::Pair:
      out["s"] = json::array({point_json(e.s, dim), point_json(e.s2, dim)});
      out["h"] = e.h;
      out["pencils"] = json::array({e.pencils[0] == 0 ? "lo" : "hi", e.pencils[1] == 0 ? "lo" : "hi"});
      out["weights"] = json::array({e.weights[0], e.weights[1]});
      break;
    case BoundProof::None:
    case BoundProof::Bounds:
    case BoundProof::NoDextrousCentre: break;
  }
  return out;
}

}  // namespace

json largest_cube_certificate(const Scenario& s, const LargestCubeResult& r) {
  if (!r.evidence) throw std::logic_error("largest_cube_certificate: the result carries no evidence");
  const LargestCubeEvidence& ev = *r.evidence;
  const int dim = r.dimension;
  const bool found = std::isfinite(r.center[0]);

  json claims = {{"task", "largest_cube"},
                 {"dimension", dim},
                 {"center", found ? point_json(r.center, dim) : json(nullptr)},
                 {"edge", r.edge},
                 {"edge_upper", r.edge_upper},
                 {"termination", to_string(r.termination)}};

  json inside = json::array();
  for (const Box& b : ev.cube_leaves) inside.push_back(box_json(b, dim));
  json lower = {{"cube", found ? box_json(ev.cube, dim) : json(nullptr)}, {"inside", inside}};

  json proofs = json::array();
  for (const BoundEvidence& e : ev.proofs) proofs.push_back(proof_json(e, dim));
  json leaves = json::array();
  for (const CentreLeaf& leaf : ev.leaves) {
    json row = box_json(leaf.box, dim);
    row.push_back(leaf.proof);
    leaves.push_back(row);
  }
  json upper = {{"region", box_json(ev.region, dim)},
                {"workspace_bounds", box_json(ev.bounds, dim)},
                {"proofs", proofs},
                {"leaves", leaves}};

  return {{"format", {{"name", kCertificateFormat}, {"version", kCertificateVersion}}},
          {"problem", scenario_json(s)},
          {"claims", claims},
          {"evidence", {{"lower", lower}, {"upper", upper}}}};
}

}  // namespace dexcube::scenarios
