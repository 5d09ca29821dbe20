// A replay's episodes on another rank, without a launcher: the adjusted walking problem is
// rebuilt from its spec and answers an episode request bit for bit as the original runs it.
#include "study/walking/episode_requests.h"

#include <gtest/gtest.h>

#include <cstring>

#include "base/config_reader.h"
#include "problems/registry.h"
#include "study/tasks/task_server.h"

namespace walkopt {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::unique_ptr<WalkingProblem> AdjustedWalkingProblem() {
  const YAML::Node settings = YAML::Load(
      "{type: walking, runs: 2, terrain: {type: flat}, episode: {time_limit: 0.5}, "
      "noise: {target_stddev: 0.005}}");
  std::unique_ptr<WalkingProblem> walking =
      WalkingProblem::FromConfig(ConfigReader(settings, "test", "problem"));
  walking->mutable_env_config().terrain.type = "ramp";
  walking->mutable_env_config().episode.max_distance = 3.5;
  walking->set_runs(4);
  return walking;
}

std::map<std::string, double> MiddleGenes(const WalkingProblem& problem) {
  Vector x(static_cast<size_t>(problem.Dimension()));
  for (size_t i = 0; i < x.size(); ++i) x[i] = 0.5 * (problem.Lower()[i] + problem.Upper()[i]);
  return problem.NamedGenes(x);
}

TEST(EpisodeRequestsTest, AnEpisodeSpecCarriesTheReplayAdjustments) {
  RegisterEpisodeRequests();
  const std::unique_ptr<WalkingProblem> walking = AdjustedWalkingProblem();
  const std::unique_ptr<Problem> rebuilt =
      BuildSpecProblem(FromWire(ToWire(EpisodeSpec(*walking))));
  auto* copy = dynamic_cast<WalkingProblem*>(rebuilt.get());
  ASSERT_NE(copy, nullptr);
  EXPECT_EQ(copy->env_config().terrain.type, "ramp");
  EXPECT_EQ(copy->env_config().episode.max_distance, 3.5);
  EXPECT_EQ(copy->runs(), 4);
  const std::map<std::string, double> genes = MiddleGenes(*walking);
  const RunRecord direct = walking->RunEpisode(genes, 5);
  const RunRecord remote =
      RunFromAnswer(FromWire(ToWire(RunRequest(rebuilt.get(), EpisodeRequest(genes, 5)))));
  EXPECT_TRUE(SameBits(direct.score, remote.score));
  EXPECT_EQ(direct.end_reason, remote.end_reason);
}

TEST(EpisodeRequestsTest, AnEpisodeOnAnotherProblemIsAnError) {
  RegisterEpisodeRequests();
  const std::unique_ptr<Problem> sphere = MakeTestProblem("sphere", 3);
  const nlohmann::json answer = RunRequest(sphere.get(), EpisodeRequest({}, 1));
  ASSERT_TRUE(answer.contains("error"));
  EXPECT_THROW(RunFromAnswer(answer), std::runtime_error);
  EXPECT_TRUE(RunRequest(nullptr, EpisodeRequest({}, 1)).contains("error"));
}

}  // namespace
}  // namespace walkopt
