#ifndef WALKOPT_STUDY_WALKING_RESCORE_H_
#define WALKOPT_STUDY_WALKING_RESCORE_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "problems/individual.h"
#include "study/walking/replay.h"

namespace walkopt {

// `study rescore`: the best of a noisy study is partly luck (it was picked on the very runs that
// scored it). Rescoring walks the study's top evaluations again under noise seeds the study never
// used, picks the one with the best mean score there (or the best fitness of a study with
// problem.objectives: its first objective or weighted sum), and then validates that pick on a
// second, independent set of seeds (so the reported numbers are not the selection's own luck
// either). A cross-engine study (problem.engines) is rescored as it was optimised: every
// candidate walks the same seeds on each listed engine, and the engines' measures combine as
// problem.engines_combine says.
struct RescoreOptions {
  int top = 10;   // distinct genomes taken from evaluations.csv, best study fitness first
  int runs = 10;  // episodes per candidate (selection) and for the validation
  int threads = 0;
};

struct RescoreCandidate {
  int64_t index = 0;         // evaluation index in the study
  double study_fitness = 0;  // as recorded by the study
  Individual individual;
  // Runs under the selection seeds: one replay per engine of RescoreReport::engines, or one
  // replay on env.engine when that is empty.
  std::vector<ReplayResult> selection;
  double score = 0;  // the selection's measure (RescoreReport::measure), combined over the engines
};

struct RescoreReport {
  std::string results_dir;
  uint64_t selection_seed = 0;
  uint64_t validation_seed = 0;
  std::vector<std::string> engines;  // the study's problem.engines (empty: env.engine alone)
  EnginesCombine combine = EnginesCombine::kWorst;
  std::vector<RescoreCandidate> candidates;  // in study-fitness order
  size_t chosen = 0;                         // index into candidates
  // The chosen one under the validation seeds, per engine as RescoreCandidate::selection.
  std::vector<ReplayResult> validation;
  double validation_score = 0;  // combined over the engines
  // What candidates are judged by: the mean score, or, for a study with problem.objectives,
  // the problem's fitness of the runs (its first objective or weighted sum) in its sense; the
  // selection and validation results' fitness hold it.
  std::string measure = "mean score";
  Sense sense = Sense::kMaximize;
};

// Seeds derived from the study's, distinct from its evaluations' and from `check`'s fresh test.
uint64_t RescoreSelectionSeed(uint64_t study_seed);
uint64_t RescoreValidationSeed(uint64_t study_seed);

// The individual's runs under options.seed on each of `engines` (the same seeds on each), or
// on its env.engine alone when `engines` is empty.
std::vector<ReplayResult> ReplayOnEngines(const Individual& individual,
                                          const std::vector<std::string>& engines,
                                          const ReplayOptions& options);
// The replays' fitnesses combined as a cross-engine evaluation combines them: the worst
// engine's in `sense`, or their mean. One replay: its fitness.
double CombineEngineScores(const std::vector<ReplayResult>& replays, EnginesCombine combine,
                           Sense sense = Sense::kMaximize);

// Reads <dir>/best.yaml (settings, fixed genes), <dir>/evaluations.csv and <dir>/summary.json.
// Throws ConfigError for a folder that is not a walking study's.
RescoreReport RunRescore(const std::string& results_dir, const RescoreOptions& options);
std::string RescoreMarkdown(const RescoreReport& report);
nlohmann::json RescoreJson(const RescoreReport& report);
// "worst-engine mean" or "engines' mean", how report text names a combined score.
std::string EnginesCombineLabel(EnginesCombine combine);
std::string JoinEngines(const std::vector<std::string>& engines);  // "simbody, mujoco"
// What a combined measure is called after EnginesCombineLabel: "score" or "fitness".
std::string CombinedMeasure(const RescoreReport& report);
// One line for the end of `study run`: the study best's rescored score and the validated choice.
std::string RescoreSummaryLine(const RescoreReport& report);
// rescore.md, rescore.json and best_rescored.yaml (an individual file), each atomically.
void WriteRescoreFiles(const RescoreReport& report, const std::string& dir);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_RESCORE_H_
