#ifndef WALKOPT_STUDY_RUN_CHECKPOINT_H_
#define WALKOPT_STUDY_RUN_CHECKPOINT_H_

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "study/run/results_writer.h"

namespace walkopt {

// checkpoint.json: everything a resumed run needs to continue exactly where the checkpointed
// generation ended. Written atomically, so a kill -9 leaves the previous one intact.
struct Checkpoint {
  std::string fingerprint;  // StudyConfig::Fingerprint() of the run that wrote it
  std::string optimizer;
  nlohmann::json optimizer_state;  // SaveState(); null for loop-owning optimizers
  int64_t evaluations = 0;
  int64_t generations = 0;
  double elapsed_s = 0;
  uint64_t evaluations_csv_bytes = 0;  // evaluations.csv is cut back to this on resume
  uint64_t residuals_csv_bytes = 0;    // and residuals.csv (loop-owning optimizers) to this
  std::optional<BestRecord> best;
  std::vector<GenerationStats> stats;
  bool finished = false;
  std::string stop_reason;  // when finished
  std::string message;
};

nlohmann::json ToJson(const Checkpoint& checkpoint);
Checkpoint CheckpointFromJson(const nlohmann::json& json);

void SaveCheckpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);
// Null when the file does not exist; throws std::runtime_error when it is unreadable.
std::optional<Checkpoint> LoadCheckpoint(const std::filesystem::path& path);

nlohmann::json ToJson(const EvaluatedPoint& point);
EvaluatedPoint PointFromJson(const nlohmann::json& json);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_CHECKPOINT_H_
