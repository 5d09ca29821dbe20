#ifndef WALKOPT_STUDY_RUN_FOLDER_RECORDERS_H_
#define WALKOPT_STUDY_RUN_FOLDER_RECORDERS_H_

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "optimizers/optimizer.h"
#include "problems/problem.h"
#include "study/run/recorder.h"
#include "study/run/results_writer.h"

namespace walkopt {

// The recorders of a results folder (docs/study.md lists its files).

// evaluations.csv, and residuals.csv for a loop-owning optimizer (its resume re-runs from
// the recorded residuals). Created on a fresh run, cut back to the checkpoint on a resume.
class EvaluationsRecorder : public RunRecorder {
 public:
  EvaluationsRecorder(const Problem& problem, bool keep_residuals);
  void OnStart(const RunStart& start) override;
  void OnGeneration(const GenerationRecord& generation) override;

  // Sizes checkpoint.json records, so a resume drops rows written after it.
  uint64_t evaluations_bytes() const { return csv_.bytes(); }
  uint64_t residuals_bytes() const { return residuals_bytes_; }

 private:
  EvaluationsCsv csv_;
  bool keep_residuals_;
  std::ofstream residuals_;
  uint64_t residuals_bytes_ = 0;
};

// generations.csv: rebuilt from the checkpoint's statistics, then appended to (rewriting it
// every generation would be quadratic for NLopt's many iterations).
class GenerationsRecorder : public RunRecorder {
 public:
  void OnStart(const RunStart& start) override;
  void OnGeneration(const GenerationRecord& generation) override;

 private:
  std::ofstream out_;
};

// config.yaml at the start; best.yaml and summary.json at the end.
class ResultsRecorder : public RunRecorder {
 public:
  void OnStart(const RunStart& start) override;
  void OnFinish(const RunEnd& end) override;

 private:
  const StudyConfig* config_ = nullptr;
  std::filesystem::path dir_;
  int threads_ = 0;
};

// checkpoint.json every `every` generations and at the end. After a failure the last
// generation's checkpoint stays, so --resume can try again.
class CheckpointRecorder : public RunRecorder {
 public:
  CheckpointRecorder(const Optimizer& optimizer, const EvaluationsRecorder& files, int64_t every)
      : optimizer_(optimizer), files_(files), every_(every) {}
  void OnStart(const RunStart& start) override { file_ = start.dir / "checkpoint.json"; }
  void OnGeneration(const GenerationRecord& generation) override;
  void OnFinish(const RunEnd& end) override;

 private:
  void Save(Checkpoint state, bool finished, const OptimizeResult* result) const;

  const Optimizer& optimizer_;
  const EvaluationsRecorder& files_;
  int64_t every_;
  std::filesystem::path file_;
};

// Removes what a run killed inside WriteFileAtomic left behind ("<file>.tmp<pid>").
void RemoveStaleTemporaries(const std::filesystem::path& dir);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_FOLDER_RECORDERS_H_
