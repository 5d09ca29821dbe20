// Results files and checkpoints: statistics, CSV round trip, checkpoint round trip, progress.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "problems/registry.h"
#include "study/run/checkpoint.h"
#include "study/run/progress.h"
#include "study/run/results_writer.h"
#include "tests/study/study_test_util.h"

namespace walkopt {
namespace {

using study_test::ReadFile;
using study_test::TempDir;
namespace fs = std::filesystem;

TEST(StudyStatsTest, QuartilesAndBestFollowTheSense) {
  const std::vector<double> f = {5, 1, 4, 2, 3};
  const GenerationStats min = ComputeStats(f, Sense::kMinimize);
  EXPECT_EQ(min.best, 1);
  EXPECT_EQ(min.min, 1);
  EXPECT_EQ(min.max, 5);
  EXPECT_EQ(min.median, 3);
  EXPECT_EQ(min.q1, 2);
  EXPECT_EQ(min.q3, 4);
  EXPECT_EQ(min.mean, 3);
  EXPECT_EQ(ComputeStats(f, Sense::kMaximize).best, 5);
  EXPECT_DOUBLE_EQ(ComputeStats({1, 2}, Sense::kMinimize).median, 1.5);
  EXPECT_TRUE(Better(Sense::kMaximize, 2, 1));
  EXPECT_TRUE(Better(Sense::kMinimize, 1, 2));
  EXPECT_FALSE(Better(Sense::kMinimize, 1, 1));
}

TEST(StudyResultsTest, FilesWrittenAsAPairReplaceNeitherWhenOneCannotBeWritten) {
  TempDir tmp;
  const fs::path md = tmp / "courses_named.md", json = tmp / "courses_named.json";
  WriteFileAtomic(md, "old md");
  WriteFileAtomic(json, "old json");
  // The second file's folder does not exist: its temporary cannot be written.
  EXPECT_THROW(
      WriteFilesAtomic({{md, "new md"}, {fs::path(tmp / "missing") / "courses.json", "new"}}),
      std::runtime_error);
  EXPECT_EQ(ReadFile(md), "old md");
  EXPECT_EQ(ReadFile(json), "old json");
  WriteFilesAtomic({{md, "new md"}, {json, "new json"}});
  EXPECT_EQ(ReadFile(md), "new md");
  EXPECT_EQ(ReadFile(json), "new json");
  // No temporary is left behind either way.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(tmp.path())) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
    ++files;
  }
  EXPECT_EQ(files, 2);
}

TEST(StudyResultsTest, FormatDoubleRoundTrips) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 12345678.901234567, 0.0}) {
    EXPECT_EQ(std::stod(FormatDouble(v)), v);
  }
  EXPECT_EQ(FormatDouble(std::numeric_limits<double>::infinity()), "inf");
}

TEST(StudyResultsTest, EvaluationsCsvRoundTripsAndTruncates) {
  TempDir tmp;
  const auto problem = MakeTestProblem("sphere", 2);
  EvaluationsCsv csv(*problem);
  EXPECT_EQ(csv.Header(),
            (std::vector<std::string>{"index", "generation", "seed", "x0", "x1", "fitness"}));
  const fs::path path = tmp.path() / "evaluations.csv";
  csv.Create(path);
  std::vector<EvaluatedPoint> points(3);
  for (int i = 0; i < 3; ++i) {
    points[i].index = i;
    points[i].seed = 1000 + i;
    points[i].x = {0.1 * i, 1.0 / 3.0 + i};
    points[i].record.fitness = 0.7 + i;
  }
  csv.Append({points[0], points[1]}, 1);
  csv.Flush();
  const uint64_t after_first = csv.bytes();
  EXPECT_EQ(fs::file_size(path), after_first);
  csv.Append({points[2]}, 2);
  csv.Flush();

  const auto back = csv.Read(path, 100);
  ASSERT_EQ(back.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].index, i);
    EXPECT_EQ(back[i].seed, points[i].seed);
    EXPECT_EQ(back[i].x, points[i].x);  // bit-exact: the replay cache depends on it
    EXPECT_EQ(back[i].record.fitness, points[i].record.fitness);
  }
  // Resume: back to the first generation's rows, then append again.
  EvaluationsCsv again(*problem);
  again.Reopen(path, after_first);
  again.Append({points[2]}, 2);
  again.Flush();
  const auto lines = study_test::Lines(ReadFile(path));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[3].substr(0, 4), "2,2,");
  // A folder of another problem is refused.
  EvaluationsCsv other(*MakeTestProblem("sphere", 3));
  EXPECT_THROW(other.Reopen(path, after_first), std::runtime_error);
}

TEST(StudyCheckpointTest, JsonRoundTripKeepsEverything) {
  Checkpoint c;
  c.fingerprint = "study: x\n";
  c.optimizer = "ga";
  c.optimizer_state = {{"rng", "1 2 3"}};
  c.evaluations = 42;
  c.generations = 3;
  c.elapsed_s = 1.25;
  c.evaluations_csv_bytes = 777;
  BestRecord best;
  best.generation = 2;
  best.point.index = 17;
  best.point.seed = 123456789012345ULL;
  best.point.x = {0.1, -1.0 / 7.0};
  best.point.record.fitness = 260.5;
  RunRecord run;
  run.duration_s = 15;
  run.dx = 8.1;
  run.dy = -0.7;
  run.distance = std::hypot(8.1, -0.7);
  run.vx = 0.54;
  run.end_reason = "time_limit";
  run.score = 260.5;
  best.point.record.runs = {run};
  best.point.record.residuals = {std::numeric_limits<double>::infinity()};
  c.best = best;
  GenerationStats s;
  s.generation = 1;
  s.best = 3.5;
  c.stats = {s};
  TempDir tmp;
  SaveCheckpoint(tmp.path() / "checkpoint.json", c);
  const auto loaded = LoadCheckpoint(tmp.path() / "checkpoint.json");
  ASSERT_TRUE(loaded.has_value());
  EXPECT_EQ(ToJson(*loaded), ToJson(c));
  EXPECT_EQ(loaded->best->point.x, best.point.x);
  EXPECT_TRUE(std::isinf(loaded->best->point.record.residuals[0]));
  EXPECT_FALSE(LoadCheckpoint(tmp.path() / "absent.json").has_value());
  study_test::WriteFile(tmp.path() / "bad.json", "{\"version\": 1");
  EXPECT_THROW(LoadCheckpoint(tmp.path() / "bad.json"), std::runtime_error);
}

TEST(StudyProgressTest, BudgetFractionAndDurations) {
  ProgressBudget b;
  EXPECT_EQ(BudgetFraction(b, 10, 1, 5), 0);
  b.max_evaluations = 100;
  b.max_generations = 4;
  EXPECT_DOUBLE_EQ(BudgetFraction(b, 10, 2, 0), 0.5);
  EXPECT_DOUBLE_EQ(BudgetFraction(b, 90, 2, 0), 0.9);
  EXPECT_EQ(FormatDuration(42), "42s");
  EXPECT_EQ(FormatDuration(185), "3m05s");
  EXPECT_EQ(FormatDuration(3720), "1h02m");
  EXPECT_EQ(FormatDuration(-1), "?");
}

TEST(StudyProgressTest, PlainLinesWhenNotATerminal) {
  std::ostringstream out;
  ProgressBudget b;
  b.max_generations = 4;
  ProgressReporter p(out, false, b);
  p.Line("start");
  p.Heartbeat(1, 7, 5);
  GenerationStats s;
  s.generation = 1;
  s.evaluations = 20;
  s.best = 0.5;
  s.median = 2;
  s.best_so_far = 0.5;
  s.elapsed_s = 10;
  p.Generation(s, 20, 10);
  const auto lines = study_test::Lines(out.str());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "start");
  EXPECT_EQ(lines[1], "gen 1 running: 7 evals, 5s elapsed");
  EXPECT_EQ(lines[2],
            "gen 1: 20 evals, best 0.5, median 2, best so far 0.5, 2.00 evals/s, elapsed 10s, "
            "ETA 30s");
  EXPECT_EQ(out.str().find('\r'), std::string::npos);
}

TEST(StudyProgressTest, TerminalRewritesOneLine) {
  std::ostringstream out;
  ProgressReporter p(out, true, {});
  p.Heartbeat(1, 3, 1);
  p.Heartbeat(1, 6, 2);
  p.Line("done");
  EXPECT_EQ(out.str(),
            "\r\033[Kgen 1 running: 3 evals, 1s elapsed\r\033[Kgen 1 running: 6 "
            "evals, 2s elapsed\n\r\033[Kdone\n");
}

}  // namespace
}  // namespace walkopt
