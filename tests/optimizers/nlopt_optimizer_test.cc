#include "optimizers/nlopt_optimizer.h"

#include <gtest/gtest.h>
#include <nlopt.h>

#include <atomic>
#include <thread>
#include <vector>

#include "optimizers/registry.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

using testing::Box;

TEST(NloptOptimizerTest, HasNoAskTellSide) {
  auto opt = MakeOptimizer("nlopt:LN_BOBYQA");
  opt->Initialize(Box(2, 0, 1), 1);
  EXPECT_EQ(opt->AsAskTell(), nullptr);
  EXPECT_TRUE(opt->OwnsLoop());
  testing::RecordingObjective sphere(testing::ShiftedSphere);
  EXPECT_THROW(MakeOptimizer("nlopt:LN_BOBYQA")->Minimize(sphere, Budget{}, nullptr),
               std::logic_error);  // not initialised
}

// NLopt's random generator (nlopt_srand) is thread-local in the library Debian ships (its
// MT19937 state sits in a TLS segment), and Minimize() seeds it on the thread that optimises, so
// stochastic algorithms on parallel threads (study bench) repeat their serial runs exactly.
TEST(NloptOptimizerTest, StochasticRunsOnThreadsRepeatTheirSerialRuns) {
  const std::vector<uint64_t> seeds = {1, 2, 3, 1};
  auto run = [](uint64_t seed) {
    auto opt = MakeOptimizer("nlopt:GN_CRS2_LM");
    opt->Initialize(Box(6, -5, 5), seed);
    testing::RecordingObjective sphere(testing::ShiftedSphere);
    Budget budget;
    budget.max_evaluations = 3000;
    opt->Minimize(sphere, budget, nullptr);
    return sphere.points;
  };
  std::vector<std::vector<Vector>> serial;
  for (uint64_t seed : seeds) serial.push_back(run(seed));
  ASSERT_NE(serial[0], serial[1]);  // the seed matters
  ASSERT_EQ(serial[0], serial[3]);
  std::vector<std::vector<Vector>> parallel(seeds.size());
  // A thread that keeps reseeding NLopt's generator meanwhile: with a process-wide generator
  // the runs would draw from its seeds.
  std::atomic<bool> done{false};
  std::thread meddler([&] {
    for (unsigned long k = 0; !done; ++k) nlopt_srand(12345 + k);
  });
  std::vector<std::thread> threads;
  for (size_t i = 0; i < seeds.size(); ++i) {
    threads.emplace_back([&, i] { parallel[i] = run(seeds[i]); });
  }
  for (auto& t : threads) t.join();
  done = true;
  meddler.join();
  for (size_t i = 0; i < seeds.size(); ++i)
    EXPECT_EQ(parallel[i], serial[i]) << "seed " << seeds[i];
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
