// Every registered optimizer against the same contract: it finds the optimum of a shifted
// 5-D sphere, stays in the bounds, spends its evaluation budget exactly, is reproducible for
// a seed, and reports failures, targets and observer stops with the right StopReason.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "optimizers/registry.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

using testing::Box;
using testing::RecordingObjective;
using testing::ShiftedSphere;
using testing::StoppingObserver;

constexpr int kDim = 5;

// Budget and tolerance on the shifted sphere, per optimizer. Default: 1e-6 within 5000
// evaluations, which the local methods (NLopt LN_*, Ceres) reach in a few hundred, and
// DIRECT, CRS2 and MLSL within the budget. Looser by nature:
//  * random: 5000 uniform points in [-5, 5]^5 bring the best only to f ~ 1 (expected 1.7);
//  * ga: the paper's GA has no step-size adaptation (mutation stddev 1.0 absolute);
//  * ISRES, ESCH: NLopt's evolution strategies converge slowly (0.16 and 4e-3 seen);
//  * turbo: built for a few hundred expensive evaluations, its GP costs grow with the data:
//    a small model and candidate set keep these tests fast;
//  * pagmo's sga, gwo, sea, simulated_annealing and gaco (see their cases).
struct Case {
  nlohmann::json params = nlohmann::json::object();
  int64_t budget = 5000;
  double tolerance = 1e-6;
};

Case CaseFor(const std::string& name) {
  static const std::map<std::string, Case> cases = {
      // Clip so the in-bounds contract holds; the paper's default may leave the bounds.
      {"ga", {{{"bound_handling", "clip"}}, 5000, 1e-3}},
      {"cmaes", {{}, 5000, 1e-8}},
      {"random", {{}, 5000, 5.0}},
      {"turbo", {{{"candidates", 200}, {"max_model_points", 100}, {"batch_size", 10}}, 1000, 1e-3}},
      {"nlopt:GN_ISRES", {{}, 5000, 0.5}},
      {"nlopt:GN_ESCH", {{}, 5000, 0.1}},
      {"nlopt:GN_AGS", {{}, 5000, 1e-1}},  // only where libnlopt was built with AGS
      // pagmo's GA, grey wolf, (N+1)-EA, annealing and ant colony have no step-size adaptation
      // fast enough for 1e-6 in 5000 evaluations (seen: 7e-4, 5e-6, 1e-4, 3e-2, 5e-5);
      // compass_search stops at its stop_range (0.01 by default, giving 5e-3).
      {"pagmo:sga", {{}, 5000, 1e-2}},
      {"pagmo:gwo", {{}, 5000, 1e-4}},
      {"pagmo:sea", {{}, 5000, 1e-2}},
      {"pagmo:simulated_annealing", {{}, 5000, 0.2}},
      {"pagmo:compass_search", {{{"stop_range", 1e-6}}, 5000, 1e-6}},
      {"pagmo:gaco", {{}, 5000, 1e-3}},
  };
  auto it = cases.find(name);
  return it == cases.end() ? Case{} : it->second;
}

Bounds SphereBounds() { return Box(kDim, -5.0, 5.0); }

class ConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Optimizer> Make(nlohmann::json extra = nlohmann::json::object()) {
    nlohmann::json params = CaseFor(GetParam()).params;
    params.update(extra);
    auto optimizer = MakeOptimizer(GetParam(), params);
    optimizer->Initialize(SphereBounds(), 7);
    return optimizer;
  }
};

TEST_P(ConformanceTest, ReachesToleranceOnShiftedSphere) {
  const Case c = CaseFor(GetParam());
  auto optimizer = Make();
  RecordingObjective objective(ShiftedSphere, SphereBounds());
  Budget budget;
  budget.max_evaluations = c.budget;
  const OptimizeResult r = optimizer->Minimize(objective, budget, nullptr);
  std::printf("%-32s best %.3e after %lld evaluations (%s)\n", GetParam().c_str(), r.best_objective,
              static_cast<long long>(r.evaluations), ToString(r.stop_reason).c_str());
  EXPECT_LE(r.best_objective, c.tolerance) << r.message;
  EXPECT_NE(r.stop_reason, StopReason::kFailure) << r.message;
  EXPECT_EQ(r.evaluations, objective.evaluations);
  EXPECT_EQ(r.optimizer, GetParam());
  ASSERT_EQ(r.best_x.size(), static_cast<size_t>(kDim));
  EXPECT_NEAR(ShiftedSphere(r.best_x), r.best_objective, 1e-12);
  EXPECT_EQ(optimizer->BestObjective(), r.best_objective);
}

TEST_P(ConformanceTest, NeverEvaluatesOutsideBounds) {
  auto optimizer = Make();
  // Optimum outside the box, so methods press against the bounds.
  RecordingObjective objective(
      [](const Vector& x) {
        double s = 0;
        for (double v : x) s += (v - 7.0) * (v - 7.0);
        return s;
      },
      SphereBounds());
  Budget budget;
  budget.max_evaluations = 1500;
  optimizer->Minimize(objective, budget, nullptr);
  EXPECT_GT(objective.evaluations, 0);
  EXPECT_EQ(objective.outside, 0);
}

TEST_P(ConformanceTest, SpendsMaxEvaluationsExactly) {
  // 37 evaluations: too few for anyone to converge on 5-D Rosenbrock, and not a multiple of
  // any population or stencil size, so the last batch must be cut short.
  auto optimizer = Make();
  RecordingObjective objective(testing::Rosenbrock);
  Budget budget;
  budget.max_evaluations = 37;
  const OptimizeResult r = optimizer->Minimize(objective, budget, nullptr);
  EXPECT_EQ(r.stop_reason, StopReason::kMaxEvaluations) << r.message;
  EXPECT_EQ(objective.evaluations, 37);
  EXPECT_EQ(r.evaluations, 37);
}

TEST_P(ConformanceTest, SameSeedGivesSameRun) {
  auto run = [&](uint64_t seed) {
    auto optimizer = MakeOptimizer(GetParam(), CaseFor(GetParam()).params);
    optimizer->Initialize(SphereBounds(), seed);
    RecordingObjective objective(ShiftedSphere);
    Budget budget;
    budget.max_evaluations = 600;
    const OptimizeResult r = optimizer->Minimize(objective, budget, nullptr);
    return std::make_pair(r, objective.points);
  };
  const auto [a, points_a] = run(11);
  const auto [b, points_b] = run(11);
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.best_objective, b.best_objective);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.stop_reason, b.stop_reason);
  EXPECT_EQ(points_a, points_b);
}

TEST_P(ConformanceTest, ThrowingObjectiveIsAFailureWithTheMessage) {
  auto optimizer = Make();
  RecordingObjective objective(ShiftedSphere);
  objective.throw_after = 20;
  Budget budget;
  budget.max_evaluations = 1000;
  const OptimizeResult r = optimizer->Minimize(objective, budget, nullptr);
  EXPECT_EQ(r.stop_reason, StopReason::kFailure);
  EXPECT_NE(r.message.find("objective exploded at evaluation 20"), std::string::npos) << r.message;
  EXPECT_EQ(objective.evaluations, 20);
}

TEST_P(ConformanceTest, StopsAtTarget) {
  auto optimizer = Make();
  RecordingObjective objective(ShiftedSphere);
  Budget budget;
  budget.max_evaluations = 20000;
  budget.target = 10.0;  // random search needs ~50 evaluations for this, the others fewer
  const OptimizeResult r = optimizer->Minimize(objective, budget, nullptr);
  EXPECT_EQ(r.stop_reason, StopReason::kTargetReached) << r.message;
  EXPECT_LE(r.best_objective, 10.0);
  EXPECT_LT(r.evaluations, 20000);
}

TEST_P(ConformanceTest, ObserverCanStopTheRun) {
  auto optimizer = Make();
  RecordingObjective objective(testing::Rosenbrock);
  StoppingObserver observer(3);
  Budget budget;
  budget.max_evaluations = 20000;
  const OptimizeResult r = optimizer->Minimize(objective, budget, &observer);
  EXPECT_EQ(r.stop_reason, StopReason::kStoppedByCaller) << r.message;
  EXPECT_EQ(observer.calls, 3);
  EXPECT_EQ(observer.last.generation, 3);
  EXPECT_EQ(observer.last.evaluations, r.evaluations);
  EXPECT_EQ(r.evaluations, objective.evaluations);
  EXPECT_FALSE(observer.last.generation_objectives.empty());
}

std::string TestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

// The multi-objective ones have their own contract (tests/optimizers/multi_objective_test.cc).
std::vector<std::string> SingleObjectiveNames() {
  std::vector<std::string> names;
  for (const std::string& name : OptimizerNames()) {
    if (!IsMultiObjectiveOptimizer(name)) names.push_back(name);
  }
  return names;
}

INSTANTIATE_TEST_SUITE_P(AllOptimizers, ConformanceTest,
                         ::testing::ValuesIn(SingleObjectiveNames()), TestName);

}  // namespace
}  // namespace walkopt
