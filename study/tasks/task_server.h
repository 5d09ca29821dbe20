#ifndef WALKOPT_STUDY_TASKS_TASK_SERVER_H_
#define WALKOPT_STUDY_TASKS_TASK_SERVER_H_

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/config_reader.h"
#include "optimizers/types.h"
#include "problems/problem.h"

namespace walkopt {

// The work a rank other than 0 does, as data: a spec from which it rebuilds the problem, and
// requests (one evaluation, or a kind registered below) it answers. Free of MPI, so the wire
// format lives in one place and is tested without a launcher. Doubles travel as CBOR binary
// floats, so a record comes back bit for bit.

// A problem rebuilt from its resolved settings as YAML text (a study's config.yaml `problem:`,
// EmitYaml in study/run/config.h, which keeps quoted scalars quoted).
nlohmann::json ProblemSpec(const std::string& problem_yaml);
// Throws ConfigError when the spec no longer builds (a file missing on this node), and
// std::invalid_argument for a section no builder is registered for.
std::unique_ptr<Problem> BuildSpecProblem(const nlohmann::json& spec);

nlohmann::json EvaluateRequest(const Vector& x, uint64_t seed);

// Answers one request on `problem` (the calling thread's own clone of the spec's problem;
// null for a spec without one): an evaluation as {"record": its EvaluationRecord in the one
// JSON form, problems/record_json.h}. Exceptions become {"error": what}, so one bad request
// does not take a rank down.
nlohmann::json RunRequest(Problem* problem, const nlohmann::json& request);

// What the code above the run engine adds to the wire, registered by the program before it
// serves (study/cli/main.cc), on every rank alike:
// - a spec section next to `problem`, whose builder makes the problem from the settings and
//   the section (a replay's adjusted walking problem, study/walking/episode_requests.h);
// - a request kind, answered on the rank's problem (null when the spec had none: whole
//   `study bench` runs need none).
using SpecBuilder = std::function<std::unique_ptr<Problem>(const ConfigReader& problem_settings,
                                                           const nlohmann::json& section)>;
void RegisterSpecSection(const std::string& section, SpecBuilder builder);
using RequestHandler =
    std::function<nlohmann::json(Problem* problem_or_null, const nlohmann::json& request)>;
void RegisterRequestKind(const std::string& kind, RequestHandler handler);

// Read back from an answer; throws std::runtime_error for an answer that carries an error.
EvaluationRecord RecordFromAnswer(const nlohmann::json& answer);

std::vector<uint8_t> ToWire(const nlohmann::json& message);
nlohmann::json FromWire(const std::vector<uint8_t>& bytes);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_TASKS_TASK_SERVER_H_
