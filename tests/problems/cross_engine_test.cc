// problem.engines: one evaluation walks the same seeds on Simbody and on MuJoCo and scores the
// worse engine's mean (or the mean of both); each engine's runs are those a one-engine problem
// walks.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "base/config_reader.h"
#include "problems/individual.h"
#include "problems/walking_problem.h"
#include "tests/problems/config_error_of.h"

namespace walkopt {
namespace {

// Short noisy episodes: the fast suite walks each engine for 1.5 s a run.
const char* kShort =
    "type: walking\nruns: 2\nepisode: {time_limit: 1.5}\nnoise: {target_stddev: 0.01}\n";

std::unique_ptr<WalkingProblem> Parse(const std::string& extra) {
  return WalkingProblem::FromConfig(
      ConfigReader(YAML::Load(std::string(kShort) + extra), "p.yaml", "problem"));
}

std::string ErrorOf(const std::string& extra) {
  return ConfigErrorOf([&] { Parse(extra); });
}

std::vector<double> FlatRecord(const WalkingProblem& p) {
  const Individual ind =
      LoadIndividual(std::string(WALKOPT_SOURCE_DIR) + "/configs/gaits/paper_table4_flat.yaml");
  return p.genome().Compress(ind.genes);
}

TEST(CrossEngineTest, EachEngineWalksTheSeedsAOneEngineProblemWalks) {
  auto both = Parse("engines: [simbody, mujoco]\n");
  auto simbody = Parse("");
  auto mujoco = Parse("env: {engine: mujoco}\n");
  EXPECT_EQ(both->EpisodesPerEvaluation(), 4);
  const std::vector<double> x = FlatRecord(*both);
  const EvaluationRecord b = both->Evaluate(x, 11);
  const EvaluationRecord s = simbody->Evaluate(x, 11);
  const EvaluationRecord m = mujoco->Evaluate(x, 11);
  ASSERT_TRUE(b.error.empty()) << b.error;
  ASSERT_EQ(b.runs.size(), 4u);
  for (size_t r = 0; r < 2; ++r) {
    EXPECT_EQ(b.runs[r].seed, s.runs[r].seed);
    EXPECT_EQ(b.runs[r].dx, s.runs[r].dx);  // bit for bit
    EXPECT_EQ(b.runs[2 + r].seed, m.runs[r].seed);
    EXPECT_EQ(b.runs[2 + r].dx, m.runs[r].dx);
  }
  EXPECT_NE(s.fitness, m.fitness);  // the engines differ, so the combination means something
  EXPECT_EQ(b.fitness, std::min(s.fitness, m.fitness));
  EXPECT_EQ(b.residuals.size(), 2u);

  auto mean = Parse("engines: [mujoco, simbody]\nengines_combine: mean\n");
  const EvaluationRecord a = mean->Evaluate(x, 11);
  EXPECT_EQ(a.runs[0].dx, m.runs[0].dx);  // in the listed order
  EXPECT_DOUBLE_EQ(a.fitness, 0.5 * (s.fitness + m.fitness));
  EXPECT_EQ(a.residuals.size(), 4u);
}

TEST(CrossEngineTest, ClonesAndSettingsRebuildTheSameEvaluation) {
  auto both = Parse("engines: [simbody, mujoco]\n");
  const YAML::Node settings = both->settings();
  EXPECT_EQ(settings["engines_combine"].as<std::string>(), "worst");
  auto rebuilt = WalkingProblem::FromConfig(ConfigReader(settings, "again.yaml", "problem"));
  auto clone = both->CloneWalking();
  const std::vector<double> x = FlatRecord(*both);
  const EvaluationRecord a = both->Evaluate(x, 5);
  const EvaluationRecord b = rebuilt->Evaluate(x, 5);
  const EvaluationRecord c = clone->Evaluate(x, 5);
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.fitness, c.fitness);
  EXPECT_EQ(a.runs.back().dx, c.runs.back().dx);
  // A single episode (replays) walks on env.engine.
  EXPECT_EQ(both->RunEpisode(both->genome().Expand(x), WalkingProblem::RunSeed(5, 0)).dx,
            a.runs[0].dx);
}

TEST(CrossEngineTest, BadEnginesNameTheKey) {
  EXPECT_EQ(ErrorOf("engines: [simbody, ode]\n"),
            "p.yaml: problem.engines[1]: must be simbody, mujoco or bullet, got 'ode'");
  EXPECT_EQ(ErrorOf("engines: [mujoco, mujoco]\n"),
            "p.yaml: problem.engines[1]: 'mujoco' is listed twice");
  EXPECT_EQ(ErrorOf("engines: []\n"), "p.yaml: problem.engines: must list an engine");
  EXPECT_EQ(ErrorOf("engines_combine: mean\n"),
            "p.yaml: problem.engines_combine: needs `engines`, a list of engines");
  EXPECT_EQ(ErrorOf("engines: [simbody]\nengines_combine: max\n"),
            "p.yaml: problem.engines_combine: must be worst or mean, got 'max'");
  // Settings one engine refuses are refused for the list, naming both.
  EXPECT_EQ(ErrorOf("engines: [simbody, mujoco]\nenv: {servo_solve: diagonal}\n"),
            "p.yaml: problem.engines[1]: engine mujoco: problem.env.servo_solve: engine mujoco "
            "needs servo_solve coupled");
}

}  // namespace
}  // namespace walkopt
