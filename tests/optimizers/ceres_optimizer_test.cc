#include "optimizers/ceres_optimizer.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "optimizers/registry.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

using testing::Box;

// The sphere as 5 residuals x_i - 1.234; EvaluateBatch must not be used by ceres:lsq.
class ResidualSphere : public BatchObjective {
 public:
  std::vector<double> EvaluateBatch(const std::vector<Vector>& xs) override {
    plain_calls += static_cast<int64_t>(xs.size());
    std::vector<double> out;
    for (const Vector& x : xs) out.push_back(testing::ShiftedSphere(x));
    return out;
  }
  int NumResiduals() const override { return 5; }
  ResidualBatch EvaluateResidualsBatch(const std::vector<Vector>& xs) override {
    residual_calls += static_cast<int64_t>(xs.size());
    ResidualBatch out;
    for (const Vector& x : xs) {
      Vector r;
      for (double v : x) r.push_back(v - testing::kSphereOptimum);
      out.residuals.push_back(r);
      out.objectives.push_back(testing::ShiftedSphere(x));
    }
    return out;
  }
  int64_t plain_calls = 0;
  int64_t residual_calls = 0;
};

TEST(CeresOptimizerTest, LeastSquaresUsesTheObjectivesResiduals) {
  auto opt = MakeOptimizer("ceres:lsq");
  opt->Initialize(Box(5, -5, 5), 1);
  ResidualSphere objective;
  Budget budget;
  budget.max_evaluations = 1000;
  const OptimizeResult r = opt->Minimize(objective, budget, nullptr);
  EXPECT_EQ(objective.plain_calls, 0);
  EXPECT_EQ(objective.residual_calls, r.evaluations);
  EXPECT_LT(r.best_objective, 1e-16);
  EXPECT_LT(r.evaluations, 100);  // linear residuals: Gauss-Newton solves it in one step
  EXPECT_EQ(r.stop_reason, StopReason::kConverged) << r.message;
}

// The walking problem's case: residuals whose sum of squares is not the objective. The run
// reports the objective (here the sphere plus 7), not Ceres's cost.
class OffsetResidualSphere : public ResidualSphere {
 public:
  ResidualBatch EvaluateResidualsBatch(const std::vector<Vector>& xs) override {
    ResidualBatch out = ResidualSphere::EvaluateResidualsBatch(xs);
    for (double& f : out.objectives) f += 7.0;
    return out;
  }
};

TEST(CeresOptimizerTest, LeastSquaresReportsTheObjectiveNotTheCost) {
  auto opt = MakeOptimizer("ceres:lsq");
  opt->Initialize(Box(5, -5, 5), 1);
  OffsetResidualSphere objective;
  Budget budget;
  budget.max_evaluations = 1000;
  const OptimizeResult r = opt->Minimize(objective, budget, nullptr);
  EXPECT_NEAR(r.best_objective, 7.0, 1e-12);
  EXPECT_NEAR(opt->BestObjective(), 7.0, 1e-12);
  ASSERT_EQ(r.best_x.size(), 5u);
  EXPECT_NEAR(r.best_x[0], testing::kSphereOptimum, 1e-6);
}

TEST(CeresOptimizerTest, LowerBoundShiftsNegativeObjectives) {
  auto opt = MakeOptimizer("ceres:lsq", {{"objective_lower_bound", -3.0}});
  opt->Initialize(Box(3, -5, 5), 1);
  testing::RecordingObjective objective(
      [](const Vector& x) { return testing::ShiftedSphere(x) - 3.0; });
  Budget budget;
  budget.max_evaluations = 2000;
  const OptimizeResult r = opt->Minimize(objective, budget, nullptr);
  EXPECT_NEAR(r.best_objective, -3.0, 1e-8);
  // Without the bound sqrt(max(f, 0)) is flat where f < 0: it stops short of the optimum.
  auto plain = MakeOptimizer("ceres:lsq");
  plain->Initialize(Box(3, -5, 5), 1);
  testing::RecordingObjective objective2(
      [](const Vector& x) { return testing::ShiftedSphere(x) - 3.0; });
  EXPECT_GT(plain->Minimize(objective2, budget, nullptr).best_objective, -2.9);
}

TEST(CeresOptimizerTest, LbfgsEvaluatesPointAndStencilAsOneBatch) {
  auto opt = MakeOptimizer("ceres:lbfgs");
  opt->Initialize(Box(4, -5, 5), 1);
  testing::RecordingObjective objective(testing::Rosenbrock);
  Budget budget;
  budget.max_evaluations = 4000;
  const OptimizeResult r = opt->Minimize(objective, budget, nullptr);
  int64_t full = 0;
  for (int64_t size : objective.batch_sizes) {
    EXPECT_TRUE(size == 9 || size == 1) << size;
    full += size == 9;
  }
  EXPECT_GT(full, 10);
  EXPECT_LT(r.best_objective, 1e-4) << r.message;
}

TEST(CeresOptimizerTest, FiniteDifferenceStencilStaysInBounds) {
  // Optimum on the upper bound: x + h would leave the box; the stencil is truncated instead.
  for (const char* name : {"ceres:lbfgs", "ceres:lsq"}) {
    auto opt = MakeOptimizer(name, {{"step", 1e-2}});
    const Bounds b = Box(3, -5, 5);
    opt->Initialize(b, 1);
    testing::RecordingObjective objective(
        [](const Vector& x) {
          double s = 0;
          for (double v : x) s += (v - 6) * (v - 6);
          return s;
        },
        b);
    Budget budget;
    budget.max_evaluations = 3000;
    const OptimizeResult r = opt->Minimize(objective, budget, nullptr);
    EXPECT_EQ(objective.outside, 0) << name;
    EXPECT_LT(r.best_objective, 3.0 + 0.1) << name;  // the corner (5, 5, 5): f = 3
  }
}

TEST(CeresOptimizerTest, NonFiniteObjectiveIsNotAFailureOnceSomethingWorked) {
  auto opt = MakeOptimizer("ceres:lbfgs");
  opt->Initialize(Box(2, -5, 5), 1);
  testing::RecordingObjective objective([](const Vector& x) {
    return x[0] > 3 ? std::numeric_limits<double>::quiet_NaN() : testing::ShiftedSphere(x);
  });
  Budget budget;
  budget.max_evaluations = 2000;
  const OptimizeResult r = opt->Minimize(objective, budget, nullptr);
  EXPECT_NE(r.stop_reason, StopReason::kFailure) << r.message;
  EXPECT_LT(r.best_objective, 1e-6);
}

}  // namespace
}  // namespace walkopt
