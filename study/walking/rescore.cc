#include "study/walking/rescore.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "base/config_reader.h"
#include "optimizers/rng.h"
#include "study/run/csv_table.h"
#include "study/run/results_writer.h"

namespace walkopt {
namespace {

namespace fs = std::filesystem;

uint64_t StudySeed(const fs::path& dir) {
  const fs::path summary = dir / "summary.json";
  if (!fs::exists(summary))
    throw ConfigError(summary.string() + ": missing (not a results folder)");
  try {
    std::ifstream in(summary);
    return nlohmann::json::parse(in).at("seed").get<uint64_t>();
  } catch (const std::exception& e) {
    throw ConfigError(summary.string() + ": no readable seed (" + e.what() + ")");
  }
}

int CountStopped(const std::vector<RunRecord>& runs) {
  int n = 0;
  for (const auto& r : runs) n += r.fell ? 1 : 0;
  return n;
}

double MeanVx(const std::vector<RunRecord>& runs) {
  double s = 0;
  for (const auto& r : runs) s += r.vx;
  return runs.empty() ? 0 : s / static_cast<double>(runs.size());
}

std::string Num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

// The recorded study's problem type, "" when config.yaml is absent or unreadable (the
// individual checks that follow then name the problem).
std::string StudyProblemType(const fs::path& dir) {
  try {
    const YAML::Node config = YAML::LoadFile((dir / "config.yaml").string());
    const YAML::Node type = config["problem"]["type"];
    return type && type.IsScalar() ? type.Scalar() : "";
  } catch (const YAML::Exception&) {
    return "";
  }
}

struct EvaluatedGenome {
  double fitness;
  int64_t index;
  std::vector<double> genes;  // RankedEvaluations::gene_names' values
};

struct RankedEvaluations {
  std::vector<std::string> gene_names;  // the free genes (the rest come from best.yaml)
  std::vector<EvaluatedGenome> rows;    // finite evaluations, best first
};

// The study's evaluations.csv: the gene columns it recorded and its evaluations ranked.
RankedEvaluations RankEvaluations(const CsvTable& table, const Individual& best, Sense sense) {
  const int index_col = table.Column("index");
  const int fitness_col = table.Column("fitness");
  if (index_col < 0 || fitness_col < 0) {
    throw ConfigError(table.file + ": needs the columns index and fitness");
  }
  RankedEvaluations out;
  std::vector<int> gene_cols;
  for (const auto& [name, value] : best.genes) {
    if (const int c = table.Column(name); c >= 0) {
      out.gene_names.push_back(name);
      gene_cols.push_back(c);
    }
  }
  if (gene_cols.empty()) throw ConfigError(table.file + ": no gene columns of " + best.name);
  for (size_t r = 0; r < table.rows.size(); ++r) {
    EvaluatedGenome row{
        table.Number(r, fitness_col), static_cast<int64_t>(table.Number(r, index_col)), {}};
    if (!std::isfinite(row.fitness)) continue;
    for (const int c : gene_cols) row.genes.push_back(table.Number(r, c));
    out.rows.push_back(std::move(row));
  }
  // Best first in the problem's sense; ties keep the earlier evaluation first.
  std::stable_sort(out.rows.begin(), out.rows.end(),
                   [sense](const EvaluatedGenome& a, const EvaluatedGenome& b) {
                     return sense == Sense::kMaximize ? a.fitness > b.fitness
                                                      : a.fitness < b.fitness;
                   });
  return out;
}

}  // namespace

uint64_t RescoreSelectionSeed(uint64_t study_seed) {
  return DeriveSeed(study_seed, 0x726573636f7231ULL);
}
uint64_t RescoreValidationSeed(uint64_t study_seed) {
  return DeriveSeed(study_seed, 0x726573636f7232ULL);
}

RescoreReport RunRescore(const std::string& results_dir, const RescoreOptions& options) {
  if (options.top < 1) throw ConfigError("--top: must be >= 1");
  if (options.runs < 1) throw ConfigError("--runs: must be >= 1");
  const fs::path dir(results_dir);
  if (!fs::is_directory(dir)) throw ConfigError(results_dir + ": not a results folder");
  if (const std::string type = StudyProblemType(dir); !type.empty() && type != "walking") {
    throw ConfigError((dir / "config.yaml").string() +
                      ": problem.type: rescore needs a walking study, got '" + type + "'");
  }
  const Individual best = LoadReplayIndividual(results_dir);
  const uint64_t study_seed = StudySeed(dir);
  const CsvTable table = ReadCsv((dir / "evaluations.csv").string());
  // A study with objectives is judged by its problem's fitness of the runs, in its sense.
  const std::unique_ptr<WalkingProblem> problem = ReplayProblem(best, {});
  const bool objectives = !problem->objectives().empty();
  RescoreReport report;
  report.sense = problem->sense();
  if (objectives) report.measure = "fitness";
  const RankedEvaluations ranked = RankEvaluations(table, best, report.sense);
  const std::vector<std::string>& gene_names = ranked.gene_names;
  auto walk = [&](const Individual& individual, const ReplayOptions& replay) {
    ReplayResult result = Replay(individual, replay);
    if (objectives) result.fitness = problem->FitnessOfRuns(result.runs, result.fitness);
    return result;
  };

  report.results_dir = results_dir;
  report.selection_seed = RescoreSelectionSeed(study_seed);
  report.validation_seed = RescoreValidationSeed(study_seed);
  ReplayOptions replay;
  replay.runs = options.runs;
  replay.threads = options.threads;
  std::set<std::vector<double>> seen;  // unmutated GA copies repeat a genome
  for (const EvaluatedGenome& row : ranked.rows) {
    if (static_cast<int>(report.candidates.size()) >= options.top) break;
    if (!seen.insert(row.genes).second) continue;
    RescoreCandidate c;
    c.index = row.index;
    c.study_fitness = row.fitness;
    c.individual = best;
    for (size_t g = 0; g < gene_names.size(); ++g) c.individual.genes[gene_names[g]] = row.genes[g];
    c.individual.name = best.name + "_eval" + std::to_string(row.index);
    c.individual.fitness.reset();
    // Common random numbers: every candidate walks under the same seeds, a fairer comparison.
    replay.seed = report.selection_seed;
    c.selection = walk(c.individual, replay);
    report.candidates.push_back(std::move(c));
  }
  if (report.candidates.empty()) throw ConfigError(table.file + ": no evaluated individual");
  for (size_t i = 1; i < report.candidates.size(); ++i) {
    const double f = report.candidates[i].selection.fitness;
    const double chosen = report.candidates[report.chosen].selection.fitness;
    if (report.sense == Sense::kMaximize ? f > chosen : f < chosen) {
      report.chosen = i;
    }
  }
  replay.seed = report.validation_seed;
  report.validation = walk(report.candidates[report.chosen].individual, replay);
  return report;
}

std::string RescoreMarkdown(const RescoreReport& r) {
  const RescoreCandidate& chosen = r.candidates[r.chosen];
  const size_t n = chosen.selection.runs.size();
  const int digits = r.measure == "mean score" ? 1 : 3;  // a score is in the hundreds
  std::string md = "# Rescore: " + r.results_dir + "\n\n";
  md += "The study's " + std::to_string(r.candidates.size()) +
        " best distinct evaluations, each walked " + std::to_string(n) +
        " times under seeds the study never used (selection seed " +
        std::to_string(r.selection_seed) + "); the best " + r.measure +
        " there is chosen, then validated on other seeds.\n\n";
  md += "| rank | evaluation | study fitness | rescored " + r.measure + " | stopped | vx (m/s) |\n";
  md += "|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < r.candidates.size(); ++i) {
    const RescoreCandidate& c = r.candidates[i];
    md += "| " + std::to_string(i + 1) + (i == r.chosen ? " **chosen**" : "") + " | " +
          std::to_string(c.index) + " | " + Num(c.study_fitness, digits) + " | " +
          Num(c.selection.fitness, digits) + " | " +
          std::to_string(CountStopped(c.selection.runs)) + "/" +
          std::to_string(c.selection.runs.size()) + " | " + Num(MeanVx(c.selection.runs), 3) +
          " |\n";
  }
  md += "\n## Validation of evaluation " + std::to_string(chosen.index) + " (seed " +
        std::to_string(r.validation_seed) + ")\n\n```\n" + FormatRunTable(r.validation.runs) +
        "```\n\n" +
        (MeanVx(r.validation.runs) < 0 ? "**The chosen gait walks backwards.**\n\n" : "") +
        "Written: best_rescored.yaml (replay it with `study replay`).\n";
  return md;
}

std::string RescoreSummaryLine(const RescoreReport& r) {
  const RescoreCandidate& first = r.candidates.front();
  const RescoreCandidate& chosen = r.candidates[r.chosen];
  const size_t n = r.validation.runs.size();
  const int digits = r.measure == "mean score" ? 1 : 3;
  return "rescore: study best (evaluation " + std::to_string(first.index) + ", " +
         Num(first.study_fitness, digits) + ") scores " + Num(first.selection.fitness, digits) +
         " on " + std::to_string(first.selection.runs.size()) + " unseen runs; chosen evaluation " +
         std::to_string(chosen.index) + " validates at " + Num(r.validation.fitness, digits) +
         ", " + std::to_string(CountStopped(r.validation.runs)) + "/" + std::to_string(n) +
         " stopped, " + Num(MeanVx(r.validation.runs), 3) + " m/s" +
         (MeanVx(r.validation.runs) < 0 ? " (WALKS BACKWARDS)" : "") + " -> best_rescored.yaml";
}

nlohmann::json RescoreJson(const RescoreReport& r) {
  nlohmann::json j;
  j["results_dir"] = r.results_dir;
  j["selection_seed"] = r.selection_seed;
  j["validation_seed"] = r.validation_seed;
  j["chosen"] = r.candidates[r.chosen].index;
  j["candidates"] = nlohmann::json::array();
  for (const auto& c : r.candidates) {
    j["candidates"].push_back({{"index", c.index},
                               {"study_fitness", c.study_fitness},
                               {"rescored_fitness", c.selection.fitness},
                               {"stopped", CountStopped(c.selection.runs)},
                               {"vx_mean", MeanVx(c.selection.runs)}});
  }
  j["validation"] = ReplayJson(r.validation);
  return j;
}

void WriteRescoreFiles(const RescoreReport& report, const std::string& dir) {
  const fs::path folder(dir);
  const RescoreCandidate& chosen = report.candidates[report.chosen];
  Individual out = chosen.individual;
  out.name = LoadReplayIndividual(dir).name + "_rescored";
  out.source = "study rescore of " + dir + ": evaluation " + std::to_string(chosen.index) +
               ", validated " + report.measure + " " + FormatDouble(report.validation.fitness) +
               " over " + std::to_string(report.validation.runs.size()) + " runs";
  out.fitness = report.validation.fitness;
  SaveIndividual(out, (folder / "best_rescored.yaml").string());
  WriteFileAtomic(folder / "rescore.md", RescoreMarkdown(report));
  WriteFileAtomic(folder / "rescore.json", RescoreJson(report).dump(2) + "\n");
}

}  // namespace walkopt
