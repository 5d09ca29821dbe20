#ifndef WALKOPT_STUDY_TASKS_WORKER_POOL_H_
#define WALKOPT_STUDY_TASKS_WORKER_POOL_H_

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>
#include <vector>

#include "problems/problem.h"

namespace walkopt {

// The threads of a rank other than 0: each owns a clone of the problem rank 0 set up, takes
// requests from one queue and leaves answers on another, for the rank's MPI thread to send.
class WorkerPool {
 public:
  WorkerPool() = default;
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // {"spec": ..., "threads": n, "delay_ms": d}: rebuilds the problem and the threads (after
  // the running requests end; queued ones are dropped). Returns {"threads": n} or {"error"}.
  nlohmann::json SetUp(const nlohmann::json& setup);
  void Push(int64_t ticket, nlohmann::json request);
  struct Done {
    int64_t ticket;
    nlohmann::json answer;
  };
  // One answer, waiting at most `wait_s` for it.
  std::optional<Done> WaitForAnswer(double wait_s);
  void Shutdown();
  int threads() const { return static_cast<int>(threads_.size()); }

 private:
  void Work(Problem* problem);  // null for a spec without a problem

  std::vector<std::unique_ptr<Problem>> clones_;  // one per thread, or nulls
  std::vector<std::thread> threads_;
  int delay_ms_ = 0;
  std::mutex mutex_;
  std::condition_variable work_cv_;
  std::condition_variable done_cv_;
  std::deque<std::pair<int64_t, nlohmann::json>> queue_;
  std::deque<Done> answers_;
  bool stopping_ = false;
};

}  // namespace walkopt

#endif  // WALKOPT_STUDY_TASKS_WORKER_POOL_H_
