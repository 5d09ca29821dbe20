#include "study/walking/front_rescore.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "base/config_reader.h"
#include "optimizers/pareto.h"
#include "optimizers/rng.h"
#include "problems/walking_objectives.h"
#include "study/run/csv_table.h"
#include "study/run/results_writer.h"
#include "study/walking/rescore.h"

namespace walkopt {
namespace {

namespace fs = std::filesystem;

std::vector<double> Minimised(const std::vector<std::string>& names,
                              const std::vector<double>& values) {
  std::vector<double> f;
  for (size_t i = 0; i < names.size(); ++i) {
    f.push_back(MinimizedObjective(FindWalkingObjective(names[i])->sense, values[i]));
  }
  return f;
}

std::vector<double> Objectives(const FrontRescoreReport& report, const std::vector<RunRecord>& runs,
                               double score, double time_limit) {
  std::vector<double> values;
  for (const std::string& o : report.objectives) {
    values.push_back(WalkingObjectiveValue(o, runs, score, time_limit, report.target_speed));
  }
  return values;
}

int Stopped(const std::vector<RunRecord>& runs) {
  int stopped = 0;
  for (const RunRecord& r : runs) stopped += r.fell ? 1 : 0;
  return stopped;
}

// Walks `entry.individual` (on each of report.engines) and fills its rescored objectives.
void Walk(FrontRescoreEntry& entry, const FrontRescoreReport& report, int threads) {
  const double time_limit = ReplayProblem(entry.individual, {})->env_config().episode.time_limit;
  ReplayOptions replay;
  replay.runs = report.runs;
  replay.seed = report.seed;
  replay.threads = threads;
  const std::vector<ReplayResult> results =
      ReplayOnEngines(entry.individual, report.engines, replay);
  // As a cross-engine evaluation is scored: the engines' runs pooled in engine order, the
  // score the engines' combined (one engine: its own runs and score).
  std::vector<RunRecord> runs;
  for (const ReplayResult& r : results) runs.insert(runs.end(), r.runs.begin(), r.runs.end());
  entry.rescored =
      Objectives(report, runs, CombineEngineScores(results, report.combine), time_limit);
  entry.stopped = Stopped(runs);
  if (report.engines.empty()) return;
  for (const ReplayResult& r : results) {
    entry.engine_rescored.push_back(Objectives(report, r.runs, r.fitness, time_limit));
    entry.engine_stopped.push_back(Stopped(r.runs));
  }
}

// Which walked entries are non-dominated, and the members' hypervolumes.
void JudgeEntries(FrontRescoreReport& report) {
  std::vector<Vector> study, rescored, all;
  for (const FrontRescoreEntry& e : report.entries) {
    all.push_back(Minimised(report.objectives, e.rescored));
    if (e.index < 0) continue;
    study.push_back(Minimised(report.objectives, e.study));
    rescored.push_back(all.back());
  }
  for (size_t i = 0; i < all.size(); ++i) {
    bool dominated = false;
    for (size_t j = 0; j < all.size() && !dominated; ++j) dominated = Dominates(all[j], all[i]);
    report.entries[i].non_dominated = !dominated;
  }
  report.study_hypervolume = Hypervolume(study, report.reference);
  report.rescored_hypervolume = Hypervolume(rescored, report.reference);
}

std::string Num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

uint64_t StudySeedOf(const std::string& results_dir) {
  const fs::path dir(results_dir);
  const fs::path summary = dir / "summary.json";
  try {
    std::ifstream in(summary);
    return nlohmann::json::parse(in).at("seed").get<uint64_t>();
  } catch (const std::exception& e) {
    throw ConfigError(summary.string() + ": no readable seed (" + e.what() + ")");
  }
}

std::vector<FrontRow> LastFront(const std::string& pareto_csv,
                                const std::vector<std::string>& objectives) {
  const fs::path file(pareto_csv);
  const CsvTable t = ReadCsv(file.string());
  const int generation = t.Column("generation"), index = t.Column("index");
  std::vector<int> objective_cols;
  for (const std::string& o : objectives) objective_cols.push_back(t.Column(o));
  if (generation < 0 || index < 0 ||
      std::find(objective_cols.begin(), objective_cols.end(), -1) != objective_cols.end()) {
    throw ConfigError(file.string() + ": needs the columns generation, index and each objective");
  }
  const int first_gene = objective_cols.back() + 1;
  double last = -1;
  for (size_t r = 0; r < t.rows.size(); ++r) last = std::max(last, t.Number(r, generation));
  std::vector<FrontRow> rows;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    if (t.Number(r, generation) != last) continue;
    FrontRow row{static_cast<int64_t>(t.Number(r, index)), {}, {}};
    for (int c : objective_cols) row.objectives.push_back(t.Number(r, c));
    for (int c = first_gene; c < static_cast<int>(t.header.size()); ++c) {
      row.genes[t.header[static_cast<size_t>(c)]] = t.Number(r, c);
    }
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw ConfigError(file.string() + ": no front members");
  return rows;
}

uint64_t FrontRescoreSeed(uint64_t study_seed) { return DeriveSeed(study_seed, 0x66726f6e7431ULL); }

FrontRescoreReport RunFrontRescore(const std::string& results_dir,
                                   const FrontRescoreOptions& options) {
  if (options.runs < 1) throw ConfigError("--runs: must be >= 1");
  const fs::path dir(results_dir);
  if (!fs::is_directory(dir)) throw ConfigError(results_dir + ": not a results folder");
  const Individual best = LoadReplayIndividual(results_dir);
  const std::unique_ptr<WalkingProblem> problem = ReplayProblem(best, {});
  if (problem->objectives().size() < 2) {
    throw ConfigError(
        (dir / "best.yaml").string() +
        ": problem.objectives: front-rescore needs a study of two or more objectives");
  }
  FrontRescoreReport report;
  report.results_dir = results_dir;
  report.seed = FrontRescoreSeed(StudySeedOf(dir));
  report.runs = options.runs;
  report.engines = problem->engines();
  report.combine = problem->engines_combine();
  report.objectives = problem->objectives();
  report.reference = problem->ReferencePoint();
  report.target_speed = problem->objective_spec().target_speed;
  for (FrontRow& row : LastFront(dir / "pareto.csv", report.objectives)) {
    FrontRescoreEntry e;
    e.label = "front";
    e.index = row.index;
    e.study = row.objectives;
    e.individual = best;
    for (const auto& [name, value] : row.genes) e.individual.genes[name] = value;
    e.individual.name = best.name + "_eval" + std::to_string(row.index);
    e.individual.fitness.reset();
    report.entries.push_back(std::move(e));
  }
  for (const std::string& file : options.gaits) {
    FrontRescoreEntry e;
    e.individual = LoadReplayIndividual(file);
    e.label = e.individual.name;
    e.individual.problem = YAML::Clone(best.problem);  // the study's physics and objectives
    report.entries.push_back(std::move(e));
  }
  for (const std::string& file : options.gaits_own_problem) {
    FrontRescoreEntry e;
    e.individual = LoadReplayIndividual(file);
    e.label = e.individual.name + " (own problem)";
    report.entries.push_back(std::move(e));
  }
  for (FrontRescoreEntry& e : report.entries) Walk(e, report, options.threads);
  JudgeEntries(report);
  return report;
}

namespace {

// Each entry's objectives and stops on one engine of a cross-engine study.
std::string EngineTable(const FrontRescoreReport& r, size_t engine) {
  std::string md = "\n### " + r.engines[engine] + "\n\n| entry | evaluation |";
  std::string rule = "|---|---|";
  for (const std::string& o : r.objectives) {
    md += " " + o + " |";
    rule += "---|";
  }
  md += " stopped |\n" + rule + "---|\n";
  for (const FrontRescoreEntry& e : r.entries) {
    md += "| " + e.label + " | " + (e.index >= 0 ? std::to_string(e.index) : "-") + " |";
    for (double v : e.engine_rescored[engine]) md += " " + Num(v, 3) + " |";
    md += " " + std::to_string(e.engine_stopped[engine]) + "/" + std::to_string(r.runs) + " |\n";
  }
  return md;
}

}  // namespace

std::string FrontRescoreMarkdown(const FrontRescoreReport& r) {
  const int runs = r.runs * static_cast<int>(std::max<size_t>(1, r.engines.size()));
  std::string md = "# Front rescore: " + r.results_dir + "\n\n";
  md += "Every member of the study's last non-dominated set (and each gait named), walked " +
        std::to_string(r.runs) + " times under seeds the study never used (seed " +
        std::to_string(r.seed) + ", the same for all) with the study's problem";
  if (!r.engines.empty()) {
    md += ", on each of its engines (" + JoinEngines(r.engines) +
          ", the same seeds on each); the rescored objectives are those of every engine's runs "
          "together with the " +
          EnginesCombineLabel(r.combine) + " score, as the study's evaluations had them";
  }
  md += ".\n\n| entry | evaluation |";
  std::string rule = "|---|---|";
  for (const std::string& o : r.objectives) {
    md += " " + o + " (study) | " + o + " (rescored) |";
    rule += "---|---|";
  }
  md += " stopped | non-dominated |\n" + rule + "---|---|\n";
  for (const FrontRescoreEntry& e : r.entries) {
    md += "| " + e.label + " | " + (e.index >= 0 ? std::to_string(e.index) : "-") + " |";
    for (size_t i = 0; i < r.objectives.size(); ++i) {
      md += " " + (e.study.empty() ? std::string("-") : Num(e.study[i], 3)) + " | " +
            Num(e.rescored[i], 3) + " |";
    }
    md += " " + std::to_string(e.stopped) + "/" + std::to_string(runs) + " | " +
          (e.non_dominated ? "yes" : "no") + " |\n";
  }
  md += "\nHypervolume of the members against the reference point: " +
        FormatDouble(r.study_hypervolume) + " on the study's runs, " +
        FormatDouble(r.rescored_hypervolume) + " rescored.\n";
  if (!r.engines.empty()) md += "\n## Each engine, rescored\n";
  for (size_t k = 0; k < r.engines.size(); ++k) md += EngineTable(r, k);
  return md;
}

void WriteFrontRescoreFiles(const FrontRescoreReport& r, const std::string& dir) {
  std::string csv = "label,index";
  for (const std::string& o : r.objectives) csv += "," + o;
  for (const std::string& o : r.objectives) csv += ",study_" + o;
  csv += ",stopped,non_dominated";
  for (const std::string& engine : r.engines) {
    for (const std::string& o : r.objectives) csv += "," + engine + "_" + o;
    csv += "," + engine + "_stopped";
  }
  csv += "\n";
  for (const FrontRescoreEntry& e : r.entries) {
    csv += CsvField(e.label) + "," + std::to_string(e.index);
    for (double v : e.rescored) csv += "," + FormatDouble(v);
    for (size_t i = 0; i < r.objectives.size(); ++i) {
      csv += "," + (e.study.empty() ? std::string() : FormatDouble(e.study[i]));
    }
    csv += "," + std::to_string(e.stopped) + "," + (e.non_dominated ? "1" : "0");
    for (size_t k = 0; k < r.engines.size(); ++k) {
      for (double v : e.engine_rescored[k]) csv += "," + FormatDouble(v);
      csv += "," + std::to_string(e.engine_stopped[k]);
    }
    csv += "\n";
  }
  WriteFileAtomic(fs::path(dir) / "pareto_rescored.csv", csv);
  WriteFileAtomic(fs::path(dir) / "front_rescore.md", FrontRescoreMarkdown(r));
}

}  // namespace walkopt
