#ifndef WALKOPT_STUDY_RUN_RECORDER_H_
#define WALKOPT_STUDY_RUN_RECORDER_H_

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "optimizers/types.h"
#include "study/run/checkpoint.h"
#include "study/run/config.h"
#include "study/run/problem_objective.h"
#include "study/run/results_writer.h"

namespace walkopt {

// A run about to evaluate: the study, its folder, and the checkpoint it resumes from.
struct RunStart {
  const StudyConfig& config;
  const std::filesystem::path& dir;
  int threads;                                    // evaluation slots: threads of every rank
  const std::optional<Checkpoint>& resumed_from;  // set on --resume
  int ranks = 1;                                  // processes of an mpirun launch
};

// One finished generation: its evaluations in order, its statistics, and the run's state
// after it (counters, best so far, every generation's statistics).
struct GenerationRecord {
  const std::vector<EvaluatedPoint>& points;
  const GenerationStats& stats;
  const Checkpoint& state;
  int64_t evaluations_this_run;  // this process only: a resumed run's rate is its own
  double seconds_this_run;
};

struct RunEnd {
  const OptimizeResult& result;
  const Checkpoint& state;
};

// Everything a run produces goes through this interface (as Google Benchmark's reporters):
// the runner evaluates and keeps the state, recorders write files and progress lines. The
// runner calls its recorders in order, so a file a resume relies on (checkpoint.json) is
// written after the ones it points into.
class RunRecorder {
 public:
  virtual ~RunRecorder() = default;
  virtual void OnStart(const RunStart&) {}
  // A permanent note: an evaluation's error, a study found already finished.
  virtual void OnMessage(const std::string&) {}
  // Evaluations finished so far (all of the run) during generation `generation`.
  virtual void OnHeartbeat(int64_t /*generation*/, int64_t /*evaluations*/, double /*elapsed_s*/) {}
  virtual void OnGeneration(const GenerationRecord&) {}
  virtual void OnFinish(const RunEnd&) {}
};

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_RECORDER_H_
