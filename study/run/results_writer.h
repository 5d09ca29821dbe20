#ifndef WALKOPT_STUDY_RUN_RESULTS_WRITER_H_
#define WALKOPT_STUDY_RUN_RESULTS_WRITER_H_

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "optimizers/types.h"
#include "problems/problem.h"
#include "study/run/problem_objective.h"

namespace walkopt {

// Fitness statistics of one generation's evaluations (problem units), a generations.csv row.
struct GenerationStats {
  int64_t generation = 0;
  int64_t evaluations = 0;  // cumulative after this generation
  double best = 0, mean = 0, median = 0, q1 = 0, q3 = 0, min = 0, max = 0;
  double best_so_far = 0;
  double elapsed_s = 0;
};

// The best evaluation so far, with what produced it.
struct BestRecord {
  int64_t generation = 0;
  EvaluatedPoint point;
};

// Statistics of `fitness` (non-empty); "best" follows the problem's sense.
GenerationStats ComputeStats(const std::vector<double>& fitness, Sense sense);
// True when fitness a is strictly better than b in the problem's sense.
bool Better(Sense sense, double a, double b);

// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a
// reader (or a resumed run after kill -9) never sees a half-written file.
void WriteFileAtomic(const std::filesystem::path& path, const std::string& content);
// Files that belong together (a report's .md and .json): every one is written to its
// temporary first, and only when all are written are they renamed over their paths, so a
// failed write replaces none of them (only a crash between the renames could part them).
void WriteFilesAtomic(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

// evaluations.csv: index, generation, seed, genes by name, per-run columns for walking
// problems (run{r}_duration, _dx, _dy, _score, _fell; r from 1), every objective by name for
// a multi-objective problem (f1, f2, ...; none for one objective), fitness. Rows are appended
// and flushed per generation; a resume truncates back to the checkpointed size.
class EvaluationsCsv {
 public:
  explicit EvaluationsCsv(const Problem& problem);

  std::vector<std::string> Header() const;
  std::string Row(const EvaluatedPoint& point, int64_t generation) const;

  // Creates the file with its header (fresh run) ...
  void Create(const std::filesystem::path& path);
  // ... or reopens it cut back to `bytes` (resume). Throws if the header does not match.
  void Reopen(const std::filesystem::path& path, uint64_t bytes);
  void Append(const std::vector<EvaluatedPoint>& points, int64_t generation);
  void Flush();
  uint64_t bytes() const { return bytes_; }

  // Reads rows back (for the replay cache): at most `max_rows` rows.
  std::vector<EvaluatedPoint> Read(const std::filesystem::path& path, int64_t max_rows) const;

 private:
  std::vector<std::string> genes_;
  std::vector<std::string> objectives_;  // multi-objective problems only
  int runs_ = 0;                         // run columns per row (walking problems)
  std::ofstream out_;
  uint64_t bytes_ = 0;
};

// generations.csv: header and rows; a row alone for appending.
// residuals.csv, kept only for loop-owning optimizers: `index,r...` per evaluation (any number
// of residuals), so a resumed ceres:lsq gets the recorded residuals instead of re-simulating.
std::string ResidualsCsvRow(const EvaluatedPoint& point);
// Residuals of evaluations 0..max_rows-1 by index (rows past the file's end stay empty).
std::vector<Vector> ReadResidualsCsv(const std::filesystem::path& path, int64_t max_rows);

std::string GenerationsCsv(const std::vector<GenerationStats>& stats);
std::string GenerationsCsvRow(const GenerationStats& stats);
std::vector<std::string> GenerationsCsvHeader();

// Full gene map of a point: Problem::NamedGenes.
std::map<std::string, double> GeneMap(const Problem& problem, const Vector& x);

// A run as summary.json and `study replay --json` show it: the paper's Table 3 fields of its
// one JSON form (problems/record_json.h).
nlohmann::json ResultRunJson(const RunRecord& run);
nlohmann::json SummaryJson(const std::string& study, const OptimizeResult& result, uint64_t seed,
                           int threads, const Problem& problem,
                           const std::optional<BestRecord>& best);
// best.yaml via SaveIndividual (with the problem's Settings(), when it has them).
void WriteBestIndividual(const std::filesystem::path& path, const std::string& study,
                         const Problem& problem, const BestRecord& best);

// Number formatting used in every CSV: shortest text that reads back to the same double.
std::string FormatDouble(double v);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_RESULTS_WRITER_H_
