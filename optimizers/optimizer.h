#ifndef WALKOPT_OPTIMIZERS_OPTIMIZER_H_
#define WALKOPT_OPTIMIZERS_OPTIMIZER_H_

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "optimizers/types.h"

namespace walkopt {

// Evaluates candidates; the caller (study runner) may do so in parallel but must return the
// objectives in the order of `xs`. May throw: the run loop turns that into kFailure.
class BatchObjective {
 public:
  virtual ~BatchObjective() = default;
  virtual std::vector<double> EvaluateBatch(const std::vector<Vector>& xs) = 0;

  // Least-squares view, used by ceres:lsq only: for each x a residual vector r(x) of
  // NumResiduals() entries with objective(x) == sum_i r_i(x)^2. The default is the single
  // residual sqrt(max(f, 0)) from EvaluateBatch, which is faithful only for objectives >= 0
  // (ceres:lsq's objective_lower_bound parameter shifts other objectives instead). The study
  // overrides both to hand the problem's own residuals to Ceres.
  // Each point's objective comes back with its residuals, so a least-squares optimizer reports
  // (and a study records) the objective itself, not sum r^2, when the two differ (the walking
  // problem's residuals are 400 - score per episode; its objective is the mean score).
  struct ResidualBatch {
    std::vector<Vector> residuals;
    std::vector<double> objectives;
  };
  virtual int NumResiduals() const { return 1; }
  virtual ResidualBatch EvaluateResidualsBatch(const std::vector<Vector>& xs);
};

// Called after each generation; returning false stops the run (kStoppedByCaller).
class Observer {
 public:
  virtual ~Observer() = default;
  virtual bool OnGeneration(const Progress& progress) = 0;
};

class AskTellOptimizer;

// Every algorithm sits behind this interface, and Minimize() runs it. Two kinds:
//  * ask/tell (GA, CMA-ES, TuRBO, random search) derive from AskTellOptimizer: Ask() hands out
//    a batch of independent candidates, Tell() takes their objectives, RunAskTell() is the one
//    loop over them, and a saved state resumes the run exactly.
//  * loop-owning libraries (NLopt, Ceres) derive from LoopOwningOptimizer and have Minimize()
//    only (optimizers/loop_owning_optimizer.h).
class Optimizer {
 public:
  virtual ~Optimizer() = default;

  // Registry name, e.g. "ga", "cmaes", "nlopt:LN_BOBYQA".
  virtual std::string Name() const = 0;

  // Resets the optimizer for a new run over `bounds` with all randomness from `seed`.
  virtual void Initialize(const Bounds& bounds, uint64_t seed) = 0;

  // The ask/tell side; null for an optimizer whose library owns the loop.
  virtual const AskTellOptimizer* AsAskTell() const { return nullptr; }
  AskTellOptimizer* AsAskTell() {
    return const_cast<AskTellOptimizer*>(static_cast<const Optimizer*>(this)->AsAskTell());
  }
  bool OwnsLoop() const { return AsAskTell() == nullptr; }

  // Warm start: the point the next Initialize() starts from instead of the default (CMA-ES's
  // initial mean, NLopt's and Ceres's x0, the first member of the GA's initial population and
  // the first candidate of random search). It is clamped into the bounds. A restart (IPOP/BIPOP)
  // still draws its own mean: the warm start is where the search begins, not a constraint.
  void SetStartPoint(std::optional<Vector> x) { start_point_ = std::move(x); }
  const std::optional<Vector>& start_point() const { return start_point_; }

  // Best point seen so far.
  virtual Vector BestX() const = 0;
  virtual double BestObjective() const = 0;

  // Full state, random generator included (ask/tell: the run resumes exactly from it).
  virtual nlohmann::json SaveState() const = 0;
  virtual void LoadState(const nlohmann::json& state) = 0;

  virtual OptimizeResult Minimize(BatchObjective& objective, const Budget& budget,
                                  Observer* observer) = 0;

 private:
  std::optional<Vector> start_point_;
};

class AskTellOptimizer : public Optimizer {
 public:
  const AskTellOptimizer* AsAskTell() const override { return this; }
  using Optimizer::AsAskTell;

  // `max_count` is the number of evaluations left in the budget (> 0); an optimizer returns
  // at most that many candidates so a budget is honoured exactly.
  virtual std::vector<Vector> Ask(int64_t max_count) = 0;
  virtual void Tell(const std::vector<Vector>& xs, const std::vector<double>& objectives) = 0;

  // kNone while running, otherwise why the optimizer itself wants to stop (e.g. kConverged).
  virtual StopReason ShouldStop() const { return StopReason::kNone; }
  virtual std::string StopMessage() const { return ""; }

  // RunAskTell(*this, ...).
  OptimizeResult Minimize(BatchObjective& objective, const Budget& budget,
                          Observer* observer) override;
};

// The single run loop over ask/tell: ask, evaluate, tell, check budget/target/observer/
// convergence. Assumes Initialize() (or LoadState()) was called. `evaluations_done` and
// `generations_done` let a resumed run continue its counters.
OptimizeResult RunAskTell(AskTellOptimizer& optimizer, BatchObjective& objective,
                          const Budget& budget, Observer* observer, int64_t evaluations_done = 0,
                          int64_t generations_done = 0, double elapsed_before = 0);

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_OPTIMIZER_H_
