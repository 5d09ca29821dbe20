#include "optimizers/loop_evaluator.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

namespace walkopt {

LoopEvaluator::LoopEvaluator(BatchObjective& objective, const Budget& budget, Observer* observer,
                             int64_t interval)
    : objective_(objective),
      budget_(budget),
      observer_(observer),
      interval_(std::max<int64_t>(1, interval)),
      start_(std::chrono::steady_clock::now()) {}

double LoopEvaluator::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

int64_t LoopEvaluator::remaining() const {
  if (budget_.max_evaluations <= 0) return std::numeric_limits<int64_t>::max();
  return std::max<int64_t>(0, budget_.max_evaluations - evaluations_);
}

void LoopEvaluator::Stop(StopReason reason, std::string message) {
  if (stopped()) return;  // the first reason wins
  reason_ = reason;
  message_ = std::move(message);
}

std::vector<double> LoopEvaluator::Evaluate(const std::vector<Vector>& xs) {
  return EvaluateWith(
      xs, [this](const std::vector<Vector>& batch) { return objective_.EvaluateBatch(batch); });
}

std::vector<double> LoopEvaluator::EvaluateWith(const std::vector<Vector>& xs,
                                                const BatchFunction& fn) {
  if (!stopped() && budget_.max_wall_seconds > 0 && elapsed() >= budget_.max_wall_seconds) {
    Stop(StopReason::kMaxWallTime, "");
  }
  if (stopped() || xs.empty()) return {};
  const size_t count = static_cast<size_t>(std::min<int64_t>(remaining(), xs.size()));
  const std::vector<Vector> batch(xs.begin(), xs.begin() + count);
  std::vector<double> fs;
  try {
    fs = fn(batch);
  } catch (const std::exception& e) {
    Stop(StopReason::kFailure, e.what());
    return {};
  } catch (...) {
    Stop(StopReason::kFailure, "unknown exception");
    return {};
  }
  if (fs.size() != batch.size()) {
    Stop(StopReason::kFailure, "objective returned a batch of the wrong size");
    return {};
  }
  for (size_t k = 0; k < count; ++k) {
    if (std::isnan(fs[k])) fs[k] = std::numeric_limits<double>::infinity();
    ++evaluations_;
    best_.Offer(batch[k], fs[k]);
    generation_objectives_.push_back(fs[k]);
    if (static_cast<int64_t>(generation_objectives_.size()) >= interval_) CompleteGeneration();
  }
  CheckLimits();
  return fs;
}

void LoopEvaluator::CompleteGeneration() {
  ++generations_;
  Vector objectives;
  objectives.swap(generation_objectives_);
  if (!observer_ || reason_ == StopReason::kFailure || reason_ == StopReason::kStoppedByCaller) {
    return;
  }
  Progress p;
  p.generation = generations_;
  p.evaluations = evaluations_;
  p.elapsed_seconds = elapsed();
  p.best_objective = best_.f;
  p.best_x = best_.x;
  p.generation_objectives = std::move(objectives);
  if (front_) p.front = *front_;
  try {
    if (!observer_->OnGeneration(p)) Stop(StopReason::kStoppedByCaller, "");
  } catch (const std::exception& e) {
    Stop(StopReason::kFailure, std::string("observer: ") + e.what());
  } catch (...) {
    Stop(StopReason::kFailure, "observer: unknown exception");
  }
}

// Same order as RunAskTell: target, evaluations, generations, wall time.
void LoopEvaluator::CheckLimits() {
  if (budget_.target && best_.f <= *budget_.target) Stop(StopReason::kTargetReached, "");
  if (budget_.max_evaluations > 0 && evaluations_ >= budget_.max_evaluations) {
    Stop(StopReason::kMaxEvaluations, "");
  }
  if (budget_.max_generations > 0 && generations_ >= budget_.max_generations) {
    Stop(StopReason::kMaxGenerations, "");
  }
  if (budget_.max_wall_seconds > 0 && elapsed() >= budget_.max_wall_seconds) {
    Stop(StopReason::kMaxWallTime, "");
  }
}

OptimizeResult LoopEvaluator::Finish(const std::string& name, uint64_t seed, StopReason fallback,
                                     const std::string& message) {
  const bool quiet_tail =
      reason_ == StopReason::kFailure || reason_ == StopReason::kStoppedByCaller;
  if (!generation_objectives_.empty() && !quiet_tail) {
    const StopReason before = reason_;
    CompleteGeneration();
    // The run is over either way; a "stop" answer to the tail report changes nothing.
    if (reason_ == StopReason::kStoppedByCaller) reason_ = before;
  }
  OptimizeResult result;
  result.optimizer = name;
  result.seed = seed;
  result.best_x = best_.x;
  result.best_objective = best_.f;
  result.evaluations = evaluations_;
  result.generations = generations_;
  result.wall_seconds = elapsed();
  result.stop_reason = stopped() ? reason_ : fallback;
  result.message = stopped() ? message_ : message;
  return result;
}

}  // namespace walkopt
