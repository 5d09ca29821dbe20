#include <gtest/gtest.h>

#include <random>

#include "problems/walking_problem.h"

namespace walkopt {
namespace {

// Random gaits from the whole genome box (as a GA's first generation draws them) never blow the
// simulation up: every episode ends as a fall or at the time limit.
TEST(WalkingProblemSlowTest, ThreeHundredRandomGaitsWithoutBlowUp) {
  EnvConfig env;
  env.episode.time_limit = 5.0;
  WalkingProblem problem(env, GenomeSpec::PaperDefault(), 1, YAML::Node());
  std::mt19937_64 rng(11);
  const auto lo = problem.Lower();
  const auto hi = problem.Upper();
  int blow_ups = 0;
  for (int e = 0; e < 300; ++e) {
    std::vector<double> x(lo.size());
    for (size_t i = 0; i < x.size(); ++i) {
      x[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    }
    const RunRecord r = problem.RunEpisode(problem.genome().Expand(x), rng());
    blow_ups += r.blew_up;
    EXPECT_TRUE(r.end_reason == "fall" || r.end_reason == "time_limit") << r.end_reason;
  }
  EXPECT_EQ(blow_ups, 0);
}

}  // namespace
}  // namespace walkopt
