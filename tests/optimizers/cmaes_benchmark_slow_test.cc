// Benchmark against the published figure: CMA-ES with default settings needs a median of
// well under 8000 evaluations to bring 10-D Rosenbrock to 1e-8 (Hansen & Ostermeier 2001 and
// Hansen's tutorial report about 6000-7000). From this wide start (sigma0 3 around the centre of
// [-5, 5]) a run sometimes settles in Rosenbrock's local minimum near x1 = -1 (f = 3.9866 in
// 10-D), as pycma's do: 4 and 6 of 40 seeds with the active update on and off
// (`study optimize --problem rosenbrock --optimizer cmaes --target 1e-8 --seed S`). Those runs
// must end there, and the rest reach the target. Prints the median; run with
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
    if (r.stop_reason == StopReason::kTargetReached) {
      evaluations.push_back(r.evaluations);
    } else {
      EXPECT_NEAR(r.best_objective, 3.9866, 1e-3) << "seed " << seed << ": " << r.message;
    }
  }
  ASSERT_GE(evaluations.size(), 12u) << "fewer than 12 of 15 seeds reached 1e-8";
  std::sort(evaluations.begin(), evaluations.end());
  const int64_t median = evaluations[evaluations.size() / 2];
  std::printf(
      "CMA-ES 10-D Rosenbrock to 1e-8: %zu of %d seeds, median %lld evaluations "
      "(min %lld, max %lld)\n",
      evaluations.size(), kSeeds, static_cast<long long>(median),
      static_cast<long long>(evaluations.front()), static_cast<long long>(evaluations.back()));
  EXPECT_LT(median, 8000);
}

}  // namespace
}  // namespace walkopt
