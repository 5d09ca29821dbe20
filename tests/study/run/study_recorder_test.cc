// The run engine's recorder interface: what a recorder is told, and that the results folder's
// files say the same.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "study/run/config.h"
#include "study/run/recorder.h"
#include "study/run/runner.h"
#include "tests/study/study_test_util.h"

namespace walkopt {
namespace {

using study_test::ReadFile;
using study_test::TempDir;
using study_test::WriteFile;

// Keeps what it is told, in order.
class LogRecorder : public RunRecorder {
 public:
  void OnStart(const RunStart& start) override {
    calls.push_back("start");
    threads = start.threads;
    resumed = start.resumed_from.has_value();
  }
  void OnGeneration(const GenerationRecord& g) override {
    calls.push_back("generation " + std::to_string(g.stats.generation));
    for (const EvaluatedPoint& p : g.points) indices.push_back(p.index);
    evaluations_after.push_back(g.state.evaluations);
  }
  void OnFinish(const RunEnd& end) override {
    calls.push_back("finish");
    final_evaluations = end.result.evaluations;
    best_index = end.state.best ? end.state.best->point.index : -1;
  }

  std::vector<std::string> calls;
  std::vector<int64_t> indices;
  std::vector<int64_t> evaluations_after;
  int threads = 0;
  bool resumed = true;
  int64_t final_evaluations = 0;
  int64_t best_index = -2;
};

// Random search on a 3-D sphere, 4 generations of 5 on 2 threads, into <tmp>/out.
StudyConfig FourGenerationStudy(const TempDir& tmp) {
  const std::string file = tmp / "s.yaml";
  WriteFile(file, "study: rec\nseed: 3\nthreads: 2\noutput: " + (tmp / "out") +
                      "\nproblem: {type: sphere, dimension: 3}\n"
                      "optimizer: {name: random, params: {batch_size: 5}}\n"
                      "budget: {max_evaluations: 20}\n");
  return LoadStudyConfig(file);
}

TEST(StudyRecorderTest, ARecorderSeesEveryGenerationInOrder) {
  TempDir tmp;
  const StudyConfig config = FourGenerationStudy(tmp);
  LogRecorder log;
  std::ostringstream progress;
  RunOptions options;
  options.log = &progress;
  options.tty = false;
  options.recorders.push_back(&log);
  const RunOutcome outcome = RunStudy(config, options);

  EXPECT_EQ(log.calls, (std::vector<std::string>{"start", "generation 1", "generation 2",
                                                 "generation 3", "generation 4", "finish"}));
  EXPECT_EQ(log.threads, 2);
  EXPECT_FALSE(log.resumed);
  std::vector<int64_t> expected(20);
  for (int i = 0; i < 20; ++i) expected[i] = i;
  EXPECT_EQ(log.indices, expected);
  EXPECT_EQ(log.evaluations_after, (std::vector<int64_t>{5, 10, 15, 20}));
  EXPECT_EQ(log.final_evaluations, 20);
  EXPECT_EQ(outcome.result.evaluations, 20);
  // The folder's own recorders wrote the same run: one row per evaluation the recorder saw,
  // and the best the recorder was told is summary.json's.
  const std::string csv = ReadFile(tmp.path() / "out" / "evaluations.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 21);
  EXPECT_NE(ReadFile(tmp.path() / "out" / "summary.json")
                .find("\"index\": " + std::to_string(log.best_index)),
            std::string::npos);
  // The progress recorder's first and last lines.
  EXPECT_EQ(progress.str().rfind("study rec: random on sphere (3 variables)", 0), 0u)
      << progress.str();
  EXPECT_NE(progress.str().find("study rec: max_evaluations after 20 evaluations"),
            std::string::npos)
      << progress.str();
}

// Without a results folder (as `study bench` and `study optimize` run) the same run reaches
// the recorders, and nothing is written: no folder, no progress line.
TEST(StudyRecorderTest, ARunWithoutAFolderWritesNothingAndRecordsTheSame) {
  TempDir tmp;
  const StudyConfig config = FourGenerationStudy(tmp);
  LogRecorder with_folder, without;
  std::ostringstream progress, silent;
  RunOptions options;
  options.log = &progress;
  options.tty = false;
  options.recorders.push_back(&with_folder);
  const OptimizeResult a = RunStudy(config, options).result;
  options.log = &silent;
  options.recorders = {&without};
  options.results_folder = false;
  std::filesystem::remove_all(tmp.path() / "out");
  const OptimizeResult b = RunStudy(config, options).result;

  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "out"));
  EXPECT_EQ(silent.str(), "");
  EXPECT_EQ(without.calls, with_folder.calls);
  EXPECT_EQ(without.indices, with_folder.indices);
  EXPECT_EQ(without.best_index, with_folder.best_index);
  EXPECT_EQ(b.evaluations, a.evaluations);
  EXPECT_EQ(b.best_x, a.best_x);
  EXPECT_EQ(b.best_objective, a.best_objective);
}

}  // namespace
}  // namespace walkopt
