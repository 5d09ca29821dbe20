// `study bench` on a multi-objective problem: the hypervolume column of runs.csv and the
// hypervolume-at-budget tables.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "study/benchmark/bench.h"
#include "study/run/csv_table.h"
#include "tests/study/benchmark/bench_test_util.h"

namespace walkopt::study_test {
namespace {

TEST_F(BenchCliTest, MultiObjectiveBenchTablesTheHypervolumeAtBudget) {
  const std::string file =
      Write("mo.yaml",
            "bench: mo\nseeds: 2\nbudget: {max_evaluations: 1000}\n"
            "optimizers: [{name: 'pagmo:nsga2', params: {population: 20}}, random]\n"
            "problems: [{type: zdt1, dimension: 5}]\n");
  const fs::path out = dir_ / "out";
  const CliResult o = RunStudyCli("bench " + file + " --threads 2 --quiet --out " + out.string());
  ASSERT_EQ(o.code, 0) << o.err;
  const CsvTable runs = ReadCsv((out / "runs.csv").string());
  const int hv = runs.Column("hypervolume");
  ASSERT_GE(hv, 0);
  const double known = 1.1 - 1.0 / 3 + 0.11;  // zdt1's front against (1.1, 1.1)
  for (size_t r = 0; r < runs.rows.size(); ++r) {
    const auto& row = runs.rows[r];
    const bool front =
        row[runs.Column("problem")] == "zdt1" && row[runs.Column("optimizer")] == "pagmo:nsga2";
    // Only a multi-objective optimizer on a multi-objective problem has a front.
    ASSERT_EQ(!row[hv].empty(), front) << r;
    if (front) {
      EXPECT_GT(runs.Number(r, hv), 0.3);
      EXPECT_LT(runs.Number(r, hv), known);
    }
  }
  const CsvTable table = ReadCsv((out / "table_hypervolume.csv").string());
  ASSERT_EQ(table.rows.size(), 2u);  // zdt1 x two optimizers
  EXPECT_EQ(table.rows[0][table.Column("optimizer")], "pagmo:nsga2");
  EXPECT_EQ(table.rows[0][table.Column("runs")], "2");
  EXPECT_NEAR(table.Number(0, table.Column("known_front_hv")), known, 1e-6);
  EXPECT_EQ(table.rows[1][table.Column("runs")], "0");
  const std::string md = ReadFile(out / "table_hypervolume.md");
  EXPECT_NE(md.find("| zdt1 (5-D, 2 objectives, ref (1.1, 1.1)) | pagmo:nsga2 |"),
            std::string::npos)
      << md;
  // Read back for --resume with the hypervolumes.
  const std::vector<BenchRun> back = ReadRunsCsv((out / "runs.csv").string());
  int with = 0;
  for (const BenchRun& r : back) with += r.hypervolume.has_value();
  EXPECT_EQ(with, 2);
}

TEST_F(BenchCliTest, MultiObjectiveOptimizerOnASingleObjectiveProblemIsRefused) {
  const std::string file = Write("s.yaml",
                                 "bench: s\nseeds: 1\nbudget: {max_evaluations: 40}\n"
                                 "optimizers: ['pagmo:nsga2']\n"
                                 "problems: [{type: zdt1, dimension: 3}, {type: sphere}]\n");
  const CliResult o = RunStudyCli("bench " + file + " --quiet --out " + (dir_ / "o").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "study: " + file +
                       ": optimizers: 'pagmo:nsga2' needs problems with at least 2 objectives; "
                       "'sphere' has 1\n");
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

}  // namespace
}  // namespace walkopt::study_test
