#ifndef WALKOPT_STUDY_BENCHMARK_BENCH_H_
#define WALKOPT_STUDY_BENCHMARK_BENCH_H_

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "optimizers/optimizer.h"
#include "optimizers/types.h"
#include "problems/problem.h"
#include "study/run/config.h"
#include "study/run/results_writer.h"
#include "study/run/statistics.h"

namespace walkopt {

// One optimizer run on one problem with its best-so-far trace. Used by `study optimize` (one
// run) and `study bench` (many).
struct TracedRun {
  OptimizeResult result;
  double best_fitness = 0;         // result.best_objective in the problem's own sense
  std::vector<TracePoint> trace;   // best-so-far OBJECTIVE (minimised) per improvement
  std::optional<BestRecord> best;  // the best evaluation, as summary.json has it
};

// Runs `config` as a study without a results folder (RunStudy with a trace recorder only):
// evaluation i gets seed DeriveSeed(config.seed, i), as in a study.
TracedRun RunTraced(const StudyConfig& config);

// The run as a study's summary.json would describe it (SummaryJson's keys without `study`),
// plus `dimension` and best.x, the best point as a vector.
nlohmann::json RunSummaryJson(const TracedRun& run, const Problem& problem, int threads);

// --- `study bench` ---------------------------------------------------------------------------

struct BenchOptimizer {
  std::string label;  // unique column name; defaults to the registry name
  std::string name;
  nlohmann::json params = nlohmann::json::object();
};

struct BenchProblem {
  std::string label;             // unique; defaults to the problem's Name()
  std::optional<double> target;  // fitness, in the problem's own sense
  std::shared_ptr<const Problem> problem;
  // `start`: every optimizer's warm start on this problem (none: each one's own default).
  std::optional<Vector> start;
  YAML::Node settings;  // the entry's problem keys, to rebuild it on another rank
};

struct BenchConfig {
  std::string file;
  std::string name;
  std::vector<uint64_t> seeds;
  std::vector<BenchOptimizer> optimizers;
  std::vector<BenchProblem> problems;
  int64_t max_evaluations = 0;
  bool stop_at_target = false;  // false: run the whole budget, so best-at-budget is comparable
  std::string fingerprint;      // the file's YAML re-emitted (comments dropped), for --resume
};

// Reads and validates a bench file, building every optimizer and problem once, so a config
// that loads cannot fail later for a config reason. Throws ConfigError; writes nothing.
BenchConfig LoadBenchConfig(const std::string& file);

// One row of runs.csv.
struct BenchRun {
  std::string optimizer;
  std::string problem;
  int dimension = 0;
  uint64_t seed = 0;
  double best_fitness = 0;
  int64_t evaluations = 0;
  std::optional<int64_t> evals_to_target;
  StopReason stop_reason = StopReason::kNone;
  double wall_seconds = 0;
  std::string message;
  std::vector<TracePoint> trace;
  // Multi-objective problems: the final non-dominated set's hypervolume against the problem's
  // reference point (a multi-objective optimizer's front; unset for the others).
  std::optional<double> hypervolume;

  // The run's outcome as an OptimizeResult (for its BriefReport).
  OptimizeResult Result() const {
    OptimizeResult r;
    r.optimizer = optimizer;
    r.seed = seed;
    r.evaluations = evaluations;
    r.wall_seconds = wall_seconds;
    r.stop_reason = stop_reason;
    r.message = message;
    return r;
  }
};

// Runs optimizers x problems x seeds on `threads` threads (0 = all cores): whole runs in
// parallel, each deterministic by its seed. Progress lines go to `log` when given. Runs in
// `done` (a previous runs.csv, --resume) are kept, not re-run. `on_run` is called under a lock
// after every finished run with the finished rows so far (to checkpoint runs.csv).
using BenchCheckpointFn = std::function<void(const std::vector<BenchRun>& finished)>;
std::vector<BenchRun> RunBench(const BenchConfig& config, int threads, std::ostream* log,
                               const std::vector<BenchRun>& done = {},
                               const BenchCheckpointFn& on_run = nullptr);

// runs.csv, written and read back (for --resume; the traces are in traces.csv).
std::string RunsCsv(const std::vector<BenchRun>& runs);
std::vector<BenchRun> ReadRunsCsv(const std::string& file);  // throws ConfigError

// traces.csv: every run's best-so-far trace, one row per improvement (optimizer, problem, seed,
// evaluation, best_fitness), best_fitness in the problem's sense. ReadTracesCsv (--resume) sets
// the trace of each run of `runs` that has rows in `file` and returns how many did; throws
// ConfigError for a malformed file.
std::string TracesCsv(const BenchConfig& config, const std::vector<BenchRun>& runs);
// TracesCsv is this header line, then TraceRows of each run in order (a checkpoint formats each
// finished run's rows once, not all of them after every run).
inline constexpr char kTracesCsvHeader[] = "optimizer,problem,seed,evaluation,best_fitness\n";
std::string TraceRows(const BenchConfig& config, const BenchRun& run);
int ReadTracesCsv(const std::string& file, const BenchConfig& config, std::vector<BenchRun>& runs);

// One cell of the results table: an optimizer on a problem over all seeds.
struct BenchCell {
  std::string optimizer;
  std::string problem;
  int dimension = 0;
  std::optional<double> target;
  int runs = 0;
  int successes = 0;
  Quartiles best;  // best fitness at the end of the run
  double art = 0;  // COCO aRT; +inf without a success
  double median_wall_seconds = 0;
  int failures = 0;  // runs that stopped with kFailure
};
std::vector<BenchCell> SummarizeBench(const BenchConfig& config, const std::vector<BenchRun>& runs);

std::string BenchTableMarkdown(const BenchConfig& config, const std::vector<BenchCell>& cells);

// Run-length ECDF figure: fraction of runs at the target against evaluations (log x), one
// step line per series. Writes <dir>/<stem>.dat, <stem>.gp and <stem>.png; returns the PNG.
struct EcdfSeries {
  std::string label;
  std::vector<EcdfPoint> points;
};
std::string PlotEcdf(const std::vector<EcdfSeries>& series, int64_t max_evaluations,
                     const std::string& title, const std::string& dir, const std::string& stem);

// Convergence figure of one problem: per optimizer, the median over seeds of the best-so-far
// fitness (problem's sense) against evaluations (log x), a min..max band and the target.
// Writes <dir>/convergence_<label>.dat, .gp and .png; returns the PNG.
std::string PlotConvergence(const BenchConfig& config, const BenchProblem& problem,
                            const std::vector<BenchRun>& runs, const std::string& dir);

// Multi-objective problems: the hypervolume at budget per optimizer and problem, median and
// quartiles over seeds, beside the true front's (table_hypervolume.csv / .md). Empty strings
// when no problem has two objectives.
std::string HypervolumeTableCsv(const BenchConfig& config, const std::vector<BenchRun>& runs);
std::string HypervolumeTableMarkdown(const BenchConfig& config, const std::vector<BenchRun>& runs);

// Writes runs.csv, traces.csv, table.csv, table.md, the hypervolume tables and (with `plot`) the
// ECDF and convergence figures into `dir`. Returns the paths written.
std::vector<std::string> WriteBenchResults(const BenchConfig& config,
                                           const std::vector<BenchRun>& runs,
                                           const std::string& dir, bool plot);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_BENCHMARK_BENCH_H_
