// problem.objective_weights and the speed_gap objective of the walking problem: the fitness of
// a real (short) evaluation is the declared weighted sum of its minimised objectives, which are
// all still recorded; bad weights and target speeds are one line naming the key.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "problems/individual.h"
#include "problems/walking_objectives.h"
#include "problems/walking_problem.h"
#include "tests/problems/config_error_of.h"

namespace walkopt {
namespace {

std::string ErrorOf(const std::string& yaml) {
  return ConfigErrorOf(
      [&] { WalkingProblem::FromConfig(ConfigReader(YAML::Load(yaml), "s.yaml", "problem")); });
}

// The flat record (its physics, noise and genome), 2 runs of 2 s, with `keys` added.
std::unique_ptr<WalkingProblem> RecordProblem(const std::string& keys, std::vector<double>& x) {
  const Individual ind = LoadIndividual(std::string(WALKOPT_SOURCE_DIR) +
                                        "/configs/gaits/cmaes_flat_coupled_many.yaml");
  YAML::Node node = YAML::Clone(ind.problem);
  node["runs"] = 2;
  node["episode"]["time_limit"] = 2.0;
  for (const auto& kv : YAML::Load(keys)) node[kv.first.as<std::string>()] = kv.second;
  auto p = WalkingProblem::FromConfig(ConfigReader(node, "s.yaml", "problem"));
  x = p->genome().Compress(ind.genes);
  return p;
}

TEST(WalkingObjectiveWeightsTest, FitnessIsTheWeightedSumOfTheMinimisedObjectives) {
  std::vector<double> x;
  auto p = RecordProblem(
      "{objectives: [cost_of_transport, speed_gap, speed], objective_weights: [1, 10, 2], "
      "target_speed: 0.45}",
      x);
  EXPECT_EQ(p->sense(), Sense::kMinimize);  // a weighted sum is minimised
  EXPECT_EQ(p->NumObjectives(), 3);
  EXPECT_EQ(p->ObjectiveSenses()[2], Sense::kMaximize);
  EXPECT_EQ(p->ObjectiveWeights(), (std::vector<double>{1, 10, 2}));
  const EvaluationRecord r = p->Evaluate(x, 7);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.objectives.size(), 3u);
  double speed = 0;
  for (const RunRecord& run : r.runs) {
    ASSERT_FALSE(run.fell);  // the record walks 2 s without falling
    speed += run.dx / run.duration_s / 2;
  }
  EXPECT_DOUBLE_EQ(r.objectives[2], speed);
  EXPECT_GT(speed, 0.3);
  EXPECT_DOUBLE_EQ(r.objectives[1], std::abs(speed - 0.45));
  EXPECT_GT(r.objectives[0], 0.1);
  // The maximised speed enters negated.
  EXPECT_DOUBLE_EQ(r.fitness, r.objectives[0] + 10 * r.objectives[1] - 2 * r.objectives[2]);
  EXPECT_TRUE(r.residuals.empty());  // the score's residuals do not describe the sum
  EXPECT_EQ(p->CloneWalking()->Evaluate(x, 7).fitness, r.fitness);
  // What a multi-objective optimizer gets: the objectives minimised, unweighted.
  EXPECT_EQ(MinimizedObjectives(p->ObjectiveSenses(), r),
            (std::vector<double>{r.objectives[0], r.objectives[1], -r.objectives[2]}));

  // The same objectives unweighted: the fitness is the first, the objectives the same.
  auto plain = RecordProblem(
      "{objectives: [cost_of_transport, speed_gap, speed], "
      "target_speed: 0.45}",
      x);
  const EvaluationRecord u = plain->Evaluate(x, 7);
  EXPECT_EQ(u.objectives, r.objectives);
  EXPECT_EQ(u.fitness, u.objectives[0]);
  EXPECT_TRUE(plain->ObjectiveWeights().empty());
}

TEST(WalkingObjectiveWeightsTest, AFailedEvaluationIsTheWorstWeightedFitness) {
  std::vector<double> x;
  auto p = RecordProblem("{objectives: [cost_of_transport, speed], objective_weights: [1, 1]}", x);
  const EvaluationRecord r = p->Evaluate({1.0}, 1);  // the wrong size
  EXPECT_FALSE(r.error.empty());
  EXPECT_EQ(r.fitness, p->WorstFitness());
  EXPECT_TRUE(std::isfinite(r.fitness));
  EXPECT_GT(r.fitness, 1e300);
}

TEST(WalkingObjectiveWeightsTest, BadWeightsAreOneLineNamingTheKey) {
  const std::string two = "{type: walking, objectives: [speed, drift], ";
  EXPECT_EQ(ErrorOf(two + "objective_weights: [1]}"),
            "s.yaml: problem.objective_weights: has 1 values; 2 objectives are listed");
  // Not finite: refused where the list is read, naming the element.
  EXPECT_EQ(ErrorOf(two + "objective_weights: [1, .nan]}"),
            "s.yaml: problem.objective_weights[1]: expected a number, got '.nan'");
  EXPECT_EQ(ErrorOf(two + "objective_weights: [.inf, 1]}"),
            "s.yaml: problem.objective_weights[0]: expected a number, got '.inf'");
  EXPECT_EQ(ErrorOf(two + "objective_weights: [1, -1]}"),
            "s.yaml: problem.objective_weights: holds a negative weight");
  EXPECT_EQ(ErrorOf(two + "objective_weights: [0, 0]}"),
            "s.yaml: problem.objective_weights: are all 0");
  EXPECT_NE(ErrorOf(two + "objective_weights: [1, ten]}").find("problem.objective_weights"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("{type: walking, objectives: [speed], objective_weights: [2]}"),
            "s.yaml: problem.objective_weights: needs two or more objectives (one is scored as it "
            "is)");
  EXPECT_EQ(ErrorOf("{type: walking, objective_weights: [1, 2]}"),
            "s.yaml: problem.objective_weights: needs `objectives`, a list of objective names");
}

TEST(WalkingObjectiveWeightsTest, SpeedGapNeedsATargetSpeed) {
  EXPECT_EQ(ErrorOf("{type: walking, objectives: [cost_of_transport, speed_gap]}"),
            "s.yaml: problem.target_speed: is required by the objective speed_gap (m/s)");
  EXPECT_EQ(ErrorOf("{type: walking, objectives: [speed_gap], target_speed: 0}"),
            "s.yaml: problem.target_speed: must be in (0, 10] m/s");
  EXPECT_EQ(ErrorOf("{type: walking, objectives: [speed], target_speed: 0.45}"),
            "s.yaml: problem.target_speed: needs the objective speed_gap in `objectives`");
  EXPECT_EQ(ErrorOf("{type: walking, target_speed: 0.45}"),
            "s.yaml: problem.target_speed: needs `objectives`, a list of objective names");
  EXPECT_EQ(ErrorOf("{type: walking, objectives: [speed_gap], target_speed: 0.45}"), "");
  // A run that fell counts its whole time limit, as `speed` does.
  RunRecord fell;
  fell.duration_s = 2;
  fell.dx = 1;
  fell.fell = true;
  EXPECT_DOUBLE_EQ(WalkingObjectiveValue("speed_gap", {fell}, 0, 10, 0.45), 0.35);
}

}  // namespace
}  // namespace walkopt
