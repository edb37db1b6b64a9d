// certificate_mutations CHECKER CERT WORKDIR: the mutation suite of issue 18.
// Every numeric field of a genuine certificate (the claims, the problem,
// each kind's first proof, and the first, middle and last box of every
// list of boxes) is negated, zeroed, halved, doubled, and set to +inf,
// -inf and NaN in turn; each mutant is written as CBOR (which holds
// infinities and NaN) and replayed by dexcube-check. No mutant may
//   * crash the checker or end with a status other than 0, 1 or 2;
//   * be accepted while it claims more than the genuine certificate
//     (a larger edge, a smaller edge_upper, another centre or verdict, a
//     volume interval that is not the genuine one or wider);
//   * be accepted with a NaN or an infinity in its claims or evidence
//     (but for edge_upper = +inf, the weakest upper bound);
//   * be accepted with a negative step h or weight in a proof.
// Prints one line per failure and a count; exit 1 on any failure.
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using nlohmann::json;

namespace {

struct Field {
  json::json_pointer at;
  double value;
};

// Lists of boxes are sampled at their first, middle and last element; the
// proof table at each kind's first proof.
void collect(const json& j, const json::json_pointer& at, std::vector<Field>& out) {
  if (j.is_number()) {
    out.push_back({at, j.get<double>()});
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) collect(value, at / key, out);
  } else if (j.is_array()) {
    const std::string name = at.empty() ? "" : at.back();
    if (name == "proofs") {
      std::vector<std::string> seen;
      for (std::size_t i = 0; i < j.size(); ++i) {
        const std::string kind = j[i].value("kind", "");
        bool known = false;
        for (const auto& s : seen) known = known || s == kind;
        if (known) continue;
        seen.push_back(kind);
        collect(j[i], at / i, out);
      }
    } else if (j.size() > 8 && j[0].is_array()) {
      for (const std::size_t i : {std::size_t{0}, j.size() / 2, j.size() - 1}) collect(j[i], at / i, out);
    } else {
      for (std::size_t i = 0; i < j.size(); ++i) collect(j[i], at / i, out);
    }
  }
}

int run_checker(const std::string& checker, const std::string& path) {
  const std::string command = "'" + checker + "' '" + path + "' >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  if (status == -1) return -1;
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WEXITSTATUS(status);
}

bool in_claims_or_evidence(const json::json_pointer& at) {
  const std::string s = at.to_string();
  return s.rfind("/claims", 0) == 0 || s.rfind("/evidence", 0) == 0;
}

// What makes an accepted mutant wrong, or "" when it may be accepted.
std::string accepted_wrongly(const json& genuine, const json& mutant, const Field& f, double v) {
  const std::string at = f.at.to_string();
  // workspace_bounds is informative (the checker computes its own), and
  // infinite where no leg bounds a coordinate.
  const bool informative = at.rfind("/evidence/upper/workspace_bounds", 0) == 0 && !std::isnan(v);
  if (in_claims_or_evidence(f.at) && !std::isfinite(v) && !informative) {
    const bool weakest_upper = at == "/claims/edge_upper" && v == std::numeric_limits<double>::infinity();
    if (!weakest_upper) return "a non-finite number is accepted";
  }
  const std::string last = f.at.back();
  if ((last == "h" || at.find("/weights/") != std::string::npos) && v < 0.0) return "a negative step is accepted";
  const json& g = genuine.at("claims");
  const json& m = mutant.at("claims");
  const std::string task = g.at("task");
  if (task == "largest_cube") {
    if (!(m.at("edge").get<double>() <= g.at("edge").get<double>())) return "a larger edge is accepted";
    if (!(m.at("edge_upper").get<double>() >= g.at("edge_upper").get<double>())) {
      return "a smaller edge_upper is accepted";
    }
    // Another centre may be accepted only where the genuine pieces prove
    // that cube too: it lies in the genuine evidence.lower.cube.
    if (m.at("edge").get<double>() > 0.0 && m.at("center") != g.at("center")) {
      const json& cube = genuine.at("evidence").at("lower").at("cube");
      const long double half = 0.5L * m.at("edge").get<double>();
      for (std::size_t k = 0; k < m.at("center").size(); ++k) {
        const long double c = m.at("center").at(k).get<double>();
        if (!(c - half >= cube.at(2 * k).get<double>() && c + half <= cube.at(2 * k + 1).get<double>())) {
          return "another centre, whose cube the genuine pieces do not cover, is accepted";
        }
      }
    }
  } else if (task == "pave") {
    for (const char* key : {"inner_volume", "outer_volume"}) {
      const double a = m.at(key).at(0).get<double>(), b = m.at(key).at(1).get<double>();
      if (!(a <= g.at(key).at(0).get<double>() && b >= g.at(key).at(1).get<double>())) {
        return std::string("a narrower ") + key + " is accepted";
      }
    }
  } else if (m != g) {
    return "other claims are accepted";
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: certificate_mutations CHECKER CERT WORKDIR\n");
    return 2;
  }
  const std::string checker = argv[1];
  std::ifstream in(argv[2], std::ios::binary);
  const json genuine = json::parse(in);
  std::vector<Field> fields;
  collect(genuine, json::json_pointer(), fields);

  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::pair<const char*, std::function<double(double)>>> mutations = {
      {"negated", [](double x) { return -x; }},
      {"zeroed", [](double) { return 0.0; }},
      {"halved", [](double x) { return 0.5 * x; }},
      {"doubled", [](double x) { return 2.0 * x; }},
      {"+inf", [inf](double) { return inf; }},
      {"-inf", [inf](double) { return -inf; }},
      {"NaN", [](double) { return std::numeric_limits<double>::quiet_NaN(); }},
  };
  const std::string path = std::string(argv[3]) + "/mutant.cbor";
  std::size_t runs = 0, accepted = 0, failures = 0;
  for (const Field& f : fields) {
    for (const auto& [name, change] : mutations) {
      const double v = change(f.value);
      if (v == f.value && std::signbit(v) == std::signbit(f.value)) continue;  // no change
      json mutant = genuine;
      mutant[f.at] = v;
      {
        const std::vector<std::uint8_t> bytes = json::to_cbor(mutant);
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
      }
      const int status = run_checker(checker, path);
      ++runs;
      std::string wrong;
      if (status != 0 && status != 1 && status != 2) {
        wrong = "exit status " + std::to_string(status);
      } else if (status == 0) {
        ++accepted;
        wrong = accepted_wrongly(genuine, mutant, f, v);
      }
      if (!wrong.empty()) {
        ++failures;
        std::printf("FAIL %s %s (%.17g -> %.17g): %s\n", f.at.to_string().c_str(), name, f.value, v, wrong.c_str());
      }
    }
  }
  std::printf("certificate_mutations: %zu fields, %zu mutants replayed, %zu accepted (none claiming more), "
              "%zu failures\n",
              fields.size(), runs, accepted, failures);
  return failures == 0 && runs > 0 ? 0 : 1;
}
