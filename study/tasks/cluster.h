#ifndef WALKOPT_STUDY_TASKS_CLUSTER_H_
#define WALKOPT_STUDY_TASKS_CLUSTER_H_

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace walkopt {

// The processes of one `mpirun` (or `srun`) launch. Rank 0 runs the command, the optimizer
// and every file; the other ranks only evaluate what rank 0 hands them. A process started
// without a launcher is a cluster of one, and so is every process of a build without MPI.
namespace cluster {

// Starts MPI when a launcher started this process. Returns a message for a launch this
// process cannot serve (several ranks, and a build without MPI); empty on the ranks that
// should exit without printing it again.
std::optional<std::string> Start(int* argc, char*** argv);
int Rank();
int Size();
// Ranks other than 0: evaluate until rank 0 stops them. Returns the process exit code.
int Serve();
// Rank 0, at exit: stops the other ranks and ends MPI.
void Stop();
// Rank 0 after a failure the other ranks cannot recover from (a rank that hangs): ends
// every process of the launch with `exit_code`.
[[noreturn]] void Abort(int exit_code);

}  // namespace cluster

// Rank 0's view of the other ranks' worker threads ("slots"): tasks go to a free slot, and
// answers come back in any order. Only one thread of rank 0 talks to it at a time.
class RemoteWorkers {
 public:
  virtual ~RemoteWorkers() = default;
  // Null unless this is rank 0 of a launch with several ranks. Every other rank rebuilds the
  // spec's problem (task_server.h) with `threads` worker threads (0: the cores it may use).
  static std::unique_ptr<RemoteWorkers> Connect(const nlohmann::json& spec, int threads,
                                                int eval_delay_ms = 0);

  virtual int ranks() const = 0;  // remote ranks
  virtual int slots() const = 0;  // their worker threads in all
  virtual bool HasFreeSlot() const = 0;
  virtual int busy() const = 0;
  virtual void Submit(int64_t task, const nlohmann::json& request) = 0;
  // One answer, waiting at most `wait_s` for it. Throws std::runtime_error for a rank that
  // has not answered for the launch's timeout (WALKOPT_RANK_TIMEOUT_S, default 600 s).
  struct Answer {
    int64_t task;
    nlohmann::json body;
  };
  virtual std::optional<Answer> Poll(double wait_s) = 0;
};

}  // namespace walkopt

#endif  // WALKOPT_STUDY_TASKS_CLUSTER_H_
