#include "optimizers/ga.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "optimizers/registry.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

using testing::Box;

// Tells each candidate its sphere value.
void TellSphere(SteadyStateGa& ga, const std::vector<Vector>& xs) {
  std::vector<double> fs;
  for (const Vector& x : xs) fs.push_back(testing::ShiftedSphere(x));
  ga.Tell(xs, fs);
}

TEST(GaTest, PaperDefaults) {
  const GaOptions o;
  EXPECT_EQ(o.population, 150);
  EXPECT_EQ(o.OffspringCount(), 120);
  EXPECT_EQ(o.crossover_probability, 0.9);
  EXPECT_EQ(o.blx_alpha, 0.5);
  EXPECT_EQ(o.bound_handling, GaOptions::BoundHandling::kNone);
  EXPECT_EQ(o.mutation_probability, 0.05);
  EXPECT_EQ(o.mutation_stddev, 1.0);
  EXPECT_EQ(o.scaling_multiplier, 1.2);
  EXPECT_EQ(o.selection, GaOptions::Selection::kRoulette);
  EXPECT_EQ(GaOptions::FromJson({}).OffspringCount(), 120);
  EXPECT_EQ(GaOptions::FromJson({{"population", 7}, {"replacement", 0.5}}).OffspringCount(), 4);
  EXPECT_EQ(GaOptions::FromJson({{"population", 10}, {"replacement", 0.01}}).OffspringCount(), 1);
}

TEST(GaTest, FirstAskIsTheWholeInitialPopulationUniformInBounds) {
  SteadyStateGa ga;
  const Bounds b = {{200, -1, -0.4}, {600, -0.2, 0}};
  ga.Initialize(b, 100);
  const std::vector<Vector> xs = ga.Ask(std::numeric_limits<int64_t>::max());
  ASSERT_EQ(xs.size(), 150u);
  double mean_t = 0;
  for (const Vector& x : xs) {
    EXPECT_TRUE(b.Contains(x));
    mean_t += x[0] / 150;
  }
  EXPECT_NEAR(mean_t, 400, 40);
}

TEST(GaTest, EachGenerationMakes120OffspringAndKeepsTheBest150) {
  GaOptions o;
  o.evaluate_copies = true;
  SteadyStateGa ga(o);
  ga.Initialize(Box(10, -5, 5), 1);
  TellSphere(ga, ga.Ask(1000));
  EXPECT_EQ(ga.population().size(), 150u);
  for (int g = 1; g <= 3; ++g) {
    const Vector old_f = ga.population_objectives();
    const std::vector<Vector> children = ga.Ask(1000);
    ASSERT_EQ(children.size(), 120u);
    EXPECT_EQ(ga.last_offspring_count(), 120);
    TellSphere(ga, children);
    EXPECT_EQ(ga.generation(), g);
    // Survivors: the 150 lowest objectives of the 270.
    Vector all = old_f;
    for (const Vector& c : children) all.push_back(testing::ShiftedSphere(c));
    std::sort(all.begin(), all.end());
    all.resize(150);
    Vector kept = ga.population_objectives();
    std::sort(kept.begin(), kept.end());
    EXPECT_EQ(kept, all);
    EXPECT_EQ(ga.BestObjective(), all.front());
  }
}

TEST(GaTest, UnmutatedCopiesKeepTheirParentsScoreAsInGalib) {
  // 10% no crossover, and a copy escapes mutation with probability 0.95^10: about 6% of the
  // 120 offspring are not evaluated again (the paper's 1,389 evaluations in ~11 generations).
  SteadyStateGa ga;
  ga.Initialize(Box(10, -5, 5), 2);
  TellSphere(ga, ga.Ask(1000));
  int64_t asked = 0;
  constexpr int kGenerations = 40;
  for (int g = 0; g < kGenerations; ++g) {
    const std::vector<Vector> xs = ga.Ask(1000);
    EXPECT_EQ(ga.last_offspring_count(), 120);
    EXPECT_LE(xs.size(), 120u);
    asked += static_cast<int64_t>(xs.size());
    TellSphere(ga, xs);
  }
  const double per_generation = static_cast<double>(asked) / kGenerations;
  EXPECT_NEAR(per_generation, 120 * (1 - 0.1 * std::pow(0.95, 10)), 2.0);
  EXPECT_LT(per_generation, 120);
}

TEST(GaTest, AskHonoursMaxCountAndHandsOutTheRestNext) {
  SteadyStateGa ga;
  ga.Initialize(Box(3, 0, 1), 3);
  const std::vector<Vector> first = ga.Ask(7);
  ASSERT_EQ(first.size(), 7u);
  TellSphere(ga, first);
  const std::vector<Vector> rest = ga.Ask(1000);
  EXPECT_EQ(rest.size(), 143u);
  EXPECT_NE(rest.front(), first.front());
  TellSphere(ga, rest);
  EXPECT_EQ(ga.population().size(), 150u);
  EXPECT_EQ(ga.Ask(1).size(), 1u);
}

TEST(GaTest, TellMustAnswerTheLastAsk) {
  SteadyStateGa ga;
  ga.Initialize(Box(2, 0, 1), 3);
  const std::vector<Vector> xs = ga.Ask(5);
  EXPECT_THROW(ga.Tell({xs[0]}, {1.0}), std::logic_error);
  EXPECT_THROW(SteadyStateGa().Ask(1), std::logic_error);
}

// The optimum sits outside the box; parents pile up near the upper bound and BLX children
// step past it.
int64_t OutsideEvaluations(const nlohmann::json& params) {
  auto ga = MakeOptimizer("ga", params);
  const Bounds b = Box(4, 0, 1);
  ga->Initialize(b, 4);
  testing::RecordingObjective objective(
      [](const Vector& x) {
        double s = 0;
        for (double v : x) s += (v - 2) * (v - 2);
        return s;
      },
      b);
  Budget budget;
  budget.max_generations = 10;
  ga->Minimize(objective, budget, nullptr);
  return objective.outside;
}

TEST(GaTest, PaperDefaultLetsCrossoverLeaveTheBounds) { EXPECT_GT(OutsideEvaluations({}), 100); }

TEST(GaTest, ClipAndReflectKeepChildrenInside) {
  EXPECT_EQ(OutsideEvaluations({{"bound_handling", "clip"}}), 0);
  EXPECT_EQ(OutsideEvaluations({{"bound_handling", "reflect"}}), 0);
}

TEST(GaTest, ConvergesAfterGenerationsWithoutSignificantImprovement) {
  for (int generations : {1, 3}) {
    auto ga = MakeOptimizer("ga", {{"population", 20},
                                   {"convergence_threshold", 0.01},
                                   {"convergence_generations", generations}});
    ga->Initialize(Box(2, 0, 1), 5);
    testing::RecordingObjective flat([](const Vector&) { return 4.0; });
    Budget budget;
    budget.max_generations = 50;
    const OptimizeResult r = ga->Minimize(flat, budget, nullptr);
    EXPECT_EQ(r.stop_reason, StopReason::kConverged);
    EXPECT_EQ(r.generations, 1 + generations) << "initial population + stalled generations";
    EXPECT_NE(r.message.find("improved by less than"), std::string::npos) << r.message;
  }
}

TEST(GaTest, ImprovingRunDoesNotConverge) {
  auto ga = MakeOptimizer("ga", {{"population", 20}, {"convergence_threshold", 1e-9}});
  ga->Initialize(Box(2, -5, 5), 5);
  testing::RecordingObjective sphere(testing::ShiftedSphere);
  Budget budget;
  budget.max_generations = 5;
  EXPECT_EQ(ga->Minimize(sphere, budget, nullptr).stop_reason, StopReason::kMaxGenerations);
}

TEST(GaTest, ElitismLetsEveryOffspringInExceptOverTheElite) {
  GaOptions o;
  o.population = 10;
  o.replacement = 0.5;
  o.elitism = 2;
  o.evaluate_copies = true;
  SteadyStateGa ga(o);
  ga.Initialize(Box(2, -5, 5), 6);
  TellSphere(ga, ga.Ask(100));
  Vector old_f = ga.population_objectives();
  std::sort(old_f.begin(), old_f.end());
  const std::vector<Vector> kids = ga.Ask(100);
  ASSERT_EQ(kids.size(), 5u);
  // Terrible children: without elitism none would survive.
  ga.Tell(kids, Vector(5, 1e6));
  const Vector& f = ga.population_objectives();
  EXPECT_EQ(std::count(f.begin(), f.end(), 1e6), 5);
  EXPECT_EQ(f[0], old_f[0]);
  EXPECT_EQ(f[1], old_f[1]);
}

TEST(GaTest, TournamentSelectionAlsoOptimizes) {
  auto ga = MakeOptimizer(
      "ga", {{"selection", "tournament"}, {"tournament_size", 3}, {"bound_handling", "clip"}});
  ga->Initialize(Box(5, -5, 5), 8);
  testing::RecordingObjective sphere(testing::ShiftedSphere);
  Budget budget;
  budget.max_evaluations = 3000;
  EXPECT_LT(ga->Minimize(sphere, budget, nullptr).best_objective, 0.1);
}

TEST(GaTest, RelativeMutationStddevScalesWithTheRange) {
  // Range 400 (the gait period in ms): stddev 1.0 absolute barely moves a gene, 0.1 relative
  // moves it by ~40 * 0.8 on average.
  auto mean_step = [](bool relative) {
    double total = 0;
    int count = 0;
    for (uint64_t seed = 0; seed < 200; ++seed) {
      GaOptions o;
      o.population = 2;
      o.replacement = 1.0;
      o.crossover_probability = 0;  // children are copies: only mutation changes them
      o.mutation_probability = 1;
      o.mutation_stddev = relative ? 0.1 : 1.0;
      o.mutation_stddev_relative = relative;
      SteadyStateGa ga(o);
      ga.Initialize({{200}, {600}}, seed);
      const std::vector<Vector> parents = ga.Ask(10);
      ga.Tell(parents, {1.0, 1.0});
      for (const Vector& k : ga.Ask(10)) {
        total += std::min(std::abs(k[0] - parents[0][0]), std::abs(k[0] - parents[1][0]));
        ++count;
      }
    }
    return total / count;
  };
  EXPECT_LT(mean_step(false), 1.0);
  EXPECT_GT(mean_step(true), 10.0);
}

}  // namespace
}  // namespace walkopt
