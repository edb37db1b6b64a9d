// Largest-cube robustness: every problem of bench/robustness_problems.hpp
// (issue 9), its ending, gap, time, centre boxes and peak memory.
//
//   robustness_bench [--accuracy A] [--time-limit S] [--threads N]
//                    [--filter SUBSTR] [--quick] [--json FILE] [--list]
//
// Defaults: accuracy 1e-3, 20 s per problem, 2 threads. --quick runs every
// 4th selected problem. Each problem runs in a child process: its peak RSS
// is then its own (wait4's ru_maxrss), and a crash or a hang costs one row,
// not the run; a child still alive at twice the time limit is killed.
// Progress goes to stderr, one line per problem; the Markdown summary to
// stdout.
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "dexcube/largest_cube.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/scenarios/output.hpp"
#include "robustness_problems.hpp"

using namespace dexcube;
using dexcube::bench::RobustnessProblem;

namespace {

struct Settings {
  double accuracy = 1e-3;
  double time_limit = 20.0;
  int threads = 2;
  std::string filter;
  std::string json;
  bool quick = false;
  bool list = false;
};

// What a child sends back: plain data, one write() below PIPE_BUF, so the
// parent reads it whole or not at all.
struct Report {
  int has_result = 0;  // 0: the child threw; `error` says what
  int termination = 0;
  double edge = 0.0;
  double edge_upper = 0.0;
  int has_center = 0;  // 0: no certified cube, `center` unset
  double center[3] = {0.0, 0.0, 0.0};
  double seconds = 0.0;
  std::uint64_t boxes = 0;
  std::uint64_t witnesses = 0;
  std::uint64_t local_solves = 0;
  char error[256] = {};
};
static_assert(sizeof(Report) <= PIPE_BUF);

struct Row {
  const RobustnessProblem* problem = nullptr;
  std::string ending;  // a Termination's name, or killed / crashed / error
  bool complete = false;
  Report report;
  double wall = 0.0;  // fork to reaping, seconds
  double peak_mb = 0.0;
  std::string message;

  // The solver's own time when it reported, else the wall time to the kill.
  double seconds() const { return report.has_result ? report.seconds : wall; }
  double gap() const { return report.edge_upper - report.edge; }
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "robustness_bench: %s\nusage: robustness_bench [--accuracy A] [--time-limit S] "
               "[--threads N] [--filter SUBSTR] [--quick] [--json FILE] [--list]\n",
               why);
  std::exit(2);
}

Settings parse(int argc, char** argv) {
  Settings s;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage((a + " needs a value").c_str());
      return argv[++i];
    };
    const auto number = [&](const std::string& v) {
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !std::isfinite(x) || x < 0.0) {
        usage((a + ": expected a number >= 0, got " + v).c_str());
      }
      return x;
    };
    if (a == "--accuracy") {
      s.accuracy = number(value());
    } else if (a == "--time-limit") {
      s.time_limit = number(value());
    } else if (a == "--threads") {
      s.threads = static_cast<int>(number(value()));
    } else if (a == "--filter") {
      s.filter = value();
    } else if (a == "--json") {
      s.json = value();
    } else if (a == "--quick") {
      s.quick = true;
    } else if (a == "--list") {
      s.list = true;
    } else {
      usage(("unknown argument " + a).c_str());
    }
  }
  if (!(s.accuracy > 0.0)) usage("--accuracy must be > 0");
  return s;
}

[[noreturn]] void run_child(const RobustnessProblem& p, const Settings& s, int fd) {
  Report r;
  try {
    const auto mech = make_mechanism(p.spec());
    LargestCubeOptions options{.accuracy = s.accuracy, .region = p.region, .threads = s.threads,
                               .time_limit = s.time_limit};
    const LargestCubeResult res = largest_cube(*mech, p.criteria(), options);
    r.has_result = 1;
    r.termination = static_cast<int>(res.termination);
    r.edge = res.edge;
    r.edge_upper = res.edge_upper;
    if (res.center) {
      r.has_center = 1;
      for (int k = 0; k < 3; ++k) r.center[k] = (*res.center)[k];
    }
    r.seconds = res.stats.seconds;
    r.boxes = res.stats.boxes;
    r.witnesses = res.stats.witnesses;
    r.local_solves = res.stats.local_solves;
  } catch (const std::exception& e) {
    std::snprintf(r.error, sizeof r.error, "%s", e.what());
  }
  const ssize_t n = write(fd, &r, sizeof r);
  // _exit: the parent's stdio buffers and atexit handlers are not ours.
  _exit(n == static_cast<ssize_t>(sizeof r) ? 0 : 3);
}

Row run_one(const RobustnessProblem& p, const Settings& s) {
  Row row;
  row.problem = &p;
  int fds[2];
  if (pipe(fds) != 0) {
    std::perror("robustness_bench: pipe");
    std::exit(1);
  }
  std::fflush(nullptr);  // or the child's copies of the buffers could be written twice
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    std::perror("robustness_bench: fork");
    std::exit(1);
  }
  if (pid == 0) {
    close(fds[0]);
    run_child(p, s, fds[1]);
  }
  close(fds[1]);

  // Read until the report is whole, the child closes the pipe (it exited,
  // perhaps by a signal), or the kill deadline.
  const double deadline = 2.0 * s.time_limit;
  std::size_t got = 0;
  bool killed = false;
  auto* buf = reinterpret_cast<char*>(&row.report);
  while (got < sizeof(Report)) {
    int wait_ms = -1;
    if (s.time_limit > 0.0) {
      const double left =
          deadline - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (left <= 0.0) {
        kill(pid, SIGKILL);
        killed = true;
        break;
      }
      wait_ms = static_cast<int>(std::ceil(left * 1000.0));
    }
    pollfd pfd{fds[0], POLLIN, 0};
    const int ready = poll(&pfd, 1, wait_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // timed out: the deadline check kills it
    const ssize_t n = read(fds[0], buf + got, sizeof(Report) - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  close(fds[0]);

  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  row.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  row.peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes

  if (killed) {
    row.ending = "killed";
    row.message = "still running at twice the time limit";
    row.report = Report{};
  } else if (got < sizeof(Report)) {
    row.ending = "crashed";
    row.message = WIFSIGNALED(status) ? std::string("signal ") + strsignal(WTERMSIG(status))
                                      : "exit status " + std::to_string(WEXITSTATUS(status));
    row.report = Report{};
  } else if (!row.report.has_result) {
    row.ending = "error";
    row.message = row.report.error;
  } else {
    const auto t = static_cast<Termination>(row.report.termination);
    row.ending = to_string(t);
    // Empty is a complete answer too: a proof that no centre is dextrous.
    row.complete = t == Termination::Converged || t == Termination::Empty;
  }
  return row;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// A child that sent no result has no edge, bound or count to show: a dash,
// not a zero that reads like a result.
std::string cell(const Row& r, const char* format, double x) {
  if (!r.report.has_result) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}
// A proven edge (rounded down) or bound (rounded up), as dexcube prints them.
std::string edge_cell(const Row& r) { return r.report.has_result ? scenarios::fixed_down(r.report.edge, 6) : "-"; }
std::string upper_cell(const Row& r) {
  return r.report.has_result ? scenarios::fixed_up(r.report.edge_upper, 6) : "-";
}

void print_progress(std::size_t i, std::size_t n, const Row& r) {
  std::fprintf(stderr, "[%3zu/%zu] %-24s %-10s edge %-8s upper %-8s gap %-8s %7.2f s %9s boxes %7.1f MB%s%s\n",
               i + 1, n, r.problem->name.c_str(), r.ending.c_str(),
               edge_cell(r).c_str(), upper_cell(r).c_str(),
               cell(r, "%.2e", r.gap()).c_str(), r.seconds(),
               cell(r, "%.0f", static_cast<double>(r.report.boxes)).c_str(), r.peak_mb,
               r.message.empty() ? "" : ": ", r.message.c_str());
}

void print_summary_row(const char* label, const std::vector<const Row*>& rows) {
  std::vector<double> seconds, boxes;
  double max_mb = 0.0;
  int complete = 0;
  for (const Row* r : rows) {
    seconds.push_back(r->seconds());
    if (r->report.has_result) boxes.push_back(static_cast<double>(r->report.boxes));
    max_mb = std::max(max_mb, r->peak_mb);
    complete += r->complete;
  }
  std::printf("| %s | %zu | %d | %.2f | %.2f | %.0f | %.0f | %.0f |\n", label, rows.size(), complete,
              median(seconds), seconds.empty() ? 0.0 : *std::max_element(seconds.begin(), seconds.end()),
              median(boxes), boxes.empty() ? 0.0 : *std::max_element(boxes.begin(), boxes.end()), max_mb);
}

void print_summary(const std::vector<Row>& rows, const Settings& s) {
  std::printf("## Largest-cube robustness: accuracy %g, time limit %g s, %d threads\n\n", s.accuracy,
              s.time_limit, s.threads);
  std::printf("| family | problems | converged | median s | max s | median boxes | max boxes | max MB |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  // Families in the order the problem set lists them.
  std::vector<std::string> families;
  std::map<std::string, std::vector<const Row*>> by_family;
  std::vector<const Row*> all;
  for (const Row& r : rows) {
    const std::string& f = r.problem->family;
    if (!by_family.count(f)) families.push_back(f);
    by_family[f].push_back(&r);
    all.push_back(&r);
  }
  for (const std::string& f : families) print_summary_row(f.c_str(), by_family[f]);
  print_summary_row("**all**", all);
  std::printf("\nconverged: edge_upper - edge <= accuracy, or a proof that the region is empty; "
              "seconds are the solver's own (wall time for a killed child); MB is the child's peak RSS.\n");

  std::vector<const Row*> failed;
  for (const Row& r : rows) {
    if (!r.complete) failed.push_back(&r);
  }
  std::printf("\n### Not converged (%zu)\n\n", failed.size());
  if (failed.empty()) return;
  std::printf("| problem | psi | ending | edge | edge_upper | gap | s | boxes | MB |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const Row* r : failed) {
    std::printf("| %s | [%s, %s] | %s%s%s | %s | %s | %s | %.2f | %s | %.0f |\n",
                r->problem->name.c_str(), r->problem->psi_min.c_str(), r->problem->psi_max.c_str(),
                r->ending.c_str(), r->message.empty() ? "" : ": ", r->message.c_str(),
                edge_cell(*r).c_str(), upper_cell(*r).c_str(),
                cell(*r, "%.2e", r->gap()).c_str(), r->seconds(),
                cell(*r, "%.0f", static_cast<double>(r->report.boxes)).c_str(), r->peak_mb);
  }
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// JSON has no NaN or infinity: null.
std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// The centre of a run with no certified cube: [null, null, null].
std::string center_json(const Report& p) {
  if (!p.has_center) return "[null, null, null]";
  return "[" + json_number(p.center[0]) + ", " + json_number(p.center[1]) + ", " + json_number(p.center[2]) + "]";
}

void write_json(const std::string& path, const std::vector<Row>& rows, const Settings& s) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << "{\n  \"accuracy\": " << json_number(s.accuracy)
      << ",\n  \"time_limit\": " << json_number(s.time_limit) << ",\n  \"threads\": " << s.threads
      << ",\n  \"rows\": [\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      const Report& p = r.report;
      f << "    {\"name\": " << json_string(r.problem->name)
        << ", \"family\": " << json_string(r.problem->family)
        << ", \"psi\": [" << json_string(r.problem->psi_min) << ", "
        << json_string(r.problem->psi_max) << "], \"ending\": " << json_string(r.ending)
        << ", \"converged\": " << (r.complete ? "true" : "false");
      if (p.has_result) {
        f << ", \"edge\": " << json_number(p.edge) << ", \"edge_upper\": " << json_number(p.edge_upper)
          << ", \"center\": " << center_json(p) << ", \"seconds\": " << json_number(p.seconds)
          << ", \"boxes\": " << p.boxes << ", \"witnesses\": " << p.witnesses
          << ", \"local_solves\": " << p.local_solves;
      }
      f << ", \"wall_seconds\": " << json_number(r.wall) << ", \"peak_mb\": " << json_number(r.peak_mb);
      if (!r.message.empty()) f << ", \"message\": " << json_string(r.message);
      f << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
    }
    f << "  ]\n}\n";
    if (!f) {
      std::fprintf(stderr, "robustness_bench: cannot write %s\n", tmp.c_str());
      std::exit(1);
    }
  }
  // Renamed into place, like the dexcube command's --json: no half file.
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::perror(("robustness_bench: rename to " + path).c_str());
    std::exit(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Settings s = parse(argc, argv);
  std::vector<const RobustnessProblem*> selected;
  for (const RobustnessProblem& p : dexcube::bench::robustness_problems()) {
    if (p.name.find(s.filter) != std::string::npos) selected.push_back(&p);
  }
  if (s.quick) {
    std::vector<const RobustnessProblem*> every4th;
    for (std::size_t i = 0; i < selected.size(); i += 4) every4th.push_back(selected[i]);
    selected = every4th;
  }
  if (s.list) {
    for (const RobustnessProblem* p : selected) {
      std::printf("%s\t%s\t[%s, %s]\n", p->name.c_str(), p->family.c_str(), p->psi_min.c_str(),
                  p->psi_max.c_str());
    }
    return 0;
  }
  if (selected.empty()) usage(("no problem name contains " + s.filter).c_str());

  std::vector<Row> rows;
  for (std::size_t i = 0; i < selected.size(); ++i) {
    rows.push_back(run_one(*selected[i], s));
    print_progress(i, selected.size(), rows.back());
  }
  print_summary(rows, s);
  if (!s.json.empty()) write_json(s.json, rows, s);
  return 0;
}
