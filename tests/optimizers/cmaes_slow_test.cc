// Longer CMA-ES checks: the published 10-D Rosenbrock figure for one run, and restarts
// solving a multimodal function that a single default run cannot.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "optimizers/cmaes.h"
#include "optimizers/registry.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

double Rastrigin(const Vector& x) {
  double s = 10.0 * x.size();
  for (double v : x) s += v * v - 10 * std::cos(2 * std::numbers::pi * v);
  return s;
}

TEST(CmaesSlowTest, Rosenbrock10DReaches1e8) {
  Cmaes cmaes;
  cmaes.Initialize(testing::Box(10, -5, 5), 2024);
  testing::RecordingObjective objective(testing::Rosenbrock);
  Budget budget;
  budget.max_evaluations = 20000;
  budget.target = 1e-8;
  const OptimizeResult r = cmaes.Minimize(objective, budget, nullptr);
  EXPECT_EQ(r.stop_reason, StopReason::kTargetReached) << r.message;
  EXPECT_LT(r.evaluations, 10000);
  for (double v : r.best_x) EXPECT_NEAR(v, 1.0, 1e-3);
}

TEST(CmaesSlowTest, RestartsSolveRastrigin10D) {
  for (const char* mode : {"ipop", "bipop"}) {
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      auto cmaes = MakeOptimizer("cmaes", {{"restarts", mode}, {"initial_mean", "random"}});
      cmaes->Initialize(testing::Box(10, -5, 5), seed);
      testing::RecordingObjective objective(Rastrigin);
      Budget budget;
      budget.max_evaluations = 400000;
      budget.target = 1e-8;
      const OptimizeResult r = cmaes->Minimize(objective, budget, nullptr);
      EXPECT_EQ(r.stop_reason, StopReason::kTargetReached)
          << mode << " seed " << seed << ": " << r.best_objective << " " << r.message;
    }
  }
  // Without restarts the default population gets stuck in a local minimum.
  Cmaes single;
  single.Initialize(testing::Box(10, -5, 5), 1);
  testing::RecordingObjective objective(Rastrigin);
  Budget budget;
  budget.max_evaluations = 400000;
  const OptimizeResult r = single.Minimize(objective, budget, nullptr);
  EXPECT_EQ(r.stop_reason, StopReason::kConverged);
  EXPECT_GT(r.best_objective, 0.5);
}

}  // namespace
}  // namespace walkopt
