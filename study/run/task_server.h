#ifndef WALKOPT_STUDY_RUN_TASK_SERVER_H_
#define WALKOPT_STUDY_RUN_TASK_SERVER_H_

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "optimizers/types.h"
#include "problems/problem.h"
#include "problems/walking_problem.h"

namespace walkopt {

// The work a rank other than 0 does, as data: a spec from which it rebuilds the problem, and
// requests (one evaluation, or one walking episode) it answers. Free of MPI, so the wire
// format lives in one place and is tested without a launcher. Doubles travel as CBOR binary
// floats, so a record comes back bit for bit.

// A problem rebuilt from its resolved settings (a study's config.yaml `problem:`).
nlohmann::json ProblemSpec(const YAML::Node& problem_settings);
// A walking problem as `study replay` adjusted it (terrain, time limit, distance cap).
nlohmann::json EpisodeSpec(const WalkingProblem& problem);
// Throws ConfigError when the spec no longer builds (a file missing on this node).
std::unique_ptr<Problem> BuildSpecProblem(const nlohmann::json& spec);

nlohmann::json EvaluateRequest(const Vector& x, uint64_t seed);
nlohmann::json EpisodeRequest(const std::map<std::string, double>& genes, uint64_t seed);

// Answers one request on `problem` (the calling thread's own clone of the spec's problem;
// null for a spec without one). Exceptions become {"error": what}, so one bad request does
// not take a rank down.
nlohmann::json RunRequest(Problem* problem, const nlohmann::json& request);

// More kinds of request, answered without the spec's problem (whole `study bench` runs).
// Registered by the program before it serves (study/cli/main.cc), on every rank alike.
using RequestHandler = std::function<nlohmann::json(const nlohmann::json& request)>;
void RegisterRequestKind(const std::string& kind, RequestHandler handler);

// Read back from an answer; throw std::runtime_error for an answer that carries an error.
EvaluationRecord RecordFromAnswer(const nlohmann::json& answer);
RunRecord RunFromAnswer(const nlohmann::json& answer);

std::vector<uint8_t> ToWire(const nlohmann::json& message);
nlohmann::json FromWire(const std::vector<uint8_t>& bytes);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_TASK_SERVER_H_
