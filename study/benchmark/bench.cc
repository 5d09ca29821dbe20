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
#include "study/run/task_scheduler.h"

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

std::vector<BenchRun> RunBench(const BenchConfig& config, int threads, std::ostream* log,
                               const std::vector<BenchRun>& done_before,
                               const BenchCheckpointFn& on_run) {
  auto key = [](const std::string& optimizer, const std::string& problem, uint64_t seed) {
    return optimizer + "\n" + problem + "\n" + std::to_string(seed);
  };
  std::map<std::string, const BenchRun*> previous;
  for (const BenchRun& r : done_before) previous[key(r.optimizer, r.problem, r.seed)] = &r;
  struct Job {
    size_t problem, optimizer;
    uint64_t seed;
  };
  std::vector<Job> jobs;
  for (size_t p = 0; p < config.problems.size(); ++p) {
    for (size_t o = 0; o < config.optimizers.size(); ++o) {
      for (uint64_t seed : config.seeds) jobs.push_back({p, o, seed});
    }
  }
  const int total_threads = ResolveThreads(threads);
  const int run_threads = static_cast<int>(std::min<size_t>(total_threads, jobs.size()));
  // Left-over cores evaluate inside the runs (a long walking bench with few runs).
  const int eval_threads = std::max(1, total_threads / std::max(1, run_threads));

  std::vector<BenchRun> rows(jobs.size());
  std::vector<bool> finished(jobs.size(), false);
  size_t done = 0;
  for (size_t i = 0; i < jobs.size(); ++i) {
    const auto it = previous.find(key(config.optimizers[jobs[i].optimizer].label,
                                      config.problems[jobs[i].problem].label, jobs[i].seed));
    if (it == previous.end()) continue;
    rows[i] = *it->second;
    finished[i] = true;
    ++done;
  }
  if (log && done > 0) *log << "resuming: " << done << " of " << jobs.size() << " runs done\n";
  auto finished_rows = [&] {
    std::vector<BenchRun> out;
    for (size_t i = 0; i < rows.size(); ++i) {
      if (finished[i]) out.push_back(rows[i]);
    }
    return out;
  };
  std::mutex mutex;  // guards rows, finished, done and the log
  auto store = [&](size_t i, BenchRun row) {
    std::lock_guard<std::mutex> lock(mutex);
    rows[i] = std::move(row);
    finished[i] = true;
    ++done;
    if (on_run) on_run(finished_rows());
    if (log) {
      const BenchRun& r = rows[i];
      *log << "[" << done << "/" << jobs.size() << "] " << r.optimizer << " on " << r.problem
           << " seed " << r.seed << ": " << r.Result().BriefReport() << ", best "
           << r.best_fitness << " (" << r.wall_seconds << " s)\n"
           << std::flush;
    }
  };
  // The runs still to do, in the bench's order; under mpirun the other ranks take whole runs.
  std::vector<size_t> todo;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!finished[i]) todo.push_back(i);
  }
  const std::unique_ptr<RemoteWorkers> remote =
      RemoteWorkers::Connect(nlohmann::json::object(), threads);
  TaskBatch batch;
  batch.total = static_cast<int64_t>(todo.size());
  batch.local_workers = run_threads;
  auto job_of = [&](int64_t task) -> const Job& { return jobs[todo[static_cast<size_t>(task)]]; };
  batch.run_local = [&](int64_t task, int) {
    const Job& job = job_of(task);
    store(todo[static_cast<size_t>(task)],
          RunBenchJob(config.problems[job.problem], config.optimizers[job.optimizer], job.seed,
                      config.max_evaluations, config.stop_at_target, eval_threads));
  };
  batch.remote = remote.get();
  batch.request = [&](int64_t task) {
    const Job& job = job_of(task);
    return BenchJobRequest(config.problems[job.problem], config.optimizers[job.optimizer], job.seed,
                           config.max_evaluations, config.stop_at_target);
  };
  batch.accept = [&](int64_t task, const nlohmann::json& answer) {
    store(todo[static_cast<size_t>(task)], BenchRunFromAnswer(answer));
  };
  RunTasks(batch);
  return rows;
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
