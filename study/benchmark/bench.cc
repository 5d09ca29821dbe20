// Running optimizers: one traced run (`study optimize`, and each run of `study bench`), the
// bench over optimizers x problems x seeds, and its per-cell summary. The bench's config
// reader is bench_config.cc, its files and figures bench_output.cc and bench_traces.cc.
#include "study/benchmark/bench.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <ostream>
#include <thread>

#include "optimizers/registry.h"
#include "study/benchmark/bench_jobs.h"
#include "study/run/config.h"
#include "study/run/results_writer.h"
#include "study/run/runner.h"
#include "study/tasks/task_scheduler.h"

namespace walkopt {

namespace {

// The best-so-far trace of a run, from every evaluation in order: the runner hands over each
// generation's points whole, a loop-owning optimizer's too, so evaluations-to-target is exact.
class TraceRecorder : public RunRecorder {
 public:
  explicit TraceRecorder(TracedRun& run) : run_(run) {}
  void OnStart(const RunStart& start) override { sense_ = start.config.problem->sense(); }
  void OnGeneration(const GenerationRecord& generation) override {
    for (const EvaluatedPoint& p : generation.points) {
      ++evaluations_;
      const double f = MinimizedObjective(sense_, p.record.fitness);
      if (std::isnan(f) || (!run_.trace.empty() && f >= run_.trace.back().best)) continue;
      run_.trace.push_back({evaluations_, f});
    }
  }
  void OnFinish(const RunEnd& end) override { run_.best = end.state.best; }

 private:
  TracedRun& run_;
  Sense sense_ = Sense::kMinimize;
  int64_t evaluations_ = 0;
};

}  // namespace

TracedRun RunTraced(const StudyConfig& config) {
  TracedRun run;
  TraceRecorder trace(run);
  RunOptions options;
  options.results_folder = false;
  options.recorders = {&trace};
  run.result = RunStudy(config, options).result;
  run.result.seed = config.seed;
  run.best_fitness = FitnessFromObjective(config.problem->sense(), run.result.best_objective);
  return run;
}

nlohmann::json RunSummaryJson(const TracedRun& run, const Problem& problem, int threads) {
  nlohmann::json out = SummaryJson("", run.result, run.result.seed, threads, problem, run.best);
  out.erase("study");
  out["dimension"] = problem.Dimension();
  if (out["best"].is_null()) out["best"] = nlohmann::json::object();
  // The optimizer's own best (what it reports) is the one to show, as a plain vector.
  out["best"]["fitness"] =
      std::isfinite(run.best_fitness) ? nlohmann::json(run.best_fitness) : nlohmann::json(nullptr);
  out["best"]["x"] = run.result.best_x;
  return out;
}

namespace {

struct BenchJob {
  size_t problem, optimizer;
  uint64_t seed;
};

// The bench's runs in its order (problem, optimizer, seed) and their rows as they finish;
// Store is called from the run threads.
class BenchRows {
 public:
  BenchRows(const BenchConfig& config, std::ostream* log, const BenchCheckpointFn& on_run)
      : config_(config), log_(log), on_run_(on_run) {
    for (size_t p = 0; p < config.problems.size(); ++p) {
      for (size_t o = 0; o < config.optimizers.size(); ++o) {
        for (uint64_t seed : config.seeds) jobs_.push_back({p, o, seed});
      }
    }
    rows_.resize(jobs_.size());
    finished_.assign(jobs_.size(), false);
  }

  // Keeps the runs of a previous runs.csv (--resume); returns the indices still to run.
  std::vector<size_t> Restore(const std::vector<BenchRun>& done_before) {
    auto key = [](const std::string& optimizer, const std::string& problem, uint64_t seed) {
      return optimizer + "\n" + problem + "\n" + std::to_string(seed);
    };
    std::map<std::string, const BenchRun*> previous;
    for (const BenchRun& r : done_before) previous[key(r.optimizer, r.problem, r.seed)] = &r;
    std::vector<size_t> todo;
    for (size_t i = 0; i < jobs_.size(); ++i) {
      const auto it = previous.find(key(config_.optimizers[jobs_[i].optimizer].label,
                                        config_.problems[jobs_[i].problem].label, jobs_[i].seed));
      if (it == previous.end()) {
        todo.push_back(i);
        continue;
      }
      rows_[i] = *it->second;
      finished_[i] = true;
      ++done_;
    }
    if (log_ && done_ > 0)
      *log_ << "resuming: " << done_ << " of " << jobs_.size() << " runs done\n";
    return todo;
  }

  void Store(size_t i, BenchRun row) {
    std::lock_guard<std::mutex> lock(mutex_);
    rows_[i] = std::move(row);
    finished_[i] = true;
    ++done_;
    if (on_run_) on_run_(Finished());
    if (log_) {
      const BenchRun& r = rows_[i];
      *log_ << "[" << done_ << "/" << jobs_.size() << "] " << r.optimizer << " on " << r.problem
            << " seed " << r.seed << ": " << r.Result().BriefReport() << ", best " << r.best_fitness
            << " (" << r.wall_seconds << " s)\n"
            << std::flush;
    }
  }

  const std::vector<BenchJob>& jobs() const { return jobs_; }
  const std::vector<BenchRun>& rows() const { return rows_; }

 private:
  std::vector<BenchRun> Finished() const {
    std::vector<BenchRun> out;
    for (size_t i = 0; i < rows_.size(); ++i) {
      if (finished_[i]) out.push_back(rows_[i]);
    }
    return out;
  }

  const BenchConfig& config_;
  std::ostream* log_;
  const BenchCheckpointFn& on_run_;
  std::vector<BenchJob> jobs_;
  std::vector<BenchRun> rows_;
  std::vector<bool> finished_;
  size_t done_ = 0;
  std::mutex mutex_;  // guards rows_, finished_, done_ and the log
};

}  // namespace

std::vector<BenchRun> RunBench(const BenchConfig& config, int threads, std::ostream* log,
                               const std::vector<BenchRun>& done_before,
                               const BenchCheckpointFn& on_run) {
  BenchRows rows(config, log, on_run);
  // The runs still to do, in the bench's order; under mpirun the other ranks take whole runs.
  const std::vector<size_t> todo = rows.Restore(done_before);
  const int total_threads = ResolveThreads(threads);
  const int run_threads = static_cast<int>(std::min<size_t>(total_threads, rows.jobs().size()));
  // Left-over cores evaluate inside the runs (a long walking bench with few runs).
  const int eval_threads = std::max(1, total_threads / std::max(1, run_threads));
  const std::unique_ptr<RemoteWorkers> remote =
      RemoteWorkers::Connect(nlohmann::json::object(), threads);
  TaskBatch batch;
  batch.total = static_cast<int64_t>(todo.size());
  batch.local_workers = run_threads;
  auto index = [&](int64_t task) { return todo[static_cast<size_t>(task)]; };
  auto job_of = [&](int64_t task) -> const BenchJob& { return rows.jobs()[index(task)]; };
  batch.run_local = [&](int64_t task, int) {
    const BenchJob& job = job_of(task);
    rows.Store(index(task),
               RunBenchJob(config.problems[job.problem], config.optimizers[job.optimizer], job.seed,
                           config.max_evaluations, config.stop_at_target, eval_threads));
  };
  batch.remote = remote.get();
  batch.request = [&](int64_t task) {
    const BenchJob& job = job_of(task);
    return BenchJobRequest(config.problems[job.problem], config.optimizers[job.optimizer], job.seed,
                           config.max_evaluations, config.stop_at_target);
  };
  batch.accept = [&](int64_t task, const nlohmann::json& answer) {
    rows.Store(index(task), BenchRunFromAnswer(answer));
  };
  RunTasks(batch);
  return rows.rows();
}

std::vector<BenchCell> SummarizeBench(const BenchConfig& config,
                                      const std::vector<BenchRun>& runs) {
  std::vector<BenchCell> cells;
  for (const BenchProblem& problem : config.problems) {
    for (const BenchOptimizer& opt : config.optimizers) {
      BenchCell cell;
      cell.optimizer = opt.label;
      cell.problem = problem.label;
      cell.dimension = problem.problem->Dimension();
      cell.target = problem.target;
      std::vector<double> best, wall;
      std::vector<RunLength> outcomes;
      for (const BenchRun& run : runs) {
        if (run.optimizer != opt.label || run.problem != problem.label) continue;
        ++cell.runs;
        if (run.evals_to_target) ++cell.successes;
        if (run.stop_reason == StopReason::kFailure) ++cell.failures;
        best.push_back(run.best_fitness);
        wall.push_back(run.wall_seconds);
        outcomes.push_back({run.evaluations, run.evals_to_target});
      }
      cell.best = ComputeQuartiles(best);
      cell.art = AverageRunningTime(outcomes);
      cell.median_wall_seconds = Median(wall);
      cells.push_back(cell);
    }
  }
  return cells;
}

}  // namespace walkopt
