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

std::vector<ReplayResult> ReplayOnEngines(const Individual& individual,
                                          const std::vector<std::string>& engines,
                                          const ReplayOptions& options) {
  if (engines.empty()) return {Replay(individual, options)};
  std::vector<ReplayResult> out;
  for (const std::string& engine : engines) {
    // Through the settings, so MPI ranks rebuild the problem on this engine too.
    ReplayOptions on_engine = options;
    on_engine.settings.push_back("env.engine=" + engine);
    out.push_back(Replay(individual, on_engine));
  }
  return out;
}

double CombineEngineScores(const std::vector<ReplayResult>& replays, EnginesCombine combine,
                           Sense sense) {
  double worst = replays.front().fitness;
  double total = 0;
  for (const ReplayResult& r : replays) {
    worst = sense == Sense::kMaximize ? std::min(worst, r.fitness) : std::max(worst, r.fitness);
    total += r.fitness;
  }
  return combine == EnginesCombine::kMean ? total / static_cast<double>(replays.size()) : worst;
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
  report.engines = problem->engines();
  report.combine = problem->engines_combine();
  const RankedEvaluations ranked = RankEvaluations(table, best, report.sense);
  const std::vector<std::string>& gene_names = ranked.gene_names;
  auto walk = [&](const Individual& individual, const ReplayOptions& replay) {
    std::vector<ReplayResult> results = ReplayOnEngines(individual, report.engines, replay);
    if (objectives) {
      for (ReplayResult& r : results) r.fitness = problem->FitnessOfRuns(r.runs, r.fitness);
    }
    return results;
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
    // Common random numbers: every candidate walks under the same seeds (on every engine), a
    // fairer comparison.
    replay.seed = report.selection_seed;
    c.selection = walk(c.individual, replay);
    c.score = CombineEngineScores(c.selection, report.combine, report.sense);
    report.candidates.push_back(std::move(c));
  }
  if (report.candidates.empty()) throw ConfigError(table.file + ": no evaluated individual");
  for (size_t i = 1; i < report.candidates.size(); ++i) {
    const double f = report.candidates[i].score;
    const double chosen = report.candidates[report.chosen].score;
    if (report.sense == Sense::kMaximize ? f > chosen : f < chosen) report.chosen = i;
  }
  replay.seed = report.validation_seed;
  report.validation = walk(report.candidates[report.chosen].individual, replay);
  report.validation_score = CombineEngineScores(report.validation, report.combine, report.sense);
  return report;
}

void WriteRescoreFiles(const RescoreReport& report, const std::string& dir) {
  const fs::path folder(dir);
  const RescoreCandidate& chosen = report.candidates[report.chosen];
  Individual out = chosen.individual;
  out.name = LoadReplayIndividual(dir).name + "_rescored";
  const std::string runs = std::to_string(report.validation.front().runs.size()) + " runs";
  std::string validated =
      "validated " + report.measure + " " + FormatDouble(report.validation_score) + " over " + runs;
  if (!report.engines.empty()) {
    validated = "validated " + EnginesCombineLabel(report.combine) + " " + CombinedMeasure(report) +
                " " + FormatDouble(report.validation_score) + " over " + runs + " on each of " +
                JoinEngines(report.engines);
  }
  out.source =
      "study rescore of " + dir + ": evaluation " + std::to_string(chosen.index) + ", " + validated;
  out.fitness = report.validation_score;
  SaveIndividual(out, (folder / "best_rescored.yaml").string());
  WriteFileAtomic(folder / "rescore.md", RescoreMarkdown(report));
  WriteFileAtomic(folder / "rescore.json", RescoreJson(report).dump(2) + "\n");
}

}  // namespace walkopt
