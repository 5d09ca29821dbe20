#include "study/tasks/task_server.h"

#include <map>
#include <stdexcept>

#include "problems/record_json.h"
#include "problems/registry.h"

namespace walkopt {
namespace {

constexpr const char* kSpecFile = "spec from rank 0";

std::map<std::string, SpecBuilder>& SpecBuilders() {
  static std::map<std::string, SpecBuilder> builders;
  return builders;
}

std::map<std::string, RequestHandler>& Handlers() {
  static std::map<std::string, RequestHandler> handlers;
  return handlers;
}

}  // namespace

nlohmann::json ProblemSpec(const std::string& problem_yaml) { return {{"problem", problem_yaml}}; }

std::unique_ptr<Problem> BuildSpecProblem(const nlohmann::json& spec) {
  if (!spec.contains("problem")) return nullptr;
  const YAML::Node node = YAML::Load(spec.at("problem").get<std::string>());
  const ConfigReader reader(node, kSpecFile, "problem");
  for (const auto& [section, value] : spec.items()) {
    if (section == "problem") continue;
    const auto it = SpecBuilders().find(section);
    if (it == SpecBuilders().end()) {
      throw std::invalid_argument("no builder for the spec section '" + section + "'");
    }
    return it->second(reader, value);
  }
  return MakeProblem(reader);
}

nlohmann::json EvaluateRequest(const Vector& x, uint64_t seed) {
  return {{"kind", "evaluate"}, {"x", x}, {"seed", seed}};
}

void RegisterSpecSection(const std::string& section, SpecBuilder builder) {
  SpecBuilders()[section] = std::move(builder);
}

void RegisterRequestKind(const std::string& kind, RequestHandler handler) {
  Handlers()[kind] = std::move(handler);
}

nlohmann::json RunRequest(Problem* problem_or_null, const nlohmann::json& request) {
  try {
    const std::string kind = request.at("kind").get<std::string>();
    if (const auto it = Handlers().find(kind); it != Handlers().end()) {
      return it->second(problem_or_null, request);
    }
    if (kind != "evaluate") throw std::invalid_argument("unknown request kind '" + kind + "'");
    if (!problem_or_null) throw std::invalid_argument("an evaluate request needs a problem");
    const EvaluationRecord record = problem_or_null->Evaluate(request.at("x").get<Vector>(),
                                                              request.at("seed").get<uint64_t>());
    return {{"record", record}};
  } catch (const std::exception& e) {
    return {{"error", e.what()}};
  }
}

EvaluationRecord RecordFromAnswer(const nlohmann::json& answer) {
  if (answer.contains("error")) throw std::runtime_error(answer.at("error").get<std::string>());
  return answer.at("record").get<EvaluationRecord>();
}

std::vector<uint8_t> ToWire(const nlohmann::json& message) {
  return nlohmann::json::to_cbor(message);
}

nlohmann::json FromWire(const std::vector<uint8_t>& bytes) {
  return nlohmann::json::from_cbor(bytes);
}

}  // namespace walkopt
