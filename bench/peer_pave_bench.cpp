// dexcube's paving against the IBEX 2.9.1 peer (../shared/peers/ibex/,
// docs/performance.md): the Orthoglide over [-1, 1]^3 at accuracy 0.01,
// the peer and dexcube interleaved run by run so that both see the same
// machine, and the ratio of the medians taken in the same run.
//
//   build/bench/peer_pave_bench PEER [--runs N]
//
// PEER is the peer's `ortho_pave` executable. Its time is the `seconds` it
// prints (its paving, without start-up) for one process, and the wall time
// of two processes (`--part 0/2`, `--part 1/2`, IBEX has no threads) run
// at once; dexcube's is that of pave() in this process on 2 threads, for
// the default options, without refresh_final, and without peel_both.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "dexcube/models/linear_pkm.hpp"
#include "dexcube/pave.hpp"
#include "median.hpp"

using namespace dexcube;

namespace {

double median(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// The peer's JSON line; `seconds` and `boundary_volume` read from it.
struct PeerRun {
  double seconds = -1.0, boundary = -1.0, inner = -1.0;
};

double number_after(const std::string& line, const char* key) {
  const auto at = line.find(key);
  return at == std::string::npos ? -1.0 : std::atof(line.c_str() + at + std::strlen(key));
}

PeerRun run_peer(const std::string& peer, const std::string& part) {
  const std::string command = "'" + peer + "' pave centred 0.01" + (part.empty() ? "" : " --part " + part);
  FILE* p = ::popen(command.c_str(), "r");
  PeerRun r;
  if (p == nullptr) return r;
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  if (::pclose(p) != 0) return r;
  r.seconds = number_after(out, "\"seconds\":");
  r.boundary = number_after(out, "\"boundary_volume\":");
  r.inner = number_after(out, "\"inner_volume\":");
  return r;
}

// Both halves at once: the wall time of the pair.
double run_peer_pair(const std::string& peer) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string base = "'" + peer + "' pave centred 0.01 --part ";
  FILE* a = ::popen((base + "0/2").c_str(), "r");
  FILE* b = ::popen((base + "1/2").c_str(), "r");
  char buf[4096];
  bool ok = a != nullptr && b != nullptr;
  for (FILE* f : {a, b}) {
    if (f == nullptr) continue;
    while (std::fgets(buf, sizeof buf, f) != nullptr) {
    }
    ok = ::pclose(f) == 0 && ok;
  }
  if (!ok) return -1.0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: peer_pave_bench PEER [--runs N]\n");
    return 2;
  }
  const std::string peer = argv[1];
  int runs = 5;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::atoi(argv[++i]);
  }
  const Criteria paper{Interval::enclose("0.5"), Interval::enclose("2")};
  const auto ortho = make_mechanism(orthoglide_spec("1"));
  struct Config {
    const char* name;
    bool peel_both, refresh_final;
  };
  const std::vector<Config> configs{{"default (peel 2, peel_both, refresh_final)", true, true},
                                    {"peel_both, no refresh_final", true, false},
                                    {"one half peeled (before issue 21)", false, true}};
  std::vector<std::vector<double>> times(configs.size());
  std::vector<PaveResult> results(configs.size());
  std::vector<double> peer_one, peer_two;
  PeerRun peer_last;
  for (int r = 0; r < runs; ++r) {
    peer_last = run_peer(peer, "");
    if (peer_last.seconds < 0) {
      std::fprintf(stderr, "peer_pave_bench: %s did not run\n", peer.c_str());
      return 1;
    }
    peer_one.push_back(peer_last.seconds);
    peer_two.push_back(run_peer_pair(peer));
    // The configurations in turn, starting one later each run, so that
    // none always comes first after the peer.
    for (std::size_t j = 0; j < configs.size(); ++j) {
      const std::size_t c = (j + static_cast<std::size_t>(r)) % configs.size();
      PaveOptions opt;
      opt.accuracy = 0.01;
      opt.region = {Interval(-1, 1), Interval(-1, 1), Interval(-1, 1)};
      opt.threads = 2;
      opt.peel_both = configs[c].peel_both;
      opt.refresh_final = configs[c].refresh_final;
      const auto t0 = std::chrono::steady_clock::now();
      results[c] = pave(*ortho, paper, opt);
      times[c].push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  const double one = median(peer_one), two = median(peer_two);
  std::printf("## dexcube against the IBEX 2.9.1 peer: Orthoglide, [-1,1]^3, accuracy 0.01 (medians of %d runs, "
              "interleaved)\n\n",
              runs);
  std::printf("| paver | time (s) | boundary | inner | verifications | peer 1 process / dexcube | "
              "peer 2 processes / dexcube |\n|---|---:|---:|---:|---:|---:|---:|\n");
  std::printf("| IBEX peer, natural ∩ centred, 1 process | %.3f | %.4f | %.4f | | | |\n", one, peer_last.boundary,
              peer_last.inner);
  std::printf("| IBEX peer, 2 processes (--part k/2), wall | %.3f | | | | | |\n", two);
  for (std::size_t c = 0; c < configs.size(); ++c) {
    const double t = median(times[c]);
    std::printf("| dexcube, 2 threads, %s | %.3f | %.4f | %.4f | %zu | %.1fx | %.1fx |\n", configs[c].name, t,
                results[c].boundary_volume.sup(), results[c].inner_volume.inf(), results[c].verifications, one / t,
                two / t);
  }
  return 0;
}
