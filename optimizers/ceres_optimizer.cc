#include "optimizers/ceres_optimizer.h"

#include "optimizers/loop_evaluator.h"
#include "optimizers/param_reader.h"

namespace walkopt {

CeresOptions CeresOptions::FromJson(Method method, const nlohmann::json& params) {
  const bool lsq = method == Method::kLeastSquares;
  ParamReader r(lsq ? "ceres:lsq" : "ceres:lbfgs", params);
  CeresOptions o;
  o.method = method;
  o.step = r.PositiveDouble("step", o.step, 0.5);
  o.random_start = r.Choice("initial_x", "center", {"center", "random"}) == "random";
  o.max_iterations = static_cast<int>(r.Int("max_iterations", o.max_iterations, 1, 100000000));
  o.function_tolerance = r.Double("function_tolerance", o.function_tolerance, 0.0, 1.0);
  o.gradient_tolerance = r.Double("gradient_tolerance", o.gradient_tolerance, 0.0, 1e300);
  o.parameter_tolerance = r.Double("parameter_tolerance", o.parameter_tolerance, 0.0, 1.0);
  if (lsq) o.objective_lower_bound = r.OptionalDouble("objective_lower_bound");
  o.observer_interval = r.Int("observer_interval", 0, 0, int64_t{1} << 50);
  r.Finish();
  return o;
}

OptimizeResult CeresOptimizer::Minimize(BatchObjective& objective, const Budget& budget,
                                        Observer* observer) {
  RequireInitialized();
  const int64_t n = bounds_.Dimension();
  LoopEvaluator evaluator(objective, budget, observer,
                          options_.observer_interval > 0 ? options_.observer_interval : 2 * n + 1);
  std::string message;
  const StopReason verdict = options_.method == CeresOptions::Method::kLbfgs
                                 ? SolveLbfgs(evaluator, message)
                                 : SolveLeastSquares(objective, evaluator, message);
  OptimizeResult result = evaluator.Finish(Name(), seed_, verdict, message);
  Record(result);
  return result;
}

}  // namespace walkopt
