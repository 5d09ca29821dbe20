// problem.objectives of the walking problem: each objective from the runs of a real (short)
// evaluation, in its own sense; the fitness is the first; bad names are one line naming the key.

#include "problems/walking_objectives.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "problems/individual.h"
#include "problems/walking_problem.h"
#include "tests/problems/config_error_of.h"

namespace walkopt {
namespace {

std::unique_ptr<WalkingProblem> FromYaml(const std::string& yaml) {
  return WalkingProblem::FromConfig(ConfigReader(YAML::Load(yaml), "s.yaml", "problem"));
}

std::string ErrorOf(const std::string& yaml) {
  return ConfigErrorOf([&] { FromYaml(yaml); });
}

// The flat record (its physics, noise and genome), 2 runs of 2 s, scored by `objectives`.
const char* kRecord = "/configs/gaits/cmaes_flat_coupled_many.yaml";

std::unique_ptr<WalkingProblem> RecordProblem(const std::string& objectives,
                                              std::vector<double>& x) {
  const Individual ind = LoadIndividual(std::string(WALKOPT_SOURCE_DIR) + kRecord);
  YAML::Node node = YAML::Clone(ind.problem);
  node["runs"] = 2;
  node["episode"]["time_limit"] = 2.0;
  node["objectives"] = YAML::Load(objectives);
  auto p = WalkingProblem::FromConfig(ConfigReader(node, "s.yaml", "problem"));
  x = p->genome().Compress(ind.genes);
  return p;
}

TEST(WalkingObjectivesTest, EveryObjectiveFromTheRunsInItsOwnSense) {
  std::vector<double> x;
  auto p = RecordProblem("[speed, cost_of_transport, score, distance, drift, fall_share]", x);
  ASSERT_EQ(p->NumObjectives(), 6);
  EXPECT_EQ(p->sense(), Sense::kMaximize);
  const std::vector<Sense> senses = p->ObjectiveSenses();
  EXPECT_EQ(senses[1], Sense::kMinimize);
  EXPECT_EQ(senses[2], Sense::kMaximize);
  // Defaults in the objectives' units, minimised: -0 speed, 5 cost, -0 score, ...
  EXPECT_EQ(p->ReferencePoint(), (std::vector<double>{-0.0, 5.0, -0.0, -0.0, 1.0, 1.0}));

  const EvaluationRecord r = p->Evaluate(x, 7);
  ASSERT_EQ(r.objectives.size(), 6u);
  ASSERT_EQ(r.runs.size(), 2u);
  EXPECT_EQ(r.fitness, r.objectives[0]);
  double speed = 0, score = 0, distance = 0, drift = 0, falls = 0, work = 0, dx = 0;
  for (const RunRecord& run : r.runs) {
    EXPECT_GT(run.work_positive, 0.5);  // a walking gait's servos work
    EXPECT_GT(run.work_negative, 0.0);
    EXPECT_GT(run.weight, 40.0);
    ASSERT_FALSE(run.fell);  // the record walks 2 s without falling
    speed += run.dx / run.duration_s / 2;
    score += run.score / 2;
    distance += run.distance / 2;
    drift += std::abs(run.dy) / 2;
    falls += run.fell ? 0.5 : 0.0;
    work += run.work_positive + run.work_negative;
    dx += run.dx;
  }
  EXPECT_DOUBLE_EQ(r.objectives[0], speed);
  // Runs that last their time limit: the work over weight times the forward distance.
  EXPECT_NEAR(r.objectives[1], work / (r.runs[0].weight * std::max(dx, 0.2)), 1e-9);
  EXPECT_DOUBLE_EQ(r.objectives[2], score);
  EXPECT_DOUBLE_EQ(r.objectives[3], distance);
  EXPECT_DOUBLE_EQ(r.objectives[4], drift);
  EXPECT_DOUBLE_EQ(r.objectives[5], falls);
  const EvaluationRecord again = p->CloneWalking()->Evaluate(x, 7);
  EXPECT_EQ(again.objectives, r.objectives);  // a clone scores the same, bit for bit
}

TEST(WalkingObjectivesTest, AFallCostsItsWholeTimeLimit) {
  RunRecord walked, fell;
  walked.duration_s = 10;
  walked.dx = 5;
  walked.work_positive = 40;
  walked.weight = 50;
  fell = walked;
  fell.duration_s = 2;
  fell.dx = 1;
  fell.work_positive = 8;
  fell.fell = true;
  // Walking 0.5 m/s at 4 W; the same gait falling after 2 s: 1 m in 10 s, at the same 4 W.
  EXPECT_DOUBLE_EQ(WalkingSpeed({walked}, 10), 0.5);
  EXPECT_DOUBLE_EQ(WalkingSpeed({fell}, 10), 0.1);
  EXPECT_DOUBLE_EQ(CostOfTransport({walked}, 10), 40.0 / (50 * 5));
  EXPECT_DOUBLE_EQ(CostOfTransport({fell}, 10), 4.0 / (50 * 0.1));
  RunRecord still = walked;
  still.dx = 0;
  still.work_positive = 1;
  EXPECT_DOUBLE_EQ(CostOfTransport({still}, 10), 0.1 / (50 * 0.01));  // 0.1 m per time limit
}

TEST(WalkingObjectivesTest, OneObjectiveScoresByIt) {
  std::vector<double> x;
  auto p = RecordProblem("[drift]", x);
  EXPECT_EQ(p->NumObjectives(), 1);
  EXPECT_EQ(p->sense(), Sense::kMinimize);
  const EvaluationRecord r = p->Evaluate(x, 1);
  EXPECT_TRUE(r.objectives.empty());
  EXPECT_DOUBLE_EQ(r.fitness, (std::abs(r.runs[0].dy) + std::abs(r.runs[1].dy)) / 2);
  EXPECT_TRUE(r.residuals.empty());  // the score's residuals do not describe drift
}

TEST(WalkingObjectivesTest, BadNamesAreOneLineNamingTheKey) {
  EXPECT_EQ(ErrorOf("{type: walking, objectives: [speed, energy]}"),
            "s.yaml: problem.objectives[1]: unknown objective 'energy'; known: score, distance, "
            "speed, cost_of_transport, drift, fall_share, speed_gap");
  EXPECT_NE(ErrorOf("{type: walking, objectives: [sped]}").find("did you mean 'speed'?"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("{type: walking, objectives: [speed, speed]}"),
            "s.yaml: problem.objectives[1]: 'speed' is listed twice");
  EXPECT_EQ(ErrorOf("{type: walking, objectives: []}"),
            "s.yaml: problem.objectives: must list at least one objective");
  EXPECT_EQ(ErrorOf("{type: walking, objectives: [speed, drift], reference_point: [0]}"),
            "s.yaml: problem.reference_point: has 1 values; 2 objectives are listed");
  EXPECT_EQ(ErrorOf("{type: walking, reference_point: [0, 1]}"),
            "s.yaml: problem.reference_point: needs `objectives`, a list of objective names");
}

}  // namespace
}  // namespace walkopt
