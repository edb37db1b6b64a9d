#include "certificate.hpp"

#include <algorithm>
#include <cstdio>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "../literal.hpp"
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
    case BoundProof::NoDextrousCenter: break;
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

// evidence.lower: the cube and its pieces proven inside.
json lower_json(const LargestCubeEvidence& ev, bool found, int dim) {
  json inside = json::array();
  for (const Box& b : ev.cube_leaves) inside.push_back(box_json(b, dim));
  return {{"cube", found ? box_json(ev.cube, dim) : json(nullptr)}, {"inside", inside}};
}

// evidence.upper: the search's region, its proofs and the leaves' partition.
json upper_json(const LargestCubeEvidence& ev, int dim) {
  json proofs = json::array();
  for (const BoundEvidence& e : ev.proofs) proofs.push_back(proof_json(e, dim));
  json leaves = json::array();
  for (const CenterLeaf& leaf : ev.leaves) {
    json row = box_json(leaf.box, dim);
    row.push_back(leaf.proof);
    leaves.push_back(row);
  }
  return {{"region", box_json(ev.region, dim)},
          {"workspace_bounds", box_json(ev.bounds, dim)},
          {"proofs", proofs},
          {"leaves", leaves}};
}

// The exact decimal of a finite double (glibc prints it exactly; a double
// is m / 2^k, a decimal of at most 1074 places), without trailing zeros.
std::string exact_decimal(double x) {
  std::vector<char> buf(1500);
  std::snprintf(buf.data(), buf.size(), "%.1080f", x);
  std::string out(buf.data());
  if (out.find('.') != std::string::npos) {
    while (out.back() == '0') out.pop_back();
    if (out.back() == '.') out.pop_back();
  }
  return out;
}

}  // namespace

json tolerances_json(const Scenario& s) {
  json tolerances = json::array();
  for (const auto& [key, x] : toleranced_parameters(s)) {
    const ToleranceLiteral parts = split_tolerance(x.literal).value();
    tolerances.push_back({{"key", key}, {"lower", parts.lower}, {"upper", parts.upper}});
  }
  return tolerances;
}

json optimize_certificate(const Scenario& s, const OptimizeDesignResult& r) {
  const int dim = r.dimension;
  const bool found = r.center.has_value();
  if (found && !r.edge_evidence) throw std::logic_error("optimize_certificate: the best cube carries no evidence");
  const OptimizeParams& o = *s.optimize;
  json claims = {{"task", "optimize"},
                 {"dimension", dim},
                 {"parameter", o.parameter},
                 {"range", json::array({o.range[0].literal, o.range[1].literal})},
                 {"design", found ? json(exact_decimal(mid(r.edge_piece))) : json(nullptr)},
                 {"center", found ? point_json(*r.center, dim) : json(nullptr)},
                 {"edge", r.edge},
                 {"edge_upper", r.edge_upper},
                 {"termination", to_string(r.termination)}};
  json lower = found ? lower_json(*r.edge_evidence, true, dim) : json({{"cube", nullptr}, {"inside", json::array()}});
  json pieces = json::array();
  for (const auto& b : r.bounds) {
    pieces.push_back({{"parameter", json::array({b->parameter.inf(), b->parameter.sup()})},
                      {"upper", upper_json(b->evidence, dim)}});
  }
  return {{"format", format_json(s)},
          {"problem", scenario_json(s)},
          {"claims", claims},
          {"evidence", {{"lower", lower}, {"pieces", pieces}}}};
}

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

  return {{"format", format_json(s)},
          {"problem", scenario_json(s)},
          {"claims", claims},
          {"evidence", {{"lower", lower_json(ev, found, dim)}, {"upper", upper_json(ev, dim)}}}};
}

json robust_cube_certificate(const Scenario& s, const LargestCubeResult& robust, double edge_upper,
                             const std::string& termination, const LargestCubeResult& upper,
                             const std::optional<UpperMachine>& machine) {
  if (!upper.evidence) throw std::logic_error("robust_cube_certificate: the upper search carries no evidence");
  // The upper part is the evidence of the search whose bound it is; the
  // lower part the robust search's cube and pieces (none when it was
  // skipped or found no cube: then the claim is edge 0).
  json out = largest_cube_certificate(s, upper);
  json& claims = out["claims"];
  claims["center"] = nullptr;
  claims["edge"] = 0.0;
  out["evidence"]["lower"] = {{"cube", nullptr}, {"inside", json::array()}};
  if (robust.evidence && robust.center) {
    const json lower = largest_cube_certificate(s, robust);
    claims["center"] = lower.at("claims").at("center");
    claims["edge"] = lower.at("claims").at("edge");
    out["evidence"]["lower"] = lower.at("evidence").at("lower");
  }
  claims["edge_upper"] = edge_upper;
  claims["termination"] = termination;
  claims["tolerances"] = tolerances_json(s);
  json& upper_part = out["evidence"]["upper"];
  if (machine) {
    json values = json::array();
    for (const auto& [key, v] : machine->parameters) values.push_back({{"key", key}, {"value", v}});
    upper_part["machine"] = {{"kind", "member"}, {"parameters", values}};
  } else {
    upper_part["machine"] = {{"kind", "every"}};
  }
  return out;
}

json verify_certificate(const Scenario& s, const Box& cube, const ProveResult& r) {
  const int dim = s.dimension;
  json center = json::array();
  for (const Real& c : s.task.center) center.push_back(c.literal);
  json claims = {{"task", "verify"},
                 {"dimension", dim},
                 {"center", center},
                 {"edge", s.task.edge->literal},
                 {"verdict", to_string(r.verdict)}};
  // The verdict is the interval model's, for every machine of the box.
  if (!toleranced_parameters(s).empty()) claims["tolerances"] = tolerances_json(s);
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

namespace {

// The pave certificate's bisection tree (docs/certificate.md, "The tree of
// a pave certificate"): node codes in preorder, 0 a leaf, 1 + k a split of
// coordinate k at mid(); and each leaf's verdict, 0 inner, 1 outer, 2
// boundary, 3 unfinished. Both are packed four 2-bit codes a byte, the
// first in the high bits, and written as base64.
class TreeWriter {
 public:
  TreeWriter(const PaveResult& r, int dim) : dim_(dim) {
    const std::array<const std::vector<Box>*, 4> lists{&r.inner, &r.outer, &r.boundary, &r.unfinished};
    for (std::uint8_t kind = 0; kind < 4; ++kind) {
      for (const Box& b : *lists[kind]) leaves_.push_back({b, kind});
    }
    ids_.resize(leaves_.size());
    std::iota(ids_.begin(), ids_.end(), std::size_t{0});
  }

  // Rebuilds the tree below `region` from the leaves, as the checker's
  // tiling did: at each box the widest coordinate (the lowest on ties)
  // whose midpoint no leaf straddles. The paver's bisections and peelings
  // are such splits, so the tree exists; a failure is a bug.
  void write(const Box& region) {
    if (!leaves_.empty()) node(region, 0, ids_.size());
  }

  json tree_json() const { return {{"nodes", nodes_}, {"codes", base64(codes_)}}; }
  std::string verdicts_base64() const { return base64(verdicts_); }

 private:
  struct Leaf {
    Box box;
    std::uint8_t kind;
  };

  static void push(std::vector<std::uint8_t>& bytes, std::size_t index, unsigned code) {
    if (index % 4 == 0) bytes.push_back(0);
    bytes.back() = static_cast<std::uint8_t>(bytes.back() | (code << (6 - 2 * (index % 4))));
  }

  bool same(const Box& a, const Box& b) const {
    for (int k = 0; k < dim_; ++k) {
      if (a[k].inf() != b[k].inf() || a[k].sup() != b[k].sup()) return false;
    }
    return true;
  }

  void node(const Box& b, std::size_t first, std::size_t last) {
    if (last - first == 1 && same(leaves_[ids_[first]].box, b)) {
      push(codes_, nodes_++, 0);
      push(verdicts_, leaf_count_++, leaves_[ids_[first]].kind);
      return;
    }
    std::array<int, 3> axes{0, 1, 2};
    std::stable_sort(axes.begin(), axes.begin() + dim_, [&](int p, int q) { return width(b[p]) > width(b[q]); });
    for (int a = 0; a < dim_; ++a) {
      const int k = axes[static_cast<std::size_t>(a)];
      const auto halves = bisect(b, k);
      const double m = halves[0][k].sup();
      if (!(b[k].inf() < m && m < b[k].sup())) continue;
      bool straddles = false;
      for (std::size_t i = first; i < last && !straddles; ++i) {
        const Interval& x = leaves_[ids_[i]].box[k];
        straddles = !(x.sup() <= m || x.inf() >= m);
      }
      if (straddles) continue;
      const auto split = std::partition(ids_.begin() + static_cast<std::ptrdiff_t>(first),
                                        ids_.begin() + static_cast<std::ptrdiff_t>(last),
                                        [&](std::size_t id) { return leaves_[id].box[k].sup() <= m; });
      const auto middle = static_cast<std::size_t>(split - ids_.begin());
      if (middle == first || middle == last) continue;  // every leaf on one side: not this split
      push(codes_, nodes_++, static_cast<unsigned>(1 + k));
      node(halves[0], first, middle);
      node(halves[1], middle, last);
      return;
    }
    throw std::logic_error("pave_certificate: the paving's boxes are not the leaves of a bisection of the region");
  }

  static std::string base64(const std::vector<std::uint8_t>& bytes) {
    static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
      const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
      std::uint32_t v = static_cast<std::uint32_t>(bytes[i]) << 16;
      if (n > 1) v |= static_cast<std::uint32_t>(bytes[i + 1]) << 8;
      if (n > 2) v |= bytes[i + 2];
      out += kAlphabet[(v >> 18) & 63];
      out += kAlphabet[(v >> 12) & 63];
      out += n > 1 ? kAlphabet[(v >> 6) & 63] : '=';
      out += n > 2 ? kAlphabet[v & 63] : '=';
    }
    return out;
  }

  int dim_;
  std::vector<Leaf> leaves_;
  std::vector<std::size_t> ids_;
  std::vector<std::uint8_t> codes_, verdicts_;
  std::size_t nodes_ = 0, leaf_count_ = 0;
};

}  // namespace

json pave_certificate(const Scenario& s, const Box& region, const PaveResult& r) {
  const int dim = r.dimension;
  // The outer volume is not in PaveResult; summed here with outward rounding.
  Interval outer_volume(0.0);
  for (const Box& b : r.outer) outer_volume = outer_volume + measure_enclosure(b, dim);
  json claims = {{"task", "pave"},
                 {"dimension", dim},
                 {"inner_volume", to_json(r.inner_volume)},
                 {"outer_volume", to_json(outer_volume)},
                 {"termination", to_string(r.termination)}};
  // Inner and outer for every machine of the box (the interval model's).
  if (!toleranced_parameters(s).empty()) claims["tolerances"] = tolerances_json(s);
  TreeWriter tree(r, dim);
  tree.write(region);
  json out = {{"format", format_json(s)}, {"problem", scenario_json(s)}, {"claims", claims}};
  json& evidence = out["evidence"];
  evidence["region"] = box_json(region, dim);
  evidence["tree"] = tree.tree_json();
  evidence["verdicts"] = tree.verdicts_base64();
  // Informative: the paving's wall time, which dexcube-check prints beside its own.
  out["run"] = {{"seconds", r.seconds}};
  return out;
}

json sweep_certificate(const Scenario& s, const std::vector<Scenario>& points,
                       const std::vector<LargestCubeResult>& results) {
  return bundle_certificate(s, "sweep", points, results);
}

json bundle_certificate(const Scenario& s, const std::string& task, const std::vector<Scenario>& points,
                        const std::vector<LargestCubeResult>& results) {
  json rows = json::array();
  for (std::size_t n = 0; n < results.size(); ++n) rows.push_back(largest_cube_certificate(points[n], results[n]));
  json claims = {{"task", task}, {"rows", results.size()}, {"points", points.size()}};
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
