#include "optimizers/nlopt_optimizer.h"

#include <gtest/gtest.h>

#include "optimizers/registry.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

using testing::Box;

TEST(NloptOptimizerTest, AskTellAreNotTheWayIn) {
  auto opt = MakeOptimizer("nlopt:LN_BOBYQA");
  opt->Initialize(Box(2, 0, 1), 1);
  EXPECT_THROW(opt->Ask(1), std::logic_error);
  EXPECT_THROW(opt->Tell({}, {}), std::logic_error);
  testing::RecordingObjective sphere(testing::ShiftedSphere);
  EXPECT_THROW(MakeOptimizer("nlopt:LN_BOBYQA")->Minimize(sphere, Budget{}, nullptr),
               std::logic_error);  // not initialised
}

TEST(NloptOptimizerTest, ObserverSeesAGenerationEveryDimensionPlusOneEvaluations) {
  auto opt = MakeOptimizer("nlopt:GN_DIRECT_L");
  opt->Initialize(Box(4, -5, 5), 1);
  testing::RecordingObjective sphere(testing::ShiftedSphere);
  testing::StoppingObserver observer(1000000);
  Budget budget;
  budget.max_evaluations = 103;
  const OptimizeResult r = opt->Minimize(sphere, budget, &observer);
  EXPECT_EQ(r.evaluations, 103);
  EXPECT_EQ(observer.calls, 21);  // 20 full generations of 5, then the tail of 3
  EXPECT_EQ(observer.last.generation_objectives.size(), 3u);
  EXPECT_EQ(r.generations, 21);
}

TEST(NloptOptimizerTest, MlslUsesTheConfiguredLocalAlgorithm) {
  for (const char* local : {"LN_BOBYQA", "LN_SBPLX"}) {
    auto opt = MakeOptimizer("nlopt:GN_MLSL_LDS", {{"local_algorithm", local}});
    opt->Initialize(Box(3, -5, 5), 2);
    testing::RecordingObjective sphere(testing::ShiftedSphere);
    Budget budget;
    budget.max_evaluations = 3000;
    EXPECT_LT(opt->Minimize(sphere, budget, nullptr).best_objective, 1e-8) << local;
  }
}

TEST(NloptOptimizerTest, StochasticAlgorithmsDependOnTheSeed) {
  auto best = [](uint64_t seed) {
    auto opt = MakeOptimizer("nlopt:GN_CRS2_LM");
    opt->Initialize(Box(3, -5, 5), seed);
    testing::RecordingObjective sphere(testing::ShiftedSphere);
    Budget budget;
    budget.max_evaluations = 200;
    return opt->Minimize(sphere, budget, nullptr).best_x;
  };
  EXPECT_EQ(best(1), best(1));
  EXPECT_NE(best(1), best(2));
}

TEST(NloptOptimizerTest, RandomStartComesFromTheSeed) {
  auto first = [](uint64_t seed) {
    auto opt = MakeOptimizer("nlopt:LN_NELDERMEAD", {{"initial_x", "random"}});
    opt->Initialize(Box(3, -5, 5), seed);
    testing::RecordingObjective sphere(testing::ShiftedSphere);
    Budget budget;
    budget.max_evaluations = 1;
    opt->Minimize(sphere, budget, nullptr);
    return sphere.points.at(0);
  };
  EXPECT_EQ(first(3), first(3));
  EXPECT_NE(first(3), first(4));
  EXPECT_NE(first(3), Vector(3, 0.0));
}

TEST(NloptOptimizerTest, SaveStateKeepsBestAndCounters) {
  auto opt = MakeOptimizer("nlopt:LN_SBPLX");
  opt->Initialize(Box(3, -5, 5), 5);
  testing::RecordingObjective sphere(testing::ShiftedSphere);
  Budget budget;
  budget.max_evaluations = 50;
  const OptimizeResult r = opt->Minimize(sphere, budget, nullptr);
  auto fresh = MakeOptimizer("nlopt:LN_SBPLX");
  fresh->LoadState(nlohmann::json::parse(opt->SaveState().dump()));
  EXPECT_EQ(fresh->BestX(), r.best_x);
  EXPECT_EQ(fresh->BestObjective(), r.best_objective);
  EXPECT_EQ(fresh->SaveState()["evaluations"], 50);
  EXPECT_THROW(MakeOptimizer("nlopt:LN_BOBYQA")->LoadState(opt->SaveState()),
               std::invalid_argument);
}

TEST(NloptOptimizerTest, WallTimeStopsTheRun) {
  auto opt = MakeOptimizer("nlopt:GN_DIRECT");
  opt->Initialize(Box(3, -5, 5), 5);
  testing::RecordingObjective sphere(testing::ShiftedSphere);
  Budget budget;
  budget.max_wall_seconds = 0.05;
  const OptimizeResult r = opt->Minimize(sphere, budget, nullptr);
  EXPECT_EQ(r.stop_reason, StopReason::kMaxWallTime) << r.message;
  EXPECT_GT(r.evaluations, 0);
  EXPECT_LT(r.wall_seconds, 1.0);
}

}  // namespace
}  // namespace walkopt
