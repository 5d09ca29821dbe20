#ifndef WALKOPT_STUDY_WALKING_FRONT_RESCORE_H_
#define WALKOPT_STUDY_WALKING_FRONT_RESCORE_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "problems/individual.h"
#include "study/walking/replay.h"

namespace walkopt {

// `study front-rescore`: a multi-objective walking study's final non-dominated set was judged on
// the very runs that put it there, as optimistic as a single best. This walks every member
// `runs` times again under seeds the study never used (one seed for all: common random
// numbers), with the study's problem, and scores the same objectives; `gaits` (individual
// files) are walked the same way, with the study's problem and physics and their own genes,
// to place them against the front. A cross-engine study (problem.engines) is rescored as it
// was optimised: every entry walks the same seeds on each listed engine, its objectives are
// those of the engines' runs pooled with the score combined as problem.engines_combine says,
// and each engine's own objectives are reported beside them.
struct FrontRescoreOptions {
  int runs = 10;
  int threads = 0;
  std::vector<std::string> gaits;
  // Individual files walked with the problem they record (their own physics, noise and time
  // limit), scored by the study's objectives: a published gait under the physics it was
  // published for.
  std::vector<std::string> gaits_own_problem;
};

struct FrontRescoreEntry {
  std::string label;             // "front" or the gait's name
  int64_t index = -1;            // evaluation index of a front member; -1 for a gait
  std::vector<double> study;     // the objectives on the study's own runs (members only)
  std::vector<double> rescored;  // on the unseen runs (every engine's, combined)
  int stopped = 0;               // runs that fell or stopped, on every engine
  // With FrontRescoreReport::engines: each engine's objectives and stops, in that order.
  std::vector<std::vector<double>> engine_rescored;
  std::vector<int> engine_stopped;
  bool non_dominated = false;  // among the rescored front members and gaits
  Individual individual;
};

struct FrontRescoreReport {
  std::string results_dir;
  uint64_t seed = 0;
  int runs = 0;                      // per engine
  std::vector<std::string> engines;  // the study's problem.engines (empty: env.engine alone)
  EnginesCombine combine = EnginesCombine::kWorst;
  std::vector<std::string> objectives;
  std::vector<double> reference;           // minimised, as Problem::ReferencePoint()
  double target_speed = 0;                 // the study's problem.target_speed (speed_gap)
  double study_hypervolume = 0;            // of the members on their study runs
  double rescored_hypervolume = 0;         // of the members (not the gaits) on the unseen runs
  std::vector<FrontRescoreEntry> entries;  // members in pareto.csv order, then the gaits
};

// The seed of the unseen runs, distinct from the study's, rescore's and check's.
uint64_t FrontRescoreSeed(uint64_t study_seed);

// Reads <dir>/best.yaml (the problem), <dir>/pareto.csv (its last generation) and
// <dir>/summary.json (the seed). Throws ConfigError for a folder that is not a multi-objective
// walking study's or a gait file that cannot be read.
FrontRescoreReport RunFrontRescore(const std::string& results_dir,
                                   const FrontRescoreOptions& options);
// pareto_rescored.csv (label, index, each objective rescored, then study_<objective>, stopped,
// non_dominated; a cross-engine study's then <engine>_<objective> and <engine>_stopped for
// each engine) and front_rescore.md, each atomically.
void WriteFrontRescoreFiles(const FrontRescoreReport& report, const std::string& dir);
std::string FrontRescoreMarkdown(const FrontRescoreReport& report);

// The last generation's members of a pareto.csv: evaluation index, objectives (in their own
// sense, as the file records them) and free genes by name. Throws ConfigError for a file without
// the columns generation, index and each objective, or without members.
struct FrontRow {
  int64_t index;
  std::vector<double> objectives;
  std::map<std::string, double> genes;
};
std::vector<FrontRow> LastFront(const std::string& pareto_csv,
                                const std::vector<std::string>& objectives);
// The study seed in <results_dir>/summary.json; ConfigError when it cannot be read.
uint64_t StudySeedOf(const std::string& results_dir);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_FRONT_RESCORE_H_
