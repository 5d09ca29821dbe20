#ifndef WALKOPT_STUDY_RUN_PROBLEM_OBJECTIVE_H_
#define WALKOPT_STUDY_RUN_PROBLEM_OBJECTIVE_H_

#include <cstdint>
#include <functional>
#include <vector>

#include "optimizers/optimizer.h"
#include "problems/problem.h"
#include "study/run/parallel_evaluator.h"

namespace walkopt {

// One evaluation of a study, in the problem's own fitness sense.
struct EvaluatedPoint {
  int64_t index = 0;  // position in the study's evaluation order, from 0
  uint64_t seed = 0;
  Vector x;
  EvaluationRecord record;
  bool from_cache = false;  // served from the replay cache, not evaluated now
};

// The optimizer framework's view of a Problem: evaluates on a ParallelEvaluator, converts each
// fitness with MinimizedObjective, numbers evaluations consecutively (evaluation i gets seed
// DeriveSeed(base_seed, i)) and reports every evaluated batch to a callback.
//
// A replay cache (evaluations 0..n-1 read back from evaluations.csv) lets a loop-owning
// optimizer (NLopt, Ceres), which cannot load a saved state, resume by re-running from the
// start: the first n requests are answered from the cache when x matches exactly. A mismatch
// means the re-run diverged, which would silently break reproducibility, so it throws.
class ProblemObjective : public BatchObjective {
 public:
  using BatchFn = std::function<void(const std::vector<EvaluatedPoint>&)>;

  ProblemObjective(ParallelEvaluator& evaluator, uint64_t base_seed, int64_t first_index = 0);

  std::vector<double> EvaluateBatch(const std::vector<Vector>& xs) override;

  // Least-squares view for ceres:lsq: the problem's own residuals (sum r^2 = objective for the
  // test functions). A problem without residuals (the walking problem) keeps the framework's
  // default single residual. The count is learnt from one probe evaluation of a spare clone,
  // which is not part of the study. A cached point without recorded residuals (a folder
  // without residuals.csv) has them recomputed under its own seed.
  int NumResiduals() const override;
  ResidualBatch EvaluateResidualsBatch(const std::vector<Vector>& xs) override;

  // Multi-objective view: the problem's objectives, minimised (a cached point's come from
  // evaluations.csv, so a replaying resume serves them all).
  int NumObjectives() const override;
  std::vector<Vector> EvaluateObjectivesBatch(const std::vector<Vector>& xs) override;

  void set_on_batch(BatchFn fn) { on_batch_ = std::move(fn); }
  // cache[i] must be evaluation i (index == i).
  void set_replay_cache(std::vector<EvaluatedPoint> cache);

  int64_t next_index() const { return next_index_; }
  int64_t cache_hits() const { return cache_hits_; }
  Sense sense() const { return sense_; }

 private:
  std::vector<EvaluatedPoint> EvaluatePoints(const std::vector<Vector>& xs);

  ParallelEvaluator& evaluator_;
  uint64_t base_seed_;
  int64_t next_index_;
  Sense sense_;
  BatchFn on_batch_;
  std::vector<EvaluatedPoint> cache_;
  int64_t cache_hits_ = 0;
  mutable int num_residuals_ = -1;  // -1: not probed yet; 0: the problem has none
};

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_PROBLEM_OBJECTIVE_H_
