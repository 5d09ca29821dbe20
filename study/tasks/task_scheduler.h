#ifndef WALKOPT_STUDY_TASKS_TASK_SCHEDULER_H_
#define WALKOPT_STUDY_TASKS_TASK_SCHEDULER_H_

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>

#include "study/tasks/cluster.h"

namespace walkopt {

// Tasks 0..total-1 handed out one at a time as workers come free (episodes last from half a
// second to minutes, so fixed slices would wait on the slowest): `local_workers` threads call
// run_local(task, worker); with `remote`, the calling thread also feeds the other ranks'
// slots with request(task) and hands each answer to accept(task, answer). Task i's result
// must depend on i only, so any layout gives the same results.
struct TaskBatch {
  int64_t total = 0;
  int local_workers = 1;
  std::function<void(int64_t task, int worker)> run_local;
  RemoteWorkers* remote = nullptr;
  int64_t first_remote_task = 0;  // tasks before it run here only
  std::function<nlohmann::json(int64_t task)> request;
  std::function<void(int64_t task, const nlohmann::json& answer)> accept;
  // Called from the calling thread at most every interval_s with the tasks done so far.
  std::function<void(int64_t done, int64_t total)> progress;
  double interval_s = 0;
};

// Returns when every task is done; rethrows the first exception of a task.
void RunTasks(const TaskBatch& batch);

// The cores this process may run on (under mpirun each rank is bound to its own): what a
// worker pool set up with 0 threads starts.
int UsableCores();

}  // namespace walkopt

#endif  // WALKOPT_STUDY_TASKS_TASK_SCHEDULER_H_
