// certificate_tamper IN OUT MUTATION: writes IN with one change to OUT, for
// the tests that dexcube-check catches it (tests/check/CMakeLists.txt).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <string>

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

void mutate(json& c, const std::string& what) {
  json& claims = c.at("claims");
  json& upper = c.at("evidence").at("upper");
  json& lower = c.at("evidence").at("lower");
  if (what == "edge_raised") {
    claims["edge"] = claims.at("edge").get<double>() * 1.01;
  } else if (what == "edge_upper_lowered") {
    claims["edge_upper"] = claims.at("edge_upper").get<double>() * 0.99;
  } else if (what == "centre_leaf_moved" || what == "cube_leaf_moved") {
    json& leaves = what == "centre_leaf_moved" ? upper.at("leaves") : lower.at("inside");
    json& box = leaves.at(leaves.size() / 2);
    const double shift = 0.25 * (box.at(1).get<double>() - box.at(0).get<double>());
    box[0] = box.at(0).get<double>() + shift;
    box[1] = box.at(1).get<double>() + shift;
  } else if (what == "witness_into_w") {
    json& proof = upper.at("proofs").at(first_witness_leaf_proof(upper));
    proof["point"] = claims.at("center");  // the certified cube's centre is dextrous
  } else if (what == "centre_leaf_removed" || what == "cube_leaf_removed") {
    json& leaves = what == "centre_leaf_removed" ? upper.at("leaves") : lower.at("inside");
    leaves.erase(leaves.size() / 2);
  } else if (what == "psi_narrowed") {
    c.at("problem").at("criteria").at("psi")[0] = "0.52";
  } else if (what == "leg_length_changed") {
    c.at("problem").at("mechanism")["leg_length"] = "1.01";
  } else if (what == "leg_length_shortened") {
    c.at("problem").at("mechanism")["leg_length"] = "0.999";
  } else if (what == "not_json") {
    c = json();  // written as "null"
  } else {
    throw std::runtime_error("unknown mutation " + what);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: certificate_tamper IN OUT MUTATION\n");
    return 2;
  }
  try {
    std::ifstream in(argv[1]);
    json c = json::parse(in);
    mutate(c, argv[3]);
    std::ofstream out(argv[2]);
    if (std::string(argv[3]) == "not_json") {
      out << "{\"format\": ";  // truncated
    } else {
      out << c.dump();
    }
    return out ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "certificate_tamper: %s\n", e.what());
    return 1;
  }
}
