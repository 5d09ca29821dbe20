#ifndef WALKOPT_STUDY_WALKING_CHECK_REPORT_H_
#define WALKOPT_STUDY_WALKING_CHECK_REPORT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "problems/individual.h"
#include "study/walking/replay.h"

namespace walkopt {

// What `study check` reports, paper check (study/walking/check.h) and course check
// (study/walking/course_check.h) alike, and the parts of it they share.

// How a measured value stands against the paper's.
enum class Verdict { kMatches, kBeats, kShort };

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

struct CheckRow {
  PublishedFigure published;
  double measured = 0;
  std::string measured_text;  // e.g. "9/10"
  std::string published_text;
  Verdict verdict = Verdict::kShort;
};

// The paper's long test (Section 5.1, Figure 13): runs without time limit, stopped at the
// cap; it counts the runs that pass the mark and those that reach the cap.
constexpr double kLongTestMarkMeters = 50.0;
constexpr double kLongTestCapMeters = 200.0;
// ... and, unlike the paper's, stopped after this much simulated time: 200 m at 0.1 m/s. A gait
// that neither falls nor gets anywhere (one that turns and wanders) would otherwise run forever;
// measured: the paper GA's best under the fixed servo, 0.24 m/s for 15 s, is back behind its
// start after 300 s.
constexpr double kLongTestDefaultTimeCapSeconds = 2000.0;

struct PaperCheckOptions {
  int long_runs = 10;                                     // 0 skips the long test
  double long_time_cap = kLongTestDefaultTimeCapSeconds;  // s of simulated time per long run
  // The best of a noisy search is partly luck (its recorded 3 runs are the ones it was picked
  // on): the fresh test walks it again under noise seeds the study never used. 0 skips it.
  int fresh_runs = 10;
  int threads = 0;  // parallel episodes (0 = all cores)
  // `--set KEY=VALUE` edits of the study's problem for every test (ReplayOptions::settings),
  // e.g. noise.push_stddev=0 to judge a gait trained under pushes without them.
  std::vector<std::string> settings;
  // Check the folder's rescore pick (best_rescored.yaml, `study rescore`) instead of best.yaml.
  bool rescored = false;
};

struct CheckReport {
  std::string results_dir;
  std::string individual;
  std::string terrain;                // the study's
  std::vector<std::string> settings;  // PaperCheckOptions::settings, recorded in the report
  ReplayResult main;                  // 3 runs of 15 s on the study's terrain
  bool has_fresh = false;
  ReplayResult fresh;  // fresh_runs runs of 15 s on the study's terrain, new noise seeds
  uint64_t fresh_seed = 0;
  // A cross-engine study's (problem.engines): the fresh runs, the same seeds, on each listed
  // engine in order (the paper's rows judge `fresh`, on env.engine). Empty for one engine.
  std::vector<ReplayResult> fresh_engines;
  bool has_long = false;
  ReplayResult long_test;  // flat only
  bool has_transfer = false;
  ReplayResult transfer;  // the flat individual on the ramp
  std::vector<CheckRow> rows;
  std::string view_page;  // the 3-D replay written beside check.md (file name), if any
  bool course = false;    // a course study: main and fresh runs on its course, no paper rows
};

// Seed of the fresh test: derived from the study's seed, so it is reproducible, but never one
// of the study's evaluation seeds' run streams.
uint64_t FreshSeed(uint64_t study_seed);
// The fresh test of a check whose main test is `main`: `runs` runs (none for 0) of the same
// length under FreshSeed(main.seed), into report.fresh, and on each of the problem's engines
// into report.fresh_engines.
void RunFreshTest(const Individual& best, const ReplayOptions& main, int runs, CheckReport& report);
// The report's link to its 3-D replay and its `--set` edits, as Markdown paragraphs (check.md
// and the course report share them).
std::string ViewAndSettingsMarkdown(const CheckReport& report);
// report.fresh_engines as a Markdown section ("" without) and as JSON (an array).
std::string FreshEnginesMarkdown(const CheckReport& report);
nlohmann::json FreshEnginesJson(const CheckReport& report);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_CHECK_REPORT_H_
