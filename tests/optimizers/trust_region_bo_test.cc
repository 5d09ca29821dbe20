#include "optimizers/trust_region_bo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "optimizers/random_search.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

TrustRegionBoOptions Small() {
  TrustRegionBoOptions o;
  o.candidates = 300;
  o.max_model_points = 150;
  return o;
}

double Ackley(const Vector& x) {
  double sq = 0, cs = 0;
  for (double v : x) {
    sq += v * v;
    cs += std::cos(2 * M_PI * v);
  }
  const double n = static_cast<double>(x.size());
  return -20 * std::exp(-0.2 * std::sqrt(sq / n)) - std::exp(cs / n) + 20 + M_E;
}

// What it is for: a small budget. On 6-D Ackley and Rosenbrock with 200 evaluations it ends
// far below random search on each of 3 seeds (measured: Ackley 0.03-0.05 vs 5-6, Rosenbrock
// 6-7 vs 1,400-2,100).
TEST(TrustRegionBoTest, BeatsRandomSearchOnASmallBudget) {
  Budget budget;
  budget.max_evaluations = 200;
  for (auto* f : {&Ackley, &testing::Rosenbrock}) {
    for (uint64_t seed : {1, 2, 3}) {
      const Bounds bounds = testing::Box(6, -5, 5);
      TrustRegionBo turbo(Small());
      turbo.Initialize(bounds, seed);
      testing::RecordingObjective a(*f);
      const double bo = RunAskTell(turbo, a, budget, nullptr).best_objective;
      RandomSearch random;
      random.Initialize(bounds, seed);
      testing::RecordingObjective b(*f);
      const double rs = RunAskTell(random, b, budget, nullptr).best_objective;
      std::printf("seed %d: turbo %.3g, random %.3g\n", static_cast<int>(seed), bo, rs);
      EXPECT_LT(bo, 0.1 * rs) << "seed " << seed;
    }
  }
}

// What ard is for: coordinates that matter differently. On a 10-D function of which 3
// coordinates matter (a shifted sphere in them), ard ends below the isotropic kernel on each of
// 3 seeds at 120 evaluations.
TEST(TrustRegionBoTest, ArdBeatsIsotropicWhenFewCoordinatesMatter) {
  Budget budget;
  budget.max_evaluations = 120;
  auto f = [](const Vector& x) {
    return std::pow(x[0] - 0.3, 2) + std::pow(x[4] + 0.2, 2) + 10 * std::pow(x[7] - 0.5, 2);
  };
  for (uint64_t seed : {1, 2, 3}) {
    double result[2];
    for (int ard = 0; ard < 2; ++ard) {
      TrustRegionBoOptions o = Small();
      o.kernel = ard ? "ard" : "isotropic";
      TrustRegionBo turbo(o);
      turbo.Initialize(testing::Box(10, -1, 1), seed);
      testing::RecordingObjective objective(f);
      result[ard] = RunAskTell(turbo, objective, budget, nullptr).best_objective;
    }
    std::printf("seed %d: isotropic %.3g, ard %.3g\n", static_cast<int>(seed), result[0],
                result[1]);
    EXPECT_LT(result[1], result[0]) << "seed " << seed;
  }
}

// On a flat objective no batch improves: the trust region halves until it is below
// length_min, then the search starts again from a fresh design.
TEST(TrustRegionBoTest, ACollapsedTrustRegionRestarts) {
  TrustRegionBoOptions o = Small();
  o.length_min = 0.1;  // 0.8 -> 0.4 -> 0.2 -> 0.1 -> 0.05: four halvings
  o.batch_size = 5;
  o.failure_tolerance = 2;
  TrustRegionBo turbo(o);
  turbo.Initialize(testing::Box(3, 0, 1), 5);
  testing::RecordingObjective flat([](const Vector&) { return 1.0; });
  Budget budget;
  budget.max_evaluations = 6 + 4 * 2 * 5;  // the design (2 x 3) + 4 halvings x 2 batches
  RunAskTell(turbo, flat, budget, nullptr);
  EXPECT_EQ(turbo.restarts(), 1);
  EXPECT_DOUBLE_EQ(turbo.length(), o.length_init);
}

// Improving batches widen the box, up to length_max.
TEST(TrustRegionBoTest, RepeatedSuccessDoublesTheTrustRegion) {
  TrustRegionBoOptions o = Small();
  o.success_tolerance = 1;
  o.length_init = 0.2;
  TrustRegionBo turbo(o);
  turbo.Initialize(testing::Box(2, -1, 1), 9);
  int64_t calls = 0;
  // Every point is better than all before it.
  testing::RecordingObjective improving([&calls](const Vector&) { return -1.0 * ++calls; });
  Budget budget;
  budget.max_evaluations = 4 + 4 * 3;  // the design, then 3 batches of 4
  RunAskTell(turbo, improving, budget, nullptr);
  EXPECT_DOUBLE_EQ(turbo.length(), o.length_max);  // 0.2 -> 0.4 -> 0.8 -> 1.6
}

// With output_transform rank the model sees only the order of the values, so any increasing
// transform of the objective gives the same run, point for point (here on Rosenbrock and
// 1 + log of it, centre at the best posterior mean).
TEST(TrustRegionBoTest, RankTransformIsInvariantToIncreasingTransforms) {
  TrustRegionBoOptions o = Small();
  o.output_transform = "rank";
  o.center = "best_mean";
  Budget budget;
  budget.max_evaluations = 60;
  auto run = [&](std::function<double(const Vector&)> f) {
    TrustRegionBo turbo(o);
    turbo.Initialize(testing::Box(3, -2, 2), 4);
    testing::RecordingObjective objective(f);
    RunAskTell(turbo, objective, budget, nullptr);
    return objective.points;
  };
  const auto plain = run(testing::Rosenbrock);
  const auto logged = run([](const Vector& x) { return 1 + std::log(testing::Rosenbrock(x)); });
  EXPECT_EQ(plain, logged);
  o.output_transform = "standardize";
  EXPECT_NE(run(testing::Rosenbrock),
            run([](const Vector& x) { return 1 + std::log(testing::Rosenbrock(x)); }));
}

}  // namespace
}  // namespace walkopt
