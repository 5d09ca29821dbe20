#include "optimizers/cmaes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "optimizers/registry.h"
#include "optimizers/rng.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

using testing::Box;

OptimizeResult Solve(Cmaes& cmaes, BatchObjective& objective, int64_t evaluations,
                     std::optional<double> target = std::nullopt) {
  Budget budget;
  budget.max_evaluations = evaluations;
  budget.target = target;
  return cmaes.Minimize(objective, budget, nullptr);
}

TEST(CmaesTest, DefaultPopulationIsFourPlusThreeLogN) {
  EXPECT_EQ(CmaesRun::DefaultLambda(2), 6);
  EXPECT_EQ(CmaesRun::DefaultLambda(5), 8);
  EXPECT_EQ(CmaesRun::DefaultLambda(10), 10);
  Cmaes cmaes;
  cmaes.Initialize(Box(10, -1, 1), 1);
  EXPECT_EQ(cmaes.Ask(1000).size(), 10u);
}

TEST(CmaesTest, SolvesIllConditionedEllipsoid) {
  Cmaes cmaes;
  cmaes.Initialize(Box(5, -5, 5), 3);
  testing::RecordingObjective objective(testing::Ellipsoid);
  const OptimizeResult r = Solve(cmaes, objective, 8000, 1e-8);
  EXPECT_EQ(r.stop_reason, StopReason::kTargetReached) << r.message;
  EXPECT_LT(r.evaluations, 5000);  // covariance learning: a plain ES would need far more
}

TEST(CmaesTest, SolvesRosenbrock5D) {
  // 5-D Rosenbrock has a local minimum near (-1, 1, 1, 1, 1) that some runs converge to.
  int solved = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    Cmaes cmaes;
    cmaes.Initialize(Box(5, -5, 5), seed);
    testing::RecordingObjective objective(testing::Rosenbrock);
    solved += Solve(cmaes, objective, 6000, 1e-6).stop_reason == StopReason::kTargetReached;
  }
  EXPECT_GE(solved, 7);
}

TEST(CmaesTest, ActiveWeightsFollowTheTutorialRules) {
  // n = 10, lambda = 10: the five worst get negative weights summing to
  // -min(1 + c1/cmu, 1 + 2 mueff^- / (mueff + 2), (1 - c1 - cmu) / (n cmu)).
  const CmaesRun run(Eigen::VectorXd::Zero(10), 0.3, 10, /*active=*/true);
  ASSERT_EQ(run.weights().size(), 5);
  ASSERT_EQ(run.negative_weights().size(), 5);
  EXPECT_NEAR(run.weights().sum(), 1.0, 1e-15);
  Eigen::VectorXd raw(10);
  for (int i = 0; i < 10; ++i) raw[i] = std::log(5.5) - std::log(i + 1.0);
  const Eigen::VectorXd positive = raw.head(5), negative = raw.tail(5);
  const double mueff = positive.sum() * positive.sum() / positive.squaredNorm();
  const double mueff_minus = negative.sum() * negative.sum() / negative.squaredNorm();
  const double c1 = 2 / (11.3 * 11.3 + mueff);
  const double cmu = std::min(1 - c1, 2 * (mueff - 2 + 1 / mueff) / (144 + mueff));
  const double scale =
      std::min({1 + c1 / cmu, 1 + 2 * mueff_minus / (mueff + 2), (1 - c1 - cmu) / (10 * cmu)});
  for (int i = 0; i < 5; ++i) {
    EXPECT_LT(run.negative_weights()[i], 0);
    EXPECT_NEAR(run.negative_weights()[i], scale * negative[i] / -negative.sum(), 1e-14);
  }
  // Ordered by rank: the worst candidate gets the most negative weight.
  EXPECT_LT(run.negative_weights()[4], run.negative_weights()[0]);
  const CmaesRun passive(Eigen::VectorXd::Zero(10), 0.3, 10, /*active=*/false);
  EXPECT_EQ(passive.negative_weights(), Eigen::VectorXd::Zero(5));
}

TEST(CmaesTest, ActiveIsTheDefaultAndCanBeSwitchedOff) {
  EXPECT_TRUE(CmaesOptions().active);
  EXPECT_FALSE(CmaesOptions::FromJson({{"active", false}}).active);
  Cmaes on, off(CmaesOptions::FromJson({{"active", false}}));
  on.Initialize(Box(4, -5, 5), 1);
  off.Initialize(Box(4, -5, 5), 1);
  EXPECT_TRUE(on.run().active());
  EXPECT_FALSE(off.run().active());
  // Mirrored candidates keep the update passive.
  Cmaes mirror(CmaesOptions::FromJson({{"bound_handling", "mirror"}}));
  mirror.Initialize(Box(4, -5, 5), 1);
  EXPECT_FALSE(mirror.run().active());
}

TEST(CmaesTest, ActiveNeedsFewerEvaluationsOnRosenbrock10D) {
  // pycma's setting (docs/benchmarks/cmaes-vs-pycma.md), 5 seeds: the sum of evaluations to
  // 1e-8 drops with negative weights (by ~17% over 40 seeds).
  int64_t total[2] = {0, 0};
  for (bool active : {false, true}) {
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      CmaesOptions options;
      options.active = active;
      options.sigma0 = 0.02;
      options.bound_handling = CmaesOptions::BoundHandling::kNone;
      Cmaes cmaes(options);
      cmaes.SetStartPoint(Vector(10, 0.1));
      cmaes.Initialize(Box(10, -5, 10), seed);
      testing::RecordingObjective objective(testing::Rosenbrock);
      const OptimizeResult r = Solve(cmaes, objective, 20000, 1e-8);
      ASSERT_EQ(r.stop_reason, StopReason::kTargetReached) << r.message;
      total[active] += r.evaluations;
    }
  }
  EXPECT_LT(total[1], 0.95 * total[0]);
}

TEST(CmaesTest, ConvergesOnItsOwnWithoutRestarts) {
  Cmaes cmaes;
  cmaes.Initialize(Box(3, -5, 5), 5);
  testing::RecordingObjective objective(testing::ShiftedSphere);
  const OptimizeResult r = Solve(cmaes, objective, 100000);
  EXPECT_EQ(r.stop_reason, StopReason::kConverged);
  EXPECT_NE(r.message.find("cmaes: tol"), std::string::npos) << r.message;
  EXPECT_LT(r.best_objective, 1e-12);
}

TEST(CmaesTest, WorksInCoordinatesNormalisedToTheBox) {
  // Ranges 400 and 0.8 (the genome's period and an amplitude): still solved quickly.
  Cmaes cmaes;
  cmaes.Initialize({{200, -1.0}, {600, -0.2}}, 6);
  testing::RecordingObjective objective([](const Vector& x) {
    return std::pow((x[0] - 295) / 400, 2) + std::pow((x[1] + 0.7) / 0.8, 2);
  });
  EXPECT_EQ(Solve(cmaes, objective, 2000, 1e-10).stop_reason, StopReason::kTargetReached);
}

double OutsideOptimum(const Vector& x) {
  double s = 0;
  for (double v : x) s += (v - 7) * (v - 7);
  return s;
}

TEST(CmaesTest, PenaltyAndMirrorFindTheCornerWithoutLeavingTheBox) {
  for (const char* mode : {"penalty", "mirror"}) {
    auto cmaes = MakeOptimizer("cmaes", {{"bound_handling", mode}});
    const Bounds b = Box(4, -5, 5);
    cmaes->Initialize(b, 7);
    testing::RecordingObjective objective(OutsideOptimum, b);
    Budget budget;
    budget.max_evaluations = 3000;
    const OptimizeResult r = cmaes->Minimize(objective, budget, nullptr);
    EXPECT_EQ(objective.outside, 0) << mode;
    EXPECT_NEAR(r.best_objective, 4 * 4.0, 1e-6) << mode;  // the corner (5, 5, 5, 5)
  }
}

TEST(CmaesTest, NoBoundHandlingEvaluatesOutside) {
  auto cmaes = MakeOptimizer("cmaes", {{"bound_handling", "none"}});
  const Bounds b = Box(4, -5, 5);
  cmaes->Initialize(b, 7);
  testing::RecordingObjective objective(OutsideOptimum, b);
  Budget budget;
  budget.max_evaluations = 2000;
  const OptimizeResult r = cmaes->Minimize(objective, budget, nullptr);
  EXPECT_GT(objective.outside, 0);
  EXPECT_LT(r.best_objective, 1e-6);
}

TEST(CmaesTest, IpopDoublesThePopulationAtEachRestart) {
  CmaesOptions o;
  o.restarts = CmaesOptions::Restarts::kIpop;
  o.max_restarts = 3;
  o.tolerances.tolfun = 1e-3;  // ends runs early
  Cmaes cmaes(o);
  cmaes.Initialize(Box(4, -5, 5), 8);
  testing::RecordingObjective objective(testing::ShiftedSphere);
  int last_restarts = 0;
  Budget budget;
  budget.max_evaluations = 1;
  for (int64_t done = 0; cmaes.ShouldStop() == StopReason::kNone && done < 100000;) {
    budget.max_evaluations = done + 1000;
    done = RunAskTell(cmaes, objective, budget, nullptr, done).evaluations;
    if (cmaes.restarts_done() != last_restarts) {
      last_restarts = cmaes.restarts_done();
      EXPECT_EQ(cmaes.run().lambda(), 8 << last_restarts);
    }
  }
  EXPECT_EQ(cmaes.restarts_done(), 3);
  EXPECT_EQ(cmaes.ShouldStop(), StopReason::kConverged);
  EXPECT_NE(cmaes.StopMessage().find("run 4"), std::string::npos) << cmaes.StopMessage();
}

TEST(CmaesTest, BipopAlternatesLargeAndSmallRegimes) {
  CmaesOptions o;
  o.restarts = CmaesOptions::Restarts::kBipop;
  o.max_restarts = 3;  // large-regime restarts; small ones interleave freely
  o.tolerances.tolfun = 1e-3;
  Cmaes cmaes(o);
  cmaes.Initialize(Box(4, -5, 5), 9);
  testing::RecordingObjective objective(testing::ShiftedSphere);
  bool saw_small = false;
  int max_lambda = 0;
  Budget budget;
  for (int64_t done = 0; cmaes.ShouldStop() == StopReason::kNone && done < 200000;) {
    budget.max_evaluations = done + 50;
    done = RunAskTell(cmaes, objective, budget, nullptr, done).evaluations;
    max_lambda = std::max(max_lambda, cmaes.run().lambda());
    if (cmaes.small_regime()) {
      saw_small = true;
      EXPECT_LE(cmaes.run().lambda(), max_lambda);
      EXPECT_GE(cmaes.run().lambda(), 8);
    }
  }
  EXPECT_TRUE(saw_small);
  EXPECT_EQ(max_lambda, 8 << 3);
  EXPECT_EQ(cmaes.large_restarts(), 3);
  EXPECT_GT(cmaes.restarts_done(), 3);
  EXPECT_GT(cmaes.evaluations_small_regime(), 0);
  EXPECT_GT(cmaes.evaluations_large_regime(), cmaes.evaluations_small_regime() / 2);
}

// Deterministic noise of amplitude ~100 that sums to zero over each three consecutive
// calls: a, b, -(a + b) from a hash of the triple. One evaluation is mostly noise; the mean of
// three consecutive ones is the true value.
class TripleNoise : public BatchObjective {
 public:
  std::vector<double> EvaluateBatch(const std::vector<Vector>& xs) override {
    std::vector<double> out;
    for (const Vector& x : xs) {
      const uint64_t triple = static_cast<uint64_t>(calls / 3);
      const double a = 200.0 * (DeriveSeed(1, triple) >> 11) * 0x1.0p-53 - 100.0;
      const double b = 200.0 * (DeriveSeed(2, triple) >> 11) * 0x1.0p-53 - 100.0;
      const double noise = calls % 3 == 0 ? a : calls % 3 == 1 ? b : -(a + b);
      out.push_back(testing::ShiftedSphere(x) + noise);
      ++calls;
    }
    return out;
  }
  int64_t calls = 0;
};

TEST(CmaesTest, ReevaluationAsksDuplicatesAndRanksByTheirMean) {
  Cmaes cmaes(CmaesOptions::FromJson({{"reevaluations", 3}}));
  cmaes.Initialize(Box(3, -5, 5), 10);
  const std::vector<Vector> xs = cmaes.Ask(1000);
  ASSERT_EQ(xs.size(), 3u * 7u);
  for (size_t i = 0; i < xs.size(); i += 3) {
    EXPECT_EQ(xs[i], xs[i + 1]);
    EXPECT_EQ(xs[i], xs[i + 2]);
    if (i > 0) {
      EXPECT_NE(xs[i], xs[i - 1]);
    }
  }
  TripleNoise noise;
  cmaes.Tell(xs, noise.EvaluateBatch(xs));
  Budget budget;
  budget.max_evaluations = 6000;
  RunAskTell(cmaes, noise, budget, nullptr, static_cast<int64_t>(xs.size()));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(cmaes.run().mean()[i], 0.6234, 1e-4);  // normalised

  Cmaes single;  // the same noise without re-evaluation defeats it
  single.Initialize(Box(3, -5, 5), 10);
  TripleNoise noise2;
  RunAskTell(single, noise2, budget, nullptr);
  double error = 0;
  for (int i = 0; i < 3; ++i) error += std::abs(single.run().mean()[i] - 0.6234);
  EXPECT_GT(error, 1e-3);
}

TEST(CmaesTest, AskHonoursMaxCountWithinAGeneration) {
  Cmaes cmaes;
  cmaes.Initialize(Box(5, -1, 1), 11);
  const std::vector<Vector> a = cmaes.Ask(3);
  ASSERT_EQ(a.size(), 3u);
  cmaes.Tell(a, {1, 2, 3});
  const std::vector<Vector> b = cmaes.Ask(100);
  EXPECT_EQ(b.size(), 5u);
  cmaes.Tell(b, {4, 5, 6, 7, 8});
  EXPECT_EQ(cmaes.run().generation(), 1);
  EXPECT_THROW(cmaes.Tell(b, {1, 2, 3, 4, 5}), std::logic_error);
}

TEST(CmaesTest, FailedEvaluationsRankLast) {
  Cmaes cmaes;
  cmaes.Initialize(Box(3, -5, 5), 12);
  const double inf = std::numeric_limits<double>::infinity();
  testing::RecordingObjective objective([&](const Vector& x) {
    return x[0] > 2 ? std::numeric_limits<double>::quiet_NaN() : testing::ShiftedSphere(x);
  });
  const OptimizeResult r = Solve(cmaes, objective, 3000, 1e-8);
  EXPECT_EQ(r.stop_reason, StopReason::kTargetReached) << r.message;
  EXPECT_LT(r.best_objective, inf);
}

}  // namespace
}  // namespace walkopt
