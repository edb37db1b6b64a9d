// The 3-D figure writers against the paving they draw (issue 23's goals,
// docs/performance.md): the shipped scenarios/orthoglide-pave.toml (the
// Orthoglide of L = 1, psi in [0.5, 2], accuracy 0.01 over [-1, 1]^3), paved
// and then written as legacy VTK, .vtu, .vtp, OBJ and PLY, each file
// written to disk as the command does.
//
//   build/bench/figure_bench [--runs N] [--threads T] [--out DIR] [--only vtu]
//
// Each file is streamed to disk in the parts its writer makes
// (write_paving_*), as the command does, without the command's fsync.
//
// Each run paves once and writes every format once, so each writer's time
// is divided by the paving time of its own run; the table gives the medians
// over N runs (default 5) of the times and of those ratios (wall time, and
// CPU time of all threads, which a loaded machine disturbs less), and the sizes
// (the same in every run) beside the legacy file's.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/pave.hpp"
#include "figures/figures.hpp"

using namespace dexcube;
namespace fig = dexcube::scenarios::figures;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// User and system time of every thread of this process.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Writer {
  const char* name;
  const char* file;
  std::function<void(const fig::Emit&, const PaveResult&)> draw;  // streams the file as the command does
  std::vector<double> seconds, ratio, cpu_ratio;
  std::size_t bytes = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int runs = 5, threads = 0;
  std::string out = "/tmp", only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
    if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
  }
  const auto ortho = make_mechanism(orthoglide_spec("1"));
  const Criteria criteria{Interval::enclose("0.5"), Interval::enclose("2")};
  PaveOptions opt;
  opt.accuracy = 0.01;
  opt.region = Box{Interval(-1, 1), Interval(-1, 1), Interval(-1, 1)};
  opt.threads = threads;

  const std::string title = "orthoglide: dextrous workspace";
  std::vector<Writer> writers{
      {"legacy VTK (ASCII)", "bench.vtk", [&](const fig::Emit& e, const PaveResult& p) { fig::write_paving_vtk(e, p, std::nullopt, title); }, {}, {}, {}},
      {".vtu (binary, LZMA; verdict and width)", "bench-plain.vtu", [&](const fig::Emit& e, const PaveResult& p) { fig::write_paving_vtu(e, p, std::nullopt, title); }, {}, {}, {}},
      {".vtu (binary, LZMA; and margin, binding: as the command writes it)", "bench.vtu", [&](const fig::Emit& e, const PaveResult& p) {
         const fig::BoxMargins m = fig::box_margins(*ortho, criteria, p);
         fig::write_paving_vtu(e, p, std::nullopt, title, 0.0, &m);
       }, {}, {}, {}},
      {".vtp surface", "bench.vtp", [&](const fig::Emit& e, const PaveResult& p) { fig::write_paving_vtp(e, p, std::nullopt, title); }, {}, {}, {}},
      {"OBJ surface", "bench.obj", [&](const fig::Emit& e, const PaveResult& p) { fig::write_paving_obj(e, p, std::nullopt, title); }, {}, {}, {}},
      {"PLY surface", "bench.ply", [&](const fig::Emit& e, const PaveResult& p) { fig::write_paving_ply(e, p, std::nullopt, title); }, {}, {}, {}},
  };
  if (!only.empty()) {
    std::erase_if(writers, [&](const Writer& w) { return std::string(w.file).find(only) == std::string::npos; });
  }
  std::vector<double> pave_seconds;
  PaveResult r;
  for (int run = 0; run < runs; ++run) {
    auto t0 = std::chrono::steady_clock::now();
    double c0 = cpu_seconds();
    r = pave(*ortho, criteria, opt);
    const double tp = seconds_since(t0), cp = cpu_seconds() - c0;
    pave_seconds.push_back(tp);
    for (Writer& w : writers) {
      t0 = std::chrono::steady_clock::now();
      c0 = cpu_seconds();
      std::ofstream f(out + "/" + w.file, std::ios::binary);
      std::size_t bytes = 0;
      w.draw([&](std::string_view part) {
        f.write(part.data(), static_cast<std::streamsize>(part.size()));
        bytes += part.size();
      }, r);
      f.close();
      const double tw = seconds_since(t0);
      w.seconds.push_back(tw);
      w.ratio.push_back(tw / tp);
      w.cpu_ratio.push_back((cpu_seconds() - c0) / cp);
      w.bytes = bytes;
    }
  }
  std::printf("## 3-D figures of scenarios/orthoglide-pave.toml (median of %d runs)\n\n", runs);
  std::printf("paving: %.3f s, %zu inner, %zu boundary, %zu outer boxes, threads %d (0: all cores)\n\n",
              median(pave_seconds), r.inner.size(), r.boundary.size(), r.outer.size(), threads);
  std::printf("| file | size (MB) | size / legacy | write (s) | write / paving, wall (same run) | write / paving, "
              "CPU (same run) |\n|---|---:|---:|---:|---:|---:|\n");
  const double legacy = writers.front().file == std::string("bench.vtk") ? static_cast<double>(writers.front().bytes) : 0;
  for (const Writer& w : writers) {
    std::printf("| %s | %.2f | %s | %.3f | %.2f | %.2f |\n", w.name, static_cast<double>(w.bytes) / 1e6,
                legacy > 0 ? ("1/" + std::to_string(legacy / static_cast<double>(w.bytes)).substr(0, 4)).c_str() : "-",
                median(w.seconds), median(w.ratio), median(w.cpu_ratio));
  }
  return 0;
}
