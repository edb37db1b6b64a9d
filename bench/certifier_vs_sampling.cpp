// Certifier versus sampling (issue 4, docs/certifier_vs_sampling.md).
//
//   build/bench/certifier_vs_sampling [--runs N] [--quick] [--threads T] [--out DIR]
//
// The largest dextrous cube by sampling (a grid or Sobol points checked in
// double precision, sampling.hpp) against the certified largest_cube(), on
// the Orthoglide and the UraneSX at several psi bounds and on the paper's
// UraneSX sweep (Table 1). For every sampling result the certifier judges
// the reported cube: certify_inside() on it, and the certified largest
// cube about the same centre, which says by how much it is too big.
// Writes DIR/certifier_vs_sampling.md and DIR/figures/certifier_vs_sampling.svg
// (DIR defaults to the source tree's docs/) and prints the markdown.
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
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "dexcube/largest_cube.hpp"
#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/sampling.hpp"
#include "dexcube/verify.hpp"
#include "median.hpp"

#ifndef DEXCUBE_DOCS_DIR
#define DEXCUBE_DOCS_DIR "docs"
#endif

using namespace dexcube;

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
  double centre_lower = 0.0;           // proven: the cube of this edge about r.center is in W
  double centre_upper = 0.0;           // proven: a cube of this edge about r.center is not
};

// What the certifier proves about the cube sampling reports, with its
// centre kept: the largest edge proven Inside and the smallest proven to
// hold a non-dextrous point (certify_inside() says Outside for a piece), by
// two bisections of the half-edge below the reported one; an undecided
// probe counts against the bound being sought, so both stay proven.
std::pair<double, double> proven_edge_at(const Case& c, const Point& centre, double half_edge,
                                         Verdict at_reported) {
  const int dim = c.mech->dimension();
  const CertifyOptions budget{.max_boxes = 50'000};
  auto verdict = [&](double h) {
    return certify_inside(*c.mech, cube_box(centre, h, dim), c.criteria, budget).verdict;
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

// ---- SVG: edge error against time, log-log ------------------------------------

struct Series {
  std::string name;
  std::string colour;
  std::string marker;  // "circle", "square", "triangle"
  double label_dy = -6;  // labels above (-) or below (+) the points
  std::vector<std::pair<double, double>> pts;   // (seconds, error)
  std::vector<std::string> labels;              // beside each point
};

void marker(std::ostringstream& s, const std::string& kind, double x, double y,
            const std::string& colour) {
  if (kind == "circle") {
    s << fmt("<circle cx='%.1f' cy='%.1f' r='4' fill='%s'/>\n", x, y, colour.c_str());
  } else if (kind == "square") {
    s << fmt("<rect x='%.1f' y='%.1f' width='8' height='8' fill='%s'/>\n", x - 4, y - 4,
             colour.c_str());
  } else {
    s << fmt("<polygon points='%.1f,%.1f %.1f,%.1f %.1f,%.1f' fill='%s'/>\n", x, y - 5, x - 5,
             y + 4, x + 5, y + 4, colour.c_str());
  }
}

// 1000 -> "1e3", 10648 -> "1.1e4".
std::string short_count(std::size_t n) {
  std::string t = fmt("%.2g", static_cast<double>(n));
  for (const char* junk : {"+0", "+"}) {
    if (const auto p = t.find(junk); p != std::string::npos) t.erase(p, std::strlen(junk));
  }
  return t;
}

std::string decade_label(int e) {
  if (e == 0) return "1";
  if (e == 1) return "10";
  if (e == -1) return "0.1";
  return fmt("1e%d", e);
}

void panel(std::ostringstream& s, double x0, double y0, double w, double h,
           const std::string& title, const std::vector<Series>& series) {
  double tmin = 1e300, tmax = -1e300, emin = 1e300, emax = -1e300;
  for (const Series& se : series) {
    for (auto [t, e] : se.pts) {
      tmin = std::min(tmin, t);
      tmax = std::max(tmax, t);
      emin = std::min(emin, e);
      emax = std::max(emax, e);
    }
  }
  const int tx0 = static_cast<int>(std::floor(std::log10(tmin)));
  const int tx1 = static_cast<int>(std::ceil(std::log10(tmax)));
  const int ey0 = static_cast<int>(std::floor(std::log10(emin)));
  const int ey1 = std::max(static_cast<int>(std::ceil(std::log10(emax))), ey0 + 1);
  auto X = [&](double t) { return x0 + w * (std::log10(t) - tx0) / (tx1 - tx0); };
  auto Y = [&](double e) { return y0 + h - h * (std::log10(e) - ey0) / (ey1 - ey0); };

  s << fmt("<text x='%.1f' y='%.1f' text-anchor='middle' font-size='14' font-weight='bold'>%s</text>\n",
           x0 + w / 2, y0 - 12, title.c_str());
  s << fmt("<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='none' stroke='#333'/>\n", x0,
           y0, w, h);
  for (int e = tx0; e <= tx1; ++e) {
    const double x = X(std::pow(10.0, e));
    s << fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#ddd'/>\n", x, y0, x, y0 + h);
    s << fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#333'/>\n", x, y0 + h, x,
             y0 + h + 5);
    s << fmt("<text x='%.1f' y='%.1f' text-anchor='middle' font-size='11'>%s</text>\n", x,
             y0 + h + 18, decade_label(e).c_str());
  }
  for (int e = ey0; e <= ey1; ++e) {
    const double y = Y(std::pow(10.0, e));
    s << fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#ddd'/>\n", x0, y, x0 + w, y);
    s << fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#333'/>\n", x0 - 5, y, x0, y);
    s << fmt("<text x='%.1f' y='%.1f' text-anchor='end' font-size='11'>%s</text>\n", x0 - 8, y + 4,
             decade_label(e).c_str());
  }
  s << fmt("<text x='%.1f' y='%.1f' text-anchor='middle' font-size='12'>wall time (s)</text>\n",
           x0 + w / 2, y0 + h + 36);
  s << fmt("<text x='%.1f' y='%.1f' text-anchor='middle' font-size='12' "
           "transform='rotate(-90 %.1f %.1f)'>edge error</text>\n",
           x0 - 44, y0 + h / 2, x0 - 44, y0 + h / 2);
  for (const Series& se : series) {
    std::string path;
    for (auto [t, e] : se.pts) path += fmt("%.1f,%.1f ", X(t), Y(e));
    s << "<polyline fill='none' stroke='" << se.colour << "' stroke-width='1.5' points='" << path
      << "'/>\n";
    for (std::size_t i = 0; i < se.pts.size(); ++i) {
      const double x = X(se.pts[i].first), y = Y(se.pts[i].second);
      marker(s, se.marker, x, y, se.colour);
      if (i < se.labels.size()) {
        s << fmt("<text x='%.1f' y='%.1f' font-size='10' fill='%s'>%s</text>\n", x + 6,
                 y + se.label_dy, se.colour.c_str(), se.labels[i].c_str());
      }
    }
  }
}

std::string svg_figure(const std::vector<std::pair<std::string, std::vector<Series>>>& panels) {
  const double pw = 380, ph = 300, left = 70, top = 50, gap = 90;
  const double width = left + panels.size() * (pw + gap);
  const double height = top + ph + 130;
  std::ostringstream s;
  s << fmt("<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f' "
           "font-family='sans-serif'>\n",
           width, height);
  s << fmt("<rect width='%.0f' height='%.0f' fill='white'/>\n", width, height);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    panel(s, left + i * (pw + gap), top, pw, ph, panels[i].first, panels[i].second);
  }
  // One legend for both panels.
  const double ly = top + ph + 62;
  double lx = left;
  for (const Series& se : panels.front().second) {
    marker(s, se.marker, lx, ly - 4, se.colour);
    s << fmt("<text x='%.1f' y='%.1f' font-size='12'>%s</text>\n", lx + 10, ly, se.name.c_str());
    lx += 12 + 7.0 * se.name.size();
  }
  s << fmt("<text x='%.1f' y='%.1f' font-size='11' fill='#555'>Sampling: |edge - H| against a "
           "certified H to 1e-5 (its user cannot know it), labels = samples. Certified: the "
           "proven bracket width edge_upper - edge, labels = accuracy.</text>\n",
           left, ly + 24);
  s << "</svg>\n";
  return s.str();
}

// ---- tables -----------------------------------------------------------------------

std::string centre_text(const Point& c, int dim) {
  return dim == 2 ? fmt("(%.4f, %.4f)", c[0], c[1]) : fmt("(%.4f, %.4f, %.4f)", c[0], c[1], c[2]);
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
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) {
      runs = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out_dir = argv[++i];
    } else if (!std::strcmp(argv[i], "--quick")) {
      quick = true;
    } else {
      std::fprintf(stderr,
                   "usage: certifier_vs_sampling [--runs N] [--quick] [--threads T] [--out DIR]\n");
      return 2;
    }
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
        if (row.r.termination != Termination::Empty) {
          const CertifyResult v = certify_inside(
              *c.mech, cube_box(row.r.center, 0.5 * row.r.edge, c.mech->dimension()), c.criteria);
          row.verdict = v.verdict;
          row.verdict_boxes = v.boxes;
          std::tie(row.centre_lower, row.centre_upper) =
              proven_edge_at(c, row.r.center, 0.5 * row.r.edge, row.verdict);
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
     << un.sysname << " " << un.release << " " << un.machine << "\n"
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
       << fmt("%.5f | %.5f | %s | %.3f | %zu | %zu |\n", r.r.edge, r.r.edge_upper,
              centre_text(r.r.center, r.r.dimension).c_str(), r.seconds, r.r.stats.boxes,
              r.r.stats.verifications);
  }

  md << "\n## The cost of a proof: accuracy against time\n\n"
        "| mechanism | psi | accuracy | edge | edge_upper | edge_upper - edge | time (s) | centre "
        "boxes | verifications | termination |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    if (!cases[ci].plotted) continue;
    for (const CertifiedRow& r : results[ci].sweep) {
      md << "| " << cases[ci].label << " | " << cases[ci].psi_text << " | "
         << fmt("%g | %.6f | %.6f | %.2g | %.3f | %zu | %zu | %s |\n", r.accuracy, r.r.edge,
                r.r.edge_upper, r.r.edge_upper - r.r.edge, r.seconds, r.r.stats.boxes,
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
        const double over = s.r.edge - s.centre_upper;
        if (over > 0.0) ++too_big;
        if (excess > 0.0) ++above_upper;
        if (s.verdict == Verdict::Outside) ++refuted;
        if (s.verdict == Verdict::Inside) ++inside;
        worst = std::max(worst, over);
        if (first_within == 0 && excess <= 0.0 && s.r.edge >= res.cert.r.edge - 1e-3) {
          first_within = s.r.samples_evaluated;
        }
        md << fmt("%.5f | %+.5f | [%.5f, %.5f] | %.5f | %s |\n", s.r.edge, excess, s.centre_lower,
                  s.centre_upper, over, verdict_text(s.verdict));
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
              << fmt("%.4f | %.4f (%zu) | ", worst, last->r.edge - last->centre_upper,
                     last->r.samples_evaluated)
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
  std::vector<std::pair<std::string, std::vector<Series>>> panels;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    if (!cases[ci].plotted) continue;
    const CaseResult& res = results[ci];
    const LargestCubeResult& ref = res.sweep.back().r;  // the tightest accuracy
    const double truth = 0.5 * (ref.edge + ref.edge_upper);
    std::vector<Series> ss{{"sampling, grid", "#d62728", "circle", -6, {}, {}},
                           {"sampling, Sobol", "#ff7f0e", "square", 14, {}, {}},
                           {"certified (proven bound)", "#1f77b4", "triangle", -6, {}, {}}};
    for (const SamplingRow& s : res.samples) {
      if (s.r.termination == Termination::Empty) continue;
      Series& se = ss[s.pattern == SamplePattern::Grid ? 0 : 1];
      se.pts.push_back({s.seconds, std::max(std::abs(s.r.edge - truth), 1e-7)});
      se.labels.push_back(short_count(s.r.samples_evaluated));
    }
    for (const CertifiedRow& r : res.sweep) {
      ss[2].pts.push_back({r.seconds, std::max(r.r.edge_upper - r.r.edge, 1e-7)});
      ss[2].labels.push_back(fmt("%g", r.accuracy));
    }
    std::string title = cases[ci].label + ", psi in " + cases[ci].psi_text;
    if (const auto p = title.find("&lambda;"); p != std::string::npos) title.replace(p, 8, "\u03bb");
    panels.push_back({title, ss});
  }
  std::string svg = svg_figure(panels);
  md << "\n## Figure\n\n![edge error against time](figures/certifier_vs_sampling.svg)\n";

  namespace fs = std::filesystem;
  fs::create_directories(fs::path(out_dir) / "figures");
  std::ofstream(fs::path(out_dir) / "certifier_vs_sampling.md") << md.str();
  std::ofstream(fs::path(out_dir) / "figures" / "certifier_vs_sampling.svg") << svg;
  std::fputs(md.str().c_str(), stdout);
  std::fprintf(stderr, "wrote %s/certifier_vs_sampling.md and figures/certifier_vs_sampling.svg\n",
               out_dir.c_str());
  return 0;
}
