// What a worker rank does, without a launcher: problems rebuilt from a spec answer requests
// bit for bit as the original does, through the wire format and the worker pool.
#include "study/run/task_server.h"

#include <gtest/gtest.h>

#include <cstring>

#include "env/config_reader.h"
#include "optimizers/rng.h"
#include "problems/registry.h"
#include "study/run/task_scheduler.h"
#include "study/run/worker_pool.h"

namespace walkopt {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The middle of the bounds: a valid gait (its period is positive).
Vector Middle(const Problem& problem) {
  Vector x(static_cast<size_t>(problem.Dimension()));
  for (size_t i = 0; i < x.size(); ++i) x[i] = 0.5 * (problem.Lower()[i] + problem.Upper()[i]);
  return x;
}

YAML::Node WalkingSettings() {
  return YAML::Load(
      "{type: walking, runs: 2, terrain: {type: flat}, episode: {time_limit: 0.5}, "
      "noise: {target_stddev: 0.005}}");
}

std::unique_ptr<Problem> Build(const YAML::Node& node) {
  return MakeProblem(ConfigReader(node, "test", "problem"));
}

TEST(TaskServerTest, ARebuiltWalkingProblemAnswersBitForBit) {
  const std::unique_ptr<Problem> original = Build(WalkingSettings());
  const std::unique_ptr<Problem> rebuilt =
      BuildSpecProblem(FromWire(ToWire(ProblemSpec(original->Settings()))));
  const Vector x = Middle(*original);
  const EvaluationRecord direct = original->Evaluate(x, 77);
  const nlohmann::json answer = FromWire(ToWire(RunRequest(rebuilt.get(), EvaluateRequest(x, 77))));
  const EvaluationRecord remote = RecordFromAnswer(answer);
  EXPECT_TRUE(SameBits(direct.fitness, remote.fitness));
  ASSERT_EQ(direct.runs.size(), remote.runs.size());
  for (size_t r = 0; r < direct.runs.size(); ++r) {
    EXPECT_TRUE(SameBits(direct.runs[r].dx, remote.runs[r].dx));
    EXPECT_EQ(direct.runs[r].end_reason, remote.runs[r].end_reason);
  }
}

// problem.engines travels in the settings: a rank rebuilds the cross-engine evaluation.
TEST(TaskServerTest, ARebuiltCrossEngineProblemAnswersBitForBit) {
  YAML::Node settings = WalkingSettings();
  settings["engines"] = YAML::Load("[simbody, mujoco]");
  const std::unique_ptr<Problem> original = Build(settings);
  const std::unique_ptr<Problem> rebuilt =
      BuildSpecProblem(FromWire(ToWire(ProblemSpec(original->Settings()))));
  const Vector x = Middle(*original);
  const EvaluationRecord direct = original->Evaluate(x, 78);
  const EvaluationRecord remote =
      RecordFromAnswer(FromWire(ToWire(RunRequest(rebuilt.get(), EvaluateRequest(x, 78)))));
  EXPECT_TRUE(SameBits(direct.fitness, remote.fitness));
  ASSERT_EQ(remote.runs.size(), 4u);
  for (size_t r = 0; r < direct.runs.size(); ++r) {
    EXPECT_TRUE(SameBits(direct.runs[r].dx, remote.runs[r].dx));
  }
}

TEST(TaskServerTest, AnEpisodeSpecCarriesTheReplayAdjustments) {
  std::unique_ptr<WalkingProblem> walking =
      WalkingProblem::FromConfig(ConfigReader(WalkingSettings(), "test", "problem"));
  walking->mutable_env_config().terrain.type = "ramp";
  walking->mutable_env_config().episode.max_distance = 3.5;
  walking->set_runs(4);
  const std::unique_ptr<Problem> rebuilt = BuildSpecProblem(EpisodeSpec(*walking));
  auto* copy = dynamic_cast<WalkingProblem*>(rebuilt.get());
  ASSERT_NE(copy, nullptr);
  EXPECT_EQ(copy->env_config().terrain.type, "ramp");
  EXPECT_EQ(copy->env_config().episode.max_distance, 3.5);
  EXPECT_EQ(copy->runs(), 4);
  const std::map<std::string, double> genes = walking->NamedGenes(Middle(*walking));
  const RunRecord direct = walking->RunEpisode(genes, 5);
  const RunRecord remote = RunFromAnswer(RunRequest(rebuilt.get(), EpisodeRequest(genes, 5)));
  EXPECT_TRUE(SameBits(direct.score, remote.score));
}

TEST(TaskServerTest, BadRequestsAreAnswersNotCrashes) {
  const std::unique_ptr<Problem> sphere = MakeTestProblem("sphere", 3);
  const nlohmann::json unknown = RunRequest(sphere.get(), {{"kind", "dance"}, {"seed", 1}});
  EXPECT_TRUE(unknown.contains("error"));
  EXPECT_THROW(RecordFromAnswer(unknown), std::runtime_error);
  EXPECT_TRUE(RunRequest(sphere.get(), EpisodeRequest({}, 1)).contains("error"));
  EXPECT_THROW(BuildSpecProblem(ProblemSpec(YAML::Load("{type: no_such_problem}"))),
               std::exception);
}

TEST(WorkerPoolTest, AnswersEveryTicketAsTheProblemWould) {
  const YAML::Node settings = YAML::Load("{type: rastrigin, dimension: 4, noise_stddev: 0.5}");
  const std::unique_ptr<Problem> direct = Build(settings);
  WorkerPool pool;
  const nlohmann::json ready = pool.SetUp({{"spec", ProblemSpec(settings)}, {"threads", 3}});
  ASSERT_EQ(ready.value("threads", 0), 3) << ready.dump();
  Rng rng(3);
  std::vector<Vector> xs(20, Vector(4));
  for (auto& x : xs) {
    for (double& v : x) v = rng.Uniform(-3, 3);
  }
  for (size_t i = 0; i < xs.size(); ++i) pool.Push(100 + i, EvaluateRequest(xs[i], i));
  std::map<int64_t, double> answers;
  while (answers.size() < xs.size()) {
    if (auto done = pool.WaitForAnswer(5.0)) {
      answers[done->ticket] = RecordFromAnswer(done->answer).fitness;
    } else {
      FAIL() << "no answer within 5 s";
    }
  }
  for (size_t i = 0; i < xs.size(); ++i) {
    EXPECT_TRUE(SameBits(answers.at(100 + i), direct->Evaluate(xs[i], i).fitness)) << i;
  }
  EXPECT_TRUE(pool.SetUp({{"spec", ProblemSpec(YAML::Load("{type: nope}"))}, {"threads", 1}})
                  .contains("error"));
  EXPECT_EQ(pool.threads(), 0);
}

TEST(TaskSchedulerTest, EveryTaskRunsOnceAndErrorsReachTheCaller) {
  std::vector<int> runs(50, 0);
  TaskBatch batch;
  batch.total = 50;
  batch.local_workers = 4;
  batch.run_local = [&](int64_t task, int) { ++runs[static_cast<size_t>(task)]; };
  RunTasks(batch);
  for (int n : runs) EXPECT_EQ(n, 1);
  batch.run_local = [&](int64_t task, int) {
    if (task == 7) throw std::runtime_error("task 7 failed");
  };
  EXPECT_THROW(RunTasks(batch), std::runtime_error);
}

}  // namespace
}  // namespace walkopt
