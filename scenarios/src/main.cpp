// The dexcube command: reads a scenario, runs one task, prints a summary
// and optionally writes a JSON result. Exit status: 0 success, 1 a failure
// while solving, writing an output or standard output (or a task not
// implemented yet), 2 a usage or scenario error, reported as one line
// "dexcube: error: FILE: KEY: message", 3 a verify, solve, sweep or pave
// stopped by task.time_limit, task.max_boxes, task.max_memory or the first
// Ctrl-C (its valid bounds written; a second Ctrl-C kills it), or out of
// memory before task.max_memory was reached (nothing written).
#include <fcntl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "dexcube/scenarios/output.hpp"
#include "dexcube/scenarios/parameters.hpp"
#include "dexcube/scenarios/scenario.hpp"
#include "figures/figure_files.hpp"
#include "spelling.hpp"
#include "tasks/certificate.hpp"
#include "tasks/mpi_session.hpp"
#include "tasks/sweep_points_run.hpp"
#include "tasks/task.hpp"

namespace dexcube::scenarios {
namespace {

// A command line that cannot be run (exit status 2); the message ends by
// naming the subcommand's help.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// std::bad_alloc while a task ran, said with the scenario's memory budget
// (exit status 3, like the limits).
struct OutOfMemory : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Why what was printed to standard output did not all reach it (a full
// disk, /dev/full, a pipe whose reader exited), or "" when it did.
std::string standard_output_lost() {
  errno = 0;
  std::cout.flush();
  const bool cout_failed = !std::cout;
  const bool flush_failed = std::fflush(stdout) != 0;
  const int err = errno;
  if (!cout_failed && !flush_failed && std::ferror(stdout) == 0) return "";
  std::string why = "standard output: cannot write the summary";
  if (err == EPIPE) return why + ": the reading end was closed (Broken pipe)";
  return err != 0 ? why + ": " + std::strerror(err) : why;
}

// Thrown before any output is published: the summary is part of the run.
void require_standard_output() {
  if (std::string why = standard_output_lost(); !why.empty()) throw std::runtime_error(why + "; nothing written");
}

const std::vector<std::string>& command_names() {
  static const std::vector<std::string> names = {"verify", "eval", "pave", "solve", "check", "help"};
  return names;
}

// " (see 'dexcube help solve')", or the top-level help without a command.
std::string see_help(const std::string& command) {
  return " (see 'dexcube help" + (command.empty() ? std::string() : " " + command) + "')";
}

// Help in the shape git's and cargo's take: usage, what the command does,
// one line per option, and the exit statuses (the footer).
class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_help(const CLI::App* app, std::string, CLI::AppFormatMode) const override {
    std::string out;
    if (app->get_parent() == nullptr) {
      out += "usage: dexcube [--quiet] [--json FILE|-] [--set KEY=VALUE]... COMMAND SCENARIO [OPTIONS]\n"
             "       dexcube help COMMAND\n       dexcube --version\n\n" + app->get_description() +
             "\n\nCommands:\n";
      for (const CLI::App* cmd : app->get_subcommands({})) {
        out += row(cmd->get_name(), cmd->get_description());
      }
      out += row("help COMMAND", "Print a command's options and exit statuses");
      out += "\nOptions:\n" + row("-h, --help", "Print this help") + row("--version", "Print the version");
      out += "\nThe options every command shares (--quiet, --json, --set, and --threads and --time-limit\n"
             "where the command takes them) may come before the command, as after it.\n";
    } else {
      std::string positionals;
      for (const CLI::Option* opt : app->get_options()) {
        if (opt->get_positional()) positionals += " " + type_name(*opt);
      }
      out += "usage: dexcube " + app->get_name() + positionals + " [OPTIONS]\n\n" + app->get_description() +
             "\n\nOptions:\n";
      for (const CLI::Option* opt : app->get_options()) {
        if (opt->get_positional()) continue;
        std::string name = opt->get_name(false, true);
        std::replace(name.begin(), name.end(), ',', ' ');
        if (name == "-h --help") name = "-h, --help";
        const std::string type = opt->get_type_size() > 0 ? " " + type_name(*opt) : "";
        out += row(name + type, opt->get_description());
      }
    }
    const std::string footer = app->get_footer();
    if (!footer.empty()) out += "\n" + footer + "\n";
    return out;
  }

 private:
  // The type name without the validators' descriptions CLI11 appends.
  static std::string type_name(const CLI::Option& opt) {
    const std::string t = opt.get_type_name();
    return t.substr(0, t.find(':'));
  }
  static std::string row(const std::string& left, const std::string& right) {
    constexpr std::size_t kWidth = 26;
    std::string out = "  " + left;
    out += out.size() < kWidth ? std::string(kWidth - out.size(), ' ') : "\n" + std::string(kWidth, ' ');
    return out + right + "\n";
  }
};

// What every subcommand accepts.
struct CommonOptions {
  std::string scenario;
  std::string json;
  std::vector<std::string> sets;
  std::optional<int> threads;
  std::optional<std::string> time_limit;
  figures::FigurePaths figures;           // --svg, --vtk, --obj, --png
  std::optional<double> figure_accuracy;  // --figure-accuracy
  std::vector<std::string> sections;      // --section AXIS=VALUE (repeatable)
  std::optional<std::string> view;        // --view workspace|region
  std::string certificate;                // --certificate
  bool quiet = false;                     // --quiet: no progress line
};

struct VerifyOptions {
  std::string center;
  std::string edge;
  bool bisect = false;  // the default's explicit name
  bool single = false;
};

// A value > 0 ("--samples: expected an integer > 0, got -3").
CLI::Validator positive(const std::string& what) {
  return CLI::Validator(
      [what](std::string& v) {
        double x = 0.0;
        const bool ok = CLI::detail::lexical_cast(v, x) && x > 0.0 && std::isfinite(x) &&
                        (what != "an integer" || v.find_first_not_of("0123456789+") == std::string::npos);
        const std::string shown = v.size() <= 40 ? v : v.substr(0, 37) + "...";
        return ok ? std::string() : "expected " + what + " > 0" + (what == "a number" ? " and finite" : "") +
                                        ", got " + shown;
      },
      "");
}

void add_certificate_option(CLI::App& cmd, CommonOptions& o) {
  cmd.add_option("--certificate", o.certificate,
                 "Write a proof certificate (JSON, or CBOR for a FILE ending in .cbor; docs/certificate.md) "
                 "that dexcube-check replays")
      ->type_name("FILE");
}

void add_figure_options(CLI::App& cmd, CommonOptions& o) {
  cmd.add_option("--svg", o.figures.svg, "Draw the paving and the cube (or the sweep) as SVG")
      ->type_name("FILE");
  cmd.add_option("--vtk", o.figures.vtk,
                 "Write the boxes and the cube as a VTK grid, for ParaView (FILE.vtu: binary XML, else ASCII); "
                 "FILE.vtp: the cube and the inner boxes' closed surface as VTK XML polygons")
      ->type_name("FILE");
  cmd.add_option("--obj", o.figures.obj, "Write the inner boxes' closed, oriented surface (and the cube) as Wavefront OBJ; "
                 "FILE.ply: the surface as binary PLY")
      ->type_name("FILE");
  cmd.add_option("--png", o.figures.png, "Render the --svg figure to PNG (librsvg, in-process)")->type_name("FILE");
  cmd.add_option("--section", o.sections,
                 "A spatial paving's figure: the section plane normal to AXIS (x, y or z) at VALUE, instead of "
                 "through the binding point (repeatable, one per axis)")
      ->type_name("AXIS=VALUE")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd.add_option("--view", o.view,
                 "A paving's figure shows the workspace (default: the inner and boundary boxes, zoomed) or the "
                 "whole region paved")
      ->type_name("workspace|region");
}

// --view workspace|region: only a paving's figure (pave, or a largest-cube
// solve) has a view to choose; true for region.
bool whole_region_view(const CommonOptions& common, bool paving_drawn, const std::string& command) {
  if (!common.view) return false;
  const std::string& v = *common.view;
  if (v != "workspace" && v != "region") {
    const std::string near = closest(v, {"workspace", "region"});
    throw UsageError("--view: unknown value '" + v + "'; expected workspace or region" +
                     (near.empty() ? "" : " (did you mean '" + near + "'?)") + see_help(command));
  }
  if (common.figures.svg.empty() && common.figures.png.empty()) {
    throw UsageError("--view: no figure asked for (--svg or --png)" + see_help(command));
  }
  if (!paving_drawn) {
    throw UsageError("--view: only a paving's figure (pave, or a largest-cube solve) shows a region" + see_help(command));
  }
  return v == "region";
}

// --section z=0.1 ...: per axis, the plane asked for. Only a spatial
// paving's figure (pave, or a largest-cube solve) has sections; the value
// is where the figure cuts, so its nearest double is enough.
std::array<std::optional<double>, 3> section_planes(const CommonOptions& common, const Scenario& s, bool sections_drawn) {
  std::array<std::optional<double>, 3> at{};
  if (common.sections.empty()) return at;
  if (common.figures.svg.empty() && common.figures.png.empty()) {
    throw UsageError("--section: no figure asked for (--svg or --png)");
  }
  if (s.dimension != 3 || !sections_drawn) {
    throw UsageError(std::string("--section: ") +
                     (s.dimension != 3 ? "a planar machine's figure is its whole x-y paving, with no sections"
                                       : "only a paving's figure (pave, or a largest-cube solve) has sections"));
  }
  for (const std::string& text : common.sections) {
    const auto eq = text.find('=');
    const std::string axis = text.substr(0, eq);
    const std::size_t k = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : 3;
    char* end = nullptr;
    const std::string value = eq == std::string::npos ? "" : text.substr(eq + 1);
    const double v = value.empty() ? 0.0 : std::strtod(value.c_str(), &end);
    if (k == 3 || value.empty() || end != value.c_str() + value.size() || !std::isfinite(v)) {
      throw UsageError("--section: '" + text + "' is not AXIS=VALUE with AXIS x, y or z and VALUE a number (z=0.1)");
    }
    if (at[k]) throw UsageError("--section: two planes normal to " + axis + " (" + text + ")");
    at[k] = v;
  }
  return at;
}

void add_figure_accuracy(CLI::App& cmd, CommonOptions& o) {
  cmd.add_option("--figure-accuracy", o.figure_accuracy,
                 "Epsilon of the paving drawn around the cube (default 0.02)")
      ->type_name("EPS")
      ->check(positive("a number"));
}

void add_time_limit(CLI::App& cmd, CommonOptions& o, const char* help = "Stop after S seconds, 0 for none (task.time_limit)") {
  cmd.add_option("--time-limit", o.time_limit, help)->type_name("S");
}

void add_threads(CLI::App& cmd, CommonOptions& o, const char* help = "Worker threads, 0 for all cores (task.threads)") {
  cmd.add_option("--threads", o.threads, help)->type_name("N");
}

void add_common(CLI::App& cmd, CommonOptions& o, bool solving) {
  cmd.add_option("scenario", o.scenario, "Scenario file (TOML), see docs/scenarios.md")
      ->required()
      ->type_name("SCENARIO");
  cmd.add_option("--json", o.json, "Write the result as JSON to FILE (- for standard output)")
      ->type_name("FILE|-");
  cmd.add_option("--set", o.sets, "Replace a scenario key by a TOML value (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  // Every command takes --quiet, so that a script can pass it to each; only
  // the long ones (pave, solve) draw a progress line for it to silence.
  cmd.add_flag("--quiet", o.quiet, solving ? "No progress line on standard error"
                                           : "Accepted on every command; this one draws no progress line");
  if (solving) {
    add_threads(cmd, o);
    add_time_limit(cmd, o);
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
      throw UsageError("--center: '" + text + "' is not a list X,Y[,Z] of numbers" + see_help("verify"));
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
  if (o.time_limit) out.push_back({"task.time_limit", *o.time_limit, "--time-limit"});
  return out;
}

// 0 converged (or empty), 3 a limit or an interrupt struck: the bounds
// written are valid but looser than task.accuracy asked (solve, sweep: any
// row, pave).
constexpr int kLimitStatus = 3;

bool stopped_by_limit(const nlohmann::json& result) {
  const auto t = result.find("termination");
  return t != result.end() && t->is_string() &&
         (*t == "time_limit" || *t == "box_limit" || *t == "memory_limit" || *t == "interrupted");
}

int exit_status(const nlohmann::json& result) {
  const std::string task = result.value("task", "");
  if (task == "verify") return stopped_by_limit(result) ? kLimitStatus : 0;  // the bisection's termination
  if (task == "largest_cube" || task == "pave") {
    const auto figure = result.find("figure_paving");
    if (figure != result.end() && stopped_by_limit(*figure)) return kLimitStatus;
    return stopped_by_limit(result) ? kLimitStatus : 0;
  }
  if (task == "optimize") return stopped_by_limit(result) || result.value("termination", "") == "piece_limit" ||
                                        result.value("termination", "") == "width_limit"
                                    ? kLimitStatus
                                    : 0;
  if (task == "compare") {
    if (stopped_by_limit(result)) return kLimitStatus;
    // One comparison's machines, or a comparison over a sweep's, point by point.
    const auto limited_machines = [](const nlohmann::json& comparison) {
      const auto machines = comparison.find("machines");
      if (machines == comparison.end()) return false;
      for (const nlohmann::json& m : *machines) {
        if (stopped_by_limit(m) || stopped_by_limit(m.at("paving"))) return true;
      }
      return false;
    };
    if (limited_machines(result)) return kLimitStatus;
    if (const auto points = result.find("points"); points != result.end()) {
      for (const nlohmann::json& point : *points) {
        if (stopped_by_limit(point) || limited_machines(point)) return kLimitStatus;
      }
    }
  }
  if (task == "sweep") {
    // "interrupted": an interrupt stopped the handing out of points (the
    // rows run may all have converged).
    if (stopped_by_limit(result)) return kLimitStatus;
    for (const nlohmann::json& row : result["rows"]) {
      if (stopped_by_limit(row)) return kLimitStatus;
    }
  }
  return 0;
}

// The solve options that only some task kinds read, refused for the others
// before anything runs.
void check_solve_options(const CLI::App& solve, const Scenario& s, const TaskFlags& flags,
                         const figures::FigurePaths& fp) {
  const std::string kind = std::string("this scenario's task.kind is \"") + to_string(s.task.kind) + "\"";
  if (solve.count("--csv") > 0 && s.task.kind != TaskKind::Sweep && s.task.kind != TaskKind::Compare) {
    throw UsageError("--csv: only a sweep (task.kind = \"sweep\") or a comparison writes a table; " + kind +
                     see_help("solve"));
  }
  if (solve.count("--local") > 0 && s.task.kind != TaskKind::LargestCube && s.task.kind != TaskKind::Sweep &&
      s.task.kind != TaskKind::Optimize && s.task.kind != TaskKind::Compare) {
    throw UsageError("--local: only the largest-cube search uses a local solver; " + kind + see_help("solve"));
  }
  if (solve.count("--figure-accuracy") > 0) {
    if (s.task.kind != TaskKind::LargestCube || flags.sampling) {
      throw UsageError("--figure-accuracy: only a certified largest-cube solve paves for its figure; " + kind +
                       see_help("solve"));
    }
    if (fp.svg.empty() && fp.vtk.empty() && fp.obj.empty() && fp.png.empty()) {
      throw UsageError("--figure-accuracy: no figure asked for (--svg, --png, --vtk or --obj)" + see_help("solve"));
    }
  }
}

// Refused before any work: an output that is the scenario file, and two
// outputs that name the same file (through links, "a/../b" or a hard link).
void check_distinct_outputs(const CommonOptions& common, const std::string& csv) {
  const std::vector<std::pair<const char*, const std::string*>> named = {
      {"--json", &common.json},       {"--certificate", &common.certificate}, {"--csv", &csv},
      {"--svg", &common.figures.svg}, {"--vtk", &common.figures.vtk},        {"--obj", &common.figures.obj},
      {"--png", &common.figures.png}};
  const std::string input = file_identity(common.scenario);
  std::vector<std::pair<const char*, std::string>> seen;
  for (const auto& [flag, path] : named) {
    if (path->empty() || *path == "-") continue;
    const std::string id = file_identity(*path);
    if (id.empty()) continue;
    if (id == input) {
      throw UsageError(std::string(flag) + " " + *path + ": is the scenario file " + common.scenario +
                       "; refusing to overwrite the input");
    }
    for (const auto& [other, other_id] : seen) {
      if (other_id == id) {
        throw UsageError(std::string(flag) + " " + *path + ": names the same file as " + other +
                         "; give each output its own file");
      }
    }
    seen.emplace_back(flag, id);
  }
}

int run(const CommonOptions& common, const std::vector<Override>& extra, TaskFunction task,
        const TaskFlags& flags, const CLI::App* solve) {
  const bool by_kind = solve != nullptr;
  check_distinct_outputs(common, flags.csv);
  std::vector<Override> all = overrides(common);
  all.insert(all.end(), extra.begin(), extra.end());
  const Scenario scenario = load_scenario(common.scenario, all);
  if (solve != nullptr) check_solve_options(*solve, scenario, flags, common.figures);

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
                     ": a sweep draws no 3D figure (only --svg, the edge against the parameter)" + see_help("solve"));
  }
  if (by_kind && scenario.task.kind == TaskKind::Compare) {
    if (!common.figures.vtk.empty() || !common.figures.obj.empty()) {
      throw UsageError(std::string(common.figures.vtk.empty() ? "--obj" : "--vtk") +
                       ": a comparison draws no 3D figure (only --svg, the machines side by side)" + see_help("solve"));
    }
  }
  if (by_kind && scenario.task.kind == TaskKind::Optimize &&
      (!common.figures.svg.empty() || !common.figures.vtk.empty() || !common.figures.obj.empty() ||
       !common.figures.png.empty())) {
    throw UsageError("--svg, --png, --vtk, --obj: optimize draws no figure yet" + see_help("solve"));
  }
  if (!common.certificate.empty()) {
    if (const std::string why = certificate_refusal(task, scenario, flags.sampling); !why.empty()) {
      throw UsageError("--certificate: " + why);
    }
  }
  const figures::FigurePaths& fp = common.figures;
  if (by_kind && flags.sampling && !(fp.svg.empty() && fp.vtk.empty() && fp.obj.empty() && fp.png.empty())) {
    throw UsageError(std::string(!fp.svg.empty()   ? "--svg"
                                 : !fp.png.empty() ? "--png"
                                 : !fp.vtk.empty() ? "--vtk"
                                                   : "--obj") +
                     ": --method sampling proves no cube to draw; figures need the certified solver" +
                     see_help("solve"));
  }

  if (mpi::size() > 1) {
    // Under mpirun every process loads and checks the scenario as above;
    // rank 0 then runs the sweep and writes every output, the others only
    // solve the points it hands them (tasks/sweep_points_run.hpp).
    if (!by_kind || scenario.task.kind != TaskKind::Sweep) {
      if (mpi::rank() != 0) return 2;  // rank 0 says why and ends the run
      throw UsageError("mpirun: only a sweep (task.kind = \"sweep\") is shared among processes; run this without "
                       "mpirun");
    }
    if (mpi::rank() != 0) {
      catch_interrupts(false);
      const TaskContext worker{scenario, stdout, false, flags};
      serve_sweep_points(worker, sweep_points(scenario));
      return 0;
    }
  }
  std::optional<OutputFile> output, certificate_file, csv_file;
  std::optional<figures::FigureFiles> figure_files;
  if (!common.certificate.empty() && common.certificate == "-") {
    throw UsageError("--certificate: needs a file name");
  }
  if (!flags.csv.empty() && flags.csv == "-") throw UsageError("--csv: needs a file name");
  // Every output is checked (and its temporary file made) before the run.
  try {
    if (!common.json.empty()) output.emplace(common.json, "--json");
    if (!common.certificate.empty()) certificate_file.emplace(common.certificate, "--certificate");
    if (!flags.csv.empty()) csv_file.emplace(flags.csv, "--csv");
    figure_files.emplace(common.figures);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  TaskFlags task_flags = flags;
  if (common.figure_accuracy) task_flags.figure_accuracy = *common.figure_accuracy;
  const bool paving_drawn = task == run_pave || (task == run_largest_cube && !flags.sampling);
  task_flags.section = section_planes(common, scenario, paving_drawn);
  task_flags.whole_region = whole_region_view(common, paving_drawn, task == run_pave ? "pave" : "solve");
  task_flags.certificate = certificate_file.has_value();
  nlohmann::json certificate;
  std::string csv;
  const bool progress = ::isatty(STDERR_FILENO) == 1 && !common.quiet;
  // A long search stops at the first Ctrl-C and writes what it proved.
  if (task != run_eval && !flags.sampling) catch_interrupts(progress);
  const TaskContext ctx{scenario, output && output->to_stdout() ? stderr : stdout, progress, task_flags,
                        &*figure_files, certificate_file ? &certificate : nullptr, csv_file ? &csv : nullptr};
  nlohmann::json result;
  try {
    result = task(ctx);
  } catch (const std::system_error& e) {
    // fmt::print throws when the summary cannot be written (a full disk,
    // a pipe whose reader exited): said as standard output's failure.
    if (ctx.report == stdout && std::ferror(stdout) != 0) {
      throw std::runtime_error("standard output: cannot write the summary: " + e.code().message() +
                               "; nothing written");
    }
    throw;
  } catch (const std::bad_alloc&) {
    const std::size_t budget = max_memory_of(scenario);
    throw OutOfMemory(scenario.file + ": out of memory (std::bad_alloc) while running the task, within task.max_memory = " +
                      std::to_string(budget) + " bytes" +
                      (scenario.task.max_memory ? std::string() : std::string(" (the default, half the physical memory)")) +
                      "; this machine (or ulimit -v) gives less: lower task.max_memory (pave, the figure paving) or "
                      "task.max_boxes (the largest-cube search) so that the run stops at its limit and writes what "
                      "it proved; nothing was written");
  }
  // A summary that did not reach standard output fails the run before any
  // output appears (flushed there, so that the error's cause is known).
  if (ctx.report == stdout) {
    require_standard_output();
  } else {
    std::fflush(ctx.report);
  }
  // Every output is written to its temporary file first (a figure the task
  // could not draw fails the run before any file appears), then the
  // devices and standard output are written, then the files renamed into
  // place: a failure leaves none of them behind.
  figure_files->stage();
  std::vector<OutputFile*> outputs = figure_files->outputs();
  if (certificate_file) {
    if (certificate.is_null()) throw std::runtime_error("--certificate: this task wrote no certificate");
    certificate_file->stage(certificate_bytes(certificate, common.certificate));
    outputs.push_back(&*certificate_file);
  }
  if (csv_file) {
    csv_file->stage(csv);
    outputs.push_back(&*csv_file);
  }
  if (output) {
    output->stage(result.dump(2) + "\n");
    outputs.push_back(&*output);
  }
  std::stable_sort(outputs.begin(), outputs.end(),
                   [](const OutputFile* a, const OutputFile* b) { return a->publish_order() < b->publish_order(); });
  for (OutputFile* f : outputs) f->publish();
  return exit_status(result);
}

// The scenario's echo as "key = value" lines, every real as its literal
// ("mechanism.base_radius = 7/13", "criteria.psi = [0.5, 2.0]").
std::string echo_value(const nlohmann::json& v) {
  if (v.is_string()) return shown(v.get<std::string>(), std::string_view::npos);  // no raw control characters
  if (!v.is_array()) return v.dump();
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + echo_value(v[i]);
  return out + "]";
}

void echo(std::FILE* out, const nlohmann::json& v, const std::string& key) {
  if (v.is_object()) {
    for (const auto& [k, x] : v.items()) echo(out, x, key.empty() ? k : key + "." + k);
  } else if (v.is_array() && !v.empty() && v[0].is_object()) {
    for (std::size_t i = 0; i < v.size(); ++i) echo(out, v[i], key + "[" + std::to_string(i) + "]");
  } else {
    std::fprintf(out, "  %s = %s\n", key.c_str(), echo_value(v).c_str());
  }
}

int check(const CommonOptions& common) {
  check_distinct_outputs(common, "");
  std::optional<OutputFile> file;
  try {
    if (!common.json.empty()) file.emplace(common.json, "--json");
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  const Scenario s = load_scenario(common.scenario, overrides(common));
  nlohmann::json out = result_header(s, "check");
  // The parameter table: what a sweep, a map, optimize or a tolerance may vary.
  nlohmann::json table = nlohmann::json::array();
  std::string names;
  for (const Parameter& p : parameters(s)) {
    const char* quantity = p.quantity == Quantity::Length ? "length" : p.quantity == Quantity::Psi   ? "psi"
                                                                                   : p.quantity == Quantity::Ratio ? "ratio"
                                                                                                                   : "angle";
    const char* sign = p.sign == Sign::Positive ? "> 0" : p.sign == Sign::NonNegative ? ">= 0" : "any";
    table.push_back({{"name", p.name}, {"key", p.key}, {"symbol", p.symbol}, {"quantity", quantity},
                     {"values", sign}, {"machine", p.machine}, {"tolerance", p.tolerance}, {"literal", p.value.literal}});
    names += (names.empty() ? "" : ", ") + p.name;
  }
  out["parameters"] = table;
  if (file) file->stage(out.dump(2) + "\n");
  std::FILE* report = common.json == "-" ? stderr : stdout;
  std::fprintf(report, "%s: %s, task %s: ok\n", shown(s.file, std::string_view::npos).c_str(), machine_text(s).c_str(),
               to_string(s.task.kind));
  nlohmann::json parsed = scenario_json(s);
  parsed.erase("file");
  echo(report, parsed, "");
  std::fprintf(report, "  parameters = [%s]\n", names.c_str());
  // As for a run: the echo is the answer, so losing it fails the check
  // before the JSON appears.
  if (report == stdout) require_standard_output();
  if (file) file->publish();
  return 0;
}

// An error message as one terminal line: CLI11's line breaks as spaces,
// any other control character (a user's ESC or CR) escaped, and at most
// 8192 characters (a ScenarioError is shorter already).
std::string one_line(std::string text) {
  for (char& c : text) {
    if (c == '\n') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return shown(text, 8192);
}

// Options that would do nothing are refused, each by name: an empty
// value, and --samples or --pattern without --method sampling.
void check_values(const CLI::App& cmd) {
  for (const CLI::Option* opt : cmd.get_options()) {
    if (opt->count() == 0 || opt->get_type_size() == 0) continue;
    for (const std::string& v : opt->results()) {
      if (v.find_first_not_of(" \t") == std::string::npos) {
        const std::string t = opt->get_type_name();
        throw UsageError(opt->get_name() + ": empty value; expected " + t.substr(0, t.find(':')) +
                         see_help(cmd.get_name()));
      }
    }
  }
}

// A choice among fixed words, with the closest one suggested.
std::string choice(const CLI::App& cmd, const std::string& option, const std::string& value,
                   const std::vector<std::string>& words) {
  if (std::find(words.begin(), words.end(), value) != words.end()) return value;
  const std::string near = closest(value, words);
  std::string expected;
  for (std::size_t i = 0; i < words.size(); ++i) expected += (i ? " or " : "") + words[i];
  throw UsageError(option + ": unknown value '" + value + "'; expected " + expected +
                   (near.empty() ? "" : " (did you mean '" + near + "'?)") + see_help(cmd.get_name()));
}

// Why a command does not take an option that others do (empty: it is
// simply unknown here).
std::string not_for(const std::string& command, const std::string& option) {
  const bool figure = option == "--svg" || option == "--vtk" || option == "--obj" || option == "--png";
  if (option == "--figure-accuracy") {
    return command == "pave" ? "pave draws the boxes it proves (task.accuracy); only solve paves again for a figure"
                             : command + " draws no figure; only solve paves for one";
  }
  if (command == "verify" && option == "--threads") {
    return "verify bisects the cube on one thread (prove_cube is sequential); task.threads is for pave and solve";
  }
  if (command == "eval" && (option == "--threads" || option == "--time-limit")) {
    return "eval evaluates one point at once; there is nothing to share among threads or to stop";
  }
  if (figure && (command == "verify" || command == "eval" || command == "check")) {
    return command + " draws no figure; pave and solve do";
  }
  return "";
}

// What CLI11 left over: an option this command does not have, or an
// extra argument.
[[noreturn]] void unknown_argument(const CLI::App& cmd, const std::string& arg) {
  const std::string name = arg.substr(0, arg.find('='));
  if (name.size() < 2 || name[0] != '-') {
    throw UsageError("unexpected argument '" + arg + "'; " + cmd.get_name() + " takes one SCENARIO" +
                     see_help(cmd.get_name()));
  }
  if (const std::string why = not_for(cmd.get_name(), name); !why.empty()) {
    throw UsageError(name + ": " + why + see_help(cmd.get_name()));
  }
  std::vector<std::string> names;
  for (const CLI::Option* opt : cmd.get_options()) {
    for (const std::string& l : opt->get_lnames()) names.push_back("--" + l);
  }
  const std::string near = closest(name, names);
  throw UsageError("unknown option '" + name + "' for " + cmd.get_name() +
                   (near.empty() ? "" : "; did you mean '" + near + "'?") + see_help(cmd.get_name()));
}

// The options every command shares, and whether each takes a value. Given
// before the command (`dexcube --quiet solve f.toml`, as git and cargo take
// theirs) they are moved after it, so each command checks them exactly as
// its own; --threads and --time-limit then get the command's own answer
// (verify and eval say why they take no --threads).
std::optional<bool> global_option_takes_value(const std::string& name) {
  if (name == "--quiet") return false;
  if (name == "--json" || name == "--set" || name == "--threads" || name == "--time-limit") return true;
  return std::nullopt;
}

// argv with the options before the command moved after the command word;
// argv itself when the first argument is no option (or --help, --version).
std::vector<char*> command_first(int argc, char** argv) {
  std::vector<char*> out(argv, argv + argc);
  std::vector<char*> moved;
  int i = 1;
  for (; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.empty() || arg[0] != '-') break;
    if (arg == "-h" || arg == "--help" || arg == "--version") {
      if (i == 1) return out;  // CLI11 answers them
      throw UsageError(arg + ": give it first (dexcube " + arg + ") or after a command (dexcube help COMMAND)");
    }
    const std::string name = arg.substr(0, arg.find('='));
    const std::optional<bool> takes_value = global_option_takes_value(name);
    if (!takes_value) {
      throw UsageError("option '" + arg.substr(0, 40) + "' before the command: only --quiet, --json, --set, " +
                       "--threads and --time-limit may come before it; put the others after the command "
                       "(dexcube COMMAND SCENARIO " + name + " ...)" + see_help(""));
    }
    moved.push_back(argv[i]);
    if (*takes_value && arg.find('=') == std::string::npos) {
      const bool is_command = i + 1 < argc && std::find(command_names().begin(), command_names().end(),
                                                        std::string(argv[i + 1])) != command_names().end();
      if (i + 1 >= argc || is_command) {
        throw UsageError(name + ": needs a value before the command (" + name + " VALUE COMMAND ...)" + see_help(""));
      }
      moved.push_back(argv[++i]);
    }
  }
  if (moved.empty()) return out;
  if (i >= argc) {
    throw UsageError("no command after " + std::string(moved.front()) + "; expected verify, eval, pave, solve or "
                     "check" + see_help(""));
  }
  if (std::string(argv[i]) == "help") {
    throw UsageError("help takes no options; dexcube help COMMAND lists a command's options");
  }
  out.assign(argv, argv + 1);
  out.push_back(argv[i]);
  out.insert(out.end(), moved.begin(), moved.end());
  out.insert(out.end(), argv + i + 1, argv + argc);
  return out;
}

int main_impl(int argc_in, char** argv_in) {
  std::vector<char*> reordered = command_first(argc_in, argv_in);
  const int argc = static_cast<int>(reordered.size());
  char** argv = reordered.data();
  CLI::App app{"Certified dextrous workspace and largest cube of three-axis parallel kinematic "
               "machines (interval analysis).",
               "dexcube"};
  app.formatter(std::make_shared<HelpFormatter>());
  app.set_version_flag("--version", std::string("dexcube ") + version());
  app.set_help_flag("-h,--help", "Print this help");
  app.require_subcommand(0, 1);
  const std::string statuses =
      "Exit status: 0 success (converged, or an empty region), 1 a failure while solving,\n"
      "2 a usage or scenario error, 3 stopped by task.time_limit, task.max_boxes,\n"
      "task.max_memory or an interrupt (the valid bounds proven so far are written), or out\n"
      "of memory before task.max_memory (nothing written).";
  app.footer(statuses + "\nScenario format: docs/scenarios.md; a command's options: dexcube help COMMAND");

  CommonOptions verify_common, pave_common, solve_common, check_common;
  VerifyOptions verify_options;
  bool write_boxes = false;

  CLI::App* verify_cmd = app.add_subcommand("verify", "Prove a cube inside or outside the dextrous workspace");
  add_common(*verify_cmd, verify_common, false);
  verify_cmd->add_option("--center", verify_options.center, "Cube centre (X,Y for a planar machine)")
      ->type_name("X,Y[,Z]");
  verify_cmd->add_option("--edge", verify_options.edge, "Cube edge length")->type_name("E");
  add_time_limit(*verify_cmd, verify_common);
  add_certificate_option(*verify_cmd, verify_common);
  CLI::Option* bisect_flag = verify_cmd->add_flag(
      "--bisect", verify_options.bisect, "Bisect until every piece is proven (the default; task.max_boxes)");
  verify_cmd->add_flag("--single", verify_options.single, "One verification of the whole cube instead")
      ->excludes(bisect_flag);
  verify_cmd->footer("Exit status: 0 a verdict (inside, outside, not_inside or unknown), 1 a failure,\n"
                     "2 a usage or scenario error, 3 stopped by task.time_limit, task.max_boxes or an\n"
                     "interrupt (the verdict is what was proven by then: unknown unless decided).\n"
                     "verify bisects on one thread, so it takes no --threads.");

  CommonOptions eval_common;
  std::string eval_at;
  CLI::App* eval_cmd = app.add_subcommand("eval", "Evaluate psi, rho, det A, det B and the verdict at one point");
  add_common(*eval_cmd, eval_common, false);
  eval_cmd->add_option("--at", eval_at, "The platform position (X,Y for a planar machine)")
      ->type_name("X,Y[,Z]")
      ->required();
  eval_cmd->footer("Exit status: 0 evaluated (whatever the verdict), 1 a failure (writing the JSON or\n"
                   "standard output), 2 a usage or scenario error.\n"
                   "eval evaluates one point at once, so it takes no --threads or --time-limit.");

  CLI::App* pave_cmd = app.add_subcommand(
      "pave", "Pave the dextrous workspace with boxes (boundary boxes no wider than task.accuracy), whatever task.kind says");
  add_common(*pave_cmd, pave_common, true);
  pave_cmd->add_flag("--boxes", write_boxes, "List every inner, boundary and outer box in the JSON");
  add_certificate_option(*pave_cmd, pave_common);
  pave_cmd->footer("Exit status: 0 converged (or empty), 1 a failure, 2 a usage or scenario error,\n"
                   "3 stopped by task.time_limit, task.max_boxes, task.max_memory or an interrupt (what was\n"
                   "paved is written).");

  CLI::App* solve_cmd = app.add_subcommand("solve", "Run the scenario's task (task.kind): largest cube, sweep, ...");
  add_common(*solve_cmd, solve_common, true);
  add_certificate_option(*solve_cmd, solve_common);
  add_figure_accuracy(*solve_cmd, solve_common);
  std::string local_name = "nlopt", method_name = "certified", pattern_name = "sobol";
  TaskFlags solve_flags;
  solve_cmd->add_option("--local", local_name, "Local solver proposing cubes: nlopt (default) or ipopt")
      ->type_name("nlopt|ipopt");
  solve_cmd->add_option("--method", method_name, "certified (interval proof, default) or sampling (no proof)")
      ->type_name("certified|sampling");
  solve_cmd->add_option("--samples", solve_flags.samples, "Sample count for --method sampling (default 100000)")
      ->check(positive("an integer"))
      ->type_name("N");
  solve_cmd->add_option("--pattern", pattern_name, "Sample pattern for --method sampling (default sobol)")
      ->type_name("grid|sobol");
  solve_cmd->add_option("--csv", solve_flags.csv, "Sweep: also write the table as CSV")->type_name("FILE");
  solve_cmd->footer("Exit status: 0 converged (or an empty region), 1 a failure, 2 a usage or scenario\n"
                    "error, 3 stopped by task.time_limit, task.max_boxes, task.max_memory (the figure's\n"
                    "paving) or an interrupt (any sweep row; for optimize also optimize.min_width or\n"
                    "optimize.max_pieces): the valid bounds proven so far are written.");

  CLI::App* check_cmd = app.add_subcommand("check", "Validate a scenario and print it as parsed");
  add_common(*check_cmd, check_common, false);
  // check validates what a run would use, so the shorthands are overrides
  // here too (checked and echoed like --set task.threads=N).
  add_threads(*check_cmd, check_common, "Check and echo task.threads = N, as a run would use it");
  add_time_limit(*check_cmd, check_common, "Check and echo task.time_limit = S, as a run would use it");
  check_cmd->footer("Exit status: 0 valid, 1 a failure (writing the JSON or standard output), 2 a usage\n"
                    "or scenario error.");

  std::vector<CLI::App*> commands = {verify_cmd, eval_cmd, pave_cmd, solve_cmd, check_cmd};
  for (CLI::App* cmd : commands) cmd->allow_extras();

  // A command word that is none of them: CLI11 would call it a missing one.
  const std::string first = argc > 1 ? argv[1] : "";
  if (!first.empty() && first[0] != '-' &&
      std::find(command_names().begin(), command_names().end(), first) == command_names().end()) {
    const std::string near = closest(first, command_names());
    std::fprintf(stderr, "dexcube: error: unknown command '%s'; %sexpected verify, eval, pave, solve or check%s\n",
                 shown(first).c_str(), near.empty() ? "" : ("did you mean '" + near + "'? ").c_str(),
                 see_help("").c_str());
    return 2;
  }
  if (first == "help") {
    if (argc == 2) {
      std::fputs(app.help().c_str(), stdout);
      return 0;
    }
    const std::string topic = argv[2];
    for (CLI::App* cmd : commands) {
      if (cmd->get_name() == topic && argc == 3) {
        std::fputs(cmd->help().c_str(), stdout);
        return 0;
      }
    }
    const std::string near = closest(topic, command_names());
    std::fprintf(stderr, "dexcube: error: help: no command '%s'; %sexpected verify, eval, pave, solve or check\n",
                 shown(topic).c_str(), near.empty() ? "" : ("did you mean '" + near + "'? ").c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::string command;
    for (CLI::App* cmd : commands) {
      if (cmd->parsed()) command = cmd->get_name();
    }
    std::fprintf(stderr, "dexcube: error: %s%s\n", one_line(e.what()).c_str(), see_help(command).c_str());
    return 2;
  }
  if (std::none_of(commands.begin(), commands.end(), [](const CLI::App* c) { return c->parsed(); })) {
    throw UsageError("no command; expected verify, eval, pave, solve or check" + see_help(""));
  }
  for (CLI::App* cmd : commands) {
    if (!cmd->parsed()) continue;
    if (!cmd->remaining().empty()) unknown_argument(*cmd, cmd->remaining().front());
    check_values(*cmd);
  }

  if (verify_cmd->parsed()) {
    std::vector<Override> extra;
    if (!verify_options.center.empty()) {
      extra.push_back({"task.center", coordinate_list(verify_options.center), "--center"});
    }
    if (!verify_options.edge.empty()) {
      if (verify_options.edge.find_first_of("\"\\") != std::string::npos) {
        throw UsageError("--edge: '" + verify_options.edge + "' is not a number" + see_help("verify"));
      }
      extra.push_back({"task.edge", "\"" + verify_options.edge + "\"", "--edge"});
    }
    TaskFlags flags;
    flags.single = verify_options.single;
    return run(verify_common, extra, run_verify, flags, nullptr);
  }
  if (eval_cmd->parsed()) {
    TaskFlags flags;
    std::size_t start = 0;
    while (true) {
      const auto comma = eval_at.find(',', start);
      flags.at.push_back(eval_at.substr(start, comma == std::string::npos ? comma : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    return run(eval_common, {}, run_eval, flags, nullptr);
  }
  if (pave_cmd->parsed()) {
    TaskFlags flags;
    flags.write_boxes = write_boxes;
    return run(pave_common, {}, run_pave, flags, nullptr);
  }
  if (solve_cmd->parsed()) {
    local_name = choice(*solve_cmd, "--local", local_name, {"nlopt", "ipopt"});
    method_name = choice(*solve_cmd, "--method", method_name, {"certified", "sampling"});
    pattern_name = choice(*solve_cmd, "--pattern", pattern_name, {"grid", "sobol"});
    solve_flags.local = local_name == "ipopt" ? LocalSolver::Ipopt : LocalSolver::Nlopt;
    solve_flags.sampling = method_name == "sampling";
    solve_flags.pattern = pattern_name == "grid" ? SamplePattern::Grid : SamplePattern::Sobol;
    for (const char* name : {"--samples", "--pattern"}) {
      if (!solve_flags.sampling && solve_cmd->count(name) > 0) {
        throw UsageError(std::string(name) + ": only --method sampling draws samples" + see_help("solve"));
      }
    }
    if (solve_flags.sampling && solve_cmd->count("--local") > 0) {
      throw UsageError("--local: --method sampling runs no local solver" + see_help("solve"));
    }
    return run(solve_common, {}, nullptr, solve_flags, solve_cmd);
  }
  return check(check_common);
}

}  // namespace
}  // namespace dexcube::scenarios

int main(int argc, char** argv) {
  using namespace dexcube::scenarios;
  // A pipe whose reader exits makes a write fail with EPIPE, reported as
  // an error (status 1, the temporary files removed), not a silent death.
  std::signal(SIGPIPE, SIG_IGN);
  // A closed standard descriptor (">&-") is taken by /dev/null, so that no
  // output file opened later becomes descriptor 1 or 2 and receives the
  // summary or the messages; a closed standard output fails the run before
  // any work, since its summary would be lost.
  bool stdout_closed = false;
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    const int got = ::open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
    if (got >= 0 && got != fd) {
      ::dup2(got, fd);
      ::close(got);
    }
    if (fd == 1) stdout_closed = true;
  }
  if (stdout_closed) {
    std::fprintf(stderr, "dexcube: error: standard output is closed; the summary would be lost (redirect it to "
                         "/dev/null to discard it)\n");
    return 1;
  }
  const mpi::Session mpi_session(&argc, &argv);  // only under mpirun
  // Under mpirun a process that fails ends them all: the others may be
  // waiting for it (rank 0's output checks come after the workers start).
  const auto fail = [](const std::exception& e, int status) {
    std::fprintf(stderr, "dexcube: error: %s\n", one_line(e.what()).c_str());
    if (mpi::size() > 1) {
      std::fflush(stderr);
      mpi::abort(status);
    }
    return status;
  };
  try {
    const int status = main_impl(argc, argv);
    // What a command printed last (help, --version, check's echo, a
    // summary) must have reached standard output too.
    if (status == 0 || status == 3) {
      if (const std::string why = standard_output_lost(); !why.empty()) {
        std::fprintf(stderr, "dexcube: error: %s\n", why.c_str());
        return 1;
      }
    }
    return status;
  } catch (const ScenarioError& e) {
    return fail(e, 2);
  } catch (const UsageError& e) {
    return fail(e, 2);
  } catch (const OutOfMemory& e) {
    return fail(e, 3);
  } catch (const std::bad_alloc&) {
    // Outside a task (loading a scenario, writing a result): no budget
    // to name but the limit itself.
    const std::runtime_error e("out of memory (std::bad_alloc) before the run's own limits (task.max_memory, "
                               "task.max_boxes) could stop it; nothing was written");
    return fail(e, 3);
  } catch (const std::exception& e) {
    return fail(e, 1);
  }
}
