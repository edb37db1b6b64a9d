#include "certificate.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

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

json box_list(const std::vector<Box>& boxes, int dim) {
  json out = json::array();
  for (const Box& b : boxes) out.push_back(box_json(b, dim));
  return out;
}

// Version 2 only when it is needed (problem.limits), so that a checker of
// version 1 refuses a certificate whose limits it would not replay, and
// every other certificate stays readable by it.
json format_json(const Scenario& s) {
  return {{"name", kCertificateFormat}, {"version", s.limits ? kCertificateVersionLimits : kCertificateVersion}};
}

}  // namespace

json largest_cube_certificate(const Scenario& s, const LargestCubeResult& r) {
  if (!r.evidence) throw std::logic_error("largest_cube_certificate: the result carries no evidence");
  const LargestCubeEvidence& ev = *r.evidence;
  const int dim = r.dimension;
  const bool found = r.center.has_value();

  json claims = {{"task", "largest_cube"},
                 {"dimension", dim},
                 {"center", found ? point_json(*r.center, dim) : json(nullptr)},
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

  return {{"format", format_json(s)},
          {"problem", scenario_json(s)},
          {"claims", claims},
          {"evidence", {{"lower", lower}, {"upper", upper}}}};
}

json verify_certificate(const Scenario& s, const Box& cube, const ProveResult& r) {
  const int dim = s.dimension;
  json center = json::array();
  for (const Real& c : s.task.center) center.push_back(c.literal);
  const json claims = {{"task", "verify"},
                       {"dimension", dim},
                       {"center", center},
                       {"edge", s.task.edge->literal},
                       {"verdict", to_string(r.verdict)}};
  json evidence = {{"cube", box_json(cube, dim)}, {"inside", json::array()}, {"outside", json::array()},
                   {"witness", nullptr}};
  switch (r.verdict) {
    case BoxVerdict::Inside:
      if (r.inside_leaves.empty()) throw std::logic_error("verify_certificate: no leaves recorded");
      evidence["inside"] = box_list(r.inside_leaves, dim);
      break;
    case BoxVerdict::Outside:
      if (r.outside_leaves.empty()) throw std::logic_error("verify_certificate: no leaves recorded");
      evidence["outside"] = box_list(r.outside_leaves, dim);
      break;
    case BoxVerdict::NotInside:
      if (!r.witness) throw std::logic_error("verify_certificate: not_inside without a witness");
      evidence["witness"] = {{"point", point_json(*r.witness, dim)},
                             {"piece", r.witness_piece ? box_json(*r.witness_piece, dim) : json(nullptr)}};
      break;
    case BoxVerdict::Unknown: break;  // claims nothing, proves nothing
  }
  json out = {{"format", format_json(s)}, {"problem", scenario_json(s)}, {"claims", claims}};
  out["evidence"] = std::move(evidence);
  return out;
}

json pave_certificate(const Scenario& s, const Box& region, const PaveResult& r) {
  const int dim = r.dimension;
  // The outer volume is not in PaveResult; summed here with outward rounding.
  Interval outer_volume(0.0);
  for (const Box& b : r.outer) outer_volume = outer_volume + measure_enclosure(b, dim);
  const json claims = {{"task", "pave"},
                       {"dimension", dim},
                       {"inner_volume", to_json(r.inner_volume)},
                       {"outer_volume", to_json(outer_volume)},
                       {"termination", to_string(r.termination)}};
  json out = {{"format", format_json(s)}, {"problem", scenario_json(s)}, {"claims", claims}};
  // Assigned in place, not copied: the lists may hold a million boxes.
  json& evidence = out["evidence"];
  evidence["region"] = box_json(region, dim);
  evidence["inner"] = box_list(r.inner, dim);
  evidence["outer"] = box_list(r.outer, dim);
  evidence["boundary"] = box_list(r.boundary, dim);
  evidence["unfinished"] = box_list(r.unfinished, dim);
  return out;
}

json sweep_certificate(const Scenario& s, const std::vector<Scenario>& points,
                       const std::vector<LargestCubeResult>& results) {
  json rows = json::array();
  for (std::size_t n = 0; n < results.size(); ++n) rows.push_back(largest_cube_certificate(points[n], results[n]));
  json claims = {{"task", "sweep"}, {"rows", results.size()}, {"points", points.size()}};
  json out = {{"format", format_json(s)}, {"problem", scenario_json(s)}, {"claims", claims}};
  out["evidence"] = {{"rows", std::move(rows)}};
  return out;
}

std::string certificate_bytes(const json& certificate, const std::string& path) {
  constexpr std::string_view kCbor = ".cbor";
  if (path.size() >= kCbor.size() && path.compare(path.size() - kCbor.size(), kCbor.size(), kCbor) == 0) {
    const std::vector<std::uint8_t> bytes = json::to_cbor(certificate);
    return std::string(bytes.begin(), bytes.end());
  }
  // Compact: a certificate may hold a million boxes.
  return certificate.dump() + "\n";
}

}  // namespace dexcube::scenarios
