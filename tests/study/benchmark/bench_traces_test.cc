// `study bench` traces.csv and convergence figures through the library: a maximised problem
// (the walking score's sense, without the walking cost), reading traces back, bad files.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "base/config_reader.h"
#include "problems/problem.h"
#include "study/benchmark/bench.h"
#include "study/run/csv_table.h"
#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

// A cheap maximised problem: 100 - |x|^2 on [-5, 5]^2, so every fitness is in [50, 100].
class PeakProblem : public Problem {
 public:
  std::string Name() const override { return "peak"; }
  int Dimension() const override { return 2; }
  std::vector<double> Lower() const override { return {-5, -5}; }
  std::vector<double> Upper() const override { return {5, 5}; }
  Sense sense() const override { return Sense::kMaximize; }
  std::unique_ptr<Problem> Clone() const override { return std::make_unique<PeakProblem>(); }

 protected:
  EvaluationRecord DoEvaluate(const std::vector<double>& x, uint64_t) override {
    EvaluationRecord r;
    r.fitness = 100 - x[0] * x[0] - x[1] * x[1];
    return r;
  }
};

BenchConfig PeakConfig() {
  BenchConfig config;
  config.file = "peak.yaml";
  config.name = "peak";
  config.seeds = {1, 2, 3};
  config.max_evaluations = 200;
  config.optimizers = {{"random", "random", nlohmann::json::object()},
                       {"cmaes", "cmaes", {{"initial_mean", "random"}}}};
  config.problems = {{"peak", 99.9, std::make_shared<PeakProblem>(), std::nullopt, {}}};
  return config;
}

using RunKey = std::tuple<std::string, std::string, std::string>;

TEST(BenchTracesTest, MaximisedProblemTracesAreInTheProblemsSense) {
  TempDir tmp;
  const BenchConfig config = PeakConfig();
  const std::vector<BenchRun> runs = RunBench(config, 1, nullptr);
  WriteBenchResults(config, runs, tmp.path().string(), /*plot=*/true);

  const CsvTable traces = ReadCsv(tmp / "traces.csv");
  std::map<RunKey, std::vector<double>> best;
  for (size_t i = 0; i < traces.rows.size(); ++i) {
    const auto& row = traces.rows[i];
    best[{row[0], row[1], row[2]}].push_back(traces.Number(i, traces.Column("best_fitness")));
  }
  ASSERT_EQ(best.size(), runs.size());
  for (const BenchRun& r : runs) {
    const std::vector<double>& b = best.at({r.optimizer, r.problem, std::to_string(r.seed)});
    // Maximised: every value is a real score (not negated) and each row improves on the last.
    for (size_t i = 0; i < b.size(); ++i) {
      EXPECT_GE(b[i], 50.0);
      if (i > 0) {
        EXPECT_GT(b[i], b[i - 1]);
      }
    }
    EXPECT_DOUBLE_EQ(b.back(), r.best_fitness);
  }

  // Read back, the traces are the runs' own (minimised objectives), point for point.
  std::vector<BenchRun> again = runs;
  for (BenchRun& r : again) r.trace.clear();
  EXPECT_EQ(ReadTracesCsv(tmp / "traces.csv", config, again), static_cast<int>(runs.size()));
  for (size_t i = 0; i < runs.size(); ++i) {
    ASSERT_EQ(again[i].trace.size(), runs[i].trace.size()) << i;
    for (size_t k = 0; k < runs[i].trace.size(); ++k) {
      EXPECT_EQ(again[i].trace[k].evaluation, runs[i].trace[k].evaluation);
      EXPECT_EQ(again[i].trace[k].best, runs[i].trace[k].best);
    }
  }

  EXPECT_TRUE(IsPng(tmp.path() / "convergence_peak.png"));
  const std::string gp = ReadFile(tmp.path() / "convergence_peak.gp");
  EXPECT_EQ(gp.find("logscale y"), std::string::npos) << "a maximised score stays linear";
  EXPECT_NE(gp.find("99.9 with lines dt 2"), std::string::npos) << gp;  // the target
  EXPECT_NE(gp.find("title 'cmaes'"), std::string::npos);
  const std::string dat = ReadFile(tmp.path() / "convergence_peak.dat");
  EXPECT_NE(dat.find("\n200 "), std::string::npos) << "the grid ends at the budget";
}

TEST(BenchTracesTest, MinimisedPositiveProblemGetsALogYAxis) {
  TempDir tmp;
  const std::string file = tmp / "b.yaml";
  WriteFile(file,
            "bench: b\nseeds: 2\nbudget: {max_evaluations: 100}\noptimizers: [random]\n"
            "problems: [{type: sphere, dimension: 2}]\n");
  const BenchConfig config = LoadBenchConfig(file);
  WriteBenchResults(config, RunBench(config, 1, nullptr), tmp.path().string(), true);
  const std::string gp = ReadFile(tmp.path() / "convergence_sphere.gp");
  EXPECT_NE(gp.find("set logscale y"), std::string::npos) << gp;
  EXPECT_EQ(gp.find("with lines dt 2"), std::string::npos) << "no target, no target line";
  EXPECT_TRUE(IsPng(tmp.path() / "convergence_sphere.png"));
  EXPECT_FALSE(fs::exists(tmp.path() / "ecdf.png")) << "no target: nothing to reach";
}

TEST(BenchTracesTest, MalformedTracesAreAConfigErrorNamingTheFile) {
  TempDir tmp;
  const BenchConfig config = PeakConfig();
  std::vector<BenchRun> runs(1);
  runs[0].optimizer = "random";
  runs[0].problem = "peak";
  runs[0].seed = 1;
  const std::string file = tmp / "traces.csv";
  WriteFile(file,
            "optimizer,problem,seed,evaluation,best_fitness\nrandom,peak,1,1,60\n"
            "random,peak,1,1,70\n");
  EXPECT_THROW(
      {
        try {
          ReadTracesCsv(file, config, runs);
        } catch (const ConfigError& e) {
          EXPECT_NE(std::string(e.what()).find(file + ": line 3: evaluations must increase"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      ConfigError);
  WriteFile(file, "optimizer,problem,seed,best_fitness\nrandom,peak,1,60\n");
  EXPECT_THROW(ReadTracesCsv(file, config, runs), ConfigError);
  // Rows of other runs are ignored; the run's own become minimised objectives.
  WriteFile(file,
            "optimizer,problem,seed,evaluation,best_fitness\nrandom,peak,2,1,60\n"
            "random,peak,1,3,60\nrandom,peak,1,7,75.5\n");
  EXPECT_EQ(ReadTracesCsv(file, config, runs), 1);
  ASSERT_EQ(runs[0].trace.size(), 2u);
  EXPECT_EQ(runs[0].trace[1].evaluation, 7);
  EXPECT_EQ(runs[0].trace[1].best, -75.5);
}

}  // namespace
}  // namespace walkopt::study_test
