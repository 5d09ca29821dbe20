#ifndef WALKOPT_STUDY_RUN_PARALLEL_EVALUATOR_H_
#define WALKOPT_STUDY_RUN_PARALLEL_EVALUATOR_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "optimizers/types.h"
#include "problems/problem.h"

namespace walkopt {

// Evaluates batches of genomes on a pool of worker threads (and, under mpirun, the other
// ranks' threads), each owning its own Clone() of the problem (and so its own Simbody system).
// Evaluation i of a study always gets the seed DeriveSeed(base_seed, first_index + i), so
// results depend on neither the thread nor the rank count.
class ParallelEvaluator {
 public:
  ParallelEvaluator(const Problem& prototype, int threads);  // threads <= 0: all cores
  ~ParallelEvaluator();
  std::vector<EvaluationRecord> Evaluate(const std::vector<Vector>& xs, uint64_t base_seed,
                                         int64_t first_index);
  // Evaluation slots: this process's threads and, once distributed, the other ranks'.
  int threads() const;
  int ranks() const;
  // Under mpirun, rank 0 also hands evaluations to the other ranks, which rebuild the problem
  // from `spec` (task_server.h) with `threads_per_rank` threads each. Without a launch of
  // several ranks it does nothing. Call set_eval_delay_ms first for the delay to reach them.
  void Distribute(const nlohmann::json& spec, int threads_per_rank);
  const Problem& prototype() const;

  // Called from the calling thread while a batch runs, at most every `interval_s`, with the
  // evaluations of the batch completed so far (for the progress heartbeat).
  using ProgressFn = std::function<void(int64_t done, int64_t total)>;
  void set_progress(ProgressFn fn, double interval_s);
  // Debug aid for the kill/resume tests: each evaluation also sleeps this long.
  void set_eval_delay_ms(int ms);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_PARALLEL_EVALUATOR_H_
