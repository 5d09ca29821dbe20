// `study bench` end to end: the smoke config, traces, determinism and bad configs (--resume:
// bench_resume_cli_test.cc).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "base/config_reader.h"
#include "study/benchmark/bench.h"
#include "study/run/csv_table.h"
#include "tests/study/benchmark/bench_test_util.h"

namespace walkopt::study_test {
namespace {

TEST_F(BenchCliTest, SmokeBenchWritesRunsTablesAndEcdf) {
  const fs::path out = dir_ / "out";
  const CliResult o = RunStudyCli("bench " + kSmoke + " --threads 2 --quiet --out " + out.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("| cmaes |"), std::string::npos) << o.out;

  const CsvTable runs = ReadCsv((out / "runs.csv").string());
  for (const char* c : {"optimizer", "problem", "dim", "seed", "best_fitness", "evaluations",
                        "evals_to_target", "stop_reason", "wall_s"}) {
    EXPECT_GE(runs.Column(c), 0) << c;
  }
  ASSERT_EQ(runs.rows.size(), 2u * 2u * 2u);  // optimizers x problems x seeds
  const std::map<std::string, double> targets = {{"sphere", 1e-4}, {"rastrigin", 1.0}};
  for (size_t r = 0; r < runs.rows.size(); ++r) {
    const auto& row = runs.rows[r];
    const double best = runs.Number(r, runs.Column("best_fitness"));
    const std::string& ett = row[runs.Column("evals_to_target")];
    EXPECT_EQ(row[runs.Column("dim")], "2");
    EXPECT_EQ(row[runs.Column("evaluations")], "400");  // no stop at target by default
    // The run is a success exactly when its final best is at the target.
    EXPECT_EQ(!ett.empty(), best <= targets.at(row[runs.Column("problem")]));
    if (!ett.empty()) {
      EXPECT_LE(std::stoll(ett), 400);
    }
  }

  const CsvTable table = ReadCsv((out / "table.csv").string());
  ASSERT_EQ(table.rows.size(), 4u);
  for (const char* c :
       {"best_median", "best_q1", "best_q3", "success_rate", "art", "wall_median_s"}) {
    EXPECT_GE(table.Column(c), 0) << c;
  }
  const std::string md = ReadFile(out / "table.md");
  EXPECT_NE(md.find("## sphere"), std::string::npos);
  EXPECT_NE(md.find("## rastrigin"), std::string::npos);
  EXPECT_NE(md.find("aRT"), std::string::npos);
  EXPECT_TRUE(IsPng(out / "ecdf.png"));
  EXPECT_TRUE(IsPng(out / "ecdf_sphere.png"));
  EXPECT_TRUE(IsPng(out / "ecdf_rastrigin.png"));
  EXPECT_TRUE(fs::exists(out / "ecdf.gp"));

  ExpectTracesMatchRuns(out);
  for (const char* problem : {"sphere", "rastrigin"}) {
    const std::string stem = std::string("convergence_") + problem;
    EXPECT_TRUE(IsPng(out / (stem + ".png"))) << stem;
    EXPECT_TRUE(fs::exists(out / (stem + ".dat"))) << stem;
    const std::string gp = ReadFile(out / (stem + ".gp"));
    EXPECT_NE(gp.find("title 'cmaes'"), std::string::npos) << gp;
    EXPECT_NE(gp.find("with lines dt 2"), std::string::npos) << "the target line: " << gp;
  }
}

TEST_F(BenchCliTest, RunsAreDeterministicWhateverTheThreadCount) {
  const CliResult a = RunStudyCli("bench " + kSmoke + " --no-plot --quiet --threads 1 --out " +
                                  (dir_ / "a").string());
  const CliResult b = RunStudyCli("bench " + kSmoke + " --no-plot --quiet --threads 2 --out " +
                                  (dir_ / "b").string());
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  const CsvTable ra = ReadCsv((dir_ / "a/runs.csv").string());
  const CsvTable rb = ReadCsv((dir_ / "b/runs.csv").string());
  ASSERT_EQ(ra.rows.size(), rb.rows.size());
  const int wall = ra.Column("wall_s");
  for (size_t r = 0; r < ra.rows.size(); ++r) {
    for (size_t c = 0; c < ra.header.size(); ++c) {
      if (static_cast<int>(c) != wall) {
        EXPECT_EQ(ra.rows[r][c], rb.rows[r][c]) << r << "," << c;
      }
    }
  }
  EXPECT_FALSE(fs::exists(dir_ / "a/ecdf.png"));
  EXPECT_FALSE(fs::exists(dir_ / "a/convergence_sphere.png"));
  EXPECT_FALSE(fs::exists(dir_ / "a/convergence_sphere.gp"));
  // Traces are deterministic too, and written without the figures.
  EXPECT_EQ(ReadFile(dir_ / "a/traces.csv"), ReadFile(dir_ / "b/traces.csv"));
  ExpectTracesMatchRuns(dir_ / "a");
}

TEST_F(BenchCliTest, SummaryMatchesTheRunsByHand) {
  const BenchConfig config = LoadBenchConfig(kSmoke);
  EXPECT_EQ(config.seeds, (std::vector<uint64_t>{1, 2}));
  const std::vector<BenchRun> runs = RunBench(config, 1, nullptr);
  const std::vector<BenchCell> cells = SummarizeBench(config, runs);
  ASSERT_EQ(cells.size(), 4u);
  for (const BenchCell& cell : cells) {
    std::vector<RunLength> lengths;
    std::vector<double> best;
    for (const BenchRun& r : runs) {
      if (r.optimizer != cell.optimizer || r.problem != cell.problem) continue;
      lengths.push_back({r.evaluations, r.evals_to_target});
      best.push_back(r.best_fitness);
      // The trace ends at the run's best.
      ASSERT_FALSE(r.trace.empty());
      EXPECT_DOUBLE_EQ(r.trace.back().best, r.best_fitness);
    }
    EXPECT_EQ(cell.runs, 2);
    EXPECT_DOUBLE_EQ(cell.best.median, Median(best));
    const double art = AverageRunningTime(lengths);
    if (std::isinf(art)) {
      EXPECT_TRUE(std::isinf(cell.art));
    } else {
      EXPECT_DOUBLE_EQ(cell.art, art);
    }
  }
}

// Warm starts name files relative to the repository root, where bin/study runs.
TEST_F(BenchCliTest, ShippedConfigsValidate) {
  const ScopedCurrentPath in_root(SourcePath(""));
  int checked = 0;
  for (const auto& item : fs::directory_iterator(SourcePath("configs/bench"))) {
    if (item.path().extension() != ".yaml") continue;
    ++checked;
    const std::string name = item.path().stem().string();
    const std::string file = item.path().string();
    const CliResult o = RunStudyCli("bench " + file + " --dry-run --out " + (dir_ / name).string());
    EXPECT_EQ(o.code, 0) << name << ": " << o.err;
    EXPECT_NE(o.out.find(" runs of "), std::string::npos) << o.out;
    EXPECT_FALSE(fs::exists(dir_ / name)) << "a dry run writes nothing";
  }
  EXPECT_GE(checked, 6);
}

// A problem's `start` is every optimizer's warm start: random search's first candidate is the
// start point, so one evaluation from the sphere's minimum scores exactly 0.
TEST_F(BenchCliTest, ProblemStartIsEveryOptimizersWarmStart) {
  const std::string head =
      "bench: t\nseeds: 2\nbudget: {max_evaluations: 1}\noptimizers: [random]\n";
  const BenchConfig config = LoadBenchConfig(
      Write("s.yaml", head + "problems: [{type: sphere, dimension: 2, start: [0, 0]}]\n"));
  ASSERT_TRUE(config.problems[0].start.has_value());
  EXPECT_EQ(*config.problems[0].start, (Vector{0, 0}));
  for (const bool warm : {true, false}) {
    const std::string file =
        Write(warm ? "w.yaml" : "c.yaml",
              head + "problems: [{type: sphere, dimension: 2" +
                  (warm ? std::string(", start: [0, 0]") : std::string()) + "}]\n");
    const fs::path out = dir_ / (warm ? "warm" : "cold");
    const CliResult o = RunStudyCli("bench " + file + " --quiet --out " + out.string());
    ASSERT_EQ(o.code, 0) << o.err;
    const CsvTable runs = ReadCsv((out / "runs.csv").string());
    ASSERT_EQ(runs.rows.size(), 2u);
    for (size_t r = 0; r < runs.rows.size(); ++r) {
      const double best = runs.Number(r, runs.Column("best_fitness"));
      if (warm) {
        EXPECT_EQ(best, 0.0) << "seed row " << r;
      } else {
        EXPECT_GT(best, 0.0) << "seed row " << r;
      }
    }
  }
}

TEST_F(BenchCliTest, SeedsMayBeACountOrAList) {
  const std::string head =
      "bench: t\nbudget: {max_evaluations: 10}\n"
      "optimizers: [random]\nproblems: [{type: sphere, dimension: 2}]\n";
  EXPECT_EQ(LoadBenchConfig(Write("a.yaml", head + "seeds: 3\n")).seeds,
            (std::vector<uint64_t>{1, 2, 3}));
  EXPECT_EQ(LoadBenchConfig(Write("b.yaml", head + "seeds: [5, 9]\n")).seeds,
            (std::vector<uint64_t>{5, 9}));
}

TEST_F(BenchCliTest, BadConfigsAreOneLineExitTwoAndWriteNothing) {
  const std::string ok_optimizers = "optimizers: [{name: random}]\n";
  const std::string ok_problems = "problems: [{type: sphere, dimension: 2, target: 1}]\n";
  const std::string ok_budget = "budget: {max_evaluations: 10}\n";
  const struct {
    std::string yaml;
    std::string expect;
  } cases[] = {
      {"bench: x\nseeds: 2\n" + ok_budget + "optimizers: [{name: random}, {name: nosuch}]\n" +
           ok_problems,
       "optimizers[1].name: unknown optimizer 'nosuch'"},
      {"bench: x\nseeds: 2\n" + ok_budget + "optimizers: [{name: cmaes, params: {bogus: 1}}]\n" +
           ok_problems,
       "optimizers[0].params.bogus"},
      {"bench: x\nseeds: 2\n" + ok_budget + ok_optimizers +
           "problems: [{type: sphere}, {type: shpere}]\n",
       "problems[1].type: unknown problem type 'shpere'"},
      {"bench: x\nseeds: 2\n" + ok_optimizers + ok_problems, "budget.max_evaluations"},
      {"bench: x\nseeds: 0\n" + ok_budget + ok_optimizers + ok_problems, "seeds: a count"},
      {"bench: x\nseeds: [1, 1]\n" + ok_budget + ok_optimizers + ok_problems,
       "seeds[1]: duplicate"},
      {"bench: x\nseedz: 2\nseeds: 2\n" + ok_budget + ok_optimizers + ok_problems,
       "seedz: unknown key (did you mean 'seeds'?)"},
      {"bench: x\nseeds: 2\n" + ok_budget + ok_optimizers +
           "problems: [{type: sphere, target: low}]\n",
       "problems[0].target: expected a number"},
      {"bench: x\nseeds: 2\n" + ok_budget + "optimizers: [random, random]\n" + ok_problems,
       "optimizers[1].label: duplicate optimizer 'random'"},
      {"bench: x\nseeds: 2\n" + ok_budget + ok_optimizers, "problems: required"},
      {"bench: x y\nseeds: 2\n" + ok_budget + ok_optimizers + ok_problems, "bench: name must"},
      {"bench: x\nseeds: 2\n" + ok_budget + ok_optimizers +
           "problems: [{type: sphere, dimension: 2, start: [1]}]\n",
       "problems[0].start: has 1 values, the problem has 2 free variables"},
      {"bench: x\nseeds: 2\n" + ok_budget + ok_optimizers +
           "problems: [{type: sphere, dimension: 2, start: best.yaml}]\n",
       "problems[0].start: an individual file needs a walking problem"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const std::string file = Write("bad" + std::to_string(i++) + ".yaml", c.yaml);
    const fs::path out = dir_ / "out";
    const CliResult o = RunStudyCli("bench " + file + " --quiet --out " + out.string());
    EXPECT_EQ(o.code, 2) << c.yaml << o.err;
    EXPECT_EQ(NewlineCount(o.err), 1) << o.err;
    EXPECT_NE(o.err.find(file + ": " + c.expect), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(out)) << c.yaml;
  }
  const CliResult missing = RunStudyCli("bench " + (dir_ / "none.yaml").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("none.yaml: cannot open file"), std::string::npos) << missing.err;
  const CliResult threads = RunStudyCli("bench " + kSmoke + " --threads many");
  EXPECT_EQ(threads.code, 2);
  EXPECT_NE(threads.err.find("--threads"), std::string::npos) << threads.err;
}

}  // namespace
}  // namespace walkopt::study_test
