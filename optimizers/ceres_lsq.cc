// ceres:lsq, see ceres_optimizer.h.
#include <ceres/ceres.h>
#include <ceres/dynamic_numeric_diff_cost_function.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "optimizers/ceres_optimizer.h"
#include "optimizers/ceres_stop_callback.h"
#include "optimizers/loop_evaluator.h"

namespace walkopt {
namespace {

// Functor for DynamicNumericDiffCostFunction: one evaluation per call, in u = [1, 2]^n.
class ResidualFunctor {
 public:
  ResidualFunctor(BatchObjective& objective, LoopEvaluator& evaluator, const Bounds& bounds,
                  int num_residuals, std::optional<double> lower_bound)
      : objective_(objective),
        evaluator_(evaluator),
        bounds_(bounds),
        num_residuals_(num_residuals),
        lower_bound_(lower_bound) {}

  bool operator()(double const* const* parameters, double* residuals) const {
    if (evaluator_.stopped()) return false;  // budget spent: evaluate nothing more
    const int n = bounds_.Dimension();
    Vector x(n);
    for (int i = 0; i < n; ++i) {
      const double u = std::clamp(parameters[0][i], 1.0, 2.0);  // stencil past a bound
      x[i] = bounds_.lower[i] + (u - 1.0) * (bounds_.upper[i] - bounds_.lower[i]);
    }
    x = bounds_.Clamp(std::move(x));
    Vector r;
    const std::vector<double> fs =
        evaluator_.EvaluateWith({x}, [&](const std::vector<Vector>& batch) -> std::vector<double> {
          if (lower_bound_) {
            const double f = objective_.EvaluateBatch(batch).at(0);
            r = {std::sqrt(std::max(f - *lower_bound_, 0.0))};
            return {f};
          }
          const BatchObjective::ResidualBatch b = objective_.EvaluateResidualsBatch(batch);
          const std::vector<Vector>& rs = b.residuals;
          if (rs.size() != 1 || static_cast<int>(rs[0].size()) != num_residuals_ ||
              b.objectives.size() != 1) {
            throw std::runtime_error(
                "EvaluateResidualsBatch returned " + std::to_string(rs.empty() ? 0 : rs[0].size()) +
                " residuals, NumResiduals() says " + std::to_string(num_residuals_));
          }
          r = rs[0];
          // Ceres minimises sum r^2; the run reports and records the objective itself.
          return {b.objectives[0]};
        });
    if (fs.empty()) return false;
    for (int k = 0; k < num_residuals_; ++k) {
      if (!std::isfinite(r[k])) return false;  // Ceres treats it as a failed point
      residuals[k] = r[k];
    }
    return true;
  }

 private:
  BatchObjective& objective_;
  LoopEvaluator& evaluator_;
  const Bounds& bounds_;
  int num_residuals_;
  std::optional<double> lower_bound_;
};

}  // namespace

StopReason CeresOptimizer::SolveLeastSquares(BatchObjective& objective, LoopEvaluator& evaluator,
                                             std::string& message) {
  const int n = bounds_.Dimension();
  const int m = options_.objective_lower_bound ? 1 : objective.NumResiduals();
  if (m < 1) throw std::invalid_argument("ceres:lsq: NumResiduals() must be >= 1");
  const Vector x0 = StartPoint(options_.random_start);
  std::vector<double> u(n);
  for (int i = 0; i < n; ++i) {
    const double range = bounds_.upper[i] - bounds_.lower[i];
    u[i] = range > 0 ? 1.0 + (x0[i] - bounds_.lower[i]) / range : 1.5;
  }

  ceres::NumericDiffOptions diff;
  diff.relative_step_size = options_.step;
  auto* cost = new ceres::DynamicNumericDiffCostFunction<ResidualFunctor, ceres::CENTRAL>(
      new ResidualFunctor(objective, evaluator, bounds_, m, options_.objective_lower_bound),
      ceres::TAKE_OWNERSHIP, diff);
  cost->AddParameterBlock(n);
  cost->SetNumResiduals(m);
  ceres::Problem problem;  // owns `cost`
  problem.AddResidualBlock(cost, nullptr, u.data());
  for (int i = 0; i < n; ++i) {
    problem.SetParameterLowerBound(u.data(), i, 1.0);
    problem.SetParameterUpperBound(u.data(), i, 2.0);
  }

  CeresStopCallback stop(evaluator);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  SetSolverOptions(options_, stop, options);
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return CeresVerdict(summary.termination_type, summary.message, evaluator, message);
}

}  // namespace walkopt
