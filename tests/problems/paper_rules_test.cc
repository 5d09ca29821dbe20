// The ramp's stop rules (episode.ramp_backwards_rule) on a gait that walks backwards, and the
// paper's Table 4 individual on the robot of the authors' V-REP scenes.
#include <gtest/gtest.h>

#include <string>

#include "base/config_reader.h"
#include "env/walking_env.h"
#include "problems/individual.h"
#include "problems/walking_problem.h"

namespace walkopt {
namespace {

std::string Source(const std::string& path) { return std::string(WALKOPT_SOURCE_DIR) + "/" + path; }

// The individual's first run (seed 21) under its own problem, with one episode key replaced.
RunRecord FirstRun(const std::string& file, const std::string& key = "",
                   const std::string& value = "") {
  const Individual ind = LoadIndividual(Source(file));
  YAML::Node problem = YAML::Clone(ind.problem);
  if (!key.empty()) problem["episode"][key] = value;
  auto walking = WalkingProblem::FromConfig(ConfigReader(problem, file, "problem"));
  return walking->RunEpisode(ind.genes, WalkingProblem::RunSeed(21, 0));
}

constexpr char kBackwards[] = "tests/problems/data/ramp_backwards_walker.yaml";

// Under the default rule a ramp run stops 0.3 m behind the best x wherever the robot is, so
// walking away from the ramp scores below standing still for 15 s.
TEST(RampRulesTest, BackwardsWalkerIsStoppedAndScoresBelowStandingStill) {
  ASSERT_EQ(EpisodeSettings{}.ramp_backwards_rule, "anywhere");
  const RunRecord r = FirstRun(kBackwards);
  EXPECT_TRUE(r.fell);
  EXPECT_EQ(r.end_reason, "ramp_backwards");
  EXPECT_LT(r.dx, -0.29);
  EXPECT_GT(r.dx, -0.35);
  EXPECT_LT(r.score, PaperScore(600, 0, 0));
}

// The paper's text (stop when going back down the ramp) and the authors' client (no stop)
// let it walk backwards for the whole 15 s, credited by equation 5's straight-line distance.
TEST(RampRulesTest, PaperRulesLetTheBackwardsWalkerScore) {
  for (const char* rule : {"on_ramp", "off"}) {
    const RunRecord r = FirstRun(kBackwards, "ramp_backwards_rule", rule);
    EXPECT_FALSE(r.fell) << rule << ": " << r.end_reason;
    EXPECT_LT(r.dx, -1.5) << rule;
    EXPECT_GT(r.score, PaperScore(600, 0, 0)) << rule;
  }
}

// Regression of the vrep_nao profile on the published flat gait: it walks at ~0.4 m/s and falls
// forward after ~2 s (docs/results/paper.md). Measured: 0.850 m in 2.62 s on this seed; the
// tolerance allows for floating-point differences between builds, not for a change of physics.
TEST(VrepProfileTest, Table4IndividualWalksThenFallsForward) {
  constexpr double kTable4VrepDx = 0.850, kTable4VrepT = 2.625;
  const RunRecord r = FirstRun("configs/individuals/paper_table4_flat_vrep.yaml");
  EXPECT_TRUE(r.fell);
  EXPECT_NEAR(r.dx, kTable4VrepDx, 0.05);
  EXPECT_NEAR(r.duration_s, kTable4VrepT, 0.1);
}

}  // namespace
}  // namespace walkopt
