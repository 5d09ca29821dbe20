#include "optimizers/optimizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

namespace walkopt {

bool Bounds::Contains(const Vector& x) const {
  if (static_cast<int>(x.size()) != Dimension()) return false;
  for (size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] >= lower[i] && x[i] <= upper[i])) return false;
  }
  return true;
}

Vector Bounds::Clamp(Vector x) const {
  for (size_t i = 0; i < x.size() && i < lower.size(); ++i) {
    x[i] = std::clamp(x[i], lower[i], upper[i]);
  }
  return x;
}

BatchObjective::ResidualBatch BatchObjective::EvaluateResidualsBatch(
    const std::vector<Vector>& xs) {
  ResidualBatch out;
  out.objectives = EvaluateBatch(xs);
  out.residuals.reserve(out.objectives.size());
  for (double f : out.objectives) out.residuals.push_back({std::sqrt(std::max(f, 0.0))});
  return out;
}

std::vector<Vector> BatchObjective::EvaluateObjectivesBatch(const std::vector<Vector>& xs) {
  std::vector<Vector> out;
  for (double f : EvaluateBatch(xs)) out.push_back({f});
  return out;
}

std::string ToString(StopReason reason) {
  switch (reason) {
    case StopReason::kNone:
      return "running";
    case StopReason::kConverged:
      return "converged";
    case StopReason::kMaxEvaluations:
      return "max_evaluations";
    case StopReason::kMaxGenerations:
      return "max_generations";
    case StopReason::kMaxWallTime:
      return "max_wall_time";
    case StopReason::kTargetReached:
      return "target_reached";
    case StopReason::kStoppedByCaller:
      return "stopped_by_caller";
    case StopReason::kFailure:
      return "failure";
  }
  return "unknown";
}

std::string OptimizeResult::BriefReport() const {
  std::string out = ToString(stop_reason);
  if (!message.empty()) out += " (" + message + ")";
  return out + " after " + std::to_string(evaluations) + " evaluations";
}

std::optional<StopReason> StopReasonFromString(const std::string& name) {
  for (StopReason r :
       {StopReason::kNone, StopReason::kConverged, StopReason::kMaxEvaluations,
        StopReason::kMaxGenerations, StopReason::kMaxWallTime, StopReason::kTargetReached,
        StopReason::kStoppedByCaller, StopReason::kFailure}) {
    if (ToString(r) == name) return r;
  }
  return std::nullopt;
}

OptimizeResult AskTellOptimizer::Minimize(BatchObjective& objective, const Budget& budget,
                                          Observer* observer) {
  return RunAskTell(*this, objective, budget, observer);
}

namespace {

// The budget's verdict before the next ask: kNone to go on.
StopReason BudgetStop(const AskTellOptimizer& optimizer, const Budget& budget,
                      const OptimizeResult& result, double elapsed) {
  // Checked before asking, so a resumed run that had already finished stops at once.
  if (budget.target && result.evaluations > 0 && optimizer.BestObjective() <= *budget.target) {
    return StopReason::kTargetReached;
  }
  if (budget.max_evaluations > 0 && result.evaluations >= budget.max_evaluations) {
    return StopReason::kMaxEvaluations;
  }
  if (budget.max_generations > 0 && result.generations >= budget.max_generations) {
    return StopReason::kMaxGenerations;
  }
  if (budget.max_wall_seconds > 0 && elapsed >= budget.max_wall_seconds) {
    return StopReason::kMaxWallTime;
  }
  return StopReason::kNone;
}

// One generation asked, evaluated and told. Returns an error message, empty on success.
std::string AskEvaluateTell(AskTellOptimizer& optimizer, BatchObjective& objective,
                            const Budget& budget, const OptimizeResult& result,
                            std::vector<Vector>& xs, std::vector<double>& fs) {
  const int64_t left = budget.max_evaluations > 0 ? budget.max_evaluations - result.evaluations
                                                  : std::numeric_limits<int64_t>::max();
  try {
    xs = optimizer.Ask(left);
    if (xs.empty()) return "";
    fs = objective.EvaluateBatch(xs);
    if (fs.size() != xs.size()) return "objective returned a batch of the wrong size";
    // NaN would poison every comparison; it counts as the worst possible value.
    for (double& f : fs) {
      if (std::isnan(f)) f = std::numeric_limits<double>::infinity();
    }
    optimizer.Tell(xs, fs);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown exception";
  }
  return "";
}

}  // namespace

OptimizeResult RunAskTell(AskTellOptimizer& optimizer, BatchObjective& objective,
                          const Budget& budget, Observer* observer, int64_t evaluations_done,
                          int64_t generations_done, double elapsed_before) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto elapsed = [&] {
    return elapsed_before + std::chrono::duration<double>(Clock::now() - start).count();
  };
  OptimizeResult result;
  result.optimizer = optimizer.Name();
  result.evaluations = evaluations_done;
  result.generations = generations_done;

  auto finish = [&](StopReason reason, std::string message = "") {
    result.stop_reason = reason;
    result.message = std::move(message);
    result.best_x = optimizer.BestX();
    result.best_objective = optimizer.BestObjective();
    result.wall_seconds = elapsed();
    return result;
  };

  while (true) {
    if (StopReason reason = BudgetStop(optimizer, budget, result, elapsed());
        reason != StopReason::kNone) {
      return finish(reason);
    }
    if (StopReason own = optimizer.ShouldStop(); own != StopReason::kNone) {
      return finish(own, optimizer.StopMessage());
    }
    std::vector<Vector> xs;
    std::vector<double> fs;
    const std::string error = AskEvaluateTell(optimizer, objective, budget, result, xs, fs);
    if (!error.empty()) return finish(StopReason::kFailure, error);
    if (xs.empty()) return finish(StopReason::kConverged, "optimizer asked no candidates");
    result.evaluations += static_cast<int64_t>(xs.size());
    result.generations += 1;

    if (observer) {
      Progress p;
      p.generation = result.generations;
      p.evaluations = result.evaluations;
      p.elapsed_seconds = elapsed();
      p.best_objective = optimizer.BestObjective();
      p.best_x = optimizer.BestX();
      p.generation_objectives = fs;
      bool keep_going = true;
      try {
        keep_going = observer->OnGeneration(p);
      } catch (const std::exception& e) {
        return finish(StopReason::kFailure, std::string("observer: ") + e.what());
      }
      if (!keep_going) return finish(StopReason::kStoppedByCaller);
    }
  }
}

}  // namespace walkopt
