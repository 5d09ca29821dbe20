#include "optimizers/ceres_optimizer.h"

#include "optimizers/loop_evaluator.h"
#include "optimizers/param_reader.h"

namespace walkopt {

CeresOptions CeresOptions::FromJson(Method method, const nlohmann::json& params) {
  ParamReader r(method == Method::kLeastSquares ? "ceres:lsq" : "ceres:lbfgs", params);
  CeresOptions o;
  o.method = method;
  Fields(o, r);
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
