// Certifier versus sampling (issue 4, docs/certifier_vs_sampling.md).
//
//   build/bench/certifier_vs_sampling [--runs N] [--quick] [--threads T] [--out DIR] [--replot CSV]
//
// The largest dextrous cube by sampling (a grid or Sobol points checked in
// double precision, sampling.hpp) against the certified largest_cube(), on
// the Orthoglide and the UraneSX at several psi bounds and on the paper's
// UraneSX sweep (Table 1). For every sampling result the certifier judges
// the reported cube: certify_inside() on it, and the certified largest
// cube about the same centre, which says by how much it is too big.
// Writes DIR/certifier_vs_sampling.md, DIR/figures/certifier_vs_sampling.svg
// with the PNG the page shows beside it, and the plotted points as
// DIR/figures/certifier_vs_sampling.csv (DIR defaults to the source tree's
// docs/) and prints the markdown. --replot CSV only redraws the SVG and PNG
// from such a CSV.
// Times are medians of N runs (default 5; --quick: 1 run, fewer samples).
#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "dexcube/largest_cube.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/sampling.hpp"
#include "dexcube/scenarios/output.hpp"
#include "dexcube/verify.hpp"
#include "figures/log_plot.hpp"
#include "figures/png.hpp"
#include "median.hpp"

#ifndef DEXCUBE_DOCS_DIR
#define DEXCUBE_DOCS_DIR "docs"
#endif

using namespace dexcube;
namespace figures = dexcube::scenarios::figures;

namespace {

using bench::median_seconds;

std::string fmt(const char* f, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

std::string read_first_line(const char* path, const char* prefix) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (prefix == nullptr || line.rfind(prefix, 0) == 0) return line;
  }
  return "";
}

std::string load_average() {
  const std::string l = read_first_line("/proc/loadavg", nullptr);
  std::istringstream in(l);
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

std::string compiler() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("GCC ") + __VERSION__;
#else
  return "an unknown compiler";
#endif
}

struct Case {
  std::string label;      // table row label
  std::string psi_text;   // "[0.5, 2]"
  std::unique_ptr<Mechanism> mech;
  Criteria criteria;
  bool plotted = false;   // gets an accuracy sweep and a panel in the figure
};

Criteria psi_between(const std::string& lo, const std::string& hi) {
  return {Interval::enclose(lo), Interval::enclose(hi)};
}

struct CertifiedRow {
  double accuracy = 0.0;
  double seconds = 0.0;
  LargestCubeResult r;
};

struct SamplingRow {
  SamplePattern pattern = SamplePattern::Grid;
  std::size_t requested = 0;
  double seconds = 0.0;
  SamplingResult r;
  Verdict verdict = Verdict::Unknown;  // certify_inside() on the reported cube
  std::size_t verdict_boxes = 0;
  double center_lower = 0.0;           // proven: the cube of this edge about r.center is in W
  double center_upper = 0.0;           // proven: a cube of this edge about r.center is not
};

// What the certifier proves about the cube sampling reports, with its
// centre kept: the largest edge proven Inside and the smallest proven to
// hold a non-dextrous point (certify_inside() says Outside for a piece), by
// two bisections of the half-edge below the reported one; an undecided
// probe counts against the bound being sought, so both stay proven.
std::pair<double, double> proven_edge_at(const Case& c, const Point& center, double half_edge,
                                         Verdict at_reported) {
  const int dim = c.mech->dimension();
  const CertifyOptions budget{.max_boxes = 50'000};
  auto verdict = [&](double h) {
    return certify_inside(*c.mech, cube_box(center, h, dim), c.criteria, budget).verdict;
  };
  if (at_reported == Verdict::Inside) return {2.0 * half_edge, 2.0 * half_edge};
  double lo = 0.0, hi = half_edge;  // lo proven inside (or 0); hi not proven inside
  for (int i = 0; i < 15; ++i) {
    const double m = 0.5 * (lo + hi);
    (verdict(m) == Verdict::Inside ? lo : hi) = m;
  }
  if (at_reported != Verdict::Outside) return {2.0 * lo, std::numeric_limits<double>::infinity()};
  double a = lo, b = half_edge;  // b proven to hold a non-dextrous point; a not
  for (int i = 0; i < 15; ++i) {
    const double m = 0.5 * (a + b);
    (verdict(m) == Verdict::Outside ? b : a) = m;
  }
  return {2.0 * lo, 2.0 * b};
}

// ---- the figure: drawn from plotted records, which are also written as CSV ----
//
// One record per plotted point; --replot reads them back, so the figure can
// be redrawn without running the benchmark again.
struct PlotRecord {
  std::string panel;   // the case, e.g. "Orthoglide, psi in [0.5, 2]"
  std::string series;  // "sampling, grid", "sampling, Sobol" or "certified"
  double seconds = 0.0;
  double y = 0.0;      // sampling: |edge - H|; certified: edge_upper - edge
  std::string label;   // samples, or the accuracy asked for
};

// 10648 -> "10,648".
std::string grouped(std::size_t n) {
  std::string t = std::to_string(n);
  for (int i = static_cast<int>(t.size()) - 3; i > 0; i -= 3) t.insert(static_cast<std::size_t>(i), ",");
  return t;
}

std::string csv_text(const std::vector<PlotRecord>& records, const std::vector<std::string>& notes) {
  std::string out;
  for (const std::string& n : notes) out += "# " + n + "\n";
  out += "panel,series,seconds,y,label\n";
  for (const PlotRecord& r : records) {
    out += "\"" + r.panel + "\",\"" + r.series + "\"," + fmt("%.9g", r.seconds) + "," + fmt("%.9g", r.y) + ",\"" +
           r.label + "\"\n";
  }
  return out;
}

// The CSV csv_text() writes: comment lines are notes; fields in quotes may hold commas.
bool read_csv(const std::string& path, std::vector<PlotRecord>& records, std::vector<std::string>& notes) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.rfind("# ", 0) == 0) {
      notes.push_back(line.substr(2));
      continue;
    }
    if (!header) {
      header = true;
      continue;
    }
    std::vector<std::string> f;
    std::string cur;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        f.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    f.push_back(cur);
    if (f.size() != 5) return false;
    records.push_back({f[0], f[1], std::stod(f[2]), std::stod(f[3]), f[4]});
  }
  return header;
}

std::string figure_svg(const std::vector<PlotRecord>& records, const std::vector<std::string>& notes) {
  using figures::LogPanel;
  using figures::LogSeries;
  figures::LogFigure fig;
  fig.title = "Certifier versus sampling: the largest dextrous cube";
  std::vector<std::string> order;
  for (const PlotRecord& r : records) {
    if (std::find(order.begin(), order.end(), r.panel) == order.end()) order.push_back(r.panel);
  }
  for (const std::string& name : order) {
    std::string title = name;
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
             {"&lambda;", "\u03bb"}, {"psi in", "\u03c8 \u2208"}}) {
      if (const auto p = title.find(from); p != std::string::npos) title.replace(p, from.size(), to);
    }
    LogPanel sampling{title + ": sampling", "wall time [s]", "sampling error |edge \u2212 H|",
                      {{"sampling, grid", "#d55e00", LogSeries::Marker::Circle, "", {}},
                       {"sampling, Sobol", "#009e73", LogSeries::Marker::Square, "5 3", {}}}};
    LogPanel certified{title + ": certified", "wall time [s]", "bracket width edge_upper \u2212 edge",
                       {{"certified: proven bracket", "#0072b2", LogSeries::Marker::Triangle, "", {}}}};
    for (const PlotRecord& r : records) {
      if (r.panel != name) continue;
      LogSeries& s = r.series == "certified" ? certified.series[0]
                     : r.series == "sampling, grid" ? sampling.series[0]
                                                     : sampling.series[1];
      s.points.push_back({r.seconds, r.y, r.label});
    }
    fig.rows.push_back({sampling, certified});
  }
  fig.notes = {
      "Left: |edge \u2212 H| of the cube sampling reports, H the certified edge to 10\u207b\u2075 (its user cannot know it); labels: samples.",
      "Right: the width of the certified bracket [edge, edge_upper], both ends proven; labels: the accuracy asked for.",
      "The panels of a row share their time axis; each has its own y axis."};
  fig.notes.insert(fig.notes.end(), notes.begin(), notes.end());
  return figures::log_figure_svg(fig);
}

// ---- tables -----------------------------------------------------------------------

// Through the CLI's fixed(): a centre of -1e-9 is "0.0000", not "-0.0000".
// "(nan, nan)" without a certified cube, as docs/certifier_vs_sampling.md
// shows it.
std::string center_text(const std::optional<Point>& c, int dim) {
  std::string out = "(";
  for (int k = 0; k < dim; ++k) out += (k ? ", " : "") + (c ? scenarios::fixed((*c)[static_cast<std::size_t>(k)], 4) : "nan");
  return out + ")";
}

// A signed difference through fixed(): "+0.00123", "-0.00045", and
// "0.00000" for a value that rounds to zero (never "-0.00000").
std::string signed_text(double x, int decimals) {
  const std::string t = scenarios::fixed(x, decimals);
  return t[0] == '-' || t.find_first_not_of("0.") == std::string::npos ? t : "+" + t;
}

const char* verdict_text(Verdict v) {
  switch (v) {
    case Verdict::Inside: return "inside";
    case Verdict::Outside: return "**refuted**";
    case Verdict::Unknown: return "unknown";
  }
  return "?";
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5;
  int threads = 1;
  bool quick = false;
  std::string out_dir = DEXCUBE_DOCS_DIR;
  std::string replot;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) {
      runs = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out_dir = argv[++i];
    } else if (!std::strcmp(argv[i], "--quick")) {
      quick = true;
    } else if (!std::strcmp(argv[i], "--replot") && i + 1 < argc) {
      replot = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: certifier_vs_sampling [--runs N] [--quick] [--threads T] [--out DIR] [--replot CSV]\n");
      return 2;
    }
  }
  if (!replot.empty()) {
    // Only the figure, from the points a run wrote; nothing is measured.
    std::vector<PlotRecord> records;
    std::vector<std::string> notes;
    if (!read_csv(replot, records, notes)) {
      std::fprintf(stderr, "certifier_vs_sampling: %s: not a CSV this bench wrote (panel,series,seconds,y,label)\n",
                   replot.c_str());
      return 2;
    }
    const std::filesystem::path svg = std::filesystem::path(out_dir) / "figures" / "certifier_vs_sampling.svg";
    std::filesystem::create_directories(svg.parent_path());
    const std::string text = figure_svg(records, notes);
    std::ofstream(svg) << text;
    std::ofstream(std::filesystem::path(svg).replace_extension(".png"), std::ios::binary) << figures::svg_to_png(text);
    std::fprintf(stderr, "wrote %s and its .png from %s\n", svg.c_str(), replot.c_str());
    return 0;
  }
  if (quick) runs = 1;
  std::string command = "certifier_vs_sampling";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  const std::string load_before = load_average();
  const auto wall0 = std::chrono::steady_clock::now();

  // ---- the cases ----
  std::vector<Case> cases;
  const std::vector<std::pair<std::string, std::string>> bounds{
      {"0.5", "2"}, {"0.6", "1.6"}, {"0.4", "2.5"}};
  for (const auto& [lo, hi] : bounds) {
    cases.push_back({"Orthoglide", "[" + lo + ", " + hi + "]", make_mechanism(orthoglide_spec("1")),
                     psi_between(lo, hi), lo == "0.5"});
  }
  // UraneSX, R' = 7/13 + lambda with lambda = k/20: (140 + 13 k) / 260 exactly.
  for (int k = 0; k <= 4; ++k) {
    const std::string big_r = std::to_string(140 + 13 * k) + "/260";
    cases.push_back({fmt("UraneSX &lambda; = %.2f", 0.05 * k), "[0.5, 2]",
                     make_mechanism(uranesx_spec("1", big_r, "3/26")), psi_between("0.5", "2"),
                     k == 0});
  }
  // [0.6, 1.6] is empty for the UraneSX: both methods should say so.
  for (const auto& [lo, hi] : std::vector<std::pair<std::string, std::string>>{
           {"0.45", "2.2"}, {"0.4", "2.5"}, {"0.6", "1.6"}}) {
    cases.push_back({"UraneSX &lambda; = 0.00", "[" + lo + ", " + hi + "]",
                     make_mechanism(uranesx_spec("1", "7/13", "3/26")), psi_between(lo, hi), false});
  }

  const std::vector<std::size_t> counts3 =
      quick ? std::vector<std::size_t>{1000, 10'000, 100'000}
            : std::vector<std::size_t>{1000, 10'000, 100'000, 1'000'000};
  const std::vector<std::size_t> counts2 =
      quick ? std::vector<std::size_t>{100, 1000, 10'000, 100'000}
            : std::vector<std::size_t>{100, 1000, 10'000, 100'000, 1'000'000};
  const std::vector<double> accuracies{1e-2, 1e-3, 1e-4, 1e-5};

  std::ostringstream md;
  md << "# Certifier versus sampling\n\n"
        "Generated by `bench/certifier_vs_sampling.cpp`; do not edit by hand. The method and the\n"
        "discussion are in [performance.md](performance.md#certifier-versus-sampling).\n\n";

  struct CaseResult {
    CertifiedRow cert;
    std::vector<CertifiedRow> sweep;
    std::vector<SamplingRow> samples;
  };
  std::vector<CaseResult> results(cases.size());

  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const Case& c = cases[ci];
    CaseResult& res = results[ci];
    std::fprintf(stderr, "%s psi %s ...\n", c.label.c_str(), c.psi_text.c_str());
    const std::vector<double> accs = c.plotted ? accuracies : std::vector<double>{1e-3};
    for (double a : accs) {
      CertifiedRow row{a, 0.0, {}};
      row.seconds = median_seconds(runs, [&] {
        row.r = largest_cube(*c.mech, c.criteria, {.accuracy = a, .threads = threads});
      });
      res.sweep.push_back(row);
      if (a == 1e-3) res.cert = row;
    }
    const auto& counts = c.mech->dimension() == 3 ? counts3 : counts2;
    for (SamplePattern pattern : {SamplePattern::Grid, SamplePattern::Sobol}) {
      for (std::size_t n : counts) {
        SamplingRow row;
        row.pattern = pattern;
        row.requested = n;
        row.seconds = median_seconds(runs, [&] {
          row.r = largest_cube_sampling(*c.mech, c.criteria,
                                        {.samples = n, .pattern = pattern, .threads = threads});
        });
        if (row.r.center) {
          const CertifyResult v = certify_inside(
              *c.mech, cube_box(*row.r.center, 0.5 * row.r.edge, c.mech->dimension()), c.criteria);
          row.verdict = v.verdict;
          row.verdict_boxes = v.boxes;
          std::tie(row.center_lower, row.center_upper) =
              proven_edge_at(c, *row.r.center, 0.5 * row.r.edge, row.verdict);
        }
        res.samples.push_back(row);
      }
    }
  }
  const std::string load_after = load_average();
  const double total_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  // ---- machine and command ----
  utsname un{};
  uname(&un);
  std::string cpu = read_first_line("/proc/cpuinfo", "model name");
  if (const auto p = cpu.find(':'); p != std::string::npos) cpu = cpu.substr(p + 2);
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  md << "## How this was made\n\n"
     << "```\ncmake -S . -B build -DCMAKE_BUILD_TYPE=Release\n"
        "cmake --build build -j1 --target certifier_vs_sampling\n"
     << "build/bench/" << command << "\n```\n\n"
     << "- machine: " << cpu << ", " << std::thread::hardware_concurrency() << " hardware threads, "
     << un.sysname << " " << un.release << " " << un.machine << ", " << compiler() << "\n"
     << "- " << date << "; " << threads << " thread(s) for both methods; times are medians of "
     << runs << " run(s); whole run " << fmt("%.0f", total_seconds) << " s\n"
     << "- load average (1, 5, 15 min) before: " << load_before << ", after: " << load_after
     << " (other engineers' builds share the machine; compare times within one run)\n\n";

  // ---- certified ----
  md << "## The certified largest cube (accuracy 1e-3)\n\n"
        "`edge` is proven (the cube at `center` is certified inside W), `edge_upper` is proven "
        "(no larger cube centred in the workspace bounds lies in W).\n\n"
        "| mechanism | psi | edge | edge_upper | center | time (s) | centre boxes | verifications |\n"
        "|---|---|---:|---:|---|---:|---:|---:|\n";
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const Case& c = cases[ci];
    const CertifiedRow& r = results[ci].cert;
    md << "| " << c.label << " | " << c.psi_text << " | "
       << fmt("%s | %s | %s | %.3f | %zu | %zu |\n", scenarios::fixed_down(r.r.edge, 5).c_str(),
              scenarios::fixed_up(r.r.edge_upper, 5).c_str(), center_text(r.r.center, r.r.dimension).c_str(),
              r.seconds, r.r.stats.boxes,
              r.r.stats.verifications);
  }

  md << "\n## The cost of a proof: accuracy against time\n\n"
        "| mechanism | psi | accuracy | edge | edge_upper | edge_upper - edge | time (s) | centre "
        "boxes | verifications | termination |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    if (!cases[ci].plotted) continue;
    for (const CertifiedRow& r : results[ci].sweep) {
      md << "| " << cases[ci].label << " | " << cases[ci].psi_text << " | "
         << fmt("%g | %s | %s | %.2g | %.3f | %zu | %zu | %s |\n", r.accuracy,
                scenarios::fixed_down(r.r.edge, 6).c_str(), scenarios::fixed_up(r.r.edge_upper, 6).c_str(),
                r.r.edge_upper - r.r.edge, r.seconds, r.r.stats.boxes,
                r.r.stats.verifications, to_string(r.r.termination));
    }
  }

  // ---- sampling ----
  md << "\n## Sampling, judged by the certifier\n\n"
        "`edge` is what sampling reports. `- edge_upper`: its excess over the proven upper bound "
        "(positive: no cube that large lies in W, whatever its centre). `proven at its centre`: "
        "bisecting the half-edge with certify_inside() about the centre sampling chose, "
        "`[lower, upper]` = the largest edge proven inside W and the smallest proven to hold a "
        "non-dextrous point. `too big by` = edge - upper: a proven lower bound on how much the "
        "reported cube overshoots W. `certify_inside`: the certifier on the reported cube itself "
        "(refuted: a piece of it is proven outside W; unknown: 200000 verifications did not "
        "decide). The bisections spend at most 50000 verifications a probe.\n\n"
        "| mechanism | psi | pattern | samples | time (s) | edge | - edge_upper | proven at its "
        "centre | too big by | certify_inside |\n|---|---|---|---:|---:|---:|---:|---|---:|---|\n";
  int reported = 0, too_big = 0, refuted = 0, inside = 0, above_upper = 0;
  std::ostringstream summary;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const Case& c = cases[ci];
    const CaseResult& res = results[ci];
    for (SamplePattern pattern : {SamplePattern::Grid, SamplePattern::Sobol}) {
      std::size_t first_within = 0;  // first count whose edge is within the certified bracket
      double worst = 0.0;
      const SamplingRow* last = nullptr;
      for (const SamplingRow& s : res.samples) {
        if (s.pattern != pattern) continue;
        md << "| " << c.label << " | " << c.psi_text << " | " << to_string(pattern) << " | "
           << s.r.samples_evaluated << " | " << fmt("%.4f", s.seconds) << " | ";
        if (s.r.termination == Termination::Empty) {
          md << "(no dextrous sample) | | | | |\n";
          continue;
        }
        ++reported;
        const double excess = s.r.edge - res.cert.r.edge_upper;
        const double over = s.r.edge - s.center_upper;
        if (over > 0.0) ++too_big;
        if (excess > 0.0) ++above_upper;
        if (s.verdict == Verdict::Outside) ++refuted;
        if (s.verdict == Verdict::Inside) ++inside;
        worst = std::max(worst, over);
        if (first_within == 0 && excess <= 0.0 && s.r.edge >= res.cert.r.edge - 1e-3) {
          first_within = s.r.samples_evaluated;
        }
        // The proven bracket at the centre outward; the differences through
        // fixed() (no "-0.00000").
        md << fmt("%.5f | %s | [%s, %s] | %s | %s |\n", s.r.edge, signed_text(excess, 5).c_str(),
                  scenarios::fixed_down(s.center_lower, 5).c_str(), scenarios::fixed_up(s.center_upper, 5).c_str(),
                  scenarios::fixed(over, 5).c_str(), verdict_text(s.verdict));
        last = &s;
      }
      if (last == nullptr) {
        summary << "| " << c.label << " | " << c.psi_text << " | " << to_string(pattern)
                << " | no dextrous sample (the certifier: empty) | | | |\n";
        continue;
      }
      // Sampling converges like its spacing, N^(-1/dim): the count that would
      // bring the error at the largest N down to 1e-3.
      const double truth = 0.5 * (res.cert.r.edge + res.cert.r.edge_upper);
      const double err = std::abs(last->r.edge - truth);
      const double needed = static_cast<double>(last->r.samples_evaluated) *
                            std::pow(std::max(err / 1e-3, 1.0), c.mech->dimension());
      summary << "| " << c.label << " | " << c.psi_text << " | " << to_string(pattern) << " | "
              << fmt("%s | %s (%zu) | ", scenarios::fixed(worst, 4).c_str(),
                     scenarios::fixed(last->r.edge - last->center_upper, 4).c_str(), last->r.samples_evaluated)
              << (first_within ? std::to_string(first_within) : std::string("not reached"))
              << fmt(" | %.0e |\n", needed);
    }
  }
  md << "\n## Summary\n\n"
     << fmt("Of %d sampling answers, %d report a cube proven to contain non-dextrous points "
            "(edge above the certified largest cube about their own centre), %d exceed the proven "
            "upper bound for any centre, certify_inside() refutes %d and proves %d inside.\n\n",
            reported, too_big, above_upper, refuted, inside)
     << "| mechanism | psi | pattern | largest overshoot | overshoot at the most samples | first "
        "sample count within [edge - 1e-3, edge_upper] | samples for an error of 1e-3 "
        "(extrapolated, N^(-1/dim)) |\n|---|---|---|---:|---:|---:|---:|\n"
     << summary.str();

  // ---- the figure: the plotted cases ----
  std::vector<PlotRecord> records;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    if (!cases[ci].plotted) continue;
    const CaseResult& res = results[ci];
    const LargestCubeResult& ref = res.sweep.back().r;  // the tightest accuracy
    const double truth = 0.5 * (ref.edge + ref.edge_upper);
    const std::string panel = cases[ci].label + ", psi in " + cases[ci].psi_text;
    for (const SamplingRow& s : res.samples) {
      if (s.r.termination == Termination::Empty) continue;
      records.push_back({panel, s.pattern == SamplePattern::Grid ? "sampling, grid" : "sampling, Sobol", s.seconds,
                         std::max(std::abs(s.r.edge - truth), 1e-7), grouped(s.r.samples_evaluated)});
    }
    for (const CertifiedRow& r : res.sweep) {
      records.push_back({panel, "certified", r.seconds, std::max(r.r.edge_upper - r.r.edge, 1e-7),
                         figures::decade_label(static_cast<int>(std::lround(std::log10(r.accuracy))))});
    }
  }
  const std::vector<std::string> notes{
      "Times: medians of " + std::to_string(runs) + " run(s), " + std::to_string(threads) + " thread(s); " + cpu + ", " +
          std::to_string(std::thread::hardware_concurrency()) + " hardware threads, " + compiler() + "; load average " +
          load_before + " before, " + load_after + " after;",
      std::string(date) + ", build/bench/" + command + "."};
  const std::string csv = csv_text(records, notes);
  std::string svg = figure_svg(records, notes);
  md << "\n## Figure\n\n[![edge error against time](figures/certifier_vs_sampling.png)](figures/certifier_vs_sampling.svg)\n\n"
        "Its points are in [figures/certifier_vs_sampling.csv](figures/certifier_vs_sampling.csv); "
        "`build/bench/certifier_vs_sampling --replot docs/figures/certifier_vs_sampling.csv` redraws it from them.\n";

  namespace fs = std::filesystem;
  fs::create_directories(fs::path(out_dir) / "figures");
  std::ofstream(fs::path(out_dir) / "certifier_vs_sampling.md") << md.str();
  std::ofstream(fs::path(out_dir) / "figures" / "certifier_vs_sampling.svg") << svg;
  // The PNG the page shows, rendered in-process as dexcube --png does.
  std::ofstream(fs::path(out_dir) / "figures" / "certifier_vs_sampling.png", std::ios::binary) << figures::svg_to_png(svg);
  std::ofstream(fs::path(out_dir) / "figures" / "certifier_vs_sampling.csv") << csv;
  std::fputs(md.str().c_str(), stdout);
  std::fprintf(stderr, "wrote %s/certifier_vs_sampling.md and figures/certifier_vs_sampling.{svg,png,csv}\n",
               out_dir.c_str());
  return 0;
}
