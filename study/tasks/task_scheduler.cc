#include "study/tasks/task_scheduler.h"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace walkopt {
namespace {

using Clock = std::chrono::steady_clock;

// What the threads of one RunTasks share.
class BatchState {
 public:
  explicit BatchState(const TaskBatch& batch) : batch_(batch) {}

  // The next task nobody has taken yet, or -1.
  int64_t Take() {
    if (Failed()) return -1;
    const int64_t task = next_.fetch_add(1);
    return task < batch_.total ? task : -1;
  }
  void Done() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++done_;
    }
    cv_.notify_one();
  }
  void Fail(std::exception_ptr e) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = e;
    }
    cv_.notify_one();
  }
  bool Failed() {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_ != nullptr;
  }
  bool Finished() {
    std::lock_guard<std::mutex> lock(mutex_);
    return done_ >= batch_.total || error_ != nullptr;
  }
  int64_t done() {
    std::lock_guard<std::mutex> lock(mutex_);
    return done_;
  }
  // Waits for a local task to end, at most `wait`.
  void Wait(std::chrono::duration<double> wait) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, wait, [&] { return done_ >= batch_.total || error_ != nullptr; });
  }
  void Rethrow() {
    if (error_) std::rethrow_exception(error_);
  }

  void Work(int worker) {
    for (int64_t task = Take(); task >= 0; task = Take()) {
      try {
        batch_.run_local(task, worker);
      } catch (...) {
        Fail(std::current_exception());
      }
      Done();
    }
  }

  // The calling thread: keeps the remote slots fed, takes their answers, and keeps the
  // heartbeat coming while every worker runs.
  void Watch() {
    const double interval = batch_.interval_s > 0 ? batch_.interval_s : 1e9;
    Clock::time_point last_beat = Clock::now();
    while (!Finished()) {
      try {
        if (batch_.remote) Feed();
        if (batch_.remote && batch_.remote->busy() > 0) {
          // Short waits: answers are picked up promptly, and an idle poll costs little.
          if (auto answer = batch_.remote->Poll(0.002)) {
            batch_.accept(answer->task, answer->body);
            Done();
          }
        } else {
          Wait(std::chrono::duration<double>(batch_.remote ? 0.002 : interval));
        }
      } catch (...) {
        Fail(std::current_exception());
      }
      if (batch_.progress && Clock::now() - last_beat >= std::chrono::duration<double>(interval)) {
        last_beat = Clock::now();
        if (!Finished()) batch_.progress(done(), batch_.total);
      }
    }
  }

 private:
  void Feed() {
    while (batch_.remote->HasFreeSlot()) {
      // next_ only grows: once past first_remote_task, every later Take() is too.
      if (next_.load() < batch_.first_remote_task) return;
      const int64_t task = Take();
      if (task < 0) return;
      batch_.remote->Submit(task, batch_.request(task));
    }
  }

  const TaskBatch& batch_;
  std::atomic<int64_t> next_{0};
  std::mutex mutex_;
  std::condition_variable cv_;
  int64_t done_ = 0;
  std::exception_ptr error_;
};

}  // namespace

void RunTasks(const TaskBatch& batch) {
  if (batch.total <= 0) return;
  TaskBatch effective = batch;
  if (effective.remote && effective.remote->slots() == 0) effective.remote = nullptr;
  BatchState state(effective);
  const int workers = static_cast<int>(std::min<int64_t>(batch.total, batch.local_workers));
  if (!effective.remote && workers <= 1 && (batch.total == 1 || !batch.progress)) {
    // Nothing to overlap and no heartbeat to keep: a thread would cost more than a one-point
    // "batch" of a test function.
    state.Work(0);
    state.Rethrow();
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(std::max(0, workers)));
  for (int w = 0; w < workers; ++w) pool.emplace_back([&state, w] { state.Work(w); });
  state.Watch();
  for (auto& t : pool) t.join();
  state.Rethrow();
}

int UsableCores() {
  cpu_set_t cpus;
  if (sched_getaffinity(0, sizeof cpus, &cpus) == 0) return std::max(1, CPU_COUNT(&cpus));
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace walkopt
