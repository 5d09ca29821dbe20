#include "study/run/runner.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "study/run/checkpoint.h"
#include "study/run/folder_recorders.h"
#include "study/run/parallel_evaluator.h"
#include "study/run/pareto_recorder.h"
#include "study/run/problem_objective.h"
#include "study/run/progress.h"
#include "study/run/results_writer.h"
#include "study/tasks/task_server.h"

namespace walkopt {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Evaluates the study and keeps its state (counters, best so far, statistics: what
// checkpoint.json holds); every file and progress line comes from its recorders.
class StudyRunner : public Observer {
 public:
  StudyRunner(const StudyConfig& config, const RunOptions& options)
      : config_(config),
        dir_(config.output),
        options_(options),
        tty_(options.tty.value_or(::isatty(2) == 1)),
        progress_(options.log ? *options.log : std::cerr, tty_,
                  {config.max_evaluations, config.max_generations, config.max_wall_seconds}) {}

  RunOutcome Run() {
    std::optional<Checkpoint> checkpoint;
    if (options_.results_folder) checkpoint = PrepareOutput();
    if (checkpoint && checkpoint->finished) {
      progress_.OnMessage("study " + config_.name + ": already finished (" +
                          checkpoint->stop_reason + ") in " + dir_.string());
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
    if (c) CheckCsvLengths(*c);
    return c;
  }

  // Resume cuts each CSV back to the length the checkpoint recorded; a shorter file lost rows
  // the checkpoint counts (cut, replaced), and extending it would write zeros into results.
  void CheckCsvLengths(const Checkpoint& c) const {
    const std::pair<const char*, uint64_t> files[] = {{"evaluations.csv", c.evaluations_csv_bytes},
                                                      {"residuals.csv", c.residuals_csv_bytes}};
    for (const auto& [name, bytes] : files) {
      const fs::path file = dir_ / name;
      std::error_code ec;
      const uint64_t size = fs::exists(file) ? fs::file_size(file, ec) : 0;
      if (bytes > 0 && size < bytes) {
        throw ConfigError(file.string() + ": holds " + std::to_string(size) +
                          " bytes but the checkpoint counts " + std::to_string(bytes) +
                          ": the file was cut or replaced, so these results cannot be resumed");
      }
    }
  }

  void Setup(const std::optional<Checkpoint>& checkpoint) {
    if (options_.results_folder) {
      fs::create_directories(dir_);
      RemoveStaleTemporaries(dir_);
    }
    optimizer_ = config_.MakeConfiguredOptimizer();
    optimizer_->Initialize({config_.problem->Lower(), config_.problem->Upper()}, config_.seed);
    evaluator_ = std::make_unique<ParallelEvaluator>(*config_.problem, config_.threads);
    evaluator_->set_eval_delay_ms(options_.eval_delay_ms);
    if (options_.results_folder) {
      evaluator_->Distribute(ProblemSpec(EmitYaml(config_.problem_node)), config_.threads);
      SetHeartbeat();
    }

    state_.optimizer = optimizer_->Name();
    if (options_.results_folder) {
      state_.fingerprint = config_.Fingerprint();
      if (checkpoint) state_ = *checkpoint;
      AddFolderRecorders();
    } else {
      recorders_ = options_.recorders;
    }
    const RunStart start{config_, dir_, evaluator_->threads(), checkpoint, evaluator_->ranks()};
    for (RunRecorder* r : recorders_) r->OnStart(start);
  }

  // The progress line's heartbeat inside a long generation (a results folder's runs only:
  // a run without one evaluates its one-thread batches inline, with no watcher thread).
  void SetHeartbeat() {
    evaluator_->set_progress(
        [this](int64_t done, int64_t) {
          const int64_t evaluations =
              state_.evaluations + static_cast<int64_t>(pending_.size()) + done;
          for (RunRecorder* r : recorders_) {
            r->OnHeartbeat(state_.generations + 1, evaluations, Elapsed());
          }
        },
        tty_ ? 1.0 : 5.0);
  }

  void AddFolderRecorders() {
    evaluations_ = std::make_unique<EvaluationsRecorder>(*config_.problem, optimizer_->OwnsLoop());
    checkpoint_ =
        std::make_unique<CheckpointRecorder>(*optimizer_, *evaluations_, config_.checkpoint_every);
    // Checkpoint after every file it points into, progress last.
    recorders_ = {evaluations_.get(), &generations_};
    recorders_.insert(recorders_.end(), options_.recorders.begin(), options_.recorders.end());
    recorders_.push_back(&results_);
    // A multi-objective study's front files: after summary.json, which they add to, and before
    // the checkpoint.
    if (config_.problem->NumObjectives() > 1) {
      pareto_ = std::make_unique<ParetoRecorder>(*config_.problem);
      recorders_.push_back(pareto_.get());
    }
    recorders_.insert(recorders_.end(), {checkpoint_.get(), &progress_});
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
        EvaluationsCsv(*config_.problem).Read(dir_ / "evaluations.csv", checkpoint->evaluations);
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
    for (const auto& p : pending_) {
      if (!p.record.error.empty() && !reported_error_) {
        // Scored as the worst fitness, so the run goes on; say so once.
        for (RunRecorder* r : recorders_) {
          r->OnMessage("evaluation " + std::to_string(p.index) + ": " + p.record.error);
        }
        reported_error_ = true;
      }
      fitness.push_back(p.record.fitness);
      if (!state_.best || Better(sense, p.record.fitness, state_.best->point.record.fitness)) {
        state_.best = BestRecord{generation, p};
      }
    }
    GenerationStats stats = ComputeStats(fitness, sense);
    stats.generation = generation;
    state_.evaluations += static_cast<int64_t>(pending_.size());
    stats.evaluations = state_.evaluations;
    stats.best_so_far = state_.best ? state_.best->point.record.fitness : stats.best;
    stats.elapsed_s = elapsed;
    state_.stats.push_back(stats);
    state_.generations = generation;
    state_.elapsed_s = elapsed;
    const GenerationRecord record{pending_, stats, state_,
                                  state_.evaluations - evaluations_at_start_,
                                  std::chrono::duration<double>(Clock::now() - start_).count()};
    for (RunRecorder* r : recorders_) r->OnGeneration(record);
    pending_.clear();
  }

  void Finalize(OptimizeResult result) {
    // A loop-owning optimizer may evaluate after its last iteration report: those rows still
    // belong in evaluations.csv, as one more generation.
    if (!pending_.empty()) CloseGeneration(state_.generations + 1, Elapsed());
    result.evaluations = state_.evaluations;
    const RunEnd end{result, state_};
    for (RunRecorder* r : recorders_) r->OnFinish(end);
  }

  const StudyConfig& config_;
  fs::path dir_;
  RunOptions options_;
  bool tty_;
  GenerationsRecorder generations_;
  ResultsRecorder results_;
  ProgressRecorder progress_;
  std::unique_ptr<EvaluationsRecorder> evaluations_;
  std::unique_ptr<CheckpointRecorder> checkpoint_;
  std::unique_ptr<ParetoRecorder> pareto_;
  std::vector<RunRecorder*> recorders_;
  bool reported_error_ = false;
  std::unique_ptr<Optimizer> optimizer_;
  std::unique_ptr<ParallelEvaluator> evaluator_;
  std::unique_ptr<ProblemObjective> objective_;
  Checkpoint state_;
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
