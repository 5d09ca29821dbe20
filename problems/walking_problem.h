#ifndef WALKOPT_PROBLEMS_WALKING_PROBLEM_H_
#define WALKOPT_PROBLEMS_WALKING_PROBLEM_H_

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "base/config_reader.h"
#include "env/env_config.h"
#include "problems/genome.h"
#include "problems/problem.h"
#include "problems/walking_objectives.h"

namespace walkopt {

class WalkingEnv;

// Per-tick hook: time (s), joint names, commanded targets before any limit clamp.
using TraceFn =
    std::function<void(double, const std::vector<std::string>&, const std::vector<double>&)>;

// Per-tick hook after each control tick: the env (joint angles, last servo torques), the
// action sent (targets before the env's limit clamp) and the observation Step() returned.
using StepFn = std::function<void(const WalkingEnv&, const std::vector<double>& action,
                                  const std::vector<double>& observation)>;

// How an evaluation on several engines (problem.engines) scores: the worst engine's mean score,
// or the mean over the engines.
enum class EnginesCombine { kWorst, kMean };

// The walking-gait problem: genome -> sinusoid gait -> `runs` episodes -> mean eq-5 score.
// Maximised. Owns one WalkingEnv (built lazily), so Clone() per worker thread.
// With `engines` (problem.engines) each evaluation walks the `runs` seeds on every engine in
// turn and combines the engines' mean scores; single episodes (RunEpisode, replays) walk on
// env.engine.
class WalkingProblem : public Problem {
 public:
  WalkingProblem(EnvConfig env, GenomeSpec genome, int runs, YAML::Node settings,
                 std::vector<std::string> engines = {},
                 EnginesCombine combine = EnginesCombine::kWorst);
  ~WalkingProblem() override;

  // problem: {type: walking, runs: 3, env: {...}, terrain: {...}, episode: {...},
  //           noise: {...}, genome: [...], engines: [simbody, mujoco],
  //           engines_combine: worst | mean, objectives: [speed, cost_of_transport],
  //           reference_point: [0, 5]}
  static std::unique_ptr<WalkingProblem> FromConfig(const ConfigReader& problem);

  std::string Name() const override { return "walking"; }
  int Dimension() const override;
  std::vector<double> Lower() const override;
  std::vector<double> Upper() const override;
  std::vector<std::string> VariableNames() const override;
  // The first of problem.objectives' senses; the score's (maximised) without objectives;
  // minimised with problem.objective_weights.
  Sense sense() const override;
  // problem.objectives (problems/walking_objectives.h): with two or more, every evaluation
  // records them all; the fitness is the first, or their weighted sum.
  int NumObjectives() const override;
  std::vector<std::string> ObjectiveNames() const override;
  std::vector<Sense> ObjectiveSenses() const override;
  std::vector<double> ReferencePoint() const override;
  std::vector<double> ObjectiveWeights() const override { return spec_.weights; }
  // Declares the objectives, their reference point, weights and target speed; empty names: the
  // paper score alone, as without problem.objectives. Throws std::invalid_argument for an
  // unknown name or a weight list of the wrong length.
  void set_objectives(WalkingObjectiveSpec spec);
  const std::vector<std::string>& objectives() const { return spec_.names; }
  const WalkingObjectiveSpec& objective_spec() const { return spec_; }
  // The fitness an evaluation with these runs and this mean paper score gets: the score
  // without objectives, else the first objective or the weighted sum (the worst fitness when
  // that is not finite). What a rescore judges a walked candidate by.
  double FitnessOfRuns(const std::vector<RunRecord>& runs, double score) const;
  std::unique_ptr<Problem> Clone() const override;
  std::unique_ptr<WalkingProblem> CloneWalking() const;

  std::map<std::string, double> NamedGenes(const std::vector<double>& x) const override {
    return genome_.Expand(x);
  }
  bool HasGenome() const override { return true; }
  std::vector<double> CompressGenes(const std::map<std::string, double>& genes) const override {
    return genome_.Compress(genes);
  }
  int EpisodesPerEvaluation() const override {
    return runs_ * static_cast<int>(std::max<size_t>(1, engines_.size()));
  }
  YAML::Node Settings() const override { return settings_; }

  const GenomeSpec& genome() const { return genome_; }
  const EnvConfig& env_config() const { return env_; }
  EnvConfig& mutable_env_config() { return env_; }  // before the first evaluation
  int runs() const { return runs_; }
  // problem.engines (empty: the evaluation walks on env.engine only) and how they combine.
  const std::vector<std::string>& engines() const { return engines_; }
  EnginesCombine engines_combine() const { return combine_; }
  void set_runs(int runs) { runs_ = runs; }
  // The problem settings as YAML, as an individual file records them.
  const YAML::Node& settings() const { return settings_; }

  // Seed of run r of an evaluation with seed `seed`.
  static uint64_t RunSeed(uint64_t seed, int run);

  // One episode of a full gene map (free and fixed genes), run `run` of its evaluation (which
  // course it walks under terrain random.per_run). `trace` gets every tick's targets.
  RunRecord RunEpisode(const std::map<std::string, double>& genes, uint64_t seed, int run = 0,
                       const TraceFn& trace = nullptr, const StepFn& after_step = nullptr);
  // The environment of the last episode (its torso / body trajectories), or null.
  WalkingEnv* env();
  // The environment, built now if no episode has run yet (e.g. to switch on body recording
  // before the first episode).
  WalkingEnv& Env();

 protected:
  EvaluationRecord DoEvaluate(const std::vector<double>& x, uint64_t seed) override;

 private:
  RunRecord RunEpisodeIn(WalkingEnv& env, const std::map<std::string, double>& genes, uint64_t seed,
                         const TraceFn& trace, const StepFn& after_step);
  // The environment of engine `engine`: Env() for env.engine, else one of its own.
  WalkingEnv& EngineEnv(const std::string& engine);
  // EngineEnv, or with a course per episode (terrain random.seeds) one built on the course of
  // run `run` under `seed` (EpisodeTerrain), rebuilt when that course changes.
  WalkingEnv& EpisodeEnv(const std::string& engine, uint64_t seed, int run);
  EvaluationRecord EvaluateOnEngines(const std::map<std::string, double>& genes, uint64_t seed);
  void SetObjectives(EvaluationRecord& record) const;
  std::vector<double> ObjectiveValues(const std::vector<RunRecord>& runs, double score) const;

  EnvConfig env_;
  GenomeSpec genome_;
  int runs_;
  YAML::Node settings_;
  std::vector<std::string> engines_;
  EnginesCombine combine_;
  WalkingObjectiveSpec spec_;
  std::unique_ptr<WalkingEnv> walking_env_;
  std::map<std::string, std::unique_ptr<WalkingEnv>> engine_envs_;
};

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_WALKING_PROBLEM_H_
