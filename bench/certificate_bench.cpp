// The cost of a certificate (docs/certificate.md, "Cost"): the median wall
// time of `dexcube solve` without and with --certificate, of dexcube-check
// on that certificate, and the certificate's size, each command a child
// process (start-up included).
//
//   certificate_bench [SCENARIO] [RUNS] [THREADS] [SOLVE ARGUMENT...]
//   (defaults: scenarios/orthoglide.toml, 5 runs, 1 solver thread; further
//   arguments go to every solve, e.g. --set limits.passive=60)
//
// The certificate goes to a directory of its own (mkdtemp under $TMPDIR or
// /tmp), removed at the end, so that two benches never share a file and
// none is left behind.
#include <stdlib.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "median.hpp"

namespace {

// A fresh directory, removed with what it holds when this goes out of scope.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base != nullptr && *base != '\0' ? base : "/tmp") +
                          "/dexcube-certificate-bench.XXXXXX";
    if (::mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    if (!path_.empty()) std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }  // empty when mkdtemp failed

 private:
  std::string path_;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string scenario = argc > 1 ? argv[1] : DEXCUBE_SCENARIO_DIR "/orthoglide.toml";
  const int runs = argc > 2 ? std::atoi(argv[2]) : 5;
  const std::string threads = argc > 3 ? argv[3] : "1";
  const TempDir dir;
  if (dir.path().empty()) {
    std::perror("certificate_bench: mkdtemp");
    return 1;
  }
  const std::string cert = dir.path() + "/certificate.json";
  std::string solve = std::string(DEXCUBE_EXE) + " solve " + scenario + " --threads " + threads;
  for (int k = 4; k < argc; ++k) solve += std::string(" '") + argv[k] + "'";  // quoted for the shell: an argument must hold no '
  const std::string check = std::string(DEXCUBE_CHECK_EXE) + " " + cert;
  bool failed = false;
  auto run = [&failed](const std::string& command) {
    if (failed) return;
    if (std::system((command + " > /dev/null 2>&1").c_str()) != 0) {
      std::fprintf(stderr, "certificate_bench: failed: %s\n", command.c_str());
      failed = true;  // main returns 1 and the directory is removed
    }
  };
  const double t_solve = dexcube::bench::median_seconds(runs, [&] { run(solve); });
  const double t_write = dexcube::bench::median_seconds(runs, [&] { run(solve + " --certificate " + cert); });
  const double t_check = dexcube::bench::median_seconds(runs, [&] { run(check); });
  struct stat st {};
  if (failed || ::stat(cert.c_str(), &st) != 0) return 1;
  std::printf("%s, %d runs, solver threads %s (medians, wall time)\n", solve.c_str(), runs, threads.c_str());
  std::printf("  solve                    %8.3f s\n", t_solve);
  std::printf("  solve --certificate      %8.3f s  (%.2fx the solve)\n", t_write, t_write / t_solve);
  std::printf("  dexcube-check            %8.3f s  (%.2fx the solve)\n", t_check, t_check / t_solve);
  std::printf("  certificate size         %8.3f MB (%lld bytes)\n", static_cast<double>(st.st_size) / 1e6,
              static_cast<long long>(st.st_size));
  std::printf("  (written in %s, removed)\n", dir.path().c_str());
  return 0;
}
