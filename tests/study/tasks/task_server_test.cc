// What a worker rank does, without a launcher: problems rebuilt from a spec answer requests
// bit for bit as the original does, through the wire format and the worker pool.
#include "study/tasks/task_server.h"

#include <gtest/gtest.h>

#include <cstring>

#include "base/config_reader.h"
#include "optimizers/rng.h"
#include "problems/registry.h"
#include "study/run/config.h"
#include "study/tasks/task_scheduler.h"
#include "study/tasks/worker_pool.h"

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
      BuildSpecProblem(FromWire(ToWire(ProblemSpec(EmitYaml(original->Settings())))));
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
      BuildSpecProblem(FromWire(ToWire(ProblemSpec(EmitYaml(original->Settings())))));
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

TEST(TaskServerTest, BadRequestsAreAnswersNotCrashes) {
  const std::unique_ptr<Problem> sphere = MakeTestProblem("sphere", 3);
  const nlohmann::json unknown = RunRequest(sphere.get(), {{"kind", "dance"}, {"seed", 1}});
  EXPECT_TRUE(unknown.contains("error"));
  EXPECT_THROW(RecordFromAnswer(unknown), std::runtime_error);
  EXPECT_TRUE(RunRequest(nullptr, EvaluateRequest({1, 2, 3}, 1)).contains("error"));
  EXPECT_THROW(BuildSpecProblem(ProblemSpec("{type: no_such_problem}")), std::exception);
  nlohmann::json unregistered = ProblemSpec("{type: sphere, dimension: 3}");
  unregistered["no_such_section"] = nlohmann::json::object();
  EXPECT_THROW(BuildSpecProblem(unregistered), std::invalid_argument);
}

// A registered section builds the problem from the settings and the section; a registered
// kind is answered on the rank's problem.
TEST(TaskServerTest, RegisteredSectionsAndKindsReachTheirHandlers) {
  RegisterSpecSection("test_dimension", [](const ConfigReader& settings, const nlohmann::json& s) {
    YAML::Node node = YAML::Clone(settings.node());
    node["dimension"] = s.at("dimension").get<int>();
    return MakeProblem(ConfigReader(node, "test", "problem"));
  });
  RegisterRequestKind("test_dimension", [](Problem* problem, const nlohmann::json&) {
    return nlohmann::json{{"dimension", problem ? problem->Dimension() : -1}};
  });
  nlohmann::json spec = ProblemSpec("{type: sphere, dimension: 3}");
  spec["test_dimension"] = {{"dimension", 5}};
  const std::unique_ptr<Problem> rebuilt = BuildSpecProblem(FromWire(ToWire(spec)));
  ASSERT_NE(rebuilt, nullptr);
  EXPECT_EQ(rebuilt->Dimension(), 5);
  EXPECT_EQ(RunRequest(rebuilt.get(), {{"kind", "test_dimension"}}).at("dimension"), 5);
  EXPECT_EQ(RunRequest(nullptr, {{"kind", "test_dimension"}}).at("dimension"), -1);
}

TEST(WorkerPoolTest, AnswersEveryTicketAsTheProblemWould) {
  const YAML::Node settings = YAML::Load("{type: rastrigin, dimension: 4, noise_stddev: 0.5}");
  const std::unique_ptr<Problem> direct = Build(settings);
  WorkerPool pool;
  const nlohmann::json ready =
      pool.SetUp({{"spec", ProblemSpec(EmitYaml(settings))}, {"threads", 3}});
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
  EXPECT_TRUE(
      pool.SetUp({{"spec", ProblemSpec("{type: nope}")}, {"threads", 1}}).contains("error"));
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
