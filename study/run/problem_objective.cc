#include "study/run/problem_objective.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "optimizers/rng.h"

namespace walkopt {

ProblemObjective::ProblemObjective(ParallelEvaluator& evaluator, uint64_t base_seed,
                                   int64_t first_index)
    : evaluator_(evaluator),
      base_seed_(base_seed),
      next_index_(first_index),
      sense_(evaluator.prototype().sense()) {}

void ProblemObjective::set_replay_cache(std::vector<EvaluatedPoint> cache) {
  for (size_t i = 0; i < cache.size(); ++i) {
    if (cache[i].index != static_cast<int64_t>(i)) {
      throw std::invalid_argument("replay cache: entry " + std::to_string(i) + " has index " +
                                  std::to_string(cache[i].index));
    }
    cache[i].from_cache = true;
  }
  cache_ = std::move(cache);
}

std::vector<EvaluatedPoint> ProblemObjective::EvaluatePoints(const std::vector<Vector>& xs) {
  const int64_t first = next_index_;
  std::vector<EvaluatedPoint> points(xs.size());
  std::vector<Vector> fresh_xs;
  std::vector<size_t> fresh_at;
  for (size_t i = 0; i < xs.size(); ++i) {
    const int64_t index = first + static_cast<int64_t>(i);
    EvaluatedPoint& p = points[i];
    p.index = index;
    p.x = xs[i];
    if (index < static_cast<int64_t>(cache_.size())) {
      const EvaluatedPoint& cached = cache_[static_cast<size_t>(index)];
      if (cached.x != xs[i]) {
        throw std::runtime_error("resume diverged: evaluation " + std::to_string(index) +
                                 " asks a different point than the recorded run");
      }
      p = cached;
      ++cache_hits_;
      continue;
    }
    p.seed = DeriveSeed(base_seed_, static_cast<uint64_t>(index));
    fresh_xs.push_back(xs[i]);
    fresh_at.push_back(i);
  }
  if (!fresh_xs.empty()) {
    // Fresh points of one batch are contiguous after the cached ones (the cache is a prefix),
    // so the evaluator's first index is the first fresh point's.
    const int64_t fresh_first = points[fresh_at.front()].index;
    std::vector<EvaluationRecord> records = evaluator_.Evaluate(fresh_xs, base_seed_, fresh_first);
    for (size_t k = 0; k < fresh_at.size(); ++k) points[fresh_at[k]].record = std::move(records[k]);
  }
  next_index_ += static_cast<int64_t>(xs.size());
  if (on_batch_) on_batch_(points);
  return points;
}

std::vector<double> ProblemObjective::EvaluateBatch(const std::vector<Vector>& xs) {
  std::vector<double> objectives;
  for (const auto& p : EvaluatePoints(xs)) {
    objectives.push_back(MinimizedObjective(sense_, p.record.fitness));
  }
  return objectives;
}

int ProblemObjective::NumObjectives() const { return evaluator_.prototype().NumObjectives(); }

std::vector<Vector> ProblemObjective::EvaluateObjectivesBatch(const std::vector<Vector>& xs) {
  std::vector<Vector> out;
  const std::vector<Sense> senses = evaluator_.prototype().ObjectiveSenses();
  for (const auto& p : EvaluatePoints(xs)) out.push_back(MinimizedObjectives(senses, p.record));
  return out;
}

int ProblemObjective::NumResiduals() const {
  if (num_residuals_ < 0) {
    const Problem& problem = evaluator_.prototype();
    std::vector<double> mid;
    const std::vector<double> lo = problem.Lower(), hi = problem.Upper();
    for (size_t i = 0; i < lo.size(); ++i) mid.push_back(0.5 * (lo[i] + hi[i]));
    num_residuals_ = static_cast<int>(problem.Clone()->Evaluate(mid, 0).residuals.size());
  }
  return num_residuals_ > 0 ? num_residuals_ : BatchObjective::NumResiduals();
}

BatchObjective::ResidualBatch ProblemObjective::EvaluateResidualsBatch(
    const std::vector<Vector>& xs) {
  NumResiduals();  // probes once
  if (num_residuals_ == 0) {
    return BatchObjective::EvaluateResidualsBatch(xs);
  }
  const size_t n = static_cast<size_t>(num_residuals_);
  std::vector<EvaluatedPoint> points = EvaluatePoints(xs);
  ResidualBatch out;
  for (auto& p : points) {
    out.objectives.push_back(MinimizedObjective(sense_, p.record.fitness));
    if (p.from_cache && p.record.residuals.empty()) {
      p.record.residuals = evaluator_.Evaluate({p.x}, base_seed_, p.index).front().residuals;
    }
    Vector r = p.record.residuals;
    if (r.size() != n) {
      // A genome the problem could not evaluate: spread its (worst) objective over the
      // residuals so sum r^2 still equals it, capped to stay finite for Ceres.
      const double f = std::min(std::abs(MinimizedObjective(sense_, p.record.fitness)), 1e200);
      r.assign(n, std::sqrt(f / static_cast<double>(n)));
    }
    out.residuals.push_back(std::move(r));
  }
  return out;
}

}  // namespace walkopt
