// What the `study bench` CLI tests share: a temporary folder, the smoke config, and the check
// of traces.csv against runs.csv.
#ifndef WALKOPT_TESTS_STUDY_BENCHMARK_BENCH_TEST_UTIL_H_
#define WALKOPT_TESTS_STUDY_BENCHMARK_BENCH_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "study/run/csv_table.h"
#include "tests/study/study_test_util.h"

namespace walkopt::study_test {

class BenchCliTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& text) {
    WriteFile(dir_ / name, text);
    return (dir_ / name).string();
  }

  TempDir tmp_;
  const fs::path dir_ = tmp_.path();
};

inline const std::string kSmoke = SourcePath("configs/bench/smoke.yaml");

// traces.csv against runs.csv: every run has rows, evaluations increase within a run and stay
// within its budget, each row improves (the smoke problems are minimised), and the last row is
// the run's best_fitness. No rows for runs runs.csv does not list.
inline void ExpectTracesMatchRuns(const fs::path& out) {
  const CsvTable runs = ReadCsv((out / "runs.csv").string());
  const CsvTable traces = ReadCsv((out / "traces.csv").string());
  EXPECT_EQ(traces.header, (std::vector<std::string>{"optimizer", "problem", "seed", "evaluation",
                                                     "best_fitness"}));
  std::map<std::string, std::vector<std::pair<int64_t, double>>> by_run;
  for (size_t i = 0; i < traces.rows.size(); ++i) {
    const auto& row = traces.rows[i];
    by_run[row[0] + "," + row[1] + "," + row[2]].emplace_back(
        static_cast<int64_t>(traces.Number(i, 3)), traces.Number(i, 4));
  }
  EXPECT_EQ(by_run.size(), runs.rows.size());
  for (size_t r = 0; r < runs.rows.size(); ++r) {
    const auto& row = runs.rows[r];
    const std::string key = row[runs.Column("optimizer")] + "," + row[runs.Column("problem")] +
                            "," + row[runs.Column("seed")];
    const auto it = by_run.find(key);
    ASSERT_NE(it, by_run.end()) << key;
    const auto& trace = it->second;
    ASSERT_FALSE(trace.empty()) << key;
    EXPECT_GE(trace.front().first, 1) << key;
    for (size_t i = 1; i < trace.size(); ++i) {
      EXPECT_GT(trace[i].first, trace[i - 1].first) << key << " row " << i;
      EXPECT_LT(trace[i].second, trace[i - 1].second) << key << " row " << i;
    }
    EXPECT_LE(trace.back().first, runs.Number(r, runs.Column("evaluations"))) << key;
    EXPECT_EQ(trace.back().second, runs.Number(r, runs.Column("best_fitness"))) << key;
  }
}

}  // namespace walkopt::study_test

#endif  // WALKOPT_TESTS_STUDY_BENCHMARK_BENCH_TEST_UTIL_H_
