// MPI for the sweeps: the few calls that hand out sweep points and bring
// their results back (sweep_points_run.cpp holds the protocol). Built from
// mpi_session.cpp when CMake found MPI (DEXCUBE_MPI), else from
// mpi_session_none.cpp, where there is only ever one process; no other file
// sees an MPI header.
#pragma once

#include <optional>
#include <vector>

namespace dexcube::scenarios::mpi {

// Starts MPI when the process was launched by mpirun or mpiexec (its
// environment says so) and dexcube was built with MPI; finalizes it on
// destruction. Without a launcher nothing is started, so a plain run
// never waits for MPI.
class Session {
 public:
  Session(int* argc, char*** argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

bool built_with_mpi();
int rank();  // 0 without MPI
int size();  // 1 without MPI
// The processes on this machine (OMPI_COMM_WORLD_LOCAL_SIZE), which share its cores.
int local_size();

// Rank 0 to a worker: the index of the next point, or -1 for "no more".
void send_index(int worker, long index);
// A worker's wait for it.
long receive_index();

// A worker to rank 0: its result for point `index` (-1 with no data: the
// first request, before any point).
void send_result(long index, const std::vector<double>& data);

// Ends every process of the run with `code` (a failure that would leave
// the others waiting for a message).
[[noreturn]] void abort(int code);

struct Message {
  int source = 0;
  long index = -1;
  std::vector<double> data;
};
// Rank 0: a worker's message if one has arrived, without waiting.
std::optional<Message> poll_result();

}  // namespace dexcube::scenarios::mpi
