#include "study/run/config.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "base/config_reader.h"
#include "optimizers/registry.h"
#include "problems/registry.h"
#include "study/run/results_folder.h"
#include "study/tasks/task_scheduler.h"

namespace walkopt {
namespace {

bool LooksLikeInteger(const std::string& s) {
  size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  if (i >= s.size()) return false;
  return std::all_of(s.begin() + static_cast<long>(i), s.end(),
                     [](unsigned char c) { return std::isdigit(c); });
}

std::optional<double> ParseNumber(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (errno != 0 || end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  // strtod also reads "nan", "inf" and hex floats; a config only means decimal numbers.
  if (s.find_first_of("nNiIxX") != std::string::npos) return std::nullopt;
  return v;
}

bool ValidStudyName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
}

std::string WithSuggestion(const std::string& what, const std::string& name,
                           const std::vector<std::string>& candidates) {
  const std::string s = SuggestKey(name, candidates);
  return s.empty() ? what : what + " (did you mean '" + s + "'?)";
}

void ReadBudget(const ConfigReader& budget, StudyConfig& config) {
  for (const char* key : {"max_evaluations", "max_generations", "max_wall_seconds", "target"}) {
    budget.Allow(key);
  }
  budget.CheckNoUnknownKeys();
  config.max_evaluations = budget.GetInt("max_evaluations", 0);
  config.max_generations = budget.GetInt("max_generations", 0);
  config.max_wall_seconds = budget.GetDouble("max_wall_seconds", 0);
  if (budget.Has("target")) config.target_fitness = budget.GetDouble("target", 0);
  if (config.max_evaluations < 0) budget.Fail("max_evaluations", "must be >= 0");
  if (config.max_generations < 0) budget.Fail("max_generations", "must be >= 0");
  if (config.max_wall_seconds < 0) budget.Fail("max_wall_seconds", "must be >= 0");
  // A run with no limit could go on for ever if the optimizer never converges.
  if (config.max_evaluations == 0 && config.max_generations == 0 && config.max_wall_seconds == 0) {
    budget.Fail("", "set at least one of max_evaluations, max_generations, max_wall_seconds");
  }
}

void ReadProblem(const ConfigReader& root, StudyConfig& config) {
  if (!root.Has("problem")) root.Fail("problem", "required mapping is missing");
  const ConfigReader problem = root.Child("problem");
  config.problem_node = YAML::Clone(problem.node());
  try {
    config.problem = MakeProblem(problem);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    problem.Fail("type", e.what());
  }
  // A problem's settings may name more than the file did (the walking problem's physics):
  // config.yaml records them too.
  if (const YAML::Node settings = config.problem->Settings(); settings.IsMap()) {
    config.problem_node = YAML::Clone(settings);
  }
  problem.CheckNoUnknownKeys();
}

void ReadOptimizer(const ConfigReader& root, StudyConfig& config) {
  if (!root.Has("optimizer")) root.Fail("optimizer", "required mapping is missing");
  const ConfigReader optimizer = root.Child("optimizer");
  optimizer.Allow("name");
  optimizer.Allow("params");
  optimizer.Allow("start");
  optimizer.CheckNoUnknownKeys();
  if (optimizer.Has("start")) config.start_point = ReadStartPoint(optimizer, *config.problem);
  config.optimizer_name = optimizer.RequireString("name");
  const ConfigReader params = optimizer.Child("params");
  config.optimizer_params = YamlToJson(params.node());
  if (config.optimizer_params.is_null()) config.optimizer_params = nlohmann::json::object();
  const std::vector<std::string> names = OptimizerNames();
  if (std::find(names.begin(), names.end(), config.optimizer_name) == names.end()) {
    optimizer.Fail("name", WithSuggestion("unknown optimizer '" + config.optimizer_name + "'",
                                          config.optimizer_name, names));
  }
  // A single-objective optimizer works on the first objective of a multi-objective problem;
  // a multi-objective one needs them all (docs/optimizers.md).
  if (IsMultiObjectiveOptimizer(config.optimizer_name) && config.problem->NumObjectives() < 2) {
    optimizer.Fail("name", "'" + config.optimizer_name +
                               "' needs a problem with at least 2 objectives; this problem has " +
                               std::to_string(config.problem->NumObjectives()));
  }
  try {
    MakeOptimizer(config.optimizer_name, config.optimizer_params);
  } catch (const OptimizerConfigError& e) {
    if (e.key().empty()) optimizer.Fail("name", e.what());
    params.Fail(e.key(), e.what());
  } catch (const std::exception& e) {
    optimizer.Fail("params", e.what());
  }
}

}  // namespace

Vector ReadStartPoint(const ConfigReader& parent, const Problem& problem) {
  const YAML::Node node = parent.node()["start"];
  const size_t dim = problem.Lower().size();
  Vector x;
  if (node.IsSequence()) {
    for (const YAML::Node& v : node) {
      try {
        x.push_back(v.as<double>());
      } catch (const YAML::Exception&) {
        parent.Fail("start", "list entries must be numbers");
      }
    }
  } else if (node.IsScalar()) {
    if (!problem.HasGenome()) {
      parent.Fail("start", "an individual file needs a walking problem; give a list");
    }
    try {
      x = problem.CompressGenes(LoadReplayIndividual(node.as<std::string>()).genes);
    } catch (const std::exception& e) {
      parent.Fail("start", e.what());
    }
  } else {
    parent.Fail("start", "must be a list of numbers or an individual file / results folder");
  }
  if (x.size() != dim) {
    parent.Fail("start", "has " + std::to_string(x.size()) + " values, the problem has " +
                             std::to_string(dim) + " free variables");
  }
  for (double v : x) {
    if (!std::isfinite(v)) parent.Fail("start", "values must be finite");
  }
  return x;
}

nlohmann::json YamlToJson(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return nullptr;
  if (node.IsMap()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& kv : node) out[kv.first.as<std::string>()] = YamlToJson(kv.second);
    return out;
  }
  if (node.IsSequence()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& item : node) out.push_back(YamlToJson(item));
    return out;
  }
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return s;  // quoted in the file: always a string
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  if (LooksLikeInteger(s)) {
    errno = 0;
    const long long v = std::strtoll(s.c_str(), nullptr, 10);
    if (errno == 0) return static_cast<int64_t>(v);
  }
  if (auto v = ParseNumber(s)) return *v;
  return s;
}

YAML::Node JsonToYaml(const nlohmann::json& json) {
  if (json.is_object()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& [k, v] : json.items()) out[k] = JsonToYaml(v);
    return out;
  }
  if (json.is_array()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& v : json) out.push_back(JsonToYaml(v));
    return out;
  }
  if (json.is_null()) return YAML::Node(YAML::NodeType::Null);
  if (json.is_boolean()) return YAML::Node(json.get<bool>());
  if (json.is_number_integer()) return YAML::Node(json.get<int64_t>());
  if (json.is_number()) return YAML::Node(json.get<double>());
  YAML::Node text(json.get<std::string>());
  text.SetTag("!");  // EmitYaml quotes it, so "150" stays a string when read back
  return text;
}

namespace {

void EmitNode(YAML::Emitter& out, const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      out << YAML::BeginMap;
      for (const auto& kv : node) {
        out << YAML::Key;
        EmitNode(out, kv.first);
        out << YAML::Value;
        EmitNode(out, kv.second);
      }
      out << YAML::EndMap;
      break;
    case YAML::NodeType::Sequence:
      out << YAML::BeginSeq;
      for (const auto& item : node) EmitNode(out, item);
      out << YAML::EndSeq;
      break;
    case YAML::NodeType::Scalar:
      if (node.Tag() == "!") {
        out << YAML::DoubleQuoted << node.Scalar();
      } else {
        out << node.Scalar();
      }
      break;
    default:
      out << YAML::Null;
  }
}

void ReadRescore(const ConfigReader& root, StudyConfig& config) {
  if (!root.Has("rescore")) return;
  const ConfigReader rescore = root.Child("rescore");
  rescore.Allow("top");
  rescore.Allow("runs");
  rescore.CheckNoUnknownKeys();
  if (config.problem->EpisodesPerEvaluation() == 0) {
    root.Fail("rescore",
              "only walking studies can be rescored (problem '" + config.problem->Name() + "')");
  }
  StudyConfig::Rescore r;
  const int64_t top = rescore.GetInt("top", r.top);
  const int64_t runs = rescore.GetInt("runs", r.runs);
  if (top < 1 || top > 1000) rescore.Fail("top", "must be 1 .. 1000");
  if (runs < 1 || runs > 1000) rescore.Fail("runs", "must be 1 .. 1000");
  r.top = static_cast<int>(top);
  r.runs = static_cast<int>(runs);
  config.rescore = r;
}

}  // namespace

std::string EmitYaml(const YAML::Node& node) {
  // yaml-cpp's own emitter drops the quotes of quoted scalars, turning '150' into a number.
  YAML::Emitter out;
  EmitNode(out, node);
  return std::string(out.c_str()) + "\n";
}

int ResolveThreads(int configured) { return configured > 0 ? configured : UsableCores(); }

// One `--set KEY=VALUE` on a problem node: creates the maps on KEY's path as needed.
void ApplyProblemSetting(YAML::Node& problem, const std::string& setting) {
  const size_t eq = setting.find('=');
  const std::string key = setting.substr(0, eq);
  if (eq == std::string::npos || key.empty() || key.front() == '.' || key.back() == '.' ||
      key.find("..") != std::string::npos) {
    throw ConfigError(
        "--set: expected KEY=VALUE with KEY a dotted path inside `problem` (e.g. "
        "env.servo_line=dc), got '" +
        setting + "'");
  }
  YAML::Node value;
  try {
    value = YAML::Load(setting.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + key + ": cannot read the value: " + e.msg);
  }
  std::vector<YAML::Node> path = {problem};
  size_t begin = 0;
  while (true) {
    const size_t dot = key.find('.', begin);
    const std::string part = key.substr(begin, dot == std::string::npos ? dot : dot - begin);
    YAML::Node& parent = path.back();
    if (parent.IsDefined() && !parent.IsMap() && !parent.IsNull()) {
      throw ConfigError("--set " + key + ": '" + part +
                        "' is inside a value that is not a mapping");
    }
    if (dot == std::string::npos) {
      parent[part] = value;
      return;
    }
    path.push_back(parent[part]);
    begin = dot + 1;
  }
}

StudyConfig LoadStudyConfig(const std::string& file, const StudyOverrides& overrides) {
  const ConfigReader root = ConfigReader::FromFile(file);
  // Unknown keys first, so a misspelt section is reported as such, not as a missing one.
  for (const char* key : {"study", "seed", "threads", "output", "checkpoint_every", "problem",
                          "optimizer", "budget", "rescore"}) {
    root.Allow(key);
  }
  root.CheckNoUnknownKeys();
  StudyConfig config;
  config.file = file;
  config.name = root.RequireString("study");
  if (!ValidStudyName(config.name)) {
    root.Fail("study", "name must be letters, digits, '_', '-' or '.', got '" + config.name + "'");
  }
  const int64_t seed = root.GetInt("seed", 1);
  if (seed < 0) root.Fail("seed", "must be >= 0");
  config.seed = static_cast<uint64_t>(seed);
  const int64_t threads = root.GetInt("threads", 0);
  if (threads < 0 || threads > 1024) root.Fail("threads", "must be 0 (all cores) .. 1024");
  config.threads = static_cast<int>(threads);
  config.output = root.GetString("output", "results/" + config.name);
  if (config.output.empty()) root.Fail("output", "must not be empty");
  config.checkpoint_every = root.GetInt("checkpoint_every", 1);
  if (config.checkpoint_every < 1) root.Fail("checkpoint_every", "must be >= 1");
  if (!overrides.settings.empty()) {
    // `--set`: applied to the file's problem before anything reads it, so the problem is
    // checked, built and recorded in config.yaml with them.
    if (!root.Has("problem")) root.Fail("problem", "required mapping is missing");
    YAML::Node problem = root.node()["problem"];
    for (const std::string& setting : overrides.settings) ApplyProblemSetting(problem, setting);
  }
  ReadProblem(root, config);
  ReadOptimizer(root, config);
  ReadBudget(root.Child("budget"), config);
  ReadRescore(root, config);

  if (overrides.threads) {
    if (*overrides.threads < 0) throw ConfigError("--threads: must be >= 0");
    config.threads = *overrides.threads;
  }
  if (overrides.output) {
    if (overrides.output->empty()) throw ConfigError("--out: must not be empty");
    config.output = *overrides.output;
  }
  if (overrides.seed) config.seed = *overrides.seed;
  return config;
}

Budget StudyConfig::OptimizerBudget() const {
  Budget b;
  b.max_evaluations = max_evaluations;
  b.max_generations = max_generations;
  b.max_wall_seconds = max_wall_seconds;
  if (target_fitness) b.target = MinimizedObjective(problem->sense(), *target_fitness);
  return b;
}

std::unique_ptr<Optimizer> StudyConfig::MakeConfiguredOptimizer() const {
  std::unique_ptr<Optimizer> optimizer = MakeOptimizer(optimizer_name, optimizer_params);
  optimizer->SetStartPoint(start_point);
  return optimizer;
}

YAML::Node StudyConfig::Resolved() const {
  YAML::Node out(YAML::NodeType::Map);
  out["study"] = name;
  out["seed"] = seed;
  out["threads"] = threads;
  out["output"] = output;
  out["checkpoint_every"] = checkpoint_every;
  out["problem"] = YAML::Clone(problem_node);
  out["optimizer"]["name"] = optimizer_name;
  out["optimizer"]["params"] = JsonToYaml(optimizer_params);
  if (start_point) {
    YAML::Node start(YAML::NodeType::Sequence);
    for (double v : *start_point) start.push_back(v);
    out["optimizer"]["start"] = start;
  }
  YAML::Node budget(YAML::NodeType::Map);
  budget["max_evaluations"] = max_evaluations;
  budget["max_generations"] = max_generations;
  budget["max_wall_seconds"] = max_wall_seconds;
  if (target_fitness) budget["target"] = *target_fitness;
  out["budget"] = budget;
  if (rescore) {
    out["rescore"]["top"] = rescore->top;
    out["rescore"]["runs"] = rescore->runs;
  }
  return out;
}

std::string StudyConfig::Fingerprint() const {
  YAML::Node node = Resolved();
  node.remove("threads");  // results are identical for any thread count
  node.remove("output");
  node.remove("rescore");  // post-processing: the run's results do not depend on it
  return EmitYaml(node);
}

std::string StudyConfig::DescribeBudget() const {
  std::ostringstream out;
  const char* sep = "";
  if (max_evaluations > 0) out << sep << "max " << max_evaluations << " evaluations", sep = ", ";
  if (max_generations > 0) out << sep << max_generations << " generations", sep = ", ";
  if (max_wall_seconds > 0) out << sep << max_wall_seconds << " s", sep = ", ";
  if (target_fitness) out << sep << "target fitness " << *target_fitness;
  return out.str();
}

}  // namespace walkopt
