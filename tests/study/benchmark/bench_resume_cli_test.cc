// `study bench --resume`: finished runs are kept, the rest run, another config is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "tests/study/benchmark/bench_test_util.h"

namespace walkopt::study_test {
namespace {

// runs.csv as if the bench was killed after `n` runs; a marker wall time (12345) shows that
// the kept rows are not re-run.
void KeepFirstRuns(const fs::path& out, const CsvTable& reference, size_t n) {
  const int wall = reference.Column("wall_s");
  std::ostringstream partial;
  for (size_t c = 0; c < reference.header.size(); ++c) {
    partial << (c ? "," : "") << reference.header[c];
  }
  partial << "\n";
  for (size_t r = 0; r < n; ++r) {
    for (size_t c = 0; c < reference.header.size(); ++c) {
      partial << (c ? "," : "")
              << (static_cast<int>(c) == wall ? "12345" : CsvField(reference.rows[r][c]));
    }
    partial << "\n";
  }
  WriteFile(out / "runs.csv", partial.str());
}

TEST_F(BenchCliTest, ResumeKeepsFinishedRunsAndRunsTheRest) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(RunStudyCli("bench " + kSmoke + " --no-plot --quiet --out " + out.string()).code, 0);
  const CsvTable reference = ReadCsv((out / "runs.csv").string());
  const std::string reference_traces = ReadFile(out / "traces.csv");
  ASSERT_EQ(reference.rows.size(), 8u);
  const int wall = reference.Column("wall_s");
  KeepFirstRuns(out, reference, 5);
  // Markers in the old traces.csv: the first row of the first run (kept, so read back) and of
  // the last run (re-run, so replaced by its real value).
  std::vector<std::string> lines = Lines(reference_traces);
  const std::string last_run = "cmaes,rastrigin,2,";
  ASSERT_EQ(lines[1].rfind("random,sphere,1,", 0), 0u) << lines[1];
  lines[1] = lines[1].substr(0, lines[1].rfind(',')) + ",12345";
  const auto last = std::find_if(lines.begin(), lines.end(), [&](const std::string& line) {
    return line.rfind(last_run, 0) == 0;
  });
  ASSERT_NE(last, lines.end());
  *last = last->substr(0, last->rfind(',')) + ",54321";
  std::string marked;
  for (const std::string& line : lines) marked += line + "\n";
  WriteFile(out / "traces.csv", marked);

  const CliResult o =
      RunStudyCli("bench " + kSmoke + " --no-plot --out " + out.string() + " --resume");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.err.find("resuming: 5 of 8 runs done"), std::string::npos) << o.err;
  const CsvTable resumed = ReadCsv((out / "runs.csv").string());
  ASSERT_EQ(resumed.rows.size(), 8u);
  for (size_t r = 0; r < 8; ++r) {
    EXPECT_EQ(resumed.rows[r][wall] == "12345", r < 5) << r;
    for (size_t c = 0; c < resumed.header.size(); ++c) {
      if (static_cast<int>(c) != wall) {
        EXPECT_EQ(resumed.rows[r][c], reference.rows[r][c]) << r << "," << c;
      }
    }
  }
  // The kept runs' traces were read back from the old traces.csv, the others re-run.
  std::vector<std::string> expected = Lines(reference_traces);
  expected[1] = lines[1];
  EXPECT_EQ(Lines(ReadFile(out / "traces.csv")), expected)
      << "only the kept run's marker differs from the reference";
  ExpectTracesMatchRuns(out);
  EXPECT_EQ(o.err.find("traces.csv"), std::string::npos) << o.err;
}

TEST_F(BenchCliTest, ResumeWithoutTracesCsvKeepsTheRunsWithoutTraces) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(RunStudyCli("bench " + kSmoke + " --no-plot --quiet --out " + out.string()).code, 0);
  const CsvTable reference = ReadCsv((out / "runs.csv").string());
  const std::vector<std::string> reference_traces = Lines(ReadFile(out / "traces.csv"));
  KeepFirstRuns(out, reference, 5);
  fs::remove(out / "traces.csv");

  const CliResult o =
      RunStudyCli("bench " + kSmoke + " --quiet --out " + out.string() + " --resume");
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string notice = "no " + out.string() + "/traces.csv, so the 5 kept runs have no";
  ASSERT_NE(o.err.find(notice), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find(notice, o.err.find(notice) + 1), std::string::npos) << "said once";
  EXPECT_EQ(ReadCsv((out / "runs.csv").string()).rows.size(), 8u);
  // Only the three re-run runs have rows, the same as in the full bench.
  std::vector<std::string> expected = {reference_traces[0]};
  for (const std::string& line : reference_traces) {
    if (line.rfind("cmaes,rastrigin,", 0) == 0 || line.rfind("random,rastrigin,2,", 0) == 0) {
      expected.push_back(line);
    }
  }
  EXPECT_EQ(Lines(ReadFile(out / "traces.csv")), expected);
  // The convergence figure is drawn from the runs that have traces.
  EXPECT_TRUE(IsPng(out / "convergence_rastrigin.png"));
  EXPECT_TRUE(IsPng(out / "convergence_sphere.png"));
}

// A --resume of another config's folder is refused and leaves it as it was; a config that
// differs only in comments is the same config.
TEST_F(BenchCliTest, ResumeRefusesAnotherConfigsFolder) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(RunStudyCli("bench " + kSmoke + " --no-plot --quiet --out " + out.string()).code, 0);
  const std::string other = Write("other.yaml", ReadFile(kSmoke) + "\n# comment only\n");
  EXPECT_EQ(
      RunStudyCli("bench " + other + " --no-plot --quiet --resume --out " + out.string()).code,
      0);  // comments do not change the config
  const std::string changed =
      Write("changed.yaml",
            "bench: smoke\nseeds: 3\nbudget: {max_evaluations: 400}\n"
            "optimizers: [random]\nproblems: [{type: sphere, dimension: 2}]\n");
  const std::string runs_before = ReadFile(out / "runs.csv");
  const CliResult refused =
      RunStudyCli("bench " + changed + " --quiet --resume --out " + out.string());
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("--resume: " + out.string() + " holds the results of a different"),
            std::string::npos)
      << refused.err;
  EXPECT_EQ(ReadFile(out / "runs.csv"), runs_before);
}

}  // namespace
}  // namespace walkopt::study_test
