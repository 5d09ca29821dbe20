// ceres:lbfgs, see ceres_optimizer.h.
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "optimizers/ceres_optimizer.h"
#include "optimizers/ceres_stop_callback.h"
#include "optimizers/loop_evaluator.h"

namespace walkopt {
namespace {

// f(x(z)) with x = lower + range (1 + sin z) / 2 and a central-difference gradient whose
// stencil is evaluated as one batch together with x.
class SineTransformedObjective : public ceres::FirstOrderFunction {
 public:
  SineTransformedObjective(LoopEvaluator& evaluator, const Bounds& bounds, double step)
      : evaluator_(evaluator), bounds_(bounds), step_(step) {}

  int NumParameters() const override { return bounds_.Dimension(); }

  bool Evaluate(const double* z, double* cost, double* gradient) const override {
    if (evaluator_.stopped()) return false;
    const int n = bounds_.Dimension();
    Vector x(n);
    for (int i = 0; i < n; ++i) {
      x[i] = bounds_.lower[i] + Range(i) * 0.5 * (1.0 + std::sin(z[i]));
    }
    x = bounds_.Clamp(std::move(x));
    std::vector<Vector> batch = {x};
    Vector lo(n), hi(n);
    if (gradient) {
      for (int i = 0; i < n; ++i) {
        const double h = step_ * Range(i);
        lo[i] = std::max(bounds_.lower[i], x[i] - h);
        hi[i] = std::min(bounds_.upper[i], x[i] + h);
        batch.push_back(x);
        batch.back()[i] = hi[i];
        batch.push_back(x);
        batch.back()[i] = lo[i];
      }
    }
    // A batch cut short by the budget still improves the best point, then the solve ends.
    const std::vector<double> fs = evaluator_.Evaluate(batch);
    if (fs.size() < batch.size() || !std::isfinite(fs[0])) return false;
    *cost = fs[0];
    if (gradient) {
      for (int i = 0; i < n; ++i) {
        const double width = hi[i] - lo[i];
        const double dfdx = width > 0 ? (fs[1 + 2 * i] - fs[2 + 2 * i]) / width : 0.0;
        gradient[i] = std::isfinite(dfdx) ? dfdx * 0.5 * Range(i) * std::cos(z[i]) : 0.0;
      }
    }
    return true;
  }

 private:
  double Range(int i) const { return bounds_.upper[i] - bounds_.lower[i]; }

  LoopEvaluator& evaluator_;
  const Bounds& bounds_;
  double step_;
};

}  // namespace

StopReason CeresOptimizer::SolveLbfgs(LoopEvaluator& evaluator, std::string& message) {
  const int n = bounds_.Dimension();
  const Vector x0 = StartPoint(options_.random_start);
  std::vector<double> z(n);
  for (int i = 0; i < n; ++i) {
    const double range = bounds_.upper[i] - bounds_.lower[i];
    const double s = range > 0 ? 2.0 * (x0[i] - bounds_.lower[i]) / range - 1.0 : 0.0;
    z[i] = std::asin(std::clamp(s, -1.0, 1.0));
  }
  ceres::GradientProblem problem(new SineTransformedObjective(evaluator, bounds_, options_.step));
  CeresStopCallback stop(evaluator);
  ceres::GradientProblemSolver::Options options;
  options.line_search_direction_type = ceres::LBFGS;
  SetSolverOptions(options_, stop, options);
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(options, problem, z.data(), &summary);
  return CeresVerdict(summary.termination_type, summary.message, evaluator, message);
}

}  // namespace walkopt
