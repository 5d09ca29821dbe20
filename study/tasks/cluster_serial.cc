// The cluster of a build without MPI: always one process. A launch of several ranks is
// refused with a message, rather than running the same study once per rank.
#include <algorithm>
#include <cstdlib>
#include <string>

#include "study/tasks/cluster.h"

namespace walkopt {
namespace {

// The rank count and rank an MPI launcher announced, or 1 and 0.
int LaunchedValue(const char* open_mpi, const char* pmi, int fallback) {
  for (const char* v : {open_mpi, pmi}) {
    if (const char* text = std::getenv(v)) return std::atoi(text);
  }
  return fallback;
}

}  // namespace

std::unique_ptr<RemoteWorkers> RemoteWorkers::Connect(const nlohmann::json&, int, int) {
  return nullptr;
}

namespace cluster {

std::optional<std::string> Start(int*, char***) {
  const int size = LaunchedValue("OMPI_COMM_WORLD_SIZE", "PMI_SIZE", 1);
  if (size <= 1) return std::nullopt;
  // Every rank refuses; rank 0 alone says why, so the message is printed once.
  if (LaunchedValue("OMPI_COMM_WORLD_RANK", "PMI_RANK", 0) != 0) return std::string();
  return "started as one of " + std::to_string(size) +
         " ranks, but this build has no MPI: install libopenmpi-dev (scripts/install-deps) "
         "and rebuild with -DWALKOPT_MPI=ON, or run without mpirun";
}

int Rank() { return 0; }
int Size() { return 1; }
int Serve() { return 0; }
void Stop() {}
void Abort(int exit_code) { std::_Exit(exit_code); }

}  // namespace cluster
}  // namespace walkopt
