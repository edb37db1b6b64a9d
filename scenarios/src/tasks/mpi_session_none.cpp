// A dexcube built without MPI: always one process (mpi_session.hpp).
#include <cstdlib>
#include <stdexcept>

#include "mpi_session.hpp"

namespace dexcube::scenarios::mpi {

Session::Session(int*, char***) {}
Session::~Session() = default;
bool built_with_mpi() { return false; }
int rank() { return 0; }
int size() { return 1; }
int local_size() { return 1; }

void abort(int code) { std::_Exit(code); }

// Never called: with one process no point is sent anywhere.
void send_index(int, long) { throw std::logic_error("MPI: not built with MPI"); }
long receive_index() { throw std::logic_error("MPI: not built with MPI"); }
void send_result(long, const std::vector<double>&) { throw std::logic_error("MPI: not built with MPI"); }
std::optional<Message> poll_result() { return std::nullopt; }

}  // namespace dexcube::scenarios::mpi
