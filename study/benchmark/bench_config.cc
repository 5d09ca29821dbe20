// `study bench` config files: reading and validating them (LoadBenchConfig).
#include <algorithm>
#include <cctype>
#include <set>

#include "base/config_reader.h"
#include "optimizers/registry.h"
#include "problems/registry.h"
#include "study/benchmark/bench.h"
#include "study/run/config.h"

namespace walkopt {
namespace {

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string WithSuggestion(const std::string& what, const std::string& name,
                           const std::vector<std::string>& candidates) {
  const std::string s = SuggestKey(name, candidates);
  return s.empty() ? what : what + " (did you mean '" + s + "'?)";
}

std::vector<uint64_t> ReadSeeds(const ConfigReader& root) {
  if (!root.Has("seeds")) root.Fail("seeds", "required: a count (seeds 1..n) or a list");
  root.Allow("seeds");
  const YAML::Node node = root.node()["seeds"];
  std::vector<uint64_t> seeds;
  if (node.IsScalar()) {
    const int64_t count = root.GetInt("seeds", 0);
    if (count < 1 || count > 100000) root.Fail("seeds", "a count must be 1 .. 100000");
    for (int64_t s = 1; s <= count; ++s) seeds.push_back(static_cast<uint64_t>(s));
    return seeds;
  }
  if (!node.IsSequence() || node.size() == 0) {
    root.Fail("seeds", "expected a count or a non-empty list of seeds");
  }
  for (size_t i = 0; i < node.size(); ++i) {
    int64_t s = -1;
    if (!node[i].IsScalar() || !YAML::convert<int64_t>::decode(node[i], s) || s < 0) {
      root.Fail("seeds[" + std::to_string(i) + "]", "expected an integer >= 0");
    }
    if (std::find(seeds.begin(), seeds.end(), static_cast<uint64_t>(s)) != seeds.end()) {
      root.Fail("seeds[" + std::to_string(i) + "]", "duplicate seed " + std::to_string(s));
    }
    seeds.push_back(static_cast<uint64_t>(s));
  }
  return seeds;
}

// A list of mappings (or plain names, for optimizers) under `key`, one reader per entry.
std::vector<ConfigReader> ReadEntries(const ConfigReader& root, const std::string& key) {
  if (!root.Has(key)) root.Fail(key, "required list is missing");
  root.Allow(key);
  const YAML::Node node = root.node()[key];
  if (!node.IsSequence() || node.size() == 0) root.Fail(key, "expected a non-empty list");
  std::vector<ConfigReader> entries;
  for (size_t i = 0; i < node.size(); ++i) {
    YAML::Node entry = node[i];
    const std::string path = root.KeyPath(key) + "[" + std::to_string(i) + "]";
    if (key == "optimizers" && entry.IsScalar()) {
      YAML::Node map(YAML::NodeType::Map);
      map["name"] = entry.Scalar();
      entry = map;
    }
    if (!entry.IsMap()) throw ConfigError(root.file() + ": " + path + ": expected a mapping");
    entries.emplace_back(entry, root.file(), path);
  }
  return entries;
}

BenchOptimizer ReadOptimizer(const ConfigReader& entry) {
  BenchOptimizer opt;
  opt.name = entry.RequireString("name");
  opt.label = entry.GetString("label", opt.name);
  const ConfigReader params = entry.Child("params");
  opt.params = YamlToJson(params.node());
  if (opt.params.is_null()) opt.params = nlohmann::json::object();
  entry.CheckNoUnknownKeys();
  const std::vector<std::string> names = OptimizerNames();
  if (!Contains(names, opt.name)) {
    entry.Fail("name", WithSuggestion("unknown optimizer '" + opt.name + "'", opt.name, names));
  }
  try {
    MakeOptimizer(opt.name, opt.params);
  } catch (const OptimizerConfigError& e) {
    if (e.key().empty()) entry.Fail("name", e.what());
    params.Fail(e.key(), e.what());
  } catch (const std::exception& e) {
    entry.Fail("params", e.what());
  }
  return opt;
}

BenchProblem ReadProblem(const ConfigReader& entry) {
  BenchProblem p;
  if (entry.Has("target")) p.target = entry.GetDouble("target", 0);
  const std::string label = entry.GetString("label", "");
  entry.Allow("start");
  try {
    p.problem = MakeProblem(entry);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    entry.Fail("type", e.what());
  }
  if (entry.Has("start")) p.start = ReadStartPoint(entry, *p.problem);
  entry.CheckNoUnknownKeys();
  p.settings = YAML::Clone(entry.node());
  for (const char* bench_key : {"label", "target", "start"}) p.settings.remove(bench_key);
  p.label = label.empty() ? p.problem->Name() : label;
  // The label names the problem's ECDF file.
  if (!std::all_of(p.label.begin(), p.label.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '_' || c == '-' || c == '.';
      })) {
    entry.Fail("label", "must be letters, digits, '_', '-' or '.', got '" + p.label + "'");
  }
  return p;
}

}  // namespace

BenchConfig LoadBenchConfig(const std::string& file) {
  const ConfigReader root = ConfigReader::FromFile(file);
  BenchConfig config;
  config.file = file;
  config.name = root.RequireString("bench");
  const bool valid_name = std::all_of(config.name.begin(), config.name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
  if (config.name.empty() || !valid_name || config.name[0] == '.') {
    root.Fail("bench", "name must be letters, digits, '_', '-' or '.', got '" + config.name + "'");
  }
  config.seeds = ReadSeeds(root);

  const ConfigReader budget = root.Child("budget");
  config.max_evaluations = budget.GetInt("max_evaluations", 0);
  config.stop_at_target = budget.GetBool("stop_at_target", false);
  budget.CheckNoUnknownKeys();
  if (config.max_evaluations < 1) budget.Fail("max_evaluations", "required, must be >= 1");

  std::set<std::string> labels;
  for (const ConfigReader& entry : ReadEntries(root, "optimizers")) {
    config.optimizers.push_back(ReadOptimizer(entry));
    if (!labels.insert(config.optimizers.back().label).second) {
      entry.Fail("label", "duplicate optimizer '" + config.optimizers.back().label +
                              "': give each entry a distinct label");
    }
  }
  labels.clear();
  for (const ConfigReader& entry : ReadEntries(root, "problems")) {
    config.problems.push_back(ReadProblem(entry));
    if (!labels.insert(config.problems.back().label).second) {
      entry.Fail("label", "duplicate problem '" + config.problems.back().label +
                              "': give each entry a distinct label");
    }
  }
  // A multi-objective optimizer has nothing to work on in a single-objective problem.
  for (const BenchOptimizer& o : config.optimizers) {
    if (!IsMultiObjectiveOptimizer(o.name)) continue;
    for (const BenchProblem& p : config.problems) {
      if (p.problem->NumObjectives() < 2) {
        root.Fail("optimizers", "'" + o.label + "' needs problems with at least 2 objectives; '" +
                                    p.label + "' has 1");
      }
    }
  }
  root.CheckNoUnknownKeys();
  config.fingerprint = YAML::Dump(root.node()) + "\n";
  return config;
}

}  // namespace walkopt
