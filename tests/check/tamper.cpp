// certificate_tamper IN OUT MUTATION: writes IN with one change to OUT, for
// the tests that dexcube-check catches it (tests/check/CMakeLists.txt).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

using nlohmann::json;

namespace {

// The proof index of the first centre leaf proven by a witness point.
std::size_t first_witness_leaf_proof(const json& upper) {
  for (const json& leaf : upper.at("leaves")) {
    const std::size_t p = leaf.back().get<std::size_t>();
    if (upper.at("proofs").at(p).at("kind") == "witness") return p;
  }
  throw std::runtime_error("no leaf is proven by a witness");
}

// [inf, sup] pairs of the box shifted by a quarter of the first width.
void shift_box(json& box) {
  const double shift = 0.25 * (box.at(1).get<double>() - box.at(0).get<double>());
  box[0] = box.at(0).get<double>() + shift;
  box[1] = box.at(1).get<double>() + shift;
}

// The box moved up by one ulp along x: both ends the next double above.
void nudge_box(json& box) {
  const double inf = std::numeric_limits<double>::infinity();
  box[0] = std::nextafter(box.at(0).get<double>(), inf);
  box[1] = std::nextafter(box.at(1).get<double>(), inf);
}

// The 2-bit codes of a pave certificate's tree or verdicts
// (docs/certificate.md): base64 of four codes a byte, high bits first.
const char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::vector<unsigned> unpack(const std::string& text, std::size_t n) {
  std::vector<std::uint8_t> bytes;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char c : text) {
    if (c == '=') break;
    acc = (acc << 6) | static_cast<std::uint32_t>(std::string(kBase64).find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push_back(static_cast<std::uint8_t>(acc >> bits));
    }
  }
  std::vector<unsigned> codes(n);
  for (std::size_t i = 0; i < n; ++i) codes[i] = (bytes.at(i / 4) >> (6 - 2 * (i % 4))) & 3u;
  return codes;
}

std::string pack(const std::vector<unsigned>& codes) {
  std::vector<std::uint8_t> bytes((codes.size() + 3) / 4, 0);
  for (std::size_t i = 0; i < codes.size(); ++i) bytes[i / 4] |= static_cast<std::uint8_t>(codes[i] << (6 - 2 * (i % 4)));
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = static_cast<std::uint32_t>(bytes[i]) << 16;
    if (n > 1) v |= static_cast<std::uint32_t>(bytes[i + 1]) << 8;
    if (n > 2) v |= bytes[i + 2];
    out += kBase64[(v >> 18) & 63];
    out += kBase64[(v >> 12) & 63];
    out += n > 1 ? kBase64[(v >> 6) & 63] : '=';
    out += n > 2 ? kBase64[v & 63] : '=';
  }
  return out;
}

// The tree's node codes and the leaves' verdicts of a pave certificate,
// changed by `change`, written back.
template <class F>
void edit_tree(json& evidence, const F& change) {
  json& tree = evidence.at("tree");
  std::vector<unsigned> nodes = unpack(tree.at("codes").get<std::string>(), tree.at("nodes").get<std::size_t>());
  std::size_t leaves = 0;
  for (const unsigned c : nodes) leaves += c == 0;
  std::vector<unsigned> verdicts = unpack(evidence.at("verdicts").get<std::string>(), leaves);
  change(nodes, verdicts);
  tree["nodes"] = nodes.size();
  tree["codes"] = pack(nodes);
  evidence["verdicts"] = pack(verdicts);
}

// The index of the first code equal to `code` at or after `from` (of a leaf
// verdict, 0 inner, 1 outer).
std::size_t find_code(const std::vector<unsigned>& codes, std::size_t from, unsigned code) {
  for (std::size_t i = from; i < codes.size(); ++i) {
    if (codes[i] == code) return i;
  }
  throw std::runtime_error("no such code in the tree");
}

// Mutations of a verify or pave certificate; false when `what` is none.
bool mutate_verify_or_pave(json& c, const std::string& what) {
  json& claims = c.at("claims");
  json& evidence = c.at("evidence");
  if (what == "verify_leaf_moved") {
    json& leaves = evidence.at("inside");
    shift_box(leaves.at(leaves.size() / 2));
  } else if (what == "verify_leaf_removed") {
    json& leaves = evidence.at("inside");
    leaves.erase(leaves.size() / 2);
  } else if (what == "witness_to_centre") {
    // The cube's centre, dextrous in the tests' not_inside case.
    json point = json::array();
    for (const json& x : claims.at("center")) point.push_back(std::stod(x.get<std::string>()));
    evidence.at("witness")["point"] = point;
  } else if (what == "edge_literal_raised") {
    // The problem and the claim agree, on a bigger cube than the evidence's.
    c.at("problem").at("task")["edge"] = "0.66";
    claims["edge"] = "0.66";
  } else if (what == "verify_verdict_flipped") {
    // An inside verdict claimed outside, its pieces moved along.
    claims["verdict"] = "outside";
    evidence["outside"] = evidence.at("inside");
    evidence["inside"] = json::array();
  } else if (what == "pave_region_moved_ulp") {
    // The paving's root moved one ulp up along x: every leaf with it.
    nudge_box(evidence.at("region"));
  } else if (what == "verify_leaf_moved_ulp") {
    json& leaves = evidence.at("inside");
    nudge_box(leaves.at(leaves.size() / 2));
  } else if (what == "witness_coordinate_changed") {
    // One coordinate of the witness set to the cube centre's: the point no
    // longer lies outside W.
    evidence.at("witness").at("point")[0] = std::stod(claims.at("center").at(0).get<std::string>());
    evidence.at("witness")["piece"] = nullptr;
  } else if (what == "tree_leaf_dropped") {
    // A leaf from the middle of the tree, with its verdict.
    edit_tree(evidence, [](std::vector<unsigned>& nodes, std::vector<unsigned>& verdicts) {
      const std::size_t at = find_code(nodes, nodes.size() / 2, 0);
      std::size_t leaf = 0;
      for (std::size_t i = 0; i < at; ++i) leaf += nodes[i] == 0;
      nodes.erase(nodes.begin() + static_cast<std::ptrdiff_t>(at));
      verdicts.erase(verdicts.begin() + static_cast<std::ptrdiff_t>(leaf));
    });
  } else if (what == "tree_leaves_swapped") {
    // The verdicts of the middle inner leaf and the next outer one swapped.
    edit_tree(evidence, [](std::vector<unsigned>&, std::vector<unsigned>& verdicts) {
      const std::size_t in = find_code(verdicts, verdicts.size() / 2, 0);
      std::swap(verdicts[in], verdicts[find_code(verdicts, in, 1)]);
    });
  } else if (what == "tree_split_flipped") {
    // A split from the middle of the tree read as a leaf.
    edit_tree(evidence, [](std::vector<unsigned>& nodes, std::vector<unsigned>&) {
      for (std::size_t i = nodes.size() / 2; i < nodes.size(); ++i) {
        if (nodes[i] != 0) {
          nodes[i] = 0;
          return;
        }
      }
      throw std::runtime_error("no split in the second half of the tree");
    });
  } else if (what == "tree_verdict_changed") {
    // The middle outer leaf called inner.
    edit_tree(evidence, [](std::vector<unsigned>&, std::vector<unsigned>& verdicts) {
      verdicts[find_code(verdicts, verdicts.size() / 2, 1)] = 0;
    });
  } else if (what == "inner_box_called_outer") {
    // An outer box that lies in W: the middle inner leaf called outer, so
    // the boxes still tile the region.
    edit_tree(evidence, [](std::vector<unsigned>&, std::vector<unsigned>& verdicts) {
      verdicts[find_code(verdicts, verdicts.size() / 2, 0)] = 1;
    });
  } else if (what == "inner_volume_raised" || what == "outer_volume_raised") {
    json& v = claims.at(what == "inner_volume_raised" ? "inner_volume" : "outer_volume");
    v[0] = v.at(0).get<double>() * 1.01;
    v[1] = v.at(1).get<double>() * 1.01;
  } else {
    return false;
  }
  return true;
}

// Every rho_i limited to [lo, hi] (literals).
json rho_rows(const char* lo, const char* hi) {
  return json::array({json::array({lo, hi}), json::array({lo, hi}), json::array({lo, hi})});
}

json theta_rows(const char* lo, const char* hi) { return rho_rows(lo, hi); }

// Mutations of problem.limits and of the format version; false when `what`
// is none. The certificates tampered here limit rho to [-1.1, -0.45].
bool mutate_limits(json& c, const std::string& what) {
  json& problem = c.at("problem");
  if (what == "rho_widened") {
    problem.at("limits")["rho"] = rho_rows("-1.1", "-0.40");
  } else if (what == "rho_narrowed") {
    problem.at("limits")["rho"] = rho_rows("-1.1", "-0.46");
  } else if (what == "rho_limits_added") {
    // The paper's cube, certified without limits, now claimed within them.
    problem["limits"] = {{"rho", rho_rows("-1.1", "-0.45")}};
    c.at("format")["version"] = 2;
  } else if (what == "version_1_with_limits") {
    c.at("format")["version"] = 1;
  } else if (what == "theta_widened") {  // the Delta's theta in [-40, 70] degrees
    problem.at("limits")["theta"] = theta_rows("-45", "75");
  } else if (what == "theta_narrowed") {
    problem.at("limits")["theta"] = theta_rows("-39", "70");
  } else if (what == "theta_in_radians") {  // -40 rad is no angle within a half turn
    problem.at("limits")["angle_units"] = "rad";
  } else if (what == "theta_limits_added") {
    problem["limits"] = {{"theta", theta_rows("-40", "70")}, {"angle_units", "deg"}};
    c.at("format")["version"] = 2;
  } else if (what.rfind("passive=", 0) == 0) {  // passive=ANGLE: the limit changed
    problem.at("limits")["passive"] = what.substr(8);
  } else if (what == "passive_limit_added_deg") {  // to a certificate without limits
    problem["limits"] = {{"passive", "30"}, {"angle_units", "deg"}};
    c.at("format")["version"] = 2;
  } else if (what == "passive_limit_added") {  // without angle_units
    problem.at("limits")["passive"] = "30";
  } else {
    return false;
  }
  return true;
}

// The region as one leaf proven by `proof`, the only proof: the forgeries
// of issue 18 replace the whole upper bound's evidence by it.
void one_leaf(json& c, const json& proof) {
  json& upper = c.at("evidence").at("upper");
  json leaf = upper.at("region");
  leaf.push_back(0);
  upper["leaves"] = json::array({leaf});
  upper["proofs"] = json::array({proof});
}

json steps(const json& c, double x) {
  return c.at("claims").at("dimension").get<int>() == 2 ? json::array({x, x}) : json::array({x, x, x});
}

// Forged certificates (issue 18) and fields of the wrong type or arity;
// false when `what` is none.
bool forge(json& c, const std::string& what) {
  json& claims = c.at("claims");
  const double inf = std::numeric_limits<double>::infinity();
  if (what == "forged_no_cube") {
    // "no dextrous cube": nothing certified, upper bound 0 by a step back
    claims["edge"] = 0.0;
    claims["edge_upper"] = 0.0;
    claims["center"] = nullptr;
    c.at("evidence")["lower"] = {{"cube", json::array()}, {"inside", json::array()}};
    one_leaf(c, {{"kind", "moving_box"}, {"h", -10.0}, {"s", steps(c, -1.0)}});
  } else if (what == "forged_optimal" || what == "forged_optimal_inf") {
    // the real lower bound claimed optimal: edge_upper = edge
    claims["edge_upper"] = claims.at("edge");
    one_leaf(c, {{"kind", "moving_box"}, {"h", what == "forged_optimal" ? -10.0 : -inf}, {"s", steps(c, -1.0)}});
  } else if (what == "forged_pair") {
    claims["edge_upper"] = claims.at("edge");
    one_leaf(c, {{"kind", "pair"},
                 {"h", -10.0},
                 {"s", json::array({steps(c, -1.0), steps(c, 1.0)})},
                 {"pencils", json::array({"lo", "lo"})},
                 {"weights", json::array({1.0, 0.0})}});
  } else if (what == "version_float") {
    c.at("format")["version"] = 1.0;
  } else if (what == "dimension_float") {
    claims["dimension"] = claims.at("dimension").get<double>();
  } else if (what == "proof_index_fraction") {
    json& leaf = c.at("evidence").at("upper").at("leaves").at(0);
    leaf[leaf.size() - 1] = leaf.back().get<double>() + 0.5;
  } else if (what == "psi_three_values") {
    c.at("problem").at("criteria").at("psi").push_back("3");
  } else if (what == "piece_extra_number") {
    c.at("evidence").at("lower").at("inside").at(0).push_back(0.5);
  } else if (what == "criteria_unknown_key") {
    c.at("problem").at("criteria")["isotropy"] = "2";
  } else if (what == "criteria_kappa") {
    // kappa <= 2 added to a psi-only certificate: the cube is not inside
    c.at("problem").at("criteria")["kappa"] = "2";
  } else if (what == "kappa_loosened") {
    // the upper bound's witnesses fail kappa <= 2 only: not outside W under 3
    c.at("problem").at("criteria")["kappa"] = "3";
  } else if (what == "kappa_dropped") {
    c.at("problem").at("criteria").erase("kappa");
  } else if (what == "mechanism_unknown_key") {
    c.at("problem").at("mechanism")["base_radius"] = "0.5";
  } else if (what == "leg_unknown_key") {
    c.at("problem").at("mechanism").at("leg").at(0)["stiffness"] = "1";
  } else if (what == "edge_upper_nan") {
    claims["edge_upper"] = std::numeric_limits<double>::quiet_NaN();
  } else if (what == "edge_upper_negative") {
    claims["edge_upper"] = -1.0;
  } else if (what == "elevation_changed") {  // a rail tilted 11 degrees instead of 10
    c.at("problem").at("mechanism").at("leg").at(0)["elevation"] = "11";
  } else if (what == "claim_unknown_key") {
    claims["optimal"] = true;
  } else {
    return false;
  }
  return true;
}

void mutate(json& c, const std::string& what) {
  if (forge(c, what)) return;
  if (what == "psi_narrowed") {
    c.at("problem").at("criteria").at("psi")[0] = "0.52";
    return;
  }
  if (what == "leg_length_changed") {
    c.at("problem").at("mechanism")["leg_length"] = "1.01";
    return;
  }
  if (what == "leg_length_shortened" || what == "leg_length_0.95") {
    c.at("problem").at("mechanism")["leg_length"] = what == "leg_length_shortened" ? "0.999" : "0.95";
    return;
  }
  if (what == "arm_length_shortened") {  // the Delta's arms, 0.35 m
    c.at("problem").at("mechanism")["arm_length"] = "0.34";
    return;
  }
  if (what == "psi_min_raised") {  // the Delta's psi in [0.15, 0.6]
    c.at("problem").at("criteria").at("psi")[0] = "0.152";
    return;
  }
  if (what == "psi_max_lowered") {  // the Delta's psi in [0.15, 0.6]
    c.at("problem").at("criteria").at("psi")[1] = "0.3";
    return;
  }
  // Tsai's 3-UPU (scenarios/tsai-3upu.toml): R = 0.4, psi in [0.85, 1.2],
  // strokes [0.3, 0.45]
  if (what == "tsai_base_radius_raised") {
    c.at("problem").at("mechanism")["base_radius"] = "0.401";
    return;
  }
  if (what.rfind("tsai_psi_min=", 0) == 0) {  // tsai_psi_min=VALUE
    c.at("problem").at("criteria").at("psi")[0] = what.substr(13);
    return;
  }
  if (what.rfind("tsai_rho_max=", 0) == 0) {  // tsai_rho_max=VALUE: every stroke's max
    const std::string hi = what.substr(13);
    c.at("problem").at("limits")["rho"] = rho_rows("0.3", hi.c_str());
    return;
  }
  if (what == "tsai_strokes_removed") {
    c.at("problem").erase("limits");
    return;
  }
  if (what == "rod_length_shortened") {  // the linear Delta printer's rods, 215 mm
    c.at("problem").at("mechanism")["rod_length"] = "214";
    return;
  }
  if (mutate_limits(c, what)) return;
  // An optimize certificate (claims.design, evidence.pieces).
  if (what == "optimize_piece_dropped") {  // the piece that holds the range's lower end
    json& pieces = c.at("evidence").at("pieces");
    std::size_t first = 0;
    for (std::size_t i = 1; i < pieces.size(); ++i) {
      if (pieces[i].at("parameter").at(0).get<double>() < pieces[first].at("parameter").at(0).get<double>()) first = i;
    }
    pieces.erase(first);
    return;
  }
  if (what == "optimize_range_widened") {  // problem and claim to 7/13 + 0.3: the pieces stop at 0.2
    c.at("problem").at("optimize")["range"][1] = "109/130";
    c.at("claims")["range"][1] = "109/130";
    return;
  }
  if (what == "optimize_design_outside") {
    c.at("claims")["design"] = "0.5";
    return;
  }
  if (what == "optimize_edge_upper_lowered" || what == "optimize_edge_raised") {
    json& claims = c.at("claims");
    const char* key = what == "optimize_edge_raised" ? "edge" : "edge_upper";
    // edge_upper by 0.05 %: still above the edge (the gap is 0.1 %), below the pieces' largest bound
    claims[key] = claims.at(key).get<double>() * (what == "optimize_edge_raised" ? 1.01 : 0.9995);
    return;
  }
  if (what == "optimize_leaf_moved_ulp") {  // a centre leaf of the last piece, one ulp up
    nudge_box(c.at("evidence").at("pieces").back().at("upper").at("leaves").at(0));
    return;
  }
  // A tolerance certificate (claims.tolerances, evidence.upper.machine).
  if (what == "tolerance_claim_widened") {  // the claim's box wider than the problem's
    c.at("claims").at("tolerances").at(0)["upper"] = "1.002";
    return;
  }
  if (what == "member_outside_box") {  // the bound's machine below the box
    c.at("evidence").at("upper").at("machine").at("parameters").at(0)["value"] = "0.998";
    return;
  }
  if (what == "tolerance_narrowed") {
    // The problem and the claim agree on half the interval the evidence's
    // bound was proven for: its machine (0.999) is not in that box.
    c.at("problem").at("mechanism")["leg_length"] = "1 ± 0.0005";
    c.at("claims").at("tolerances").at(0)["lower"] = "0.9995";
    c.at("claims").at("tolerances").at(0)["upper"] = "1.0005";
    return;
  }
  if (what == "tolerance_widened") {
    // Both widened to 1 ± 0.005, the member machine too: the pieces proven
    // for 1 ± 0.001 are not inside W for all of these machines.
    c.at("problem").at("mechanism")["leg_length"] = "1 ± 0.005";
    c.at("claims").at("tolerances").at(0)["lower"] = "0.995";
    c.at("claims").at("tolerances").at(0)["upper"] = "1.005";
    c.at("evidence").at("upper").at("machine").at("parameters").at(0)["value"] = "0.995";
    return;
  }
  if (what == "tolerance_widened_alike") {
    // Problem and claim widened alike to 1 ± 0.05 (a verify or pave
    // certificate has no bound's machine): the pieces proven for 1 ± 0.001
    // do not hold for all of these machines.
    c.at("problem").at("mechanism")["leg_length"] = "1 ± 0.05";
    c.at("claims").at("tolerances").at(0)["lower"] = "0.95";
    c.at("claims").at("tolerances").at(0)["upper"] = "1.05";
    return;
  }
  if (what == "upper_machine_every") {
    c.at("evidence").at("upper")["machine"] = {{"kind", "every"}};
    return;
  }
  if (what == "tolerance_dropped") {  // one machine, with the box's claims and evidence
    c.at("problem").at("mechanism")["leg_length"] = "1";
    return;
  }
  if (what == "edge_raised_ulp") {
    json& claims = c.at("claims");
    claims["edge"] = std::nextafter(claims.at("edge").get<double>(), std::numeric_limits<double>::infinity());
    return;
  }
  if (what == "not_json") {
    c = json();  // written truncated
    return;
  }
  if (c.at("claims").at("task") == "compare" || c.at("claims").at("task") == "compare_sweep") {
    json& rows = c.at("evidence").at("rows");
    if (what == "compare_row_edge_raised") {  // the last machine's cube
      json& claims = rows.at(rows.size() - 1).at("claims");
      claims["edge"] = claims.at("edge").get<double>() * 1.01;
    } else if (what == "compare_row_removed") {
      rows.erase(rows.size() - 1);
    } else if (what == "compare_row_radius_reset") {  // the last point's UraneSX back to R = 7/13
      rows.at(rows.size() - 1).at("problem").at("mechanism")["base_radius"] = "7/13";
    } else {
      throw std::runtime_error("unknown mutation for a comparison: " + what);
    }
    return;
  }
  if (c.at("claims").at("task") == "sweep") {
    json& rows = c.at("evidence").at("rows");
    if (what == "sweep_row_edge_raised") {
      json& claims = rows.at(2).at("claims");
      claims["edge"] = claims.at("edge").get<double>() * 1.01;
    } else if (what == "sweep_row_edge_upper_lowered") {
      json& claims = rows.at(4).at("claims");
      claims["edge_upper"] = claims.at("edge_upper").get<double>() * 0.99;
    } else if (what == "sweep_row_radius_changed") {  // row 0's base radius 7/13 -> 0.6
      rows.at(0).at("problem").at("mechanism")["base_radius"] = "0.6";
    } else if (what == "sweep_rows_claimed") {
      c.at("claims")["rows"] = c.at("claims").at("points").get<int>() + 1;
      rows.push_back(rows.at(0));
    } else if (what == "sweep_row_removed") {
      rows.erase(rows.size() - 1);
    } else if (what == "sweep_row_not_a_cube") {
      rows.at(1).at("claims")["task"] = "pave";
    } else {
      throw std::runtime_error("unknown mutation " + what);
    }
    return;
  }
  if (c.at("claims").at("task") != "largest_cube") {
    if (mutate_verify_or_pave(c, what)) return;
    throw std::runtime_error("unknown mutation " + what);
  }
  json& claims = c.at("claims");
  json& upper = c.at("evidence").at("upper");
  json& lower = c.at("evidence").at("lower");
  if (what == "edge_raised") {
    claims["edge"] = claims.at("edge").get<double>() * 1.01;
  } else if (what == "edge_upper_lowered") {
    claims["edge_upper"] = claims.at("edge_upper").get<double>() * 0.99;
  } else if (what == "centre_leaf_moved" || what == "cube_leaf_moved") {
    json& leaves = what == "centre_leaf_moved" ? upper.at("leaves") : lower.at("inside");
    shift_box(leaves.at(leaves.size() / 2));
  } else if (what == "centre_leaf_moved_ulp" || what == "cube_leaf_moved_ulp") {
    json& leaves = what == "centre_leaf_moved_ulp" ? upper.at("leaves") : lower.at("inside");
    nudge_box(leaves.at(leaves.size() / 2));
  } else if (what == "witness_coordinate_changed") {
    // One coordinate of a witness (the one farthest from the centre) set
    // to the certified centre's: the point moves into W.
    json& point = upper.at("proofs").at(first_witness_leaf_proof(upper)).at("point");
    const json& center = claims.at("center");
    std::size_t far = 0;
    for (std::size_t k = 1; k < point.size(); ++k) {
      if (std::fabs(point[k].get<double>() - center[k].get<double>()) >
          std::fabs(point[far].get<double>() - center[far].get<double>())) {
        far = k;
      }
    }
    point[far] = center[far];
  } else if (what == "region_shrunk") {
    // The root of the upper bound's search narrowed to x <= 0.5 (the
    // leaves beyond it dropped): the dextrous points with x > 0.5 have
    // centres nobody bounded.
    upper.at("region")[1] = 0.5;
    json kept = json::array();
    for (const json& leaf : upper.at("leaves")) {
      if (leaf.at(1).get<double>() <= 0.5) kept.push_back(leaf);
    }
    upper["leaves"] = kept;
  } else if (what == "witness_into_w") {
    json& proof = upper.at("proofs").at(first_witness_leaf_proof(upper));
    proof["point"] = claims.at("center");  // the certified cube's centre is dextrous
  } else if (what == "centre_leaf_removed" || what == "cube_leaf_removed") {
    json& leaves = what == "centre_leaf_removed" ? upper.at("leaves") : lower.at("inside");
    leaves.erase(leaves.size() / 2);
  } else {
    throw std::runtime_error("unknown mutation " + what);
  }
}

bool is_cbor(const std::string& path) { return path.size() > 5 && path.substr(path.size() - 5) == ".cbor"; }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: certificate_tamper IN OUT MUTATION\n");
    return 2;
  }
  try {
    if (std::string(argv[3]) == "deep_cbor") {
      // 150,000 arrays nested in one another (150 KB): the CBOR reader
      // recurses once a level.
      std::ofstream out(argv[2], std::ios::binary);
      out << std::string(150000, '\x81') << '\x00';
      return out ? 0 : 1;
    }
    // The same format in and out: JSON, or CBOR for a name ending in .cbor.
    std::ifstream in(argv[1], std::ios::binary);
    json c = is_cbor(argv[1]) ? json::from_cbor(in) : json::parse(in);
    if (std::string(argv[3]) != "duplicate_psi") mutate(c, argv[3]);
    std::ofstream out(argv[2], std::ios::binary);
    const std::string what = argv[3];
    if (what == "not_json") {
      out << (is_cbor(argv[2]) ? "\xa4\x66" : "{\"format\": ");  // truncated
    } else if (what == "duplicate_psi") {
      // The last key would win: a certificate that shows one psi range and
      // is checked against another.
      std::string text = c.dump();
      const std::string psi = "\"psi\":" + c.at("problem").at("criteria").at("psi").dump();
      const auto at = text.find(psi);
      if (at == std::string::npos) throw std::runtime_error("no psi in the certificate");
      text.insert(at, "\"psi\":[\"0.1\",\"9\"],");
      out << text;
    } else if (is_cbor(argv[2])) {
      const std::vector<std::uint8_t> bytes = json::to_cbor(c);
      out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    } else {
      out << c.dump();
    }
    return out ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "certificate_tamper: %s\n", e.what());
    return 1;
  }
}
