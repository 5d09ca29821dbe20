#ifndef WALKOPT_OPTIMIZERS_LOOP_EVALUATOR_H_
#define WALKOPT_OPTIMIZERS_LOOP_EVALUATOR_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "optimizers/best_point.h"
#include "optimizers/optimizer.h"

namespace walkopt {

// The run loop's bookkeeping for optimizers whose library owns the loop (NLopt, Ceres):
// counts evaluations against the Budget, keeps the best point, reports every `interval`
// evaluations to the observer as one "generation", and records why the run must stop.
// It never throws: neither NLopt's C callback nor Ceres may see a C++ exception, so the
// library adapters poll stopped() and ask their library to stop.
class LoopEvaluator {
 public:
  // Maps a batch to objectives; may throw.
  using BatchFunction = std::function<std::vector<double>(const std::vector<Vector>&)>;

  LoopEvaluator(BatchObjective& objective, const Budget& budget, Observer* observer,
                int64_t interval);

  // Evaluates the longest prefix of `xs` the budget allows (nothing once stopped) and returns
  // its objectives, NaN turned into +inf. An exception from the objective ends the run with
  // kFailure and an empty result.
  std::vector<double> Evaluate(const std::vector<Vector>& xs);
  // The same with a custom evaluation, e.g. residuals whose squared sum is the objective.
  std::vector<double> EvaluateWith(const std::vector<Vector>& xs, const BatchFunction& fn);

  bool stopped() const { return reason_ != StopReason::kNone; }
  StopReason reason() const { return reason_; }
  const std::string& message() const { return message_; }
  void Stop(StopReason reason, std::string message);
  // Multi-objective runs: the non-dominated set each observer report carries (Progress::front).
  void set_front(const std::vector<ParetoPoint>* front) { front_ = front; }
  // Evaluations the budget still allows (INT64_MAX without a limit).
  int64_t remaining() const;
  int64_t evaluations() const { return evaluations_; }
  int64_t generations() const { return generations_; }
  const BestPoint& best() const { return best_; }
  double elapsed() const;

  // The result; `fallback` (with `message`) applies if nothing stopped the run. A partial
  // last generation is reported to the observer first.
  OptimizeResult Finish(const std::string& name, uint64_t seed, StopReason fallback,
                        const std::string& message);

 private:
  void CompleteGeneration();
  void CheckLimits();

  BatchObjective& objective_;
  Budget budget_;
  Observer* observer_;
  const std::vector<ParetoPoint>* front_ = nullptr;
  int64_t interval_;
  std::chrono::steady_clock::time_point start_;
  int64_t evaluations_ = 0;
  int64_t generations_ = 0;
  Vector generation_objectives_;
  BestPoint best_;
  StopReason reason_ = StopReason::kNone;
  std::string message_;
};

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_LOOP_EVALUATOR_H_
