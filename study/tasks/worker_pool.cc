#include "study/tasks/worker_pool.h"

#include <chrono>
#include <exception>

#include "study/tasks/task_scheduler.h"
#include "study/tasks/task_server.h"

namespace walkopt {

WorkerPool::~WorkerPool() { Shutdown(); }

nlohmann::json WorkerPool::SetUp(const nlohmann::json& setup) {
  Shutdown();
  try {
    std::unique_ptr<Problem> prototype = BuildSpecProblem(setup.at("spec"));
    const int threads = setup.at("threads").get<int>();
    const int n = threads > 0 ? threads : UsableCores();
    delay_ms_ = setup.value("delay_ms", 0);
    for (int i = 0; i < n; ++i) clones_.push_back(prototype ? prototype->Clone() : nullptr);
  } catch (const std::exception& e) {
    clones_.clear();
    return {{"error", e.what()}};
  }
  stopping_ = false;
  for (auto& clone : clones_) threads_.emplace_back([this, p = clone.get()] { Work(p); });
  return {{"threads", static_cast<int>(threads_.size())}};
}

void WorkerPool::Push(int64_t ticket, nlohmann::json request) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.emplace_back(ticket, std::move(request));
  }
  work_cv_.notify_one();
}

std::optional<WorkerPool::Done> WorkerPool::WaitForAnswer(double wait_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait_for(lock, std::chrono::duration<double>(wait_s), [&] { return !answers_.empty(); });
  if (answers_.empty()) return std::nullopt;
  Done done = std::move(answers_.front());
  answers_.pop_front();
  return done;
}

void WorkerPool::Shutdown() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  work_cv_.notify_all();
  for (auto& t : threads_) t.join();
  threads_.clear();
  clones_.clear();
  std::lock_guard<std::mutex> lock(mutex_);
  answers_.clear();
}

void WorkerPool::Work(Problem* problem) {
  while (true) {
    std::pair<int64_t, nlohmann::json> task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      work_cv_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      task = std::move(queue_.front());
      queue_.pop_front();
    }
    if (delay_ms_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms_));
    nlohmann::json answer = RunRequest(problem, task.second);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      answers_.push_back({task.first, std::move(answer)});
    }
    done_cv_.notify_one();
  }
}

}  // namespace walkopt
