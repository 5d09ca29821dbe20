#ifndef WALKOPT_STUDY_WALKING_CHECK_H_
#define WALKOPT_STUDY_WALKING_CHECK_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/walking/check_report.h"
#include "study/walking/replay.h"

namespace walkopt {

std::string ToString(Verdict verdict);

// Within `tolerance` (relative) of the published value: matches; otherwise beats or short,
// depending on which direction is better for the quantity.
Verdict Compare(double measured, double published, bool higher_is_better, double tolerance = 0.05);

// The one table of the paper's published figures (flat Table 3, ramp Table 5, Section 5.1's
// long test, Section 5.2's transfer test; the flat score from the authors' data).
const std::vector<PublishedFigure>& PublishedFigures();
const PublishedFigure& FindPublished(const std::string& test, const std::string& quantity);

CheckRow MakeRow(const PublishedFigure& published, double measured);

// Rows for a replay of the main test (flat or ramp), the long test and the transfer test.
std::vector<CheckRow> MainRows(const std::string& terrain, const ReplayResult& main);
std::vector<CheckRow> FreshRows(const std::string& terrain, const ReplayResult& fresh);
std::vector<CheckRow> LongRows(const ReplayResult& long_test);
std::vector<CheckRow> TransferRows(const ReplayResult& transfer);

// Replays the study's best as the paper did and compares. Throws ConfigError for a folder
// without best.yaml.
CheckReport RunCheck(const std::string& results_dir, const PaperCheckOptions& options);
std::string CheckMarkdown(const CheckReport& report);
nlohmann::json CheckJson(const CheckReport& report);

// long_runs.csv, what `study plot` draws Figure 13 from: a header, then one row per long-test
// run: run (from 1), distance_m (straight line from the start), duration_s, dx, dy, vx, fell
// (1/0), end_reason, score, seed.
std::string LongRunsCsv(const std::vector<RunRecord>& runs);

// Writes check.md, check.json and, when the report has a long test, long_runs.csv into
// `dir`, each atomically. A long_runs.csv left by an earlier check is removed when this one has
// no long test, so the folder never mixes two checks.
void WriteCheckFiles(const CheckReport& report, const std::string& dir);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_CHECK_H_
