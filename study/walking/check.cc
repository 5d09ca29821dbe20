#include "study/walking/check.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "base/config_reader.h"
#include "problems/individual.h"
#include "study/run/csv_table.h"
#include "study/run/results_writer.h"
#include "study/walking/course_check.h"

namespace walkopt {
namespace {

constexpr char kTable3[] = "paper Table 3 (best flat individual, 3 runs)";
constexpr char kTable5[] = "paper Table 5 (best ramp individual, 3 runs)";
constexpr char kFlatScore[] = "authors' raw data (implementation-facts.md)";
constexpr char kLong[] = "paper Section 5.1 and Figure 13 (10 runs, no time limit, 200 m cap)";
constexpr char kFresh3[] = "paper Table 3 (no fall in its 3 runs; mean speed)";
constexpr char kFresh5[] = "paper Table 5 (no fall in its 3 runs; mean speed)";
constexpr char kTransfer[] = "paper Section 5.2 (flat individual falls as it reaches the ramp)";

std::string Num(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

double Mean(const std::vector<RunRecord>& runs, double RunRecord::*field) {
  double s = 0;
  for (const auto& r : runs) s += r.*field;
  return runs.empty() ? 0 : s / static_cast<double>(runs.size());
}

int CountFalls(const std::vector<RunRecord>& runs) {
  int n = 0;
  for (const auto& r : runs) n += r.fell ? 1 : 0;
  return n;
}

std::string Fraction(double f, size_t of) {
  return std::to_string(static_cast<long>(std::lround(f * static_cast<double>(of)))) + "/" +
         std::to_string(of);
}

}  // namespace

std::string ToString(Verdict v) {
  switch (v) {
    case Verdict::kMatches:
      return "matches";
    case Verdict::kBeats:
      return "beats";
    case Verdict::kShort:
      return "short";
  }
  return "?";
}

Verdict Compare(double measured, double published, bool higher_is_better, double tolerance) {
  const double scale = std::max(std::abs(published), 1e-12);
  if (std::abs(measured - published) <= tolerance * scale) return Verdict::kMatches;
  const bool above = measured > published;
  return above == higher_is_better ? Verdict::kBeats : Verdict::kShort;
}

const std::vector<PublishedFigure>& PublishedFigures() {
  static const std::vector<PublishedFigure> figures = {
      {"flat", "duration_mean", "time walked per run", 15.0, "s", true, kTable3},
      {"flat", "dx_mean", "distance along x per run", 8.1, "m", true, kTable3},
      {"flat", "vx_mean", "speed along x", 0.54, "m/s", true, kTable3},
      {"flat", "score_mean", "score (equation 5)", 260.0, "", true, kFlatScore},
      {"ramp", "duration_mean", "time walked per run", 15.0, "s", true, kTable5},
      {"ramp", "dx_mean", "distance along x per run", 4.9, "m", true, kTable5},
      {"ramp", "vx_mean", "speed along x", 0.326, "m/s", true, kTable5},
      // Fresh noise seeds: the paper's runs did not fall (lower is better).
      {"flat_fresh", "fell", "fresh-seed runs of 15 s that fall", 0.0, "of runs", false, kFresh3},
      {"flat_fresh", "vx_mean", "speed along x, fresh-seed runs", 0.54, "m/s", true, kFresh3},
      {"flat_fresh", "score_mean", "score, fresh-seed runs", 260.0, "", true, kFlatScore},
      {"ramp_fresh", "fell", "fresh-seed runs of 15 s stopped (fall, 1 m drift, sliding back)", 0.0,
       "of runs", false, kFresh5},
      {"ramp_fresh", "vx_mean", "speed along x, fresh-seed runs", 0.326, "m/s", true, kFresh5},
      // Counts out of the paper's 10 runs, held as fractions so any --long-runs compares.
      {"long", "past_50m", "runs past 50 m", 0.9, "of runs", true, kLong},
      {"long", "reached_200m", "runs reaching 200 m", 0.1, "of runs", true, kLong},
      // Falling is worse, so "beats" here means the individual did not fall.
      {"transfer", "fell", "flat individual's runs on the ramp that fall", 1.0, "of runs", false,
       kTransfer},
  };
  return figures;
}

const PublishedFigure& FindPublished(const std::string& test, const std::string& quantity) {
  for (const auto& f : PublishedFigures()) {
    if (f.test == test && f.quantity == quantity) return f;
  }
  throw std::invalid_argument("no published figure " + test + "." + quantity);
}

CheckRow MakeRow(const PublishedFigure& published, double measured) {
  CheckRow row;
  row.published = published;
  row.measured = measured;
  row.measured_text = Num(measured);
  row.published_text = Num(published.value);
  row.verdict = Compare(measured, published.value, published.higher_is_better);
  return row;
}

std::vector<CheckRow> MainRows(const std::string& terrain, const ReplayResult& main) {
  const std::string test = terrain == "ramp" ? "ramp" : "flat";
  std::vector<CheckRow> rows;
  rows.push_back(
      MakeRow(FindPublished(test, "duration_mean"), Mean(main.runs, &RunRecord::duration_s)));
  rows.push_back(MakeRow(FindPublished(test, "dx_mean"), Mean(main.runs, &RunRecord::dx)));
  rows.push_back(MakeRow(FindPublished(test, "vx_mean"), Mean(main.runs, &RunRecord::vx)));
  if (test == "flat") {
    rows.push_back(MakeRow(FindPublished(test, "score_mean"), Mean(main.runs, &RunRecord::score)));
  }
  return rows;
}

std::vector<CheckRow> FreshRows(const std::string& terrain, const ReplayResult& fresh) {
  const std::string test = terrain == "ramp" ? "ramp_fresh" : "flat_fresh";
  const size_t n = fresh.runs.size();
  const int falls = CountFalls(fresh.runs);
  CheckRow fell = MakeRow(FindPublished(test, "fell"), n ? falls / double(n) : 0.0);
  fell.measured_text = std::to_string(falls) + "/" + std::to_string(n);
  fell.published_text = "0/3";
  std::vector<CheckRow> rows = {fell};
  rows.push_back(MakeRow(FindPublished(test, "vx_mean"), Mean(fresh.runs, &RunRecord::vx)));
  if (test == "flat_fresh") {
    rows.push_back(MakeRow(FindPublished(test, "score_mean"), Mean(fresh.runs, &RunRecord::score)));
  }
  return rows;
}

std::vector<CheckRow> LongRows(const ReplayResult& long_test) {
  const size_t n = long_test.runs.size();
  int past50 = 0, reached200 = 0;
  for (const auto& r : long_test.runs) {
    past50 += r.distance >= kLongTestMarkMeters ? 1 : 0;
    // The cap ends a run at the first tick past 200 m, so a tiny shortfall cannot occur.
    reached200 += r.distance >= kLongTestCapMeters - 1e-6 || r.end_reason == "max_distance" ? 1 : 0;
  }
  const double denom = n ? static_cast<double>(n) : 1.0;
  std::vector<CheckRow> rows;
  for (auto [quantity, count] : {std::pair{"past_50m", past50}, {"reached_200m", reached200}}) {
    CheckRow row = MakeRow(FindPublished("long", quantity), count / denom);
    row.measured_text = std::to_string(count) + "/" + std::to_string(n);
    row.published_text = Fraction(row.published.value, 10);
    rows.push_back(row);
  }
  return rows;
}

std::vector<CheckRow> TransferRows(const ReplayResult& transfer) {
  const size_t n = transfer.runs.size();
  const int falls = CountFalls(transfer.runs);
  CheckRow row = MakeRow(FindPublished("transfer", "fell"), n ? falls / double(n) : 0.0);
  row.measured_text = std::to_string(falls) + "/" + std::to_string(n);
  row.published_text = "all";
  return {row};
}

CheckReport RunCheck(const std::string& results_dir, const PaperCheckOptions& options) {
  if (!std::filesystem::is_directory(results_dir)) {
    throw ConfigError(results_dir + ": not a results folder");
  }
  const std::filesystem::path pick = std::filesystem::path(results_dir) / "best_rescored.yaml";
  if (options.rescored && !std::filesystem::exists(pick)) {
    throw ConfigError(results_dir + ": --rescored: no best_rescored.yaml (run `study rescore`)");
  }
  const Individual best =
      options.rescored ? LoadIndividual(pick.string()) : LoadReplayIndividual(results_dir);
  if (IsCourse(best, options)) return RunCourseCheck(best, results_dir, options);
  CheckReport report;
  report.results_dir = results_dir;
  report.individual = best.name;
  report.settings = options.settings;

  // The paper's protocol: 3 runs of 15 s on the terrain the individual was evolved on.
  ReplayOptions main;
  main.runs = 3;
  main.time_limit = 15.0;
  main.max_distance = 0;
  main.threads = options.threads;
  main.seed = DefaultReplaySeed(results_dir);
  main.settings = options.settings;
  report.main = Replay(best, main);
  report.terrain = report.main.terrain;
  report.rows = MainRows(report.terrain, report.main);
  RunFreshTest(best, main, options.fresh_runs, report);
  if (report.has_fresh) {
    for (auto& row : FreshRows(report.terrain, report.fresh)) report.rows.push_back(row);
  }

  if (report.terrain == "flat") {
    ReplayOptions transfer = main;
    transfer.terrain = "ramp";
    report.transfer = Replay(best, transfer);
    report.has_transfer = true;
    if (options.long_runs > 0) {
      ReplayOptions long_opts = main;
      long_opts.runs = options.long_runs;
      long_opts.time_limit = options.long_time_cap;
      long_opts.max_distance = kLongTestCapMeters;
      report.long_test = Replay(best, long_opts);
      report.has_long = true;
      for (auto& row : LongRows(report.long_test)) report.rows.push_back(row);
    }
    for (auto& row : TransferRows(report.transfer)) report.rows.push_back(row);
  }
  return report;
}

std::string CheckMarkdown(const CheckReport& r) {
  if (r.course) return CourseCheckMarkdown(r);
  std::string md = "# Reproducibility check: " + r.individual + "\n\n";
  md += "Results folder: `" + r.results_dir + "`; robot: " + r.main.robot +
        (r.main.engine != "simbody" ? "; engine: " + r.main.engine : "") +
        "; terrain: " + r.terrain +
        ". Verdicts: *matches* = within 5% of the paper, else *beats* or *short*.\n\n";
  for (const auto& [label, runs] :
       {std::pair{"3 runs", &r.main.runs}, {"fresh runs", &r.fresh.runs}}) {
    const double dx = Mean(*runs, &RunRecord::dx);
    if (!runs->empty() && dx < 0) {
      md += "**This gait walks backwards**: mean dx " + Num(dx) + " m over its " + label + ".\n\n";
    }
  }
  md += ViewAndSettingsMarkdown(r);
  md += "| test | quantity | measured | paper | unit | verdict | source |\n";
  md += "|---|---|---|---|---|---|---|\n";
  for (const auto& row : r.rows) {
    md += "| " + row.published.test + " | " + row.published.label + " | " + row.measured_text +
          " | " + row.published_text + " | " + row.published.unit + " | **" +
          ToString(row.verdict) + "** | " + row.published.source + " |\n";
  }
  md += "\n## " + r.terrain + ": 3 runs of 15 s\n\n```\n" + FormatRunTable(r.main.runs) + "```\n";
  if (r.has_fresh) {
    md += "\n## Fresh seeds: " + std::to_string(r.fresh.runs.size()) +
          " runs of 15 s under noise the study never used (seed " + std::to_string(r.fresh_seed) +
          ")\n\n```\n" + FormatRunTable(r.fresh.runs) + "```\n" + FreshEnginesMarkdown(r);
  }
  if (r.has_long) {
    md += "\n## Long test: " + std::to_string(r.long_test.runs.size()) +
          " runs up to 200 m, no time limit but a cap of " + FormatDouble(r.long_test.time_limit) +
          " s simulated\n\n```\n" + FormatRunTable(r.long_test.runs) + "```\n";
  }
  if (r.has_transfer) {
    md += "\n## Transfer: this flat individual on the 5-degree ramp\n\n```\n" +
          FormatRunTable(r.transfer.runs) + "```\n";
  }
  return md;
}

nlohmann::json CheckJson(const CheckReport& r) {
  if (r.course) return CourseCheckJson(r);
  nlohmann::json j;
  j["results_dir"] = r.results_dir;
  j["individual"] = r.individual;
  j["robot"] = r.main.robot;
  if (r.main.engine != "simbody") j["engine"] = r.main.engine;
  j["terrain"] = r.terrain;
  j["walks_backwards"] = Mean(r.main.runs, &RunRecord::dx) < 0;
  j["settings"] = r.settings;
  if (!r.view_page.empty()) j["view"] = r.view_page;
  j["rows"] = nlohmann::json::array();
  for (const auto& row : r.rows) {
    j["rows"].push_back({{"test", row.published.test},
                         {"quantity", row.published.quantity},
                         {"label", row.published.label},
                         {"measured", row.measured},
                         {"measured_text", row.measured_text},
                         {"published", row.published.value},
                         {"published_text", row.published_text},
                         {"unit", row.published.unit},
                         {"verdict", ToString(row.verdict)},
                         {"source", row.published.source}});
  }
  j["main"] = ReplayJson(r.main);
  if (r.has_fresh) j["fresh"] = ReplayJson(r.fresh);
  if (!r.fresh_engines.empty()) j["fresh_engines"] = FreshEnginesJson(r);
  if (r.has_long) j["long"] = ReplayJson(r.long_test);
  if (r.has_transfer) j["transfer"] = ReplayJson(r.transfer);
  return j;
}

std::string LongRunsCsv(const std::vector<RunRecord>& runs) {
  std::string csv = "run,distance_m,duration_s,dx,dy,vx,fell,end_reason,score,seed\n";
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunRecord& r = runs[i];
    csv += std::to_string(i + 1) + "," + FormatDouble(r.distance) + "," +
           FormatDouble(r.duration_s) + "," + FormatDouble(r.dx) + "," + FormatDouble(r.dy) + "," +
           FormatDouble(r.vx) + "," + (r.fell ? "1" : "0") + "," + CsvField(r.end_reason) + "," +
           FormatDouble(r.score) + "," + std::to_string(r.seed) + "\n";
  }
  return csv;
}

void WriteCheckFiles(const CheckReport& report, const std::string& dir) {
  const std::filesystem::path folder(dir);
  if (report.has_long) {
    WriteFileAtomic(folder / "long_runs.csv", LongRunsCsv(report.long_test.runs));
  } else {
    std::filesystem::remove(folder / "long_runs.csv");
  }
  WriteFileAtomic(folder / "check.md", CheckMarkdown(report));
  WriteFileAtomic(folder / "check.json", CheckJson(report).dump(2) + "\n");
}

}  // namespace walkopt
