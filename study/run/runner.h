#ifndef WALKOPT_STUDY_RUN_RUNNER_H_
#define WALKOPT_STUDY_RUN_RUNNER_H_

#include <optional>
#include <ostream>
#include <vector>

#include "optimizers/types.h"
#include "study/run/config.h"
#include "study/run/recorder.h"

namespace walkopt {

struct RunOptions {
  bool resume = false;
  int eval_delay_ms = 0;        // debug: slows every evaluation (kill/resume tests)
  std::ostream* log = nullptr;  // progress output; null = std::cerr
  std::optional<bool> tty;      // in-place progress line; default: whether stderr is a TTY
  // More recorders (the walking trajectories), called after the results files and before
  // checkpoint.json. Not owned.
  std::vector<RunRecorder*> recorders;
  // False: the run keeps no folder (no files, checkpoint or progress lines) and takes no MPI
  // ranks: only `recorders` see it, and without heartbeats. `study bench` runs many such runs on
  // threads side by side (and hands whole runs to the ranks); `study optimize` prints one.
  bool results_folder = true;
};

struct RunOutcome {
  OptimizeResult result;
  bool already_finished = false;  // --resume of a study whose checkpoint says it finished
};

// `study run`: evaluates the study on a thread pool, writes the results folder through its
// recorders (config.yaml, evaluations.csv, generations.csv, best.yaml, summary.json,
// checkpoint.json, the progress lines, and options.recorders) and checkpoints so that
// --resume after any kill gives the uninterrupted run's result.
// Throws ConfigError for an output folder that conflicts with the request (exists without
// --resume, or holds another config's checkpoint), before writing anything.
RunOutcome RunStudy(const StudyConfig& config, const RunOptions& options = {});

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_RUNNER_H_
