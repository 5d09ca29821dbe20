#include "study/benchmark/bench_jobs.h"

#include <stdexcept>

#include "base/config_reader.h"
#include "optimizers/pareto.h"
#include "optimizers/registry.h"
#include "problems/registry.h"
#include "study/run/config.h"
#include "study/tasks/task_server.h"

namespace walkopt {
namespace {

constexpr const char* kKind = "bench_job";

nlohmann::json ToJson(const BenchRun& r) {
  nlohmann::json trace = nlohmann::json::array();
  for (const TracePoint& t : r.trace) trace.push_back({t.evaluation, t.best});
  return {{"optimizer", r.optimizer},
          {"problem", r.problem},
          {"dimension", r.dimension},
          {"seed", r.seed},
          {"best_fitness", r.best_fitness},
          {"evaluations", r.evaluations},
          {"evals_to_target", r.evals_to_target ? nlohmann::json(*r.evals_to_target) : nullptr},
          {"stop_reason", ToString(r.stop_reason)},
          {"wall_seconds", r.wall_seconds},
          {"message", r.message},
          {"trace", trace},
          {"hypervolume", r.hypervolume ? nlohmann::json(*r.hypervolume) : nullptr}};
}

nlohmann::json AnswerJob(const nlohmann::json& request) {
  BenchProblem problem;
  problem.label = request.at("label").get<std::string>();
  if (!request.at("target").is_null()) problem.target = request.at("target").get<double>();
  if (!request.at("start").is_null()) problem.start = request.at("start").get<Vector>();
  const YAML::Node node = YAML::Load(request.at("problem").get<std::string>());
  problem.problem = MakeProblem(ConfigReader(node, "bench job from rank 0", "problem"));
  BenchOptimizer optimizer;
  optimizer.label = request.at("optimizer_label").get<std::string>();
  optimizer.name = request.at("optimizer").get<std::string>();
  optimizer.params = request.at("params");
  const BenchRun run = RunBenchJob(problem, optimizer, request.at("seed").get<uint64_t>(),
                                   request.at("max_evaluations").get<int64_t>(),
                                   request.at("stop_at_target").get<bool>(), 1);
  return {{"run", ToJson(run)}};
}

}  // namespace

BenchRun RunBenchJob(const BenchProblem& problem, const BenchOptimizer& spec, uint64_t seed,
                     int64_t max_evaluations, bool stop_at_target, int eval_threads) {
  BenchRun row;
  row.optimizer = spec.label;
  row.problem = problem.label;
  row.dimension = problem.problem->Dimension();
  row.seed = seed;
  StudyConfig config;
  config.name = spec.label + " on " + problem.label;
  config.seed = seed;
  config.threads = eval_threads;
  config.problem = problem.problem;
  config.problem_node = problem.settings;
  config.optimizer_name = spec.name;
  config.optimizer_params = spec.params;
  config.start_point = problem.start;
  config.max_evaluations = max_evaluations;
  if (stop_at_target) config.target_fitness = problem.target;
  std::optional<double> objective_target;
  if (problem.target) {
    objective_target = MinimizedObjective(problem.problem->sense(), *problem.target);
  }
  try {
    TracedRun run = RunTraced(config);
    row.best_fitness = run.best_fitness;
    row.evaluations = run.result.evaluations;
    row.stop_reason = run.result.stop_reason;
    row.wall_seconds = run.result.wall_seconds;
    row.message = run.result.message;
    if (objective_target) row.evals_to_target = EvaluationsToTarget(run.trace, *objective_target);
    // A failed run's front is not a result at budget.
    if (problem.problem->NumObjectives() > 1 && !run.result.front.empty() &&
        run.result.stop_reason != StopReason::kFailure) {
      std::vector<Vector> front;
      for (const ParetoPoint& p : run.result.front) front.push_back(p.f);
      row.hypervolume = Hypervolume(front, problem.problem->ReferencePoint());
    }
    row.trace = std::move(run.trace);
  } catch (const std::exception& e) {
    row.stop_reason = StopReason::kFailure;
    row.message = e.what();
    row.best_fitness = problem.problem->WorstFitness();
  }
  return row;
}

nlohmann::json BenchJobRequest(const BenchProblem& problem, const BenchOptimizer& optimizer,
                               uint64_t seed, int64_t max_evaluations, bool stop_at_target) {
  return {{"kind", kKind},
          {"label", problem.label},
          {"target", problem.target ? nlohmann::json(*problem.target) : nullptr},
          {"start", problem.start ? nlohmann::json(*problem.start) : nullptr},
          {"problem", EmitYaml(problem.settings)},
          {"optimizer_label", optimizer.label},
          {"optimizer", optimizer.name},
          {"params", optimizer.params},
          {"seed", seed},
          {"max_evaluations", max_evaluations},
          {"stop_at_target", stop_at_target}};
}

BenchRun BenchRunFromAnswer(const nlohmann::json& answer) {
  if (answer.contains("error")) throw std::runtime_error(answer.at("error").get<std::string>());
  const nlohmann::json& j = answer.at("run");
  BenchRun r;
  r.optimizer = j.at("optimizer").get<std::string>();
  r.problem = j.at("problem").get<std::string>();
  r.dimension = j.at("dimension").get<int>();
  r.seed = j.at("seed").get<uint64_t>();
  r.best_fitness = j.at("best_fitness").get<double>();
  r.evaluations = j.at("evaluations").get<int64_t>();
  if (!j.at("evals_to_target").is_null())
    r.evals_to_target = j.at("evals_to_target").get<int64_t>();
  r.stop_reason =
      StopReasonFromString(j.at("stop_reason").get<std::string>()).value_or(StopReason::kNone);
  r.wall_seconds = j.at("wall_seconds").get<double>();
  r.message = j.at("message").get<std::string>();
  for (const auto& t : j.at("trace"))
    r.trace.push_back({t.at(0).get<int64_t>(), t.at(1).get<double>()});
  if (j.contains("hypervolume") && !j.at("hypervolume").is_null()) {
    r.hypervolume = j.at("hypervolume").get<double>();
  }
  return r;
}

void RegisterBenchRequests() {
  RegisterRequestKind(kKind,
                      [](Problem*, const nlohmann::json& request) { return AnswerJob(request); });
}

}  // namespace walkopt
