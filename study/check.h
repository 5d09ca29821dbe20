#ifndef WALKOPT_STUDY_CHECK_H_
#define WALKOPT_STUDY_CHECK_H_

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/replay.h"

namespace walkopt {

// How a measured value stands against the paper's.
enum class Verdict { kMatches, kBeats, kShort };
std::string ToString(Verdict verdict);

// Within `tolerance` (relative) of the published value: matches; otherwise beats or short,
// depending on which direction is better for the quantity.
Verdict Compare(double measured, double published, bool higher_is_better,
                double tolerance = 0.05);

// One figure the paper publishes, with where it is stated.
struct PublishedFigure {
  std::string test;      // "flat", "ramp", "long", "transfer"
  std::string quantity;  // "dx_mean", ...
  std::string label;     // human wording for the report
  double value;
  std::string unit;
  bool higher_is_better;
  std::string source;
};
// The one table of the paper's published figures (flat Table 3, ramp Table 5, Section 5.1's
// long test, Section 5.2's transfer test; the flat score from the authors' data).
const std::vector<PublishedFigure>& PublishedFigures();
const PublishedFigure& FindPublished(const std::string& test, const std::string& quantity);

struct CheckRow {
  PublishedFigure published;
  double measured = 0;
  std::string measured_text;   // e.g. "9/10"
  std::string published_text;
  Verdict verdict = Verdict::kShort;
};
CheckRow MakeRow(const PublishedFigure& published, double measured);

struct CheckOptions {
  int long_runs = 10;  // 0 skips the long test
  int threads = 0;     // parallel episodes (0 = all cores)
};

struct CheckReport {
  std::string results_dir;
  std::string individual;
  std::string terrain;  // the study's
  ReplayResult main;    // 3 runs of 15 s on the study's terrain
  bool has_long = false;
  ReplayResult long_test;  // flat only
  bool has_transfer = false;
  ReplayResult transfer;   // the flat individual on the ramp
  std::vector<CheckRow> rows;
};

// Rows for a replay of the main test (flat or ramp), the long test and the transfer test.
std::vector<CheckRow> MainRows(const std::string& terrain, const ReplayResult& main);
std::vector<CheckRow> LongRows(const ReplayResult& long_test);
std::vector<CheckRow> TransferRows(const ReplayResult& transfer);

// Replays the study's best as the paper did and compares. Throws ConfigError for a folder
// without best.yaml.
CheckReport RunCheck(const std::string& results_dir, const CheckOptions& options);
std::string CheckMarkdown(const CheckReport& report);
nlohmann::json CheckJson(const CheckReport& report);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_CHECK_H_
