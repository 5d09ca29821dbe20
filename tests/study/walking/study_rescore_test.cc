// `study rescore` through the real binary on a tiny walking study (1 s episodes).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "problems/individual.h"
#include "study/walking/rescore.h"
#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

TEST(StudyRescoreCliTest, RescoresTheTopEvaluationsAndWritesTheChosenIndividual) {
  TempDir tmp;
  const std::string config = tmp / "walk.yaml";
  WriteFile(config,
            "study: tiny_rescore\nseed: 7\nthreads: 2\n"
            "problem:\n  type: walking\n  runs: 2\n  episode: {time_limit: 1.0}\n"
            "  noise: {target_stddev: 0.01}\n"
            "optimizer: {name: random, params: {batch_size: 4}}\n"
            "budget: {max_evaluations: 8}\n");
  const std::string out = tmp / "out";
  ASSERT_EQ(RunStudyCli("run " + Quote(config) + " --out " + Quote(out)).code, 0);

  const CliResult r = RunStudyCli("rescore " + Quote(out) + " --top 3 --runs 2 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["candidates"].size(), 3u);
  // Candidates in study-fitness order, distinct evaluations.
  std::set<int64_t> indices;
  for (size_t i = 0; i < 3; ++i) {
    indices.insert(j["candidates"][i]["index"].get<int64_t>());
    if (i > 0) {
      EXPECT_GE(j["candidates"][i - 1]["study_fitness"].get<double>(),
                j["candidates"][i]["study_fitness"].get<double>());
    }
  }
  EXPECT_EQ(indices.size(), 3u);
  // The chosen one has the best rescored mean; its validation is 2 fresh runs.
  double best = -1e300;
  int64_t best_index = -1;
  for (const auto& c : j["candidates"]) {
    if (c["rescored_fitness"].get<double>() > best) {
      best = c["rescored_fitness"].get<double>();
      best_index = c["index"].get<int64_t>();
    }
  }
  EXPECT_EQ(j["chosen"].get<int64_t>(), best_index);
  EXPECT_EQ(j["validation"]["runs"].size(), 2u);
  EXPECT_NE(j["selection_seed"], j["validation_seed"]);

  // best_rescored.yaml is a replayable individual with the validated fitness.
  const Individual chosen = LoadIndividual((fs::path(out) / "best_rescored.yaml").string());
  EXPECT_EQ(chosen.name, "tiny_rescore_best_rescored");
  ASSERT_TRUE(chosen.fitness.has_value());
  EXPECT_DOUBLE_EQ(*chosen.fitness, j["validation"]["fitness"].get<double>());
  EXPECT_TRUE(fs::exists(fs::path(out) / "rescore.md"));
  EXPECT_EQ(nlohmann::json::parse(ReadFile(fs::path(out) / "rescore.json")), j);

  // Same folder, same numbers: every seed comes from the study's.
  const CliResult again = RunStudyCli("rescore " + Quote(out) + " --top 3 --runs 2 --json");
  EXPECT_EQ(nlohmann::json::parse(again.out), j);
}

TEST(StudyRescoreCliTest, ARescoreKeyRescoresAtTheEndOfStudyRun) {
  TempDir tmp;
  const std::string config = tmp / "walk.yaml";
  WriteFile(config,
            "study: tiny_auto\nseed: 7\nthreads: 2\n"
            "problem:\n  type: walking\n  runs: 2\n  episode: {time_limit: 1.0}\n"
            "  noise: {target_stddev: 0.01}\n"
            "optimizer: {name: random, params: {batch_size: 4}}\n"
            "budget: {max_evaluations: 8}\nrescore: {top: 3, runs: 2}\n");
  const std::string out = tmp / "out";
  const CliResult run = RunStudyCli("run " + Quote(config) + " --out " + Quote(out));
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.err.find("rescore: study best (evaluation "), std::string::npos) << run.err;
  ASSERT_TRUE(fs::exists(fs::path(out) / "best_rescored.yaml"));
  // The same numbers as the command on the finished folder.
  const CliResult r = RunStudyCli("rescore " + Quote(out) + " --top 3 --runs 2 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(ReadFile(fs::path(out) / "rescore.json")),
            nlohmann::json::parse(r.out));
  // --resume of the finished study does not rescore again.
  const CliResult resumed =
      RunStudyCli("run " + Quote(config) + " --out " + Quote(out) + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(resumed.err.find("rescore:"), std::string::npos) << resumed.err;
}

TEST(StudyRescoreCliTest, BadInputIsOneLineAndExitTwo) {
  TempDir tmp;
  const CliResult missing = RunStudyCli("rescore " + Quote(tmp / "nope"));
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("not a results folder"), std::string::npos) << missing.err;
  const CliResult top = RunStudyCli("rescore " + Quote(tmp.path().string()) + " --top 0");
  EXPECT_EQ(top.code, 2);
  EXPECT_NE(top.err.find("--top: must be >= 1"), std::string::npos) << top.err;
}

}  // namespace
}  // namespace walkopt::study_test
