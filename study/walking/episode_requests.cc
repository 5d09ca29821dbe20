#include "study/walking/episode_requests.h"

#include <stdexcept>

#include "problems/record_json.h"
#include "study/run/config.h"
#include "study/tasks/task_server.h"

namespace walkopt {
namespace {

constexpr const char* kSection = "walking";
constexpr const char* kKind = "episode";

std::unique_ptr<Problem> BuildEpisodeProblem(const ConfigReader& settings,
                                             const nlohmann::json& section) {
  std::unique_ptr<WalkingProblem> walking = WalkingProblem::FromConfig(settings);
  EnvConfig& env = walking->mutable_env_config();
  env.terrain.type = section.at("terrain").get<std::string>();
  env.episode.time_limit = section.at("time_limit").get<double>();
  env.episode.max_distance = section.at("max_distance").get<double>();
  walking->set_runs(section.at("runs").get<int>());
  return walking;
}

nlohmann::json AnswerEpisode(Problem* problem, const nlohmann::json& request) {
  auto* walking = dynamic_cast<WalkingProblem*>(problem);
  if (!walking) throw std::invalid_argument("an episode request needs a walking problem");
  EvaluationRecord record;
  record.runs.push_back(
      walking->RunEpisode(request.at("genes").get<std::map<std::string, double>>(),
                          request.at("seed").get<uint64_t>(), request.value("run", 0)));
  return {{"record", record}};
}

}  // namespace

nlohmann::json EpisodeSpec(const WalkingProblem& problem) {
  const EnvConfig& env = problem.env_config();
  return {{"problem", EmitYaml(problem.settings())},
          {kSection,
           {{"terrain", env.terrain.type},
            {"time_limit", env.episode.time_limit},
            {"max_distance", env.episode.max_distance},
            {"runs", problem.runs()}}}};
}

nlohmann::json EpisodeRequest(const std::map<std::string, double>& genes, uint64_t seed, int run) {
  return {{"kind", kKind}, {"genes", genes}, {"seed", seed}, {"run", run}};
}

RunRecord RunFromAnswer(const nlohmann::json& answer) {
  EvaluationRecord record = RecordFromAnswer(answer);
  if (record.runs.size() != 1) throw std::runtime_error("an episode answer holds no run");
  return record.runs.front();
}

void RegisterEpisodeRequests() {
  RegisterSpecSection(kSection, BuildEpisodeProblem);
  RegisterRequestKind(kKind, AnswerEpisode);
}

}  // namespace walkopt
