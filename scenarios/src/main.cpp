// The dexcube command: reads a scenario, runs one task, prints a summary
// and optionally writes a JSON result. Exit status: 0 success, 1 a failure
// while solving (or a task not implemented yet), 2 a usage or scenario
// error, reported as one line "dexcube: error: FILE: KEY: message", 3 a
// solve, sweep or pave stopped by task.time_limit or task.max_boxes (its
// valid bounds written).
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "dexcube/scenarios/output.hpp"
#include "dexcube/scenarios/scenario.hpp"
#include "figures/figure_files.hpp"
#include "tasks/task.hpp"

namespace dexcube::scenarios {
namespace {

// A command line that cannot be run (exit status 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What every subcommand accepts.
struct CommonOptions {
  std::string scenario;
  std::string json;
  std::vector<std::string> sets;
  std::optional<int> threads;
  std::string time_limit;
  figures::FigurePaths figures;           // --svg, --vtk, --obj
  std::optional<double> figure_accuracy;  // --figure-accuracy
  std::string certificate;                // --certificate
};

struct VerifyOptions {
  std::string center;
  std::string edge;
  bool bisect = false;  // the default's explicit name
  bool single = false;
};

void add_figure_options(CLI::App& cmd, CommonOptions& o) {
  cmd.add_option("--svg", o.figures.svg,
                 "Draw the paving and the cube (x-y for a planar machine, three sections "
                 "through the cube centre otherwise), or the sweep, as SVG to FILE")
      ->type_name("FILE");
  cmd.add_option("--vtk", o.figures.vtk,
                 "Write the inner and boundary boxes and the cube as a VTK unstructured grid "
                 "(cell field kind: 1 inner, 2 boundary, 3 cube) to FILE, for ParaView")
      ->type_name("FILE");
  cmd.add_option("--obj", o.figures.obj,
                 "Write the cube and the surface of the union of the inner boxes as a "
                 "Wavefront OBJ mesh to FILE")
      ->type_name("FILE");
  cmd.add_option("--figure-accuracy", o.figure_accuracy,
                 "Epsilon of the paving drawn around the cube by solve (default 0.02)")
      ->type_name("EPS")
      ->check(CLI::PositiveNumber);
}

void add_common(CLI::App& cmd, CommonOptions& o, bool solving) {
  cmd.add_option("scenario", o.scenario, "Scenario file (TOML), see docs/scenarios.md")
      ->required()
      ->type_name("FILE");
  cmd.add_option("--json", o.json, "Write the result as JSON to FILE, or to standard output for -")
      ->type_name("FILE|-");
  cmd.add_option("--set", o.sets,
                 "Override a scenario key with a TOML value before validation, e.g. "
                 "--set criteria.psi=[0.5,1.5]; repeatable")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  if (solving) {
    cmd.add_option("--threads", o.threads, "Worker threads, 0 for all cores (task.threads)")
        ->type_name("N");
    cmd.add_option("--time-limit", o.time_limit, "Stop after S seconds, 0 for none (task.time_limit)")
        ->type_name("S");
    add_figure_options(cmd, o);
  }
}

// "0.086, 1/2,0" -> ["0.086", "1/2", "0"] as TOML, each coordinate a
// string so that rationals pass and every literal is enclosed from its text.
std::string coordinate_list(const std::string& text) {
  std::string out = "[";
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? comma : comma - start);
    if (part.find_first_of("\"\\") != std::string::npos) {
      throw UsageError("--center: '" + text + "' is not a list X,Y[,Z] of numbers");
    }
    out += (start ? ", \"" : "\"") + part + "\"";
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out + "]";
}

std::vector<Override> overrides(const CommonOptions& o) {
  std::vector<Override> out;
  for (const std::string& s : o.sets) out.push_back(parse_override(s));
  if (o.threads) out.push_back({"task.threads", std::to_string(*o.threads), "--threads"});
  if (!o.time_limit.empty()) out.push_back({"task.time_limit", o.time_limit, "--time-limit"});
  return out;
}

// 0 converged (or empty), 3 a limit struck: the bounds written are valid
// but looser than task.accuracy asked (solve, sweep: any row, pave).
constexpr int kLimitStatus = 3;

bool stopped_by_limit(const nlohmann::json& result) {
  const auto t = result.find("termination");
  return t != result.end() && t->is_string() && (*t == "time_limit" || *t == "box_limit");
}

int exit_status(const nlohmann::json& result) {
  const std::string task = result.value("task", "");
  if (task == "largest_cube" || task == "pave") return stopped_by_limit(result) ? kLimitStatus : 0;
  if (task == "sweep") {
    for (const nlohmann::json& row : result["rows"]) {
      if (stopped_by_limit(row)) return kLimitStatus;
    }
  }
  return 0;
}

int run(const CommonOptions& common, const std::vector<Override>& extra, TaskFunction task,
        const TaskFlags& flags, bool by_kind) {
  std::vector<Override> all = overrides(common);
  all.insert(all.end(), extra.begin(), extra.end());
  const Scenario scenario = load_scenario(common.scenario, all);

  if (by_kind) {
    task = find_task(scenario.task.kind);
    if (task == nullptr) {
      std::fprintf(stderr, "dexcube: error: %s: task.kind: \"%s\" is not implemented yet\n",
                   scenario.file.c_str(), to_string(scenario.task.kind));
      return 1;
    }
  }
  // Checked before the run, not after a long sweep.
  if (by_kind && scenario.task.kind == TaskKind::Sweep &&
      (!common.figures.vtk.empty() || !common.figures.obj.empty())) {
    throw UsageError(std::string(common.figures.vtk.empty() ? "--obj" : "--vtk") +
                     ": a sweep draws no 3D figure (only --svg, the edge against the parameter)");
  }
  if (!common.certificate.empty() && !(by_kind && scenario.task.kind == TaskKind::LargestCube && !flags.sampling)) {
    throw UsageError("--certificate: only a certified largest_cube solve writes a certificate so far "
                     "(docs/certificate.md)");
  }
  const figures::FigurePaths& fp = common.figures;
  if (by_kind && flags.sampling && !(fp.svg.empty() && fp.vtk.empty() && fp.obj.empty())) {
    throw UsageError(std::string(!fp.svg.empty() ? "--svg" : !fp.vtk.empty() ? "--vtk" : "--obj") +
                     ": --method sampling proves no cube to draw; figures need the certified solver");
  }

  std::optional<OutputFile> output;
  if (!common.json.empty()) {
    try {
      output.emplace(common.json);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
  }
  std::optional<OutputFile> certificate_file;
  if (!common.certificate.empty()) {
    if (common.certificate == "-") throw UsageError("--certificate: needs a file name");
    try {
      certificate_file.emplace(common.certificate);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
  }
  std::optional<figures::FigureFiles> figure_files;
  try {
    figure_files.emplace(common.figures);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  TaskFlags task_flags = flags;
  if (common.figure_accuracy) task_flags.figure_accuracy = *common.figure_accuracy;
  task_flags.certificate = certificate_file.has_value();
  nlohmann::json certificate;
  const TaskContext ctx{scenario, output && output->to_stdout() ? stderr : stdout,
                        ::isatty(STDERR_FILENO) == 1, task_flags, &*figure_files,
                        certificate_file ? &certificate : nullptr};
  const nlohmann::json result = task(ctx);
  std::fflush(ctx.report);
  // Figures first: a figure the task could not draw fails the run before
  // any file appears.
  figure_files->commit();
  if (certificate_file) {
    if (certificate.is_null()) throw std::runtime_error("--certificate: this task wrote no certificate");
    // Compact: a certificate may hold a million boxes.
    certificate_file->commit_text(certificate.dump() + "\n");
  }
  if (output) output->commit(result);
  return exit_status(result);
}

int check(const CommonOptions& common) {
  const Scenario s = load_scenario(common.scenario, overrides(common));
  nlohmann::json out = result_header(s, "check");
  if (!common.json.empty()) {
    OutputFile file(common.json);
    file.commit(out);
  }
  if (common.json != "-") {
    std::printf("%s: %s (%dD), task %s: ok\n", s.file.c_str(), s.model->name().c_str(),
                s.dimension, to_string(s.task.kind));
  }
  return 0;
}

std::string one_line(std::string text) {
  for (char& c : text) {
    if (c == '\n') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

int main_impl(int argc, char** argv) {
  CLI::App app{"dexcube: certified dextrous workspace and largest cube of parallel kinematic "
               "machines (interval analysis)",
               "dexcube"};
  app.set_version_flag("--version", std::string("dexcube ") + version());
  app.require_subcommand(1);
  app.footer("Exit status: 0 success (converged, or an empty region), 1 failure while solving, 2 usage or\n"
             "scenario error, 3 solve, sweep or pave stopped by a time or box limit (valid bounds written).\n"
             "Scenario format: docs/scenarios.md");

  CommonOptions verify_common, pave_common, solve_common, check_common;
  VerifyOptions verify_options;
  bool write_boxes = false;

  CLI::App* verify_cmd = app.add_subcommand("verify", "Prove a cube inside or outside the dextrous workspace");
  add_common(*verify_cmd, verify_common, false);
  verify_cmd->add_option("--center", verify_options.center, "Cube centre X,Y,Z (X,Y for a planar machine)")
      ->type_name("X,Y[,Z]");
  verify_cmd->add_option("--edge", verify_options.edge, "Cube edge length")->type_name("E");
  CLI::Option* bisect_flag = verify_cmd->add_flag(
      "--bisect", verify_options.bisect,
      "Bisect the cube until every piece is proven (the default); task.max_boxes bounds the work");
  verify_cmd->add_flag("--single", verify_options.single,
                       "One verification of the whole cube instead of the bisection")
      ->excludes(bisect_flag);

  CLI::App* pave_cmd = app.add_subcommand(
      "pave", "Pave the dextrous workspace with boxes (task.accuracy is epsilon), whatever task.kind says");
  add_common(*pave_cmd, pave_common, true);
  pave_cmd->add_flag("--boxes", write_boxes, "List every inner, boundary and outer box in the JSON");

  CLI::App* solve_cmd = app.add_subcommand("solve", "Run the scenario's task (task.kind)");
  add_common(*solve_cmd, solve_common, true);
  solve_cmd->add_option("--certificate", solve_common.certificate,
                        "Write a proof certificate (JSON, docs/certificate.md) that dexcube-check replays")
      ->type_name("FILE");
  std::string local_name = "nlopt", method_name = "certified", pattern_name = "sobol";
  TaskFlags solve_flags;
  solve_cmd->add_option("--local", local_name, "Local solver proposing cubes: nlopt or ipopt (default nlopt)")
      ->check(CLI::IsMember({"nlopt", "ipopt"}))
      ->type_name("nlopt|ipopt");
  solve_cmd->add_option("--method", method_name,
                        "certified (interval proof, default) or sampling (the uncertified baseline)")
      ->check(CLI::IsMember({"certified", "sampling"}))
      ->type_name("certified|sampling");
  solve_cmd->add_option("--samples", solve_flags.samples, "Sample count for --method sampling")
      ->check(CLI::PositiveNumber)
      ->type_name("N");
  solve_cmd->add_option("--pattern", pattern_name, "Sample pattern for --method sampling: grid or sobol")
      ->check(CLI::IsMember({"grid", "sobol"}))
      ->type_name("grid|sobol");
  solve_cmd->add_option("--csv", solve_flags.csv, "Sweep: also write the table as CSV to FILE")
      ->type_name("FILE");

  CLI::App* check_cmd = app.add_subcommand("check", "Validate a scenario and echo it (JSON with --json)");
  add_common(*check_cmd, check_common, false);

  // CLI11 would call a misspelt command a missing one.
  const std::string first = argc > 1 ? argv[1] : "";
  if (!first.empty() && first[0] != '-' && first != "verify" && first != "pave" &&
      first != "solve" && first != "check") {
    std::fprintf(stderr,
                 "dexcube: error: unknown command '%s'; expected verify, pave, solve or check "
                 "(see dexcube --help)\n",
                 argv[1]);
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fprintf(stderr, "dexcube: error: %s (see dexcube --help)\n", one_line(e.what()).c_str());
    return 2;
  }

  if (verify_cmd->parsed()) {
    std::vector<Override> extra;
    if (!verify_options.center.empty()) {
      extra.push_back({"task.center", coordinate_list(verify_options.center), "--center"});
    }
    if (!verify_options.edge.empty()) {
      if (verify_options.edge.find_first_of("\"\\") != std::string::npos) {
        throw UsageError("--edge: '" + verify_options.edge + "' is not a number");
      }
      extra.push_back({"task.edge", "\"" + verify_options.edge + "\"", "--edge"});
    }
    TaskFlags flags;
    flags.single = verify_options.single;
    return run(verify_common, extra, run_verify, flags, false);
  }
  if (pave_cmd->parsed()) {
    TaskFlags flags;
    flags.write_boxes = write_boxes;
    return run(pave_common, {}, run_pave, flags, false);
  }
  if (solve_cmd->parsed()) {
    solve_flags.local = local_name == "ipopt" ? LocalSolver::Ipopt : LocalSolver::Nlopt;
    solve_flags.sampling = method_name == "sampling";
    solve_flags.pattern = pattern_name == "grid" ? SamplePattern::Grid : SamplePattern::Sobol;
    return run(solve_common, {}, nullptr, solve_flags, true);
  }
  return check(check_common);
}

}  // namespace
}  // namespace dexcube::scenarios

int main(int argc, char** argv) {
  using namespace dexcube::scenarios;
  try {
    return main_impl(argc, argv);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "dexcube: error: %s\n", one_line(e.what()).c_str());
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "dexcube: error: %s\n", one_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dexcube: error: %s\n", one_line(e.what()).c_str());
    return 1;
  }
}
