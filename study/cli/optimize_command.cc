// `study optimize`: one optimizer on one test problem, configured from flags alone.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "base/config_reader.h"
#include "optimizers/registry.h"
#include "problems/registry.h"
#include "study/benchmark/bench.h"
#include "study/cli/commands.h"

namespace walkopt {
namespace {

struct OptimizeArgs {
  bool list = false;
  std::string problem;
  std::string dim = "10";
  std::string optimizer;
  std::string seed = "1";
  std::string max_evals = "10000";
  std::string target;
  std::string noise = "0";
  std::string params = "{}";
  std::string threads = "1";
  std::string x0;
  std::string sigma0;
  bool json = false;
};

// Flags are parsed here rather than by CLI11 so that a bad value gives one line naming it.
int64_t ParseInt(const std::string& flag, const std::string& text, int64_t min, int64_t max) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0) {
    throw ConfigError(flag + ": expected an integer, got '" + text + "'");
  }
  if (v < min || v > max) {
    throw ConfigError(flag + ": must be " + std::to_string(min) + " .. " + std::to_string(max) +
                      ", got " + text);
  }
  return v;
}

double ParseDouble(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    throw ConfigError(flag + ": expected a finite number, got '" + text + "'");
  }
  return v;
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string Suggest(const std::string& name, const std::vector<std::string>& names) {
  const std::string s = SuggestKey(name, names);
  return s.empty() ? "" : " (did you mean '" + s + "'?)";
}

// --x0: one number for every coordinate, or a JSON list of `dim` numbers, inside the bounds.
Vector ParseStart(const std::string& text, const Problem& problem) {
  const int dim = problem.Dimension();
  Vector x;
  char* end = nullptr;
  const double scalar = std::strtod(text.c_str(), &end);
  if (!text.empty() && *end == '\0') {
    x.assign(dim, scalar);
  } else {
    nlohmann::json list;
    try {
      list = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception&) {
      throw ConfigError("--x0: expected a number or a JSON list of numbers, got '" + text + "'");
    }
    if (!list.is_array() || static_cast<int>(list.size()) != dim) {
      throw ConfigError("--x0: expected a number or a list of " + std::to_string(dim) +
                        " numbers, got '" + text + "'");
    }
    for (const nlohmann::json& v : list) {
      if (!v.is_number()) throw ConfigError("--x0: expected numbers, got " + v.dump());
      x.push_back(v.get<double>());
    }
  }
  const Vector lower = problem.Lower(), upper = problem.Upper();
  for (int i = 0; i < dim; ++i) {
    if (!std::isfinite(x[i]) || x[i] < lower[i] || x[i] > upper[i]) {
      throw ConfigError("--x0: coordinate " + std::to_string(i) + " = " + FormatDouble(x[i]) +
                        " is outside the bounds [" + FormatDouble(lower[i]) + ", " +
                        FormatDouble(upper[i]) + "]");
    }
  }
  return x;
}

// --sigma0 is in the problem's units, as in pycma; cmaes takes it relative to each
// coordinate's range, which is one number only when all ranges are equal.
void SetSigma0(const std::string& text, const std::string& optimizer, const Problem& problem,
               nlohmann::json& params) {
  const double sigma0 = ParseDouble("--sigma0", text);
  if (sigma0 <= 0) throw ConfigError("--sigma0: must be > 0, got " + text);
  if (optimizer != "cmaes") throw ConfigError("--sigma0: only cmaes has an initial step size");
  if (params.contains("sigma0")) throw ConfigError("--sigma0: also given in --params");
  const Vector lower = problem.Lower(), upper = problem.Upper();
  const double width = upper[0] - lower[0];
  for (size_t i = 1; i < lower.size(); ++i) {
    if (upper[i] - lower[i] != width) {
      throw ConfigError(
          "--sigma0: needs equal ranges in every coordinate; use --params "
          "'{\"sigma0\": ...}' (relative to each range)");
    }
  }
  params["sigma0"] = sigma0 / width;
}

void ListOptimizers() {
  for (const std::string& name : OptimizerNames()) {
    const std::string description = DescribeOptimizer(name);
    if (description.rfind(name, 0) == 0) {
      std::cout << description << "\n";
    } else {
      std::cout << name << "  " << description << "\n";
    }
  }
}

// The flags as a study of one test function, validated (no results folder is written).
StudyConfig OptimizeConfig(const OptimizeArgs& args) {
  if (args.problem.empty()) throw ConfigError("--problem: required (a test function name)");
  if (args.optimizer.empty()) throw ConfigError("--optimizer: required (see --list)");
  const std::vector<std::string> problems = TestProblemNames();
  if (args.problem == "walking") {
    throw ConfigError("--problem: 'walking' needs a study config: use study run CONFIG");
  }
  if (std::find(problems.begin(), problems.end(), args.problem) == problems.end()) {
    throw ConfigError("--problem: unknown test problem '" + args.problem + "'" +
                      Suggest(args.problem, problems) + "; known: " + Join(problems));
  }
  const std::vector<std::string> optimizers = OptimizerNames();
  if (std::find(optimizers.begin(), optimizers.end(), args.optimizer) == optimizers.end()) {
    throw ConfigError("--optimizer: unknown optimizer '" + args.optimizer + "'" +
                      Suggest(args.optimizer, optimizers) + "; see study optimize --list");
  }
  if (IsMultiObjectiveOptimizer(args.optimizer)) {
    throw ConfigError("--optimizer: '" + args.optimizer +
                      "' needs a problem with at least 2 objectives; the test functions have 1");
  }
  StudyConfig config;
  config.name = args.optimizer + " on " + args.problem;
  const int dim = static_cast<int>(ParseInt("--dim", args.dim, 1, 100000));
  config.seed =
      static_cast<uint64_t>(ParseInt("--seed", args.seed, 0, std::numeric_limits<int64_t>::max()));
  config.max_evaluations =
      ParseInt("--max-evals", args.max_evals, 1, std::numeric_limits<int64_t>::max());
  const double noise = ParseDouble("--noise", args.noise);
  if (noise < 0) throw ConfigError("--noise: must be >= 0, got " + args.noise);
  config.threads = static_cast<int>(ParseInt("--threads", args.threads, 0, 1024));
  try {
    config.optimizer_params = nlohmann::json::parse(args.params);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError("--params: invalid JSON: " + std::string(e.what()));
  }
  if (!config.optimizer_params.is_object()) {
    throw ConfigError("--params: expected a JSON object like {\"a\": 1}");
  }
  std::unique_ptr<Problem> problem = MakeTestProblem(args.problem, dim, noise);
  if (!args.target.empty()) config.target_fitness = ParseDouble("--target", args.target);
  if (!args.sigma0.empty()) {
    SetSigma0(args.sigma0, args.optimizer, *problem, config.optimizer_params);
  }
  if (!args.x0.empty()) config.start_point = ParseStart(args.x0, *problem);
  config.problem = std::move(problem);
  config.optimizer_name = args.optimizer;
  try {
    config.MakeConfiguredOptimizer();
  } catch (const OptimizerConfigError& e) {
    throw ConfigError(e.key().empty() ? "--optimizer: " + std::string(e.what())
                                      : "--params: " + e.key() + ": " + e.what());
  }
  return config;
}

void PrintRun(const TracedRun& run, const Problem& problem, uint64_t seed) {
  const OptimizeResult& r = run.result;
  std::cout << "optimizer    " << r.optimizer << "\n"
            << "problem      " << problem.Name() << " (dimension " << problem.Dimension() << ")\n"
            << "seed         " << seed << "\n"
            << "result       " << r.BriefReport() << " in " << r.generations << " generations, "
            << FormatDouble(r.wall_seconds) << " s\n"
            << "best fitness " << FormatDouble(run.best_fitness) << "\n"
            << "best x       [";
  for (size_t i = 0; i < r.best_x.size(); ++i) {
    std::cout << (i ? ", " : "") << FormatDouble(r.best_x[i]);
  }
  std::cout << "]\n";
}

int RunOptimize(const OptimizeArgs& args) {
  if (args.list) {
    ListOptimizers();
    return 0;
  }
  const StudyConfig config = OptimizeConfig(args);
  const TracedRun run = RunTraced(config);
  if (args.json) {
    std::cout << RunSummaryJson(run, *config.problem, config.threads).dump(2) << "\n";
  } else {
    PrintRun(run, *config.problem, config.seed);
  }
  return run.result.stop_reason == StopReason::kFailure ? 1 : 0;
}

}  // namespace

void RegisterOptimizeCommand(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "optimize", "Run one optimizer on one test function, without a study file");
  auto args = std::make_shared<OptimizeArgs>();
  // A repeated flag takes its last value, as in most tools (and scripts that append flags).
  cmd->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  cmd->add_flag("--list", args->list, "List the optimizers and exit");
  cmd->add_option("--problem", args->problem, "Test function: " + Join(TestProblemNames()));
  cmd->add_option("--dim", args->dim, "Dimension (default 10)");
  cmd->add_option("--optimizer", args->optimizer, "Optimizer name (see --list)");
  cmd->add_option("--seed", args->seed, "Seed of the optimizer and the evaluations (default 1)");
  cmd->add_option("--max-evals", args->max_evals, "Evaluation budget (default 10000)");
  cmd->add_option("--target", args->target, "Stop once the best fitness is <= this");
  cmd->add_option("--noise", args->noise, "Stddev of additive Gaussian noise (default 0)");
  cmd->add_option("--params", args->params, "Optimizer parameters as a JSON object");
  cmd->add_option("--threads", args->threads, "Evaluation threads, 0 = all cores (default 1)");
  cmd->add_option("--x0", args->x0,
                  "Start point: one number for every coordinate or a JSON list (default: the "
                  "optimizer's own)");
  cmd->add_option("--sigma0", args->sigma0,
                  "cmaes: initial step size in the problem's units (pycma's sigma0)");
  cmd->add_flag("--json", args->json, "Print the result as JSON (summary.json's keys)");
  cmd->callback([args, &exit_code] { exit_code = RunOptimize(*args); });
}

}  // namespace walkopt
