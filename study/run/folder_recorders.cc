#include "study/run/folder_recorders.h"

#include <algorithm>
#include <stdexcept>

namespace walkopt {

namespace fs = std::filesystem;

void RemoveStaleTemporaries(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() &&
        entry.path().filename().string().find(".tmp") != std::string::npos) {
      fs::remove(entry.path(), ec);
    }
  }
}

EvaluationsRecorder::EvaluationsRecorder(const Problem& problem, bool keep_residuals)
    : csv_(problem), keep_residuals_(keep_residuals) {}

void EvaluationsRecorder::OnStart(const RunStart& start) {
  const std::optional<Checkpoint>& checkpoint = start.resumed_from;
  if (checkpoint) {
    csv_.Reopen(start.dir / "evaluations.csv", checkpoint->evaluations_csv_bytes);
  } else {
    csv_.Create(start.dir / "evaluations.csv");
  }
  if (!keep_residuals_) return;
  const fs::path residuals = start.dir / "residuals.csv";
  if (checkpoint && fs::exists(residuals)) {
    fs::resize_file(residuals,
                    std::min<uint64_t>(fs::file_size(residuals), checkpoint->residuals_csv_bytes));
  } else {
    WriteFileAtomic(residuals, "index,residuals\n");
  }
  residuals_.open(residuals, std::ios::binary | std::ios::app);
  residuals_bytes_ = fs::file_size(residuals);
}

void EvaluationsRecorder::OnGeneration(const GenerationRecord& generation) {
  csv_.Append(generation.points, generation.stats.generation);
  csv_.Flush();
  if (!residuals_.is_open()) return;
  for (const auto& p : generation.points) {
    const std::string row = ResidualsCsvRow(p);
    residuals_ << row;
    residuals_bytes_ += row.size();
  }
  residuals_.flush();
}

void GenerationsRecorder::OnStart(const RunStart& start) {
  const fs::path file = start.dir / "generations.csv";
  WriteFileAtomic(file, GenerationsCsv(start.resumed_from ? start.resumed_from->stats
                                                          : std::vector<GenerationStats>{}));
  out_.open(file, std::ios::binary | std::ios::app);
}

void GenerationsRecorder::OnGeneration(const GenerationRecord& generation) {
  out_ << GenerationsCsvRow(generation.stats);
  out_.flush();
}

void ResultsRecorder::OnStart(const RunStart& start) {
  config_ = &start.config;
  dir_ = start.dir;
  threads_ = start.threads;
  WriteFileAtomic(dir_ / "config.yaml", EmitYaml(config_->Resolved()));
}

void ResultsRecorder::OnFinish(const RunEnd& end) {
  const StudyConfig& config = *config_;
  if (end.state.best) {
    WriteBestIndividual(dir_ / "best.yaml", config.name, *config.problem, *end.state.best);
  }
  WriteFileAtomic(dir_ / "summary.json", SummaryJson(config.name, end.result, config.seed, threads_,
                                                     *config.problem, end.state.best)
                                                 .dump(2) +
                                             "\n");
}

void CheckpointRecorder::OnGeneration(const GenerationRecord& generation) {
  if (generation.stats.generation % every_ == 0) Save(generation.state, false, nullptr);
}

void CheckpointRecorder::OnFinish(const RunEnd& end) {
  if (end.result.stop_reason != StopReason::kFailure) Save(end.state, true, &end.result);
}

void CheckpointRecorder::Save(Checkpoint state, bool finished, const OptimizeResult* result) const {
  state.optimizer_state = optimizer_.OwnsLoop() ? nlohmann::json() : optimizer_.SaveState();
  state.evaluations_csv_bytes = files_.evaluations_bytes();
  state.residuals_csv_bytes = files_.residuals_bytes();
  state.finished = finished;
  if (result) {
    state.stop_reason = ToString(result->stop_reason);
    state.message = result->message;
  }
  SaveCheckpoint(file_, state);
}

}  // namespace walkopt
