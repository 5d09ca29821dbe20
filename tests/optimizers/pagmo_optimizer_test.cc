// The pagmo2 adapter beyond the conformance contract (tests/optimizers/conformance_test.cc runs
// every pagmo algorithm through that): parameters checked with the key named, generations handed
// to the study as batches where pagmo allows it, and the walkopt seed deciding the run.
#include "optimizers/pagmo_optimizer.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "optimizers/registry.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

using testing::Box;
using testing::RecordingObjective;
using testing::ShiftedSphere;

OptimizeResult RunPagmo(const std::string& name, const nlohmann::json& params,
                        RecordingObjective& objective, int64_t evaluations, uint64_t seed = 3) {
  auto optimizer = MakeOptimizer(name, params);
  optimizer->Initialize(Box(4, -5, 5), seed);
  Budget budget;
  budget.max_evaluations = evaluations;
  return optimizer->Minimize(objective, budget, nullptr);
}

TEST(PagmoOptimizerTest, EveryAlgorithmIsRegisteredAndDescribed) {
  const std::vector<std::string> names = OptimizerNames();
  for (const PagmoAlgorithmInfo& a : PagmoAlgorithms()) {
    const std::string name = "pagmo:" + a.name;
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
    EXPECT_NE(DescribeOptimizer(name).find("pagmo2"), std::string::npos) << name;
  }
  EXPECT_GE(PagmoAlgorithms().size(), 14u);
}

TEST(PagmoOptimizerTest, BadParametersNameTheirKey) {
  auto key_of = [](const std::string& name, const nlohmann::json& params) {
    try {
      MakeOptimizer(name, params);
    } catch (const OptimizerConfigError& e) {
      return e.key() + " | " + e.what();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(key_of("pagmo:de", {{"F", 2.0}}).rfind("F | ", 0), 0u)
      << key_of("pagmo:de", {{"F", 2.0}});
  EXPECT_EQ(key_of("pagmo:de", {{"f", 0.5}}).rfind("f | ", 0), 0u);
  EXPECT_EQ(key_of("pagmo:sade", {{"population", 3}}).rfind("population | ", 0), 0u);
  EXPECT_EQ(key_of("pagmo:sga", {{"crossover", "blend"}}).rfind("crossover | ", 0), 0u);
  EXPECT_EQ(key_of("pagmo:pso", {{"variant", 2.5}}).rfind("variant | ", 0), 0u);
  EXPECT_EQ(key_of("pagmo:nope", {}).rfind(" | unknown optimizer", 0), 0u);
  EXPECT_EQ(key_of("pagmo:sade", {{"population", 7}, {"variant", 18}}), "accepted");
}

TEST(PagmoOptimizerTest, BatchAlgorithmsHandWholeGenerationsToTheStudy) {
  RecordingObjective objective(ShiftedSphere);
  const OptimizeResult r = RunPagmo("pagmo:pso_gen", {{"population", 12}}, objective, 12 * 6);
  EXPECT_EQ(r.evaluations, 72);
  ASSERT_GE(objective.batch_sizes.size(), 2u);
  for (int64_t size : objective.batch_sizes) EXPECT_EQ(size, 12);
}

TEST(PagmoOptimizerTest, SerialAlgorithmsBatchOnlyTheInitialPopulation) {
  RecordingObjective objective(ShiftedSphere);
  RunPagmo("pagmo:de", {{"population", 10}}, objective, 50);
  ASSERT_EQ(objective.batch_sizes.size(), 41u);
  EXPECT_EQ(objective.batch_sizes[0], 10);
  for (size_t i = 1; i < objective.batch_sizes.size(); ++i) EXPECT_EQ(objective.batch_sizes[i], 1);
}

TEST(PagmoOptimizerTest, TheSeedDecidesTheRun) {
  RecordingObjective a(ShiftedSphere), b(ShiftedSphere);
  RunPagmo("pagmo:sade", {}, a, 200, 5);
  RunPagmo("pagmo:sade", {}, b, 200, 6);
  EXPECT_NE(a.points, b.points);
}

TEST(PagmoOptimizerTest, StartPointIsTheFirstCandidate) {
  auto optimizer = MakeOptimizer("pagmo:cmaes");
  optimizer->SetStartPoint(Vector{1, 2, 3, 4});
  optimizer->Initialize(Box(4, -5, 5), 1);
  RecordingObjective objective(ShiftedSphere);
  Budget budget;
  budget.max_evaluations = 40;
  optimizer->Minimize(objective, budget, nullptr);
  ASSERT_FALSE(objective.points.empty());
  EXPECT_EQ(objective.points[0], (Vector{1, 2, 3, 4}));
}

}  // namespace
}  // namespace walkopt
