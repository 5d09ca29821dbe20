// A multi-objective walking study through the real binary (2 s episodes): its front rescored on
// unseen runs with a gait beside it (`study front-rescore`), chosen members viewed side by side
// (`study view --front`), and the one-line errors of both.
#include <gtest/gtest.h>

#include "study/run/csv_table.h"
#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

// A 2-objective NSGA-II study of 8 evaluations of one 2 s run, run through the binary into
// tmp/out; `problem_extra` adds lines to its problem mapping.
std::string RunTinyFront(const TempDir& tmp, const std::string& head,
                         const std::string& problem_extra) {
  const std::string config = tmp / "mo.yaml";
  WriteFile(config, head + "threads: 2\n" +
                        "problem:\n  type: walking\n  runs: 1\n  episode: {time_limit: 2.0}\n" +
                        problem_extra +
                        "  objectives: [speed, cost_of_transport]\n  reference_point: [0, 20]\n"
                        "optimizer: {name: 'pagmo:nsga2', params: {population: 8}}\n"
                        "budget: {max_evaluations: 8}\n");
  const std::string out = tmp / "out";
  const CliResult run = RunStudyCli("run " + Quote(config) + " --out " + Quote(out));
  EXPECT_EQ(run.code, 0) << run.err;
  return out;
}

TEST(FrontRescoreCliTest, RescoresTheFrontAndPlacesAGaitBesideIt) {
  TempDir tmp;
  const std::string out = RunTinyFront(tmp, "study: tiny_front\nseed: 3\n", "");
  ASSERT_FALSE(::testing::Test::HasFailure());

  const std::string gait = SourcePath("configs/gaits/cmaes_flat_coupled_many.yaml");
  const CliResult r = RunStudyCli("front-rescore " + Quote(out) + " --runs 2 --gait " +
                                  Quote(gait) + " --gait-own " + Quote(gait));
  ASSERT_EQ(r.code, 0) << r.err;
  const CsvTable front = ReadCsv(out + "/pareto.csv");
  const CsvTable t = ReadCsv(out + "/pareto_rescored.csv");
  EXPECT_EQ(t.header,
            (std::vector<std::string>{"label", "index", "speed", "cost_of_transport", "study_speed",
                                      "study_cost_of_transport", "stopped", "non_dominated"}));
  size_t members = 0;
  for (size_t i = 0; i < front.rows.size(); ++i) {
    members += front.rows[i][0] == front.rows.back()[0] ? 1 : 0;
  }
  ASSERT_EQ(t.rows.size(), members + 2);
  EXPECT_EQ(t.rows[members][0], "cmaes_flat_coupled_many");
  EXPECT_EQ(t.rows[members + 1][0], "cmaes_flat_coupled_many (own problem)");
  // The record walks its 2 s under either problem: faster than 0.3 m/s, a finite cost.
  for (size_t g = members; g < t.rows.size(); ++g) {
    EXPECT_GT(t.Number(g, 2), 0.3);
    EXPECT_GT(t.Number(g, 3), 0.1);
    EXPECT_EQ(t.rows[g][1], "-1");
  }
  EXPECT_NE(ReadFile(out + "/front_rescore.md").find("| cmaes_flat_coupled_many |"),
            std::string::npos);
  // The same folder rescored again: the same file, bit for bit.
  const std::string first = ReadFile(out + "/pareto_rescored.csv");
  ASSERT_EQ(RunStudyCli("front-rescore " + Quote(out) + " --runs 2 --threads 1 --gait " +
                        Quote(gait) + " --gait-own " + Quote(gait))
                .code,
            0);
  EXPECT_EQ(ReadFile(out + "/pareto_rescored.csv"), first);

  const std::string member = t.rows[0][1];
  const CliResult view = RunStudyCli("view " + Quote(out) + " --front " + member);
  ASSERT_EQ(view.code, 0) << view.err;
  EXPECT_TRUE(fs::exists(out + "/front_view.html"));
  const CliResult bad = RunStudyCli("view " + Quote(out) + " --front 99999");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--front: evaluation 99999 is not in"), std::string::npos) << bad.err;
  EXPECT_EQ(NewlineCount(bad.err), 1);
}

TEST(FrontRescoreCliTest, ACrossEngineFrontIsRescoredOnEachEngineAndNamesThem) {
  TempDir tmp;
  const std::string out = RunTinyFront(tmp, "study: tiny_front_engines\nseed: 5\n",
                                       "  engines: [simbody, mujoco]\n  engines_combine: mean\n");
  ASSERT_FALSE(::testing::Test::HasFailure());
  const CliResult r = RunStudyCli("front-rescore " + Quote(out) + " --runs 2");
  ASSERT_EQ(r.code, 0) << r.err;
  const CsvTable t = ReadCsv(out + "/pareto_rescored.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{
                          "label", "index", "speed", "cost_of_transport", "study_speed",
                          "study_cost_of_transport", "stopped", "non_dominated", "simbody_speed",
                          "simbody_cost_of_transport", "simbody_stopped", "mujoco_speed",
                          "mujoco_cost_of_transport", "mujoco_stopped"}));
  ASSERT_FALSE(t.rows.empty());
  bool engines_differ = false;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    // As the study's evaluations: the speed of both engines' runs pooled (2 each), the stops
    // of both.
    EXPECT_NEAR(t.Number(i, 2), (t.Number(i, 8) + t.Number(i, 11)) / 2, 1e-9) << i;
    EXPECT_EQ(t.Number(i, 6), t.Number(i, 10) + t.Number(i, 13)) << i;
    EXPECT_LE(t.Number(i, 6), 4);
    engines_differ = engines_differ || t.Number(i, 8) != t.Number(i, 11);
  }
  EXPECT_TRUE(engines_differ);  // each engine walked its own runs
  const std::string md = ReadFile(out + "/front_rescore.md");
  EXPECT_NE(md.find("on each of its engines (simbody, mujoco"), std::string::npos) << md;
  EXPECT_NE(md.find("### simbody"), std::string::npos) << md;
  EXPECT_NE(md.find("### mujoco"), std::string::npos) << md;
}

TEST(FrontRescoreCliTest, RefusesASingleObjectiveStudy) {
  TempDir tmp;
  const std::string config = tmp / "so.yaml";
  WriteFile(config,
            "study: tiny_so\nseed: 3\nproblem:\n  type: walking\n  runs: 1\n"
            "  episode: {time_limit: 0.5}\noptimizer: {name: random, params: {batch_size: 2}}\n"
            "budget: {max_evaluations: 2}\n");
  const std::string out = tmp / "out";
  ASSERT_EQ(RunStudyCli("run " + Quote(config) + " --out " + Quote(out)).code, 0);
  const CliResult r = RunStudyCli("front-rescore " + Quote(out));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("problem.objectives: front-rescore needs a study of two or more"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace walkopt::study_test
