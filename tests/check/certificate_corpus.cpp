// certificate_corpus DEXCUBE CHECK DIR FAMILY: the rule of issue 21, tested
// over a corpus. Whenever dexcube prints a certified result, the same
// command with --certificate writes a certificate that dexcube-check
// accepts. FAMILY picks the problems:
//
//   robustness  the largest-cube robustness benchmark's problems
//               (bench/robustness_problems.hpp), every fourth one
//   tilted      random custom machines (seeded) with tilted rails, their
//               directions written as 13-digit decimals, as rationals and
//               as azimuth and elevation, with and without task.region
//   delta       Delta robots of random geometry (seeded)
//   limits      rho limits (Orthoglide, tilted custom, Tsai's 3-UPU of
//               random radii and strokes), theta limits (Delta), passive
//               limits (Orthoglide, Delta, tilted custom)
//   tolerances  machines with tolerances (the robust cube, verify's
//               verdicts and pave's boxes over the parameter box):
//               Orthoglide, UraneSX, Tsai, tilted custom
//   optimize    optimize's bracket (the UraneSX)
//
// For each machine: solve (largest cube), then verify a cube inside the
// certified one and a cube wider than edge_upper at the same centre, and
// for some a coarse pave. Every run that ends with status 0 or 3 (a limit)
// must have written a certificate that dexcube-check calls valid. Small
// accuracies and budgets keep the whole corpus within about a minute.
// Prints "N certificates replayed, 0 invalid, 0 refused" and exits 0, or
// names every failure and exits 1.
#include <nlohmann/json.hpp>
#include <spawn.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "robustness_problems.hpp"

extern char** environ;

namespace {

using nlohmann::json;

struct Settings {
  std::string dexcube, check, dir;
};

// Runs argv with its standard output and error in `log`; the exit status,
// or -1 when it did not exit normally.
int run(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string last_line(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

// A file name for a problem name ("og-psi2/3-1.1" holds a slash).
std::string file_name(std::string name) {
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  return name;
}

struct Tally {
  int replayed = 0, invalid = 0, refused = 0, skipped = 0;
  std::vector<std::string> failures;
};

// dexcube ARGS --certificate CERT, then dexcube-check CERT. Returns the
// solve's JSON result when it wrote one (for the verify runs).
json certify(const Settings& s, Tally& t, const std::string& name, const std::vector<std::string>& args) {
  const std::string base = s.dir + "/" + file_name(name);
  const std::string cert = base + ".cert.json";
  const std::string result = base + ".result.json";
  const std::string log = base + ".log";
  std::vector<std::string> cmd{s.dexcube};
  cmd.insert(cmd.end(), args.begin(), args.end());
  for (const char* a : {"--quiet", "--json"}) cmd.emplace_back(a);
  cmd.push_back(result);
  cmd.emplace_back("--certificate");
  cmd.push_back(cert);
  std::remove(cert.c_str());
  const int status = run(cmd, log);
  if (status == 2) {
    const std::string why = slurp(log);
    // An empty workspace (the cylinders do not meet) has nothing to certify.
    if (why.find("nothing to certify") != std::string::npos) {
      ++t.skipped;
      return json();
    }
    ++t.refused;
    t.failures.push_back(name + ": dexcube refused the certificate: " + last_line(why));
    return json();
  }
  if (status != 0 && status != 3) {
    ++t.refused;
    t.failures.push_back(name + ": dexcube exited with " + std::to_string(status) + ": " + last_line(slurp(log)));
    return json();
  }
  const std::string check_log = base + ".check.log";
  const int verdict = run({s.check, cert}, check_log);
  ++t.replayed;
  if (verdict != 0) {
    ++t.invalid;
    t.failures.push_back(name + ": dexcube-check exit " + std::to_string(verdict) + ": " + last_line(slurp(check_log)));
  }
  std::ifstream in(result);
  json out;
  try {
    in >> out;
  } catch (const json::exception&) {
    out = json();
  }
  return out;
}

std::string write_scenario(const Settings& s, const std::string& name, const std::string& text) {
  const std::string path = s.dir + "/" + file_name(name) + ".toml";
  std::ofstream(path) << text;
  return path;
}

std::string coordinates(const json& c, double shift) {
  std::string out;
  for (const json& x : c) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9f", x.get<double>() + shift);
    out += (out.empty() ? "" : ",") + std::string(buf);
  }
  return out;
}

std::string decimal(double x, int digits = 6) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

// solve, and verify two cubes at its centre (one inside the certified
// cube, one wider than edge_upper); `extra` is passed to every run.
void solve_and_verify(const Settings& s, Tally& t, const std::string& name, const std::string& scenario,
                      const std::vector<std::string>& extra, bool verify, double inside_fraction = 0.9) {
  std::vector<std::string> args{"solve", scenario};
  args.insert(args.end(), extra.begin(), extra.end());
  const json r = certify(s, t, name + ".solve", args);
  if (!verify || !r.is_object() || !r.contains("center") || r.at("center").is_null()) return;
  const double edge = r.at("edge").get<double>();
  const double upper = r.at("edge_upper").get<double>();
  if (!(edge > 0.0) || !std::isfinite(upper)) return;
  const std::string center = coordinates(r.at("center"), 0.0);
  for (const auto& [tag, e] : {std::pair{"verify-in", inside_fraction * edge}, std::pair{"verify-wide", 1.1 * upper}}) {
    std::vector<std::string> v{"verify", scenario, "--center", center, "--edge", decimal(e, 9)};
    v.insert(v.end(), extra.begin(), extra.end());
    certify(s, t, name + "." + tag, v);
  }
}

void pave(const Settings& s, Tally& t, const std::string& name, const std::string& scenario,
          const std::vector<std::string>& extra, const std::string& accuracy) {
  std::vector<std::string> args{"pave", scenario, "--set", "task.kind=pave", "--set", "task.accuracy=" + accuracy};
  args.insert(args.end(), extra.begin(), extra.end());
  certify(s, t, name + ".pave", args);
}

std::string criteria_task(const std::string& lo, const std::string& hi, const std::string& accuracy,
                          const std::string& region = "") {
  std::string out = "[criteria]\npsi = [\"" + lo + "\", \"" + hi + "\"]\n[task]\nkind = \"largest_cube\"\naccuracy = " +
                    accuracy + "\nmax_boxes = 200000\n";
  if (!region.empty()) out += "region = " + region + "\n";
  return out;
}

void robustness(const Settings& s, Tally& t) {
  const auto& problems = dexcube::bench::robustness_problems();
  for (std::size_t i = 0; i < problems.size(); i += 4) {
    const auto& p = problems[i];
    const std::string text = p.mechanism_toml + criteria_task(p.psi_min, p.psi_max, "0.05");
    const std::string path = write_scenario(s, p.name, text);
    solve_and_verify(s, t, p.name, path, {}, i % 16 == 0);
    if (i % 32 == 0) pave(s, t, p.name, path, {}, "0.2");
  }
}

// A rail tilted from axis i by up to `tilt` radians, as a unit vector.
std::array<double, 3> tilted_axis(std::mt19937_64& gen, int i, double tilt) {
  const auto unit = [&] { return static_cast<double>(gen() >> 11) * 0x1p-53; };
  const double angle = tilt * unit(), turn = 6.283185307179586 * unit();
  std::array<double, 3> e{0.0, 0.0, 0.0};
  e[static_cast<std::size_t>(i)] = std::cos(angle);
  e[static_cast<std::size_t>((i + 1) % 3)] = std::sin(angle) * std::cos(turn);
  e[static_cast<std::size_t>((i + 2) % 3)] = std::sin(angle) * std::sin(turn);
  return e;
}

// The legs of a random tilted machine as TOML, the direction written as
// `form`: "decimal" (13 digits, a unit vector only to within 1e-13),
// "rational" (an exact rational unit vector) or "angles" (azimuth and
// elevation in degrees, 3 decimals).
std::string tilted_legs(std::mt19937_64& gen, const std::string& form) {
  std::string out = "[mechanism]\npreset = \"custom\"\nleg_length = 1\n";
  for (int i = 0; i < 3; ++i) {
    const std::array<double, 3> e = tilted_axis(gen, i, 0.26);
    out += "[[mechanism.leg]]\n";
    if (form == "angles") {
      const double az = std::atan2(e[1], e[0]) * 180.0 / 3.141592653589793;
      const double el = std::asin(std::max(-1.0, std::min(1.0, e[2]))) * 180.0 / 3.141592653589793;
      out += "azimuth = \"" + decimal(az, 3) + "\"\nelevation = \"" + decimal(el, 3) + "\"\nangle_units = \"deg\"\n";
    } else if (form == "rational") {
      // An exact rational unit vector near axis i, (a, b, c) / d with
      // a^2 + b^2 + c^2 = d^2, its signs and order drawn: the loader and
      // the checker enclose each p/q, then normalise.
      static const int quadruples[4][4] = {{5, 12, 84, 85}, {9, 12, 112, 113}, {8, 15, 144, 145}, {3, 4, 12, 13}};
      const int* q = quadruples[gen() % 4];
      std::array<std::string, 3> c;
      const bool swap = gen() % 2 == 0;
      const auto sign = [&] { return gen() % 2 == 0 ? "-" : ""; };
      c[static_cast<std::size_t>(i)] = std::to_string(q[2]) + "/" + std::to_string(q[3]);
      c[static_cast<std::size_t>((i + 1) % 3)] = sign() + std::to_string(q[swap ? 1 : 0]) + "/" + std::to_string(q[3]);
      c[static_cast<std::size_t>((i + 2) % 3)] = sign() + std::to_string(q[swap ? 0 : 1]) + "/" + std::to_string(q[3]);
      out += "direction = [\"" + c[0] + "\", \"" + c[1] + "\", \"" + c[2] + "\"]\n";
    } else {
      out += "direction = [" + decimal(e[0], 13) + ", " + decimal(e[1], 13) + ", " + decimal(e[2], 13) + "]\n";
    }
    const auto offset = [&] { return decimal((static_cast<int>(gen() % 201) - 100) / 2000.0, 4); };
    out += "offset = [" + offset() + ", " + offset() + ", " + offset() + "]\n";
    out += "length = " + decimal(0.9 + static_cast<double>(gen() % 201) / 1000.0, 3) + "\n";
  }
  return out;
}

void tilted(const Settings& s, Tally& t) {
  std::mt19937_64 gen(21);  // fixed: the corpus must not change between runs
  const char* forms[] = {"decimal", "rational", "angles"};
  for (int n = 0; n < 9; ++n) {
    const std::string form = forms[n % 3];
    const std::string name = "tilted-" + std::to_string(n) + "-" + form;
    const std::string region = n % 2 == 0 ? "" : "[[-0.6, 0.6], [-0.6, 0.6], [-0.6, 0.6]]";
    const std::string path = write_scenario(s, name, tilted_legs(gen, form) + criteria_task("0.5", "2", "0.05", region));
    solve_and_verify(s, t, name, path, {}, n % 2 == 0);
    if (n % 4 == 1 || n % 4 == 2) pave(s, t, name, path, {}, "0.2");
  }
  // The issue's machine: rails tilted 10 degrees, exact rational directions.
  const std::string exact =
      "[mechanism]\npreset = \"custom\"\nleg_length = 1\n"
      "[[mechanism.leg]]\ndirection = [\"60/61\", \"0\", \"11/61\"]\noffset = [0, 0, 0]\n"
      "[[mechanism.leg]]\ndirection = [\"0\", \"60/61\", \"11/61\"]\noffset = [0, 0, 0]\n"
      "[[mechanism.leg]]\ndirection = [\"11/61\", \"0\", \"60/61\"]\noffset = [0, 0, 0]\n";
  const std::string path = write_scenario(s, "tilted-exact", exact + criteria_task("0.5", "2", "0.05"));
  solve_and_verify(s, t, "tilted-exact", path, {}, true);
  pave(s, t, "tilted-exact", path, {}, "0.2");
}

std::string delta_mechanism(const std::string& R, const std::string& r, const std::string& a, const std::string& f) {
  return "[mechanism]\npreset = \"delta\"\nbase_radius = " + R + "\nplatform_radius = " + r + "\narm_length = " + a +
         "\nforearm_length = " + f + "\n";
}

// The checker spends about 1 ms a piece of a Delta's cube (tens of
// thousands of them), so one Delta is solved (with a box budget) and the
// others verify two cubes about (0, 0, -0.7).
void delta(const Settings& s, Tally& t) {
  std::mt19937_64 gen(2021);
  for (int n = 0; n < 5; ++n) {
    const auto pick = [&](int lo, int hi) { return decimal((lo + static_cast<int>(gen() % (hi - lo + 1))) / 100.0, 2); };
    const std::string name = "delta-" + std::to_string(n);
    const std::string text = delta_mechanism(pick(15, 25), pick(3, 8), pick(30, 40), pick(70, 90)) +
                             criteria_task("0.15", "0.6", "0.05");
    const std::string path = write_scenario(s, name, text);
    if (n == 0) {
      solve_and_verify(s, t, name, path, {"--set", "task.max_boxes=300"}, true, 0.3);
      continue;
    }
    for (const char* edge : {"0.08", "0.5"}) {
      certify(s, t, name + ".verify-" + edge, {"verify", path, "--center", "0,0,-0.7", "--edge", edge});
    }
  }
}

void limits(const Settings& s, Tally& t) {
  const std::string og = "[mechanism]\npreset = \"orthoglide\"\nleg_length = 1\n" + criteria_task("0.5", "2", "0.05");
  const std::string og_path = write_scenario(s, "limits-og", og);
  solve_and_verify(s, t, "limits-og-rho", og_path, {"--set", "limits.rho=[-1.1,-0.45]"}, true);
  solve_and_verify(s, t, "limits-og-passive", og_path, {"--set", "limits.angle_units=deg", "--set", "limits.passive=30"},
                   true);
  pave(s, t, "limits-og-rho", og_path, {"--set", "limits.rho=[-1.1,-0.45]"}, "0.2");
  std::mt19937_64 gen(7);
  const std::string tilt = tilted_legs(gen, "decimal") + criteria_task("0.5", "2", "0.05");
  const std::string tilt_path = write_scenario(s, "limits-tilted", tilt);
  solve_and_verify(s, t, "limits-tilted-rho", tilt_path, {"--set", "limits.rho=[-1.3,-0.4]"}, true);
  solve_and_verify(s, t, "limits-tilted-passive", tilt_path,
                   {"--set", "limits.angle_units=deg", "--set", "limits.passive=35"}, false);
  const std::string d = delta_mechanism("0.2", "0.05", "0.35", "0.8") + criteria_task("0.15", "0.6", "0.05");
  const std::string d_path = write_scenario(s, "limits-delta", d);
  const std::vector<std::string> theta{"--set", "limits.theta=[-40,70]", "--set", "limits.angle_units=deg"};
  std::vector<std::string> theta_budget = theta;
  for (const char* a : {"--set", "task.max_boxes=300"}) theta_budget.emplace_back(a);
  solve_and_verify(s, t, "limits-delta-theta", d_path, theta_budget, false);
  // Tsai's 3-UPU, whose strokes (rho limits) bound its workspace, of
  // random radii and strokes.
  std::mt19937_64 tsai_gen(3);
  for (int n = 0; n < 3; ++n) {
    const auto pick = [&](int lo, int hi) {
      return decimal((lo + static_cast<int>(tsai_gen() % (hi - lo + 1))) / 100.0, 2);
    };
    const std::string name = "limits-tsai-" + std::to_string(n);
    const std::string text = "[mechanism]\npreset = \"tsai_3upu\"\nbase_radius = " + pick(35, 45) +
                             "\nplatform_radius = " + pick(8, 12) + "\n[limits]\nrho = [" + pick(28, 32) + ", " +
                             pick(43, 47) + "]\n" + criteria_task("0.85", "1.2", "0.05");
    const std::string path = write_scenario(s, name, text);
    solve_and_verify(s, t, name, path, {}, true);
    if (n == 0) pave(s, t, name, path, {}, "0.02");
  }
  const std::vector<std::string> passive{"--set", "limits.angle_units=deg", "--set", "limits.passive=60"};
  for (const auto& [tag, limit] : {std::pair{"theta", theta}, std::pair{"passive", passive}}) {
    for (const char* edge : {"0.1", "0.45"}) {
      std::vector<std::string> v{"verify", d_path, "--center", "0,0,-0.7", "--edge", edge};
      v.insert(v.end(), limit.begin(), limit.end());
      certify(s, t, std::string("limits-delta-") + tag + ".verify-" + edge, v);
    }
  }
}

}  // namespace

// Machines with tolerances (the robust cube, every machine of the
// parameter box; verify's verdicts and pave's inner and outer boxes, for
// every machine of it): solve, and for some verify and a coarse pave.
// The Orthoglide's leg length, the UraneSX's three
// parameters, one of them, and a scale of them, Tsai's base radius, and
// random tilted custom machines (seed 2113) with a tolerance on their
// shared leg length (the legs that copy it vary together), on one leg's
// offset, or on one rail's elevation.
void tolerances(const Settings& s, Tally& t) {
  const std::string og =
      write_scenario(s, "tol-og", "[mechanism]\npreset = \"orthoglide\"\nleg_length = 1\n" + criteria_task("0.5", "2", "0.01"));
  for (const char* tol : {"0.001", "0.0003", "0.003"}) {
    const std::vector<std::string> set{"--set", std::string("mechanism.leg_length=1 ± ") + tol};
    solve_and_verify(s, t, std::string("tol-og-L-") + tol, og, set, std::string(tol) != "0.0003");
    if (std::string(tol) == "0.001") pave(s, t, std::string("tol-og-L-") + tol, og, set, "0.2");
  }
  solve_and_verify(s, t, "tol-og-psi0.6-L", og,
                   {"--set", "criteria.psi=[0.6,2]", "--set", "mechanism.leg_length=1 +- 0.001"}, false);
  const std::string ura = write_scenario(s, "tol-ura",
                                         "[mechanism]\npreset = \"uranesx\"\nleg_length = 1\nbase_radius = \"7/13\"\n"
                                         "platform_radius = \"3/26\"\n" +
                                             criteria_task("0.5", "2", "0.01"));
  for (const char* tol : {"0.0001", "0.001"}) {
    solve_and_verify(s, t, std::string("tol-ura-all-") + tol, ura,
                     {"--set", std::string("mechanism.base_radius=7/13 ± ") + tol, "--set",
                      std::string("mechanism.platform_radius=3/26 ± ") + tol, "--set",
                      std::string("mechanism.leg_length=1 ± ") + tol},
                     std::string(tol) == "0.0001");
  }
  solve_and_verify(s, t, "tol-ura-R", ura, {"--set", "mechanism.base_radius=7/13 ± 0.002"}, false);
  pave(s, t, "tol-ura-R", ura, {"--set", "mechanism.base_radius=7/13 ± 0.002"}, "0.05");
  solve_and_verify(s, t, "tol-ura-r", ura, {"--set", "mechanism.platform_radius=3/26+-0.002"}, false);
  const std::string tsai = write_scenario(
      s, "tol-tsai",
      "[mechanism]\npreset = \"tsai_3upu\"\nbase_radius = 0.4\nplatform_radius = 0.1\n[limits]\nrho = [0.3, 0.45]\n" +
          criteria_task("0.85", "1.2", "0.005"));
  solve_and_verify(s, t, "tol-tsai-R", tsai, {"--set", "mechanism.base_radius=0.4 ± 0.001"}, true);
  std::mt19937_64 gen(2113);
  const char* forms[] = {"rational", "decimal", "angles"};
  for (int n = 0; n < 6; ++n) {
    const std::string form = forms[n % 3];
    const std::string name = "tol-tilted-" + std::to_string(n) + "-" + form;
    std::string legs = tilted_legs(gen, form);
    std::vector<std::string> set;
    if (n % 3 == 0) {
      // every leg copies the shared length
      std::string copied;
      std::istringstream in(legs);
      for (std::string line; std::getline(in, line);) {
        if (line.rfind("length = ", 0) != 0) copied += line + "\n";
      }
      legs = copied;
      set = {"--set", "mechanism.leg_length=1 ± 0.001"};
    } else if (n % 3 == 1) {
      set = {"--set", "mechanism.leg[1].offset[0]=0.01 ± 0.001"};
    } else {
      set = {"--set", "mechanism.leg[2].elevation=80 ± 0.2"};
    }
    const std::string region = n % 2 == 0 ? "" : "[[-0.6, 0.6], [-0.6, 0.6], [-0.6, 0.6]]";
    const std::string path = write_scenario(s, name, legs + criteria_task("0.5", "2", "0.05", region));
    solve_and_verify(s, t, name, path, set, n % 2 == 0);
    if (n == 1) pave(s, t, name, path, set, "0.2");
  }
}

// optimize: the best design's cube and the bound over the whole interval
// (every piece with its family's proof), coarse: the UraneSX's base
// radius R + lambda, lambda in [0, 0.2], and its leg length in [0.9, 1.1]
// (an Orthoglide's leg length over [0.95, 1.05] took 56 s: left out).
void optimize(const Settings& s, Tally& t) {
  const std::string ura = "[mechanism]\npreset = \"uranesx\"\nleg_length = 1\nbase_radius = \"7/13\"\n"
                          "platform_radius = \"3/26\"\n[criteria]\npsi = [0.5, 2.0]\n[task]\nkind = \"optimize\"\n"
                          "accuracy = 0.005\n";
  certify(s, t, "opt-ura-R",
          {"solve", write_scenario(s, "opt-ura-R",
                                   ura + "[optimize]\nparameter = \"mechanism.base_radius\"\noffsets = [0, 0.2]\n")});
  certify(s, t, "opt-ura-L",
          {"solve", write_scenario(s, "opt-ura-L",
                                   ura + "[optimize]\nparameter = \"mechanism.leg_length\"\nvalues = [0.9, 1.1]\n")});
}

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: certificate_corpus DEXCUBE CHECK DIR robustness|tilted|delta|limits|tolerances|optimize\n");
    return 2;
  }
  const Settings s{argv[1], argv[2], argv[3]};
  const std::string family = argv[4];
  Tally t;
  if (family == "robustness") {
    robustness(s, t);
  } else if (family == "tilted") {
    tilted(s, t);
  } else if (family == "delta") {
    delta(s, t);
  } else if (family == "limits") {
    limits(s, t);
  } else if (family == "tolerances") {
    tolerances(s, t);
  } else if (family == "optimize") {
    optimize(s, t);
  } else {
    std::fprintf(stderr, "certificate_corpus: unknown family '%s'\n", family.c_str());
    return 2;
  }
  for (const std::string& f : t.failures) std::printf("FAILED %s\n", f.c_str());
  std::printf("%s: %d certificates replayed, %d invalid, %d refused (%d with an empty workspace skipped)\n",
              family.c_str(), t.replayed, t.invalid, t.refused, t.skipped);
  // A corpus that replays nothing proves nothing.
  return t.replayed > 0 && t.invalid == 0 && t.refused == 0 ? 0 : 1;
}
