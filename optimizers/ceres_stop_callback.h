#ifndef WALKOPT_OPTIMIZERS_CERES_STOP_CALLBACK_H_
#define WALKOPT_OPTIMIZERS_CERES_STOP_CALLBACK_H_

#include <ceres/ceres.h>

#include <string>

#include "optimizers/ceres_optimizer.h"
#include "optimizers/loop_evaluator.h"

namespace walkopt {

// Ends a Ceres solve at the next iteration boundary once the evaluator has stopped (budget,
// target, observer, failure); Ceres gives cost functions no other clean way out.
class CeresStopCallback : public ceres::IterationCallback {
 public:
  explicit CeresStopCallback(const LoopEvaluator& evaluator) : evaluator_(evaluator) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return evaluator_.stopped() ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }

 private:
  const LoopEvaluator& evaluator_;
};

// What both solvers' options (ceres::Solver's, ceres::GradientProblemSolver's) take from
// CeresOptions: its limits and tolerances, no output, and the evaluator's stop.
template <class SolverOptions>
void SetSolverOptions(const CeresOptions& ours, CeresStopCallback& stop, SolverOptions& options) {
  options.max_num_iterations = ours.max_iterations;
  options.function_tolerance = ours.function_tolerance;
  options.gradient_tolerance = ours.gradient_tolerance;
  options.parameter_tolerance = ours.parameter_tolerance;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.callbacks.push_back(&stop);
}

// What to report when the evaluator did not stop the run: Ceres' own verdict. A FAILURE
// after successful evaluations is usually a line search or trust region that can make no
// more progress (typical on noisy objectives), so it counts as convergence, with Ceres'
// message; only a solve that never evaluated successfully is a failure.
inline StopReason CeresVerdict(ceres::TerminationType type, const std::string& ceres_message,
                               const LoopEvaluator& evaluator, std::string& message) {
  message = "ceres: " + ceres_message;
  switch (type) {
    case ceres::CONVERGENCE:
      return StopReason::kConverged;
    case ceres::NO_CONVERGENCE:
      return StopReason::kMaxGenerations;
    case ceres::FAILURE:
      return evaluator.evaluations() > 0 && evaluator.best().f < HUGE_VAL ? StopReason::kConverged
                                                                          : StopReason::kFailure;
    default:
      return StopReason::kFailure;  // USER_*: only our callback, which set a reason
  }
}

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_CERES_STOP_CALLBACK_H_
