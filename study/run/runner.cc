#include "study/run/runner.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "env/config_reader.h"
#include "problems/walking_problem.h"
#include "study/run/checkpoint.h"
#include "study/run/parallel_evaluator.h"
#include "study/run/problem_objective.h"
#include "study/run/progress.h"
#include "study/run/results_writer.h"

namespace walkopt {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A run killed inside WriteFileAtomic leaves its "<file>.tmp<pid>" behind.
void RemoveStaleTemporaries(const fs::path& dir) {
  std::error_code ec;
  for (const fs::path& folder : {dir, dir / "trajectories"}) {
    if (!fs::is_directory(folder, ec)) continue;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      if (entry.is_regular_file() && entry.path().filename().string().find(".tmp") !=
                                         std::string::npos) {
        fs::remove(entry.path(), ec);
      }
    }
  }
}

class StudyRunner : public Observer {
 public:
  StudyRunner(const StudyConfig& config, const RunOptions& options)
      : config_(config),
        dir_(config.output),
        log_(options.log ? *options.log : std::cerr),
        progress_(log_, options.tty.value_or(::isatty(2) == 1),
                  {config.max_evaluations, config.max_generations, config.max_wall_seconds}),
        csv_(*config.problem),
        options_(options) {}

  RunOutcome Run() {
    std::optional<Checkpoint> checkpoint = PrepareOutput();
    if (checkpoint && checkpoint->finished) {
      progress_.Line("study " + config_.name + ": already finished (" + checkpoint->stop_reason +
                     ") in " + dir_.string());
      RunOutcome outcome;
      outcome.already_finished = true;
      outcome.result.stop_reason =
          StopReasonFromString(checkpoint->stop_reason).value_or(StopReason::kNone);
      outcome.result.evaluations = checkpoint->evaluations;
      outcome.result.generations = checkpoint->generations;
      return outcome;
    }
    Setup(checkpoint);
    const OptimizeResult result = Optimize(checkpoint);
    Finalize(result);
    return {result, false};
  }

  bool OnGeneration(const Progress& p) override {
    if (p.generation <= replayed_generations_) {
      pending_.clear();  // a loop-owning optimizer re-running generations served from cache
      return true;
    }
    CloseGeneration(p.generation, elapsed_offset_ + p.elapsed_seconds);
    return true;
  }

 private:
  // Checks the output folder against the request; creates nothing.
  std::optional<Checkpoint> PrepareOutput() {
    const fs::path checkpoint_file = dir_ / "checkpoint.json";
    if (!options_.resume) {
      for (const char* f : {"checkpoint.json", "summary.json", "evaluations.csv"}) {
        if (fs::exists(dir_ / f)) {
          throw ConfigError(dir_.string() +
                            ": holds results already; pass --resume to continue them or --out "
                            "DIR for a new folder");
        }
      }
      return std::nullopt;
    }
    std::optional<Checkpoint> c;
    try {
      c = LoadCheckpoint(checkpoint_file);
    } catch (const std::exception& e) {
      throw ConfigError(e.what());
    }
    if (c && c->fingerprint != config_.Fingerprint()) {
      throw ConfigError(checkpoint_file.string() +
                        ": was written by a different config; resume with the config (and "
                        "--seed) it was started with");
    }
    return c;
  }

  void Setup(const std::optional<Checkpoint>& checkpoint) {
    fs::create_directories(dir_);
    RemoveStaleTemporaries(dir_);
    WriteFileAtomic(dir_ / "config.yaml", EmitYaml(config_.Resolved()));
    walking_ = dynamic_cast<const WalkingProblem*>(config_.problem.get()) != nullptr;
    if (walking_) {
      fs::create_directories(dir_ / "trajectories");
      trajectory_problem_ = config_.problem->Clone();
    }
    optimizer_ = config_.MakeConfiguredOptimizer();
    optimizer_->Initialize({config_.problem->Lower(), config_.problem->Upper()}, config_.seed);
    evaluator_ = std::make_unique<ParallelEvaluator>(*config_.problem, config_.threads);
    evaluator_->set_eval_delay_ms(options_.eval_delay_ms);
    evaluator_->set_progress(
        [this](int64_t done, int64_t) {
          progress_.Heartbeat(state_.generations + 1,
                              state_.evaluations + static_cast<int64_t>(pending_.size()) + done,
                              Elapsed());
        },
        options_.tty.value_or(::isatty(2) == 1) ? 1.0 : 5.0);

    state_.fingerprint = config_.Fingerprint();
    state_.optimizer = optimizer_->Name();
    if (checkpoint) {
      state_ = *checkpoint;
      csv_.Reopen(dir_ / "evaluations.csv", checkpoint->evaluations_csv_bytes);
    } else {
      csv_.Create(dir_ / "evaluations.csv");
      state_.evaluations_csv_bytes = csv_.bytes();
    }
    if (optimizer_->OwnsLoop()) {
      const fs::path residuals = dir_ / "residuals.csv";
      if (checkpoint && fs::exists(residuals)) {
        fs::resize_file(residuals, std::min<uint64_t>(fs::file_size(residuals),
                                                      checkpoint->residuals_csv_bytes));
      } else {
        WriteFileAtomic(residuals, "index,residuals\n");
      }
      residuals_csv_.open(residuals, std::ios::binary | std::ios::app);
      state_.residuals_csv_bytes = fs::file_size(residuals);
    }
    // Rebuilt from the checkpoint (dropping rows of generations it does not hold), then
    // appended to: rewriting it every generation would be quadratic for NLopt's many
    // iterations.
    WriteFileAtomic(dir_ / "generations.csv", GenerationsCsv(state_.stats));
    generations_csv_.open(dir_ / "generations.csv", std::ios::binary | std::ios::app);

    std::ostringstream start;
    start << "study " << config_.name << ": " << config_.optimizer_name << " on "
          << config_.problem->Name() << " (" << config_.problem->Dimension()
          << " variables), budget " << config_.DescribeBudget() << ", " << evaluator_->threads()
          << " threads -> " << dir_.string();
    progress_.Line(start.str());
    if (checkpoint) {
      progress_.Line("resuming after generation " + std::to_string(checkpoint->generations) +
                     " (" + std::to_string(checkpoint->evaluations) + " evaluations, " +
                     FormatDuration(checkpoint->elapsed_s) + ")");
      progress_.SetStart(checkpoint->evaluations, checkpoint->generations, checkpoint->elapsed_s);
    }
  }

  OptimizeResult Optimize(const std::optional<Checkpoint>& checkpoint) {
    start_ = Clock::now();
    evaluations_at_start_ = state_.evaluations;
    Budget budget = config_.OptimizerBudget();
    const bool replay = checkpoint && optimizer_->OwnsLoop();
    // Evaluation numbering (and so the seeds) continues from the checkpoint, except for a
    // replaying re-run, which starts again at evaluation 0.
    objective_ = std::make_unique<ProblemObjective>(*evaluator_, config_.seed,
                                                    replay ? 0 : state_.evaluations);
    objective_->set_on_batch([this](const std::vector<EvaluatedPoint>& points) {
      pending_.insert(pending_.end(), points.begin(), points.end());
    });
    if (!checkpoint) return optimizer_->Minimize(*objective_, budget, this);
    elapsed_before_ = checkpoint->elapsed_s;
    if (AskTellOptimizer* ask_tell = optimizer_->AsAskTell()) {
      ask_tell->LoadState(checkpoint->optimizer_state);
      return RunAskTell(*ask_tell, *objective_, budget, this, checkpoint->evaluations,
                        checkpoint->generations, checkpoint->elapsed_s);
    }
    // A loop-owning optimizer cannot load a state: it re-runs from the start, deterministic by
    // seed, and its first evaluations come back from evaluations.csv instead of the simulator.
    std::vector<EvaluatedPoint> cache =
        csv_.Read(dir_ / "evaluations.csv", checkpoint->evaluations);
    if (static_cast<int64_t>(cache.size()) != checkpoint->evaluations) {
      throw std::runtime_error("evaluations.csv holds fewer rows than the checkpoint");
    }
    const std::vector<Vector> residuals =
        ReadResidualsCsv(dir_ / "residuals.csv", checkpoint->evaluations);
    for (size_t i = 0; i < cache.size(); ++i) cache[i].record.residuals = residuals[i];
    objective_->set_replay_cache(std::move(cache));
    replayed_generations_ = checkpoint->generations;
    elapsed_offset_ = checkpoint->elapsed_s;
    // Evaluation and generation counters restart with the re-run; wall time does not.
    if (budget.max_wall_seconds > 0) {
      budget.max_wall_seconds = std::max(1e-6, budget.max_wall_seconds - checkpoint->elapsed_s);
    }
    OptimizeResult result = optimizer_->Minimize(*objective_, budget, this);
    result.wall_seconds += checkpoint->elapsed_s;
    return result;
  }

  double Elapsed() const {
    return elapsed_before_ + std::chrono::duration<double>(Clock::now() - start_).count();
  }

  void CloseGeneration(int64_t generation, double elapsed) {
    const Sense sense = config_.problem->sense();
    std::vector<double> fitness;
    const EvaluatedPoint* gen_best = nullptr;
    for (const auto& p : pending_) {
      if (!p.record.error.empty() && !reported_error_) {
        // Scored as the worst fitness, so the run goes on; say so once.
        progress_.Line("evaluation " + std::to_string(p.index) + ": " + p.record.error);
        reported_error_ = true;
      }
      fitness.push_back(p.record.fitness);
      if (!gen_best || Better(sense, p.record.fitness, gen_best->record.fitness)) gen_best = &p;
      if (!state_.best || Better(sense, p.record.fitness, state_.best->point.record.fitness)) {
        state_.best = BestRecord{generation, p};
      }
    }
    csv_.Append(pending_, generation);
    csv_.Flush();
    GenerationStats stats = ComputeStats(fitness, sense);
    stats.generation = generation;
    state_.evaluations += static_cast<int64_t>(pending_.size());
    stats.evaluations = state_.evaluations;
    stats.best_so_far = state_.best ? state_.best->point.record.fitness : stats.best;
    stats.elapsed_s = elapsed;
    state_.stats.push_back(stats);
    state_.generations = generation;
    state_.elapsed_s = elapsed;
    state_.evaluations_csv_bytes = csv_.bytes();
    if (residuals_csv_.is_open()) {
      for (const auto& p : pending_) {
        const std::string row = ResidualsCsvRow(p);
        residuals_csv_ << row;
        state_.residuals_csv_bytes += row.size();
      }
      residuals_csv_.flush();
    }
    generations_csv_ << GenerationsCsvRow(stats);
    generations_csv_.flush();
    if (walking_ && gen_best) {
      // One extra episode per generation: the best's first run again, for its torso path.
      WriteTrajectory(dir_ / "trajectories" / ("gen_" + std::to_string(generation) + ".csv"),
                      static_cast<WalkingProblem&>(*trajectory_problem_), *gen_best);
    }
    pending_.clear();
    if (generation % config_.checkpoint_every == 0) SaveState(false, nullptr);
    progress_.Generation(stats, state_.evaluations - evaluations_at_start_,
                         std::chrono::duration<double>(Clock::now() - start_).count());
  }

  void SaveState(bool finished, const OptimizeResult* result) {
    state_.optimizer_state = optimizer_->OwnsLoop() ? nlohmann::json() : optimizer_->SaveState();
    state_.finished = finished;
    if (result) {
      state_.stop_reason = ToString(result->stop_reason);
      state_.message = result->message;
    }
    SaveCheckpoint(dir_ / "checkpoint.json", state_);
  }

  void Finalize(OptimizeResult result) {
    // A loop-owning optimizer may evaluate after its last iteration report: those rows still
    // belong in evaluations.csv, as one more generation.
    if (!pending_.empty()) CloseGeneration(state_.generations + 1, Elapsed());
    result.evaluations = state_.evaluations;
    progress_.Finish();
    const int threads = evaluator_->threads();
    if (state_.best) {
      WriteBestIndividual(dir_ / "best.yaml", config_.name, *config_.problem, *state_.best);
    }
    WriteFileAtomic(dir_ / "summary.json",
                    SummaryJson(config_.name, result, config_.seed, threads, *config_.problem,
                                state_.best)
                            .dump(2) +
                        "\n");
    // After a failure the last generation's checkpoint stays, so --resume can try again.
    if (result.stop_reason != StopReason::kFailure) SaveState(true, &result);
    std::ostringstream done;
    done << "study " << config_.name << ": " << ToString(result.stop_reason);
    if (!result.message.empty()) done << " (" << result.message << ")";
    done << " after " << result.evaluations << " evaluations, " << state_.generations
         << " generations, " << FormatDuration(result.wall_seconds);
    if (state_.best) {
      done << "; best fitness " << FormatDouble(state_.best->point.record.fitness)
           << " (evaluation " << state_.best->point.index << ")";
    }
    done << " -> " << dir_.string();
    progress_.Line(done.str());
  }

  const StudyConfig& config_;
  fs::path dir_;
  std::ostream& log_;
  ProgressReporter progress_;
  EvaluationsCsv csv_;
  std::ofstream generations_csv_;
  std::ofstream residuals_csv_;
  RunOptions options_;
  bool walking_ = false;
  bool reported_error_ = false;
  std::unique_ptr<Problem> trajectory_problem_;
  std::unique_ptr<Optimizer> optimizer_;
  std::unique_ptr<ParallelEvaluator> evaluator_;
  std::unique_ptr<ProblemObjective> objective_;
  Checkpoint state_;  // counters, best so far and statistics: what checkpoint.json holds
  std::vector<EvaluatedPoint> pending_;  // evaluations of the generation still running
  int64_t replayed_generations_ = 0;
  double elapsed_offset_ = 0;  // loop-owning resume: Progress times restart at zero
  double elapsed_before_ = 0;
  int64_t evaluations_at_start_ = 0;
  Clock::time_point start_ = Clock::now();
};

}  // namespace

RunOutcome RunStudy(const StudyConfig& config, const RunOptions& options) {
  StudyRunner runner(config, options);
  return runner.Run();
}

}  // namespace walkopt
