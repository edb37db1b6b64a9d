// MPI for the sweeps (mpi_session.hpp), with OpenMPI from Debian.
//
// Every call goes through the profiling names (PMPI_*), which OpenMPI
// defines for each function: Ipopt brings in the sequential MUMPS, whose
// libmpiseq defines dummy MPI_Comm_rank, MPI_Init and MPI_Finalize, and
// the dynamic linker may bind those first (every rank then says it is
// rank 0). libmpiseq defines no PMPI_ name.
#include <mpi.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "mpi_session.hpp"

namespace dexcube::scenarios::mpi {
namespace {

constexpr int kIndexTag = 1;
constexpr int kResultTag = 2;

bool g_started = false;

// The variables mpirun and mpiexec set (OpenMPI, PMIx, MPICH's PMI).
bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

void check(int status, const char* what) {
  if (status != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

}  // namespace

Session::Session(int* argc, char*** argv) {
  if (!launched_by_mpirun()) return;
  // Only the main thread calls MPI; the solver's threads never do.
  int provided = 0;
  check(PMPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  g_started = true;
}

Session::~Session() {
  if (g_started) PMPI_Finalize();
}

bool built_with_mpi() { return true; }

int rank() {
  if (!g_started) return 0;
  int r = 0;
  PMPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int size() {
  if (!g_started) return 1;
  int n = 1;
  PMPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

int local_size() {
  const char* v = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  const int n = v != nullptr ? std::atoi(v) : 0;
  return n > 0 ? n : 1;
}

void abort(int code) {
  PMPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

void send_index(int worker, long index) {
  check(PMPI_Send(&index, 1, MPI_LONG, worker, kIndexTag, MPI_COMM_WORLD), "MPI_Send");
}

long receive_index() {
  long index = -1;
  check(PMPI_Recv(&index, 1, MPI_LONG, 0, kIndexTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
  return index;
}

// The index travels as the first double (indices are far below 2^53).
void send_result(long index, const std::vector<double>& data) {
  std::vector<double> message;
  message.reserve(data.size() + 1);
  message.push_back(static_cast<double>(index));
  message.insert(message.end(), data.begin(), data.end());
  check(PMPI_Send(message.data(), static_cast<int>(message.size()), MPI_DOUBLE, 0, kResultTag, MPI_COMM_WORLD),
        "MPI_Send");
}

std::optional<Message> poll_result() {
  int arrived = 0;
  MPI_Status status;
  check(PMPI_Iprobe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
  if (!arrived) return std::nullopt;
  int count = 0;
  PMPI_Get_count(&status, MPI_DOUBLE, &count);
  std::vector<double> message(static_cast<std::size_t>(count));
  check(PMPI_Recv(message.data(), count, MPI_DOUBLE, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  if (message.empty()) throw std::runtime_error("MPI: an empty message from a worker");
  Message m;
  m.source = status.MPI_SOURCE;
  m.index = static_cast<long>(message.front());
  m.data.assign(message.begin() + 1, message.end());
  return m;
}

}  // namespace dexcube::scenarios::mpi
