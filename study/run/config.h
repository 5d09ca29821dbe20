#ifndef WALKOPT_STUDY_RUN_CONFIG_H_
#define WALKOPT_STUDY_RUN_CONFIG_H_

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "base/config_reader.h"
#include "optimizers/optimizer.h"
#include "optimizers/types.h"
#include "problems/problem.h"

namespace walkopt {

// Command-line values that replace the file's (study run --threads/--out/--seed).
struct StudyOverrides {
  std::optional<int> threads;
  std::optional<std::string> output;
  std::optional<uint64_t> seed;
};

// One study YAML file, fully validated: the problem and optimizer have been built once, so a
// config that loads cannot fail later for a config reason.
struct StudyConfig {
  std::string file;
  std::string name;
  uint64_t seed = 0;
  int threads = 0;  // as configured: 0 = all cores
  std::string output;
  int64_t checkpoint_every = 1;
  YAML::Node problem_node;  // the `problem:` mapping as written
  std::string optimizer_name;
  nlohmann::json optimizer_params = nlohmann::json::object();
  // `optimizer.start`, resolved to the free-variable vector (clamped into the bounds later).
  std::optional<Vector> start_point;
  // Budget in the PROBLEM's units as written (`target` is a fitness).
  int64_t max_evaluations = 0;
  int64_t max_generations = 0;
  double max_wall_seconds = 0;
  std::optional<double> target_fitness;
  // `rescore: {top, runs}` (walking only): after the run, `study rescore` of the results folder,
  // so the study's reported best is also one that holds up on unseen seeds. Post-processing
  // only: not part of the fingerprint.
  struct Rescore {
    int top = 10;
    int runs = 10;
  };
  std::optional<Rescore> rescore;

  std::shared_ptr<const Problem> problem;  // built from problem_node

  // The optimizer framework's budget: target converted with MinimizedObjective.
  Budget OptimizerBudget() const;
  // A fresh optimizer (the params were validated at load time).
  std::unique_ptr<Optimizer> MakeConfiguredOptimizer() const;
  // The resolved config (defaults filled in, overrides applied) as config.yaml holds it.
  YAML::Node Resolved() const;
  // What must match for --resume: everything that affects results (not threads or output).
  std::string Fingerprint() const;
  // One-line description of the budget ("max 2550 evaluations, 20 generations").
  std::string DescribeBudget() const;
};

// Reads and validates a study file. Throws ConfigError ("<file>: <key.path>: <what>") for any
// bad input; writes nothing.
StudyConfig LoadStudyConfig(const std::string& file, const StudyOverrides& overrides = {});

// The `start` key of `parent` (a study's `optimizer`, a bench's problem entry): the free-variable
// vector as a list, or (walking problems) an individual file or results folder whose genes are
// compressed with the problem's genome. Throws ConfigError naming `<key path>.start`.
Vector ReadStartPoint(const ConfigReader& parent, const Problem& problem);

// A YAML mapping/sequence/scalar as JSON: plain scalars become bool, integer, number or string
// by their look; quoted scalars stay strings.
nlohmann::json YamlToJson(const YAML::Node& node);
YAML::Node JsonToYaml(const nlohmann::json& json);
// YAML text that reads back to the same values: quoted scalars stay quoted.
std::string EmitYaml(const YAML::Node& node);

// Threads actually used for `configured` (0 = all cores).
int ResolveThreads(int configured);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_CONFIG_H_
