// Benchmark against the published figure: CMA-ES with default settings needs a median of
// well under 8000 evaluations to bring 10-D Rosenbrock to 1e-8 (Hansen & Ostermeier 2001 and
// Hansen's tutorial report about 6000-7000). Prints the median; run with
//   ctest -L slow -R CmaesBenchmark --output-on-failure -V
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "optimizers/cmaes.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

TEST(CmaesBenchmark, Rosenbrock10DMedianEvaluationsTo1e8) {
  constexpr int kSeeds = 15;
  const Bounds bounds = testing::Box(10, -5.0, 5.0);
  std::vector<int64_t> evaluations;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Cmaes cmaes;  // defaults: lambda 10, sigma0 0.3 of the range, mean at the centre
    cmaes.Initialize(bounds, seed);
    testing::RecordingObjective objective(testing::Rosenbrock);
    Budget budget;
    budget.max_evaluations = 100000;
    budget.target = 1e-8;
    const OptimizeResult r = cmaes.Minimize(objective, budget, nullptr);
    std::printf("seed %2d: %-15s f %.3e after %lld evaluations\n", seed,
                ToString(r.stop_reason).c_str(), r.best_objective,
                static_cast<long long>(r.evaluations));
    EXPECT_EQ(r.stop_reason, StopReason::kTargetReached) << "seed " << seed << ": " << r.message;
    evaluations.push_back(r.evaluations);
  }
  std::sort(evaluations.begin(), evaluations.end());
  const int64_t median = evaluations[kSeeds / 2];
  std::printf(
      "CMA-ES 10-D Rosenbrock to 1e-8: median %lld evaluations over %d seeds "
      "(min %lld, max %lld)\n",
      static_cast<long long>(median), kSeeds, static_cast<long long>(evaluations.front()),
      static_cast<long long>(evaluations.back()));
  EXPECT_LT(median, 8000);
}

}  // namespace
}  // namespace walkopt
