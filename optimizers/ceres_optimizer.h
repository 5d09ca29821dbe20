#ifndef WALKOPT_OPTIMIZERS_CERES_OPTIMIZER_H_
#define WALKOPT_OPTIMIZERS_CERES_OPTIMIZER_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "optimizers/loop_owning_optimizer.h"
#include "optimizers/option_check.h"

namespace walkopt {

class LoopEvaluator;

struct CeresOptions {
  enum class Method { kLeastSquares, kLbfgs };
  Method method = Method::kLeastSquares;
  // Finite-difference step as a fraction of each coordinate's range. The default suits smooth
  // objectives. On the walking simulation the score jumps when a small gene change moves a
  // contact event, so a central difference with h below that scale returns jump / h: pure
  // noise that grows as h shrinks. Use >= 1e-2 there, average several runs per point, or
  // prefer ranking methods (docs/optimizers.md, "Finite differences on a noisy ...").
  double step = 1e-6;
  bool random_start = false;  // false: start at the centre of the bounds
  int max_iterations = 1000;
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-12;
  double parameter_tolerance = 1e-12;
  // ceres:lsq only. Unset: residuals from BatchObjective::EvaluateResidualsBatch. Set to a
  // lower bound L of the objective: the single residual sqrt(max(f - L, 0)) from
  // EvaluateBatch, for objectives that can be negative.
  std::optional<double> objective_lower_bound;
  int64_t observer_interval = 0;  // evaluations per observer "generation"; 0 = 2 n + 1

  bool IsValid(std::string* why) const { return CheckOptions(*this, why); }
  static CeresOptions FromJson(Method method, const nlohmann::json& params);
  template <class O, class V>
  static void Fields(O& o, V& v) {
    v.NumberAbove("step", o.step, 0.0, 0.5);
    v.OneOf("initial_x", o.random_start, {{"center", false}, {"random", true}});
    v.Integer("max_iterations", o.max_iterations, 1, 100000000);
    v.Number("function_tolerance", o.function_tolerance, 0.0, 1.0);
    v.Number("gradient_tolerance", o.gradient_tolerance, 0.0, 1e300);
    v.Number("parameter_tolerance", o.parameter_tolerance, 0.0, 1.0);
    if (o.method == Method::kLeastSquares) {
      v.OptionalNumber("objective_lower_bound", o.objective_lower_bound);
    }
    v.Integer("observer_interval", o.observer_interval, 0, int64_t{1} << 50);
  }
};

// Ceres Solver behind the optimizer interface, two ways (registered names "ceres:lsq" and
// "ceres:lbfgs"). No exception may travel through Ceres, so objective failures, the budget
// and the observer set a flag in the LoopEvaluator; the cost functions then return false
// without evaluating and an IterationCallback ends the solve. The budget is honoured
// exactly: once spent, nothing more is evaluated and the best point seen is returned.
//
// ceres:lsq — ceres::Problem with one residual block of dynamic size (NumResiduals()),
//   central differences by DynamicNumericDiffCostFunction, bounds as parameter bounds.
//   Ceres evaluates one point per functor call, so these evaluations are sequential.
//   It works on u = 1 + (x - lower) / (upper - lower) in [1, 2]: Ceres' step is
//   relative_step * |u|, which this makes step..2 step of each range (at u = 0 it would
//   collapse to sqrt(eps)). A stencil point past a bound is clamped onto it.
// ceres:lbfgs — ceres::GradientProblemSolver with L-BFGS over the unbounded z with
//   x = lower + (upper - lower) (1 + sin z) / 2, which maps every z into the box (smooth,
//   periodic; its slope vanishes at the bounds, so optima on a bound are approached slowly).
//   The gradient is central differences in x with h = step * range, truncated to stay in
//   bounds; the 2n stencil points and x itself go to the objective as one batch, so the study
//   evaluates them in parallel.
class CeresOptimizer : public LoopOwningOptimizer {
 public:
  explicit CeresOptimizer(CeresOptions options) : options_(Validated(options, "ceres")) {}

  std::string Name() const override {
    return options_.method == CeresOptions::Method::kLbfgs ? "ceres:lbfgs" : "ceres:lsq";
  }
  OptimizeResult Minimize(BatchObjective& objective, const Budget& budget,
                          Observer* observer) override;

 private:
  // Each runs the solver and returns Ceres' verdict as the reason to report if the
  // evaluator did not stop the run itself (with `message`).
  StopReason SolveLeastSquares(BatchObjective& objective, LoopEvaluator& evaluator,
                               std::string& message);
  StopReason SolveLbfgs(LoopEvaluator& evaluator, std::string& message);

  CeresOptions options_;
};

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_CERES_OPTIMIZER_H_
