// The cost of a certificate (docs/certificate.md, "Cost"): the median wall
// time of `dexcube solve` without and with --certificate, of dexcube-check
// on that certificate, and the certificate's size, each command a child
// process (start-up included).
//
//   certificate_bench [SCENARIO] [RUNS] [THREADS] [SOLVE ARGUMENT...]
//   (defaults: scenarios/orthoglide.toml, 5 runs, 1 solver thread; further
//   arguments go to every solve, e.g. --set limits.passive=60)
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "median.hpp"

int main(int argc, char** argv) {
  const std::string scenario = argc > 1 ? argv[1] : DEXCUBE_SCENARIO_DIR "/orthoglide.toml";
  const int runs = argc > 2 ? std::atoi(argv[2]) : 5;
  const std::string threads = argc > 3 ? argv[3] : "1";
  const std::string cert = "/tmp/dexcube-certificate-bench.json";
  std::string solve = std::string(DEXCUBE_EXE) + " solve " + scenario + " --threads " + threads;
  for (int k = 4; k < argc; ++k) solve += std::string(" '") + argv[k] + "'";  // no quote in the tests' arguments
  const std::string check = std::string(DEXCUBE_CHECK_EXE) + " " + cert;
  auto run = [](const std::string& command) {
    if (std::system((command + " > /dev/null 2>&1").c_str()) != 0) {
      std::fprintf(stderr, "certificate_bench: failed: %s\n", command.c_str());
      std::exit(1);
    }
  };
  const double t_solve = dexcube::bench::median_seconds(runs, [&] { run(solve); });
  const double t_write = dexcube::bench::median_seconds(runs, [&] { run(solve + " --certificate " + cert); });
  const double t_check = dexcube::bench::median_seconds(runs, [&] { run(check); });
  struct stat st {};
  if (::stat(cert.c_str(), &st) != 0) return 1;
  std::printf("%s, %d runs, solver threads %s (medians, wall time)\n", solve.c_str(), runs, threads.c_str());
  std::printf("  solve                    %8.3f s\n", t_solve);
  std::printf("  solve --certificate      %8.3f s  (%.2fx the solve)\n", t_write, t_write / t_solve);
  std::printf("  dexcube-check            %8.3f s  (%.2fx the solve)\n", t_check, t_check / t_solve);
  std::printf("  certificate size         %8.3f MB (%lld bytes)\n", static_cast<double>(st.st_size) / 1e6,
              static_cast<long long>(st.st_size));
  std::remove(cert.c_str());
  return 0;
}
