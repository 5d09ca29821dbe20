// ParallelEvaluator and ProblemObjective on real test problems.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "base/config_reader.h"
#include "optimizers/rng.h"
#include "problems/registry.h"
#include "study/run/config.h"
#include "study/run/parallel_evaluator.h"
#include "study/run/problem_objective.h"

namespace walkopt {
namespace {

std::vector<Vector> Points(int n, int dim, uint64_t seed) {
  Rng rng(seed);
  std::vector<Vector> xs(n, Vector(dim));
  for (auto& x : xs) {
    for (double& v : x) v = rng.Uniform(-5, 5);
  }
  return xs;
}

TEST(StudyParallelEvaluatorTest, ResultsDoNotDependOnTheThreadCount) {
  // Noisy, so every result depends on the evaluation's seed.
  const auto problem = MakeTestProblem("rastrigin", 4, 0.5);
  const std::vector<Vector> xs = Points(37, 4, 11);
  ParallelEvaluator one(*problem, 1), three(*problem, 3);
  EXPECT_EQ(one.threads(), 1);
  EXPECT_EQ(three.threads(), 3);
  const auto a = one.Evaluate(xs, 99, 1000);
  const auto b = three.Evaluate(xs, 99, 1000);
  ASSERT_EQ(a.size(), xs.size());
  ASSERT_EQ(b.size(), xs.size());
  for (size_t i = 0; i < xs.size(); ++i) {
    EXPECT_EQ(a[i].fitness, b[i].fitness) << i;
    // Evaluation i gets DeriveSeed(base, first + i): the same as evaluating it alone.
    auto clone = problem->Clone();
    EXPECT_EQ(a[i].fitness, clone->Evaluate(xs[i], DeriveSeed(99, 1000 + i)).fitness) << i;
  }
  // A different first index means different seeds and so different noise.
  const auto c = three.Evaluate(xs, 99, 0);
  EXPECT_NE(c[0].fitness, a[0].fitness);
  EXPECT_TRUE(one.Evaluate({}, 1, 0).empty());
}

// `study bench` builds evaluators for runs side by side from one shared prototype: cloning it
// on several threads at once (no lock) gives clones that rebuild and score exactly as a clone
// made alone. Also run under ThreadSanitizer (scripts/sanitize --tsan).
TEST(StudyParallelEvaluatorTest, RunsSideBySideCloneOneSharedPrototype) {
  const YAML::Node settings = YAML::Load(
      "{type: walking, runs: 1, terrain: {type: flat}, episode: {time_limit: 0.2}, "
      "engines: [simbody, mujoco]}");
  const std::unique_ptr<Problem> shared = MakeProblem(ConfigReader(settings, "test", "problem"));
  Vector middle(static_cast<size_t>(shared->Dimension()));
  for (size_t i = 0; i < middle.size(); ++i) {
    middle[i] = 0.5 * (shared->Lower()[i] + shared->Upper()[i]);
  }
  const double alone = shared->Clone()->Evaluate(middle, 7).fitness;
  const std::string emitted = EmitYaml(shared->Settings());
  constexpr int kRuns = 4;
  std::vector<double> fitness(kRuns);
  std::vector<std::string> settings_seen(kRuns);
  std::vector<std::thread> runs;
  for (int r = 0; r < kRuns; ++r) {
    runs.emplace_back([&, r] {
      ParallelEvaluator evaluator(*shared, 2);
      settings_seen[r] = EmitYaml(evaluator.prototype().Settings());
      fitness[r] = evaluator.Evaluate({middle}, 0, 0)[0].fitness;
    });
  }
  for (auto& t : runs) t.join();
  const double expected = ParallelEvaluator(*shared, 1).Evaluate({middle}, 0, 0)[0].fitness;
  EXPECT_EQ(shared->Clone()->Evaluate(middle, 7).fitness, alone);
  for (int r = 0; r < kRuns; ++r) {
    EXPECT_EQ(fitness[r], expected) << r;
    EXPECT_EQ(settings_seen[r], emitted) << r;
  }
  EXPECT_EQ(EmitYaml(shared->Settings()), emitted);
}

TEST(StudyParallelEvaluatorTest, HeartbeatReportsCompletedCounts) {
  const auto problem = MakeTestProblem("sphere", 2);
  ParallelEvaluator evaluator(*problem, 2);
  evaluator.set_eval_delay_ms(20);
  std::vector<int64_t> seen;
  evaluator.set_progress(
      [&](int64_t done, int64_t total) {
        EXPECT_EQ(total, 10);
        seen.push_back(done);
      },
      0.01);
  const auto records = evaluator.Evaluate(Points(10, 2, 1), 1, 0);
  ASSERT_EQ(records.size(), 10u);
  ASSERT_FALSE(seen.empty());  // 10 evals x 20 ms on 2 threads = 100 ms, beats every 10 ms
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
  EXPECT_LE(seen.back(), 10);
}

TEST(StudyProblemObjectiveTest, NumbersEvaluationsAndReportsBatches) {
  const auto problem = MakeTestProblem("sphere", 3);
  ParallelEvaluator evaluator(*problem, 2);
  ProblemObjective objective(evaluator, 5, 10);
  std::vector<EvaluatedPoint> seen;
  objective.set_on_batch([&](const std::vector<EvaluatedPoint>& batch) {
    seen.insert(seen.end(), batch.begin(), batch.end());
  });
  const std::vector<Vector> xs = {{1, 2, 3}, {0, 0, 1}};
  const std::vector<double> f = objective.EvaluateBatch(xs);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_DOUBLE_EQ(f[0], 14.0);  // sphere is minimised: objective == fitness
  EXPECT_DOUBLE_EQ(f[1], 1.0);
  objective.EvaluateBatch({{2, 0, 0}});
  ASSERT_EQ(seen.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(seen[i].index, 10 + i);
    EXPECT_EQ(seen[i].seed, DeriveSeed(5, 10 + i));
    EXPECT_FALSE(seen[i].from_cache);
  }
  EXPECT_EQ(seen[2].x, (Vector{2, 0, 0}));
  EXPECT_EQ(objective.next_index(), 13);
}

TEST(StudyProblemObjectiveTest, ReplayCacheServesMatchingPointsAndRejectsDivergence) {
  const auto problem = MakeTestProblem("sphere", 2);
  ParallelEvaluator evaluator(*problem, 1);
  std::vector<EvaluatedPoint> cache(2);
  cache[0].index = 0;
  cache[0].x = {1, 1};
  cache[0].record.fitness = 123.0;  // not the sphere's value: proves it came from the cache
  cache[1].index = 1;
  cache[1].x = {2, 2};
  cache[1].record.fitness = 456.0;
  ProblemObjective objective(evaluator, 1, 0);
  objective.set_replay_cache(cache);
  std::vector<EvaluatedPoint> seen;
  objective.set_on_batch(
      [&](const std::vector<EvaluatedPoint>& b) { seen.insert(seen.end(), b.begin(), b.end()); });
  // A batch straddling the end of the cache: two cached, one fresh.
  const auto f = objective.EvaluateBatch({{1, 1}, {2, 2}, {3, 0}});
  EXPECT_EQ(f, (std::vector<double>{123.0, 456.0, 9.0}));
  EXPECT_EQ(objective.cache_hits(), 2);
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_TRUE(seen[0].from_cache);
  EXPECT_TRUE(seen[1].from_cache);
  EXPECT_FALSE(seen[2].from_cache);
  EXPECT_EQ(seen[2].index, 2);

  ProblemObjective diverging(evaluator, 1, 0);
  diverging.set_replay_cache(cache);
  EXPECT_THROW(diverging.EvaluateBatch({{1, 1.0000001}}), std::runtime_error);
}

TEST(StudyProblemObjectiveTest, ResidualsAreTheProblemsOwn) {
  const auto problem = MakeTestProblem("rosenbrock", 3);
  ParallelEvaluator evaluator(*problem, 1);
  ProblemObjective objective(evaluator, 1, 0);
  EXPECT_EQ(objective.NumResiduals(), 4);  // 2 (n - 1) residuals
  const Vector x = {0.5, -1, 2};
  const auto b = objective.EvaluateResidualsBatch({x});
  const auto& r = b.residuals;
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].size(), 4u);
  double sum = 0;
  for (double v : r[0]) sum += v * v;
  ASSERT_EQ(b.objectives.size(), 1u);
  EXPECT_NEAR(sum, objective.EvaluateBatch({x})[0], 1e-9);
  EXPECT_NEAR(b.objectives[0], sum, 1e-9);  // for Rosenbrock the objective is sum r^2
  EXPECT_EQ(objective.next_index(), 2);     // the residual evaluation counts as an evaluation
}

}  // namespace
}  // namespace walkopt
