#include "study/walking/front_rescore.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "base/config_reader.h"
#include "optimizers/pareto.h"
#include "optimizers/rng.h"
#include "problems/walking_objectives.h"
#include "study/run/csv_table.h"
#include "study/run/results_writer.h"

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

// Walks `entry.individual` and fills its rescored objectives.
void Walk(FrontRescoreEntry& entry, const FrontRescoreReport& report, int threads) {
  const double time_limit = ReplayProblem(entry.individual, {})->env_config().episode.time_limit;
  ReplayOptions replay;
  replay.runs = report.runs;
  replay.seed = report.seed;
  replay.threads = threads;
  const ReplayResult result = Replay(entry.individual, replay);
  for (const std::string& o : report.objectives) {
    entry.rescored.push_back(
        WalkingObjectiveValue(o, result.runs, result.fitness, time_limit, report.target_speed));
  }
  for (const RunRecord& r : result.runs) entry.stopped += r.fell ? 1 : 0;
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
  return report;
}

std::string FrontRescoreMarkdown(const FrontRescoreReport& r) {
  std::string md = "# Front rescore: " + r.results_dir + "\n\n";
  md += "Every member of the study's last non-dominated set (and each gait named), walked " +
        std::to_string(r.runs) + " times under seeds the study never used (seed " +
        std::to_string(r.seed) + ", the same for all) with the study's problem.\n\n";
  md += "| entry | evaluation |";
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
    md += " " + std::to_string(e.stopped) + "/" + std::to_string(r.runs) + " | " +
          (e.non_dominated ? "yes" : "no") + " |\n";
  }
  md += "\nHypervolume of the members against the reference point: " +
        FormatDouble(r.study_hypervolume) + " on the study's runs, " +
        FormatDouble(r.rescored_hypervolume) + " rescored.\n";
  return md;
}

void WriteFrontRescoreFiles(const FrontRescoreReport& r, const std::string& dir) {
  std::string csv = "label,index";
  for (const std::string& o : r.objectives) csv += "," + o;
  for (const std::string& o : r.objectives) csv += ",study_" + o;
  csv += ",stopped,non_dominated\n";
  for (const FrontRescoreEntry& e : r.entries) {
    csv += CsvField(e.label) + "," + std::to_string(e.index);
    for (double v : e.rescored) csv += "," + FormatDouble(v);
    for (size_t i = 0; i < r.objectives.size(); ++i) {
      csv += "," + (e.study.empty() ? std::string() : FormatDouble(e.study[i]));
    }
    csv += "," + std::to_string(e.stopped) + "," + (e.non_dominated ? "1" : "0") + "\n";
  }
  WriteFileAtomic(fs::path(dir) / "pareto_rescored.csv", csv);
  WriteFileAtomic(fs::path(dir) / "front_rescore.md", FrontRescoreMarkdown(r));
}

}  // namespace walkopt
