#include "study/run/task_server.h"

#include <map>
#include <stdexcept>

#include "env/config_reader.h"
#include "problems/registry.h"
#include "study/run/checkpoint.h"
#include "study/run/config.h"

namespace walkopt {
namespace {

constexpr const char* kSpecFile = "spec from rank 0";

std::map<std::string, RequestHandler>& Handlers() {
  static std::map<std::string, RequestHandler> handlers;
  return handlers;
}

}  // namespace

nlohmann::json ProblemSpec(const YAML::Node& problem_settings) {
  return {{"problem", EmitYaml(problem_settings)}};
}

nlohmann::json EpisodeSpec(const WalkingProblem& problem) {
  const EnvConfig& env = problem.env_config();
  return {{"problem", EmitYaml(problem.settings())},
          {"walking",
           {{"terrain", env.terrain.type},
            {"time_limit", env.episode.time_limit},
            {"max_distance", env.episode.max_distance},
            {"runs", problem.runs()}}}};
}

std::unique_ptr<Problem> BuildSpecProblem(const nlohmann::json& spec) {
  if (!spec.contains("problem")) return nullptr;
  const YAML::Node node = YAML::Load(spec.at("problem").get<std::string>());
  const ConfigReader reader(node, kSpecFile, "problem");
  if (!spec.contains("walking")) return MakeProblem(reader);
  std::unique_ptr<WalkingProblem> walking = WalkingProblem::FromConfig(reader);
  const nlohmann::json& w = spec.at("walking");
  EnvConfig& env = walking->mutable_env_config();
  env.terrain.type = w.at("terrain").get<std::string>();
  env.episode.time_limit = w.at("time_limit").get<double>();
  env.episode.max_distance = w.at("max_distance").get<double>();
  walking->set_runs(w.at("runs").get<int>());
  return walking;
}

nlohmann::json EvaluateRequest(const Vector& x, uint64_t seed) {
  return {{"kind", "evaluate"}, {"x", x}, {"seed", seed}};
}

nlohmann::json EpisodeRequest(const std::map<std::string, double>& genes, uint64_t seed) {
  return {{"kind", "episode"}, {"genes", genes}, {"seed", seed}};
}

void RegisterRequestKind(const std::string& kind, RequestHandler handler) {
  Handlers()[kind] = std::move(handler);
}

nlohmann::json RunRequest(Problem* problem_or_null, const nlohmann::json& request) {
  try {
    const std::string kind = request.at("kind").get<std::string>();
    if (const auto it = Handlers().find(kind); it != Handlers().end()) {
      return it->second(request);
    }
    if (!problem_or_null) throw std::invalid_argument("a '" + kind + "' request needs a problem");
    Problem& problem = *problem_or_null;
    const uint64_t seed = request.at("seed").get<uint64_t>();
    if (kind == "evaluate") {
      EvaluatedPoint point;
      point.x = request.at("x").get<Vector>();
      point.record = problem.Evaluate(point.x, seed);
      return {{"point", ToJson(point)}};
    }
    if (kind == "episode") {
      auto* walking = dynamic_cast<WalkingProblem*>(&problem);
      if (!walking) throw std::invalid_argument("an episode request needs a walking problem");
      EvaluatedPoint point;
      point.record.runs.push_back(
          walking->RunEpisode(request.at("genes").get<std::map<std::string, double>>(), seed));
      return {{"point", ToJson(point)}};
    }
    throw std::invalid_argument("unknown request kind '" + kind + "'");
  } catch (const std::exception& e) {
    return {{"error", e.what()}};
  }
}

EvaluationRecord RecordFromAnswer(const nlohmann::json& answer) {
  if (answer.contains("error")) throw std::runtime_error(answer.at("error").get<std::string>());
  return PointFromJson(answer.at("point")).record;
}

RunRecord RunFromAnswer(const nlohmann::json& answer) {
  EvaluationRecord record = RecordFromAnswer(answer);
  if (record.runs.size() != 1) throw std::runtime_error("an episode answer holds no run");
  return record.runs.front();
}

std::vector<uint8_t> ToWire(const nlohmann::json& message) {
  return nlohmann::json::to_cbor(message);
}

nlohmann::json FromWire(const std::vector<uint8_t>& bytes) {
  return nlohmann::json::from_cbor(bytes);
}

}  // namespace walkopt
