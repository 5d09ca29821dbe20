// A training course set (terrain random.seeds with per_run): run r of every evaluation walks
// the range's course r, whatever the evaluation's seed, on the real Simbody robot.
#include <gtest/gtest.h>

#include <string>

#include "base/config_reader.h"
#include "env/walking_env.h"
#include "problems/individual.h"
#include "problems/walking_problem.h"

namespace walkopt {
namespace {

std::unique_ptr<WalkingProblem> PerRunProblem() {
  EnvConfig env = ParseEnvConfig(ConfigReader(
      YAML::Load("{terrain: {type: course, random: {seeds: [101, 102], per_run: true}}, "
                 "episode: {time_limit: 6}, noise: {target_stddev: 0.005}}"),
      "e"));
  return std::make_unique<WalkingProblem>(env, GenomeSpec::PaperDefault(), 3, YAML::Node());
}

TEST(CoursePerRunTest, EveryEvaluationsRunRWalksTheSameCourse) {
  const auto problem = PerRunProblem();
  const Individual ind =
      LoadIndividual(std::string(WALKOPT_SOURCE_DIR) + "/configs/gaits/paper_table4_flat.yaml");
  const std::vector<double> x = problem->genome().Compress(ind.genes);
  for (uint64_t seed : {42ull, 43ull}) {
    const EvaluationRecord record = problem->Evaluate(x, seed);
    ASSERT_EQ(record.runs.size(), 3u);
    // The last run (r = 2) wrapped round to the range's first course.
    EXPECT_EQ(problem->env()->config().terrain.course, "random seed 101");
    for (int r = 0; r < 3; ++r) {
      const uint64_t run_seed = WalkingProblem::RunSeed(seed, r);
      EXPECT_EQ(record.runs[r].seed, run_seed);
      // The same episode walked alone as run r: its course, the same numbers bit for bit.
      const RunRecord alone = problem->RunEpisode(ind.genes, run_seed, r);
      EXPECT_EQ(problem->env()->config().terrain.course,
                "random seed " + std::to_string(101 + r % 2));
      EXPECT_EQ(alone.along, record.runs[r].along) << "seed " << seed << " run " << r;
      EXPECT_EQ(alone.score, record.runs[r].score) << "seed " << seed << " run " << r;
    }
  }
}

}  // namespace
}  // namespace walkopt
