#include "study/run/results_writer.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "problems/individual.h"
#include "problems/record_json.h"
#include "study/run/statistics.h"

namespace walkopt {
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double ParseDouble(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) {
    throw std::runtime_error("evaluations.csv: bad number '" + s + "'");
  }
  return v;
}

std::string Join(const std::vector<std::string>& cells) {
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    out += cells[i];
  }
  return out;
}

}  // namespace

std::string FormatDouble(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

bool Better(Sense sense, double a, double b) {
  return MinimizedObjective(sense, a) < MinimizedObjective(sense, b);
}

GenerationStats ComputeStats(const std::vector<double>& fitness, Sense sense) {
  GenerationStats s;
  if (fitness.empty()) return s;
  std::vector<double> sorted = fitness;
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  s.best = sense == Sense::kMaximize ? s.max : s.min;
  s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(sorted.size());
  s.median = Quantile(sorted, 0.5);
  s.q1 = Quantile(sorted, 0.25);
  s.q3 = Quantile(sorted, 0.75);
  return s;
}

namespace {

std::filesystem::path TemporaryOf(const std::filesystem::path& path) {
  return path.string() + ".tmp" + std::to_string(::getpid());
}

// Writes `content` to TemporaryOf(path); false (and no temporary left) if it could not.
bool WriteTemporary(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path tmp = TemporaryOf(path);
  bool written = false;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) {
      out << content;
      out.flush();
      written = static_cast<bool>(out);
    }
  }
  if (!written) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
  }
  return written;
}

}  // namespace

void WriteFileAtomic(const std::filesystem::path& path, const std::string& content) {
  WriteFilesAtomic({{path, content}});
}

void WriteFilesAtomic(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  for (size_t i = 0; i < files.size(); ++i) {
    // A full disk must leave the previous files and no half-written temporary behind.
    if (!WriteTemporary(files[i].first, files[i].second)) {
      std::error_code ec;
      for (size_t k = 0; k < i; ++k) std::filesystem::remove(TemporaryOf(files[k].first), ec);
      throw std::runtime_error("cannot write " + files[i].first.string() +
                               " (disk full or not writable)");
    }
  }
  for (const auto& [path, content] : files) std::filesystem::rename(TemporaryOf(path), path);
}

EvaluationsCsv::EvaluationsCsv(const Problem& problem)
    : genes_(problem.VariableNames()), runs_(problem.EpisodesPerEvaluation()) {
  if (problem.NumObjectives() > 1) objectives_ = problem.ObjectiveNames();
}

std::vector<std::string> EvaluationsCsv::Header() const {
  std::vector<std::string> h = {"index", "generation", "seed"};
  h.insert(h.end(), genes_.begin(), genes_.end());
  for (int r = 1; r <= runs_; ++r) {
    const std::string p = "run" + std::to_string(r) + "_";
    for (const char* c : {"duration", "dx", "dy", "score", "fell"}) h.push_back(p + c);
  }
  h.insert(h.end(), objectives_.begin(), objectives_.end());
  h.push_back("fitness");
  return h;
}

std::string EvaluationsCsv::Row(const EvaluatedPoint& p, int64_t generation) const {
  std::vector<std::string> cells = {std::to_string(p.index), std::to_string(generation),
                                    std::to_string(p.seed)};
  for (size_t i = 0; i < genes_.size(); ++i) {
    cells.push_back(i < p.x.size() ? FormatDouble(p.x[i]) : "nan");
  }
  for (int r = 0; r < runs_; ++r) {
    if (r < static_cast<int>(p.record.runs.size())) {
      const RunRecord& run = p.record.runs[static_cast<size_t>(r)];
      for (double v : {run.duration_s, run.dx, run.dy, run.score}) cells.push_back(FormatDouble(v));
      cells.push_back(run.fell ? "1" : "0");
    } else {  // a genome that could not be evaluated has no runs
      for (int k = 0; k < 4; ++k) cells.push_back("0");
      cells.push_back("1");
    }
  }
  for (size_t i = 0; i < objectives_.size(); ++i) {
    cells.push_back(i < p.record.objectives.size() ? FormatDouble(p.record.objectives[i]) : "nan");
  }
  cells.push_back(FormatDouble(p.record.fitness));
  return Join(cells) + "\n";
}

void EvaluationsCsv::Create(const std::filesystem::path& path) {
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + path.string());
  const std::string header = Join(Header()) + "\n";
  out_ << header;
  bytes_ = header.size();
  Flush();
}

void EvaluationsCsv::Reopen(const std::filesystem::path& path, uint64_t bytes) {
  {
    std::ifstream in(path);
    std::string first;
    if (!in || !std::getline(in, first) || first != Join(Header())) {
      throw std::runtime_error(path.string() + ": header does not match the study's problem");
    }
  }
  if (std::filesystem::file_size(path) < bytes) {
    throw std::runtime_error(path.string() + ": shorter than its checkpoint says");
  }
  std::filesystem::resize_file(path, bytes);  // drops rows written after the checkpoint
  out_.open(path, std::ios::binary | std::ios::app);
  if (!out_) throw std::runtime_error("cannot append to " + path.string());
  bytes_ = bytes;
}

void EvaluationsCsv::Append(const std::vector<EvaluatedPoint>& points, int64_t generation) {
  for (const auto& p : points) {
    const std::string row = Row(p, generation);
    out_ << row;
    bytes_ += row.size();
  }
}

void EvaluationsCsv::Flush() {
  out_.flush();
  if (!out_) throw std::runtime_error("evaluations.csv: write failed");
}

std::vector<EvaluatedPoint> EvaluationsCsv::Read(const std::filesystem::path& path,
                                                 int64_t max_rows) const {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) throw std::runtime_error("cannot read " + path.string());
  const size_t columns = Header().size();
  std::vector<EvaluatedPoint> points;
  while (static_cast<int64_t>(points.size()) < max_rows && std::getline(in, line)) {
    const std::vector<std::string> c = SplitCsv(line);
    if (c.size() != columns) {
      throw std::runtime_error(path.string() + ": row " + std::to_string(points.size() + 1) +
                               " has " + std::to_string(c.size()) + " columns, expected " +
                               std::to_string(columns));
    }
    EvaluatedPoint p;
    p.index = std::stoll(c[0]);
    p.seed = std::stoull(c[2]);
    size_t k = 3;
    for (size_t i = 0; i < genes_.size(); ++i) p.x.push_back(ParseDouble(c[k++]));
    for (int r = 0; r < runs_; ++r) {
      RunRecord run;
      run.duration_s = ParseDouble(c[k++]);
      run.dx = ParseDouble(c[k++]);
      run.dy = ParseDouble(c[k++]);
      run.score = ParseDouble(c[k++]);
      run.fell = c[k++] == "1";
      run.distance = std::hypot(run.dx, run.dy);
      run.vx = run.duration_s > 0 ? run.dx / run.duration_s : 0;
      p.record.runs.push_back(run);
    }
    for (size_t i = 0; i < objectives_.size(); ++i)
      p.record.objectives.push_back(ParseDouble(c[k++]));
    p.record.fitness = ParseDouble(c[k]);
    points.push_back(std::move(p));
  }
  return points;
}

std::string ResidualsCsvRow(const EvaluatedPoint& p) {
  std::string row = std::to_string(p.index);
  for (double r : p.record.residuals) row += "," + FormatDouble(r);
  return row + "\n";
}

std::vector<Vector> ReadResidualsCsv(const std::filesystem::path& path, int64_t max_rows) {
  std::vector<Vector> out(static_cast<size_t>(std::max<int64_t>(0, max_rows)));
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> c = SplitCsv(line);
    if (c.empty() || c[0] == "index") continue;
    const int64_t index = std::stoll(c[0]);
    if (index < 0 || index >= max_rows) continue;
    Vector& r = out[static_cast<size_t>(index)];
    r.clear();
    for (size_t k = 1; k < c.size(); ++k) r.push_back(ParseDouble(c[k]));
  }
  return out;
}

std::vector<std::string> GenerationsCsvHeader() {
  return {"generation", "evaluations", "best", "mean",        "median",   "q1",
          "q3",         "min",         "max",  "best_so_far", "elapsed_s"};
}

std::string GenerationsCsvRow(const GenerationStats& s) {
  return Join({std::to_string(s.generation), std::to_string(s.evaluations), FormatDouble(s.best),
               FormatDouble(s.mean), FormatDouble(s.median), FormatDouble(s.q1), FormatDouble(s.q3),
               FormatDouble(s.min), FormatDouble(s.max), FormatDouble(s.best_so_far),
               FormatDouble(s.elapsed_s)}) +
         "\n";
}

std::string GenerationsCsv(const std::vector<GenerationStats>& stats) {
  std::string out = Join(GenerationsCsvHeader()) + "\n";
  for (const auto& s : stats) out += GenerationsCsvRow(s);
  return out;
}

std::map<std::string, double> GeneMap(const Problem& problem, const Vector& x) {
  return problem.NamedGenes(x);
}

nlohmann::json ResultRunJson(const RunRecord& run) {
  return RunJson(run, {"duration_s", "dx", "dy", "vx", "fell", "score"});
}

nlohmann::json SummaryJson(const std::string& study, const OptimizeResult& result, uint64_t seed,
                           int threads, const Problem& problem,
                           const std::optional<BestRecord>& best) {
  nlohmann::json j;
  j["study"] = study;
  j["problem"] = problem.Name();
  j["optimizer"] = result.optimizer;
  j["seed"] = seed;
  j["evaluations"] = result.evaluations;
  j["generations"] = result.generations;
  j["wall_seconds"] = result.wall_seconds;
  j["stop_reason"] = ToString(result.stop_reason);
  j["message"] = result.message;
  j["threads"] = threads;
  j["evals_per_second"] =
      result.wall_seconds > 0 ? static_cast<double>(result.evaluations) / result.wall_seconds : 0;
  if (!best) {
    j["best"] = nullptr;
    return j;
  }
  nlohmann::json b;
  b["fitness"] = best->point.record.fitness;
  b["index"] = best->point.index;
  b["generation"] = best->generation;
  b["seed"] = best->point.seed;
  b["genome"] = GeneMap(problem, best->point.x);
  b["runs"] = nlohmann::json::array();
  for (const auto& run : best->point.record.runs) b["runs"].push_back(ResultRunJson(run));
  j["best"] = b;
  return j;
}

void WriteBestIndividual(const std::filesystem::path& path, const std::string& study,
                         const Problem& problem, const BestRecord& best) {
  Individual ind;
  ind.name = study + "_best";
  ind.source = "study " + study + ", evaluation " + std::to_string(best.point.index) +
               " (generation " + std::to_string(best.generation) + ")";
  ind.fitness = best.point.record.fitness;
  ind.genes = GeneMap(problem, best.point.x);
  if (const YAML::Node settings = problem.Settings(); settings.IsMap()) {
    ind.problem = YAML::Clone(settings);
  }
  SaveIndividual(ind, path.string());
}

}  // namespace walkopt
