// A single-objective optimizer on a weighted walking study through the real binary (1 s
// episodes): evaluations.csv records every objective and, as fitness, their declared weighted
// sum, which is what the best is chosen by; a bad weight list is one line, exit 2.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "study/run/csv_table.h"
#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

std::string WeightedStudy(const std::string& weights) {
  return "study: tiny_weighted\nseed: 5\nthreads: 2\n"
         "problem:\n  type: walking\n  runs: 1\n  episode: {time_limit: 1.0}\n"
         "  objectives: [cost_of_transport, speed_gap, speed]\n"
         "  objective_weights: " +
         weights +
         "\n  target_speed: 0.45\n"
         "optimizer: {name: cmaes, params: {popsize: 4}}\n"
         "budget: {max_evaluations: 8}\n";
}

TEST(WeightedStudyCliTest, FitnessIsTheWeightedSumAndPicksTheBest) {
  TempDir tmp;
  const std::string config = tmp / "w.yaml";
  WriteFile(config, WeightedStudy("[1, 10, 2]"));
  const std::string out = tmp / "out";
  const CliResult run = RunStudyCli("run " + Quote(config) + " --out " + Quote(out));
  ASSERT_EQ(run.code, 0) << run.err;
  const CsvTable t = ReadCsv(out + "/evaluations.csv");
  ASSERT_EQ(t.rows.size(), 8u);
  const int cost = t.Column("cost_of_transport"), gap = t.Column("speed_gap"),
            speed = t.Column("speed"), fitness = t.Column("fitness");
  ASSERT_GE(cost, 0);
  ASSERT_GE(gap, 0);
  ASSERT_GE(speed, 0);
  double best = INFINITY;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    EXPECT_DOUBLE_EQ(t.Number(r, gap), std::abs(t.Number(r, speed) - 0.45));
    EXPECT_DOUBLE_EQ(t.Number(r, fitness),
                     t.Number(r, cost) + 10 * t.Number(r, gap) - 2 * t.Number(r, speed));
    best = std::min(best, t.Number(r, fitness));
  }
  // The weighted sum is minimised: the best is the smallest.
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(out + "/summary.json"));
  EXPECT_EQ(summary["best"]["fitness"].get<double>(), best);
  EXPECT_EQ(YAML::LoadFile(out + "/best.yaml")["fitness"].as<double>(), best);
  EXPECT_TRUE(fs::exists(out + "/pareto.csv"));  // the objectives' front is still recorded
}

// rescore ranks a weighted study's evaluations lowest first and judges each candidate by the
// weighted sum of its unseen runs (here 10 speed_gap - speed, from the runs it records), not by
// the paper score.
TEST(WeightedStudyCliTest, RescoreMinimisesTheWeightedSum) {
  TempDir tmp;
  const std::string config = tmp / "w.yaml";
  WriteFile(config, WeightedStudy("[0, 10, 1]"));
  const std::string out = tmp / "out";
  ASSERT_EQ(RunStudyCli("run " + Quote(config) + " --out " + Quote(out)).code, 0);
  const CliResult r = RunStudyCli("rescore " + Quote(out) + " --top 3 --runs 2");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(ReadFile(out + "/rescore.json"));
  const auto& c = j["candidates"];
  ASSERT_EQ(c.size(), 3u);
  double lowest = INFINITY;
  int64_t chosen = -1;
  for (size_t i = 0; i < c.size(); ++i) {
    if (i > 0) {
      EXPECT_LE(c[i - 1]["study_fitness"].get<double>(), c[i]["study_fitness"].get<double>());
    }
    const double f = c[i]["rescored_fitness"].get<double>();
    if (f < lowest) lowest = f, chosen = c[i]["index"].get<int64_t>();
  }
  EXPECT_EQ(j["chosen"].get<int64_t>(), chosen);
  const auto& v = j["validation"];
  double speed = 0;
  for (const auto& run : v["runs"]) {
    const double t = run["fell"].get<bool>() ? 1.0 : run["duration_s"].get<double>();
    speed += run["dx"].get<double>() / t / 2;
  }
  EXPECT_NEAR(v["fitness"].get<double>(), 10 * std::abs(speed - 0.45) - speed, 1e-12);
  EXPECT_NE(ReadFile(out + "/rescore.md").find("rescored fitness"), std::string::npos);
  EXPECT_NE(ReadFile(out + "/best_rescored.yaml").find("validated fitness"), std::string::npos);
}

TEST(WeightedStudyCliTest, ABadWeightListIsOneLine) {
  TempDir tmp;
  const std::string config = tmp / "w.yaml";
  WriteFile(config, WeightedStudy("[1, 10]"));
  const CliResult r = RunStudyCli("run " + Quote(config) + " --out " + Quote(tmp / "out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("w.yaml: problem.objective_weights: has 2 values; 3 objectives are listed"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(NewlineCount(r.err), 1);
  EXPECT_FALSE(fs::exists(tmp / "out"));
}

}  // namespace
}  // namespace walkopt::study_test
