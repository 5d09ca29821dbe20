#ifndef WALKOPT_STUDY_PARALLEL_EVALUATOR_H_
#define WALKOPT_STUDY_PARALLEL_EVALUATOR_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "optimizers/types.h"
#include "problems/problem.h"

namespace walkopt {

// Evaluates batches of genomes on a pool of worker threads, each owning its own Clone() of the
// problem (and so its own Simbody system). Evaluation i of a study always gets the seed
// DeriveSeed(base_seed, first_index + i), so results do not depend on the thread count.
class ParallelEvaluator {
 public:
  ParallelEvaluator(const Problem& prototype, int threads);  // threads <= 0: all cores
  ~ParallelEvaluator();
  std::vector<EvaluationRecord> Evaluate(const std::vector<Vector>& xs, uint64_t base_seed,
                                         int64_t first_index);
  int threads() const;
  const Problem& prototype() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace walkopt

#endif  // WALKOPT_STUDY_PARALLEL_EVALUATOR_H_
