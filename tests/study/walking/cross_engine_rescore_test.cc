// `study rescore` of a cross-engine study (problem.engines: Simbody and MuJoCo, 2 s episodes)
// through the real binary: every candidate walks the same seeds on both engines, the pick is
// the best combined score, and each engine's numbers are what `study replay` walks there;
// `study check` walks its fresh runs on both engines.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "problems/individual.h"
#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

constexpr char kStudy[] =
    "study: tiny_engines\nseed: 11\nthreads: 2\n"
    "problem:\n  type: walking\n  runs: 2\n  episode: {time_limit: 2.0}\n"
    "  noise: {target_stddev: 0.01}\n  engines: [simbody, mujoco]\n"
    "optimizer: {name: random, params: {batch_size: 4}}\n"
    "budget: {max_evaluations: 8}\n";

// The mean score of `study replay` of `individual` on one engine, seed `seed`, `runs` runs.
double ReplayScore(const std::string& individual, const std::string& engine, uint64_t seed,
                   int runs = 2, const std::string& more = "") {
  const CliResult r =
      RunStudyCli("replay " + Quote(individual) + " --runs " + std::to_string(runs) + " --seed " +
                  std::to_string(seed) + " --set env.engine=" + engine + more + " --json");
  EXPECT_EQ(r.code, 0) << r.err;
  return nlohmann::json::parse(r.out)["fitness"].get<double>();
}

// The candidate index with the best combined score, each candidate's combined score being
// `combine` of its engines' rescored mean scores.
template <typename Combine>
int64_t BestCombined(const nlohmann::json& j, Combine combine) {
  double best = -1e300;
  int64_t index = -1;
  for (const auto& c : j["candidates"]) {
    std::vector<double> scores;
    for (const auto& e : c["engines"]) scores.push_back(e["rescored_fitness"].get<double>());
    EXPECT_DOUBLE_EQ(c["rescored_fitness"].get<double>(), combine(scores));
    if (combine(scores) > best) best = combine(scores), index = c["index"].get<int64_t>();
  }
  return index;
}

TEST(CrossEngineRescoreTest, PicksTheBestCombinedScoreAndValidatesOnEveryEngine) {
  TempDir tmp;
  const std::string config = tmp / "walk.yaml";
  WriteFile(config, kStudy);
  const fs::path out = tmp / "out";
  const CliResult run = RunStudyCli("run " + Quote(config) + " --out " + Quote(out.string()));
  ASSERT_EQ(run.code, 0) << run.err;

  const CliResult r = RunStudyCli("rescore " + Quote(out.string()) + " --top 3 --runs 2 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["engines"], nlohmann::json({"simbody", "mujoco"}));
  EXPECT_EQ(j["engines_combine"], "worst");
  ASSERT_EQ(j["candidates"].size(), 3u);
  for (const auto& c : j["candidates"]) {
    ASSERT_EQ(c["engines"].size(), 2u);
    EXPECT_EQ(c["engines"][0]["engine"], "simbody");
    EXPECT_EQ(c["engines"][1]["engine"], "mujoco");
  }
  auto worst = [](const std::vector<double>& s) { return *std::min_element(s.begin(), s.end()); };
  EXPECT_EQ(j["chosen"].get<int64_t>(), BestCombined(j, worst));

  // The pick's numbers on each engine are a one-engine replay's under the same seeds.
  const std::string pick = (out / "best_rescored.yaml").string();
  const uint64_t selection = j["selection_seed"].get<uint64_t>();
  const uint64_t validation = j["validation_seed"].get<uint64_t>();
  const nlohmann::json* chosen = nullptr;
  for (const auto& c : j["candidates"]) {
    if (c["index"] == j["chosen"]) chosen = &c;
  }
  ASSERT_NE(chosen, nullptr);
  const nlohmann::json& v = j["validation"];
  ASSERT_EQ(v["engines"].size(), 2u);
  for (size_t e = 0; e < 2; ++e) {
    const std::string engine = (*chosen)["engines"][e]["engine"];
    EXPECT_EQ(v["engines"][e]["engine"], engine);
    EXPECT_EQ(v["engines"][e]["runs"].size(), 2u);
    EXPECT_DOUBLE_EQ(ReplayScore(pick, engine, selection),
                     (*chosen)["engines"][e]["rescored_fitness"].get<double>());
    EXPECT_DOUBLE_EQ(ReplayScore(pick, engine, validation),
                     v["engines"][e]["fitness"].get<double>());
  }
  EXPECT_DOUBLE_EQ(v["fitness"].get<double>(), std::min(v["engines"][0]["fitness"].get<double>(),
                                                        v["engines"][1]["fitness"].get<double>()));
  const Individual written = LoadIndividual(pick);
  ASSERT_TRUE(written.fitness.has_value());
  EXPECT_DOUBLE_EQ(*written.fitness, v["fitness"].get<double>());
  EXPECT_EQ(written.problem["engines"].size(), 2u);  // still a cross-engine individual
  const std::string md = ReadFile(out / "rescore.md");
  for (const char* cell : {"simbody stopped", "mujoco vx (m/s)", "### mujoco"})
    EXPECT_NE(md.find(cell), std::string::npos) << cell << "\n" << md;

  // engines_combine: mean scores the candidates by their engines' mean instead.
  const std::string best = ReadFile(out / "best.yaml");
  const size_t at = best.find("engines_combine: worst");
  ASSERT_NE(at, std::string::npos) << best;
  WriteFile(out / "best.yaml", std::string(best).replace(at, 22, "engines_combine: mean"));
  const CliResult mean = RunStudyCli("rescore " + Quote(out.string()) + " --top 3 --runs 2 --json");
  ASSERT_EQ(mean.code, 0) << mean.err;
  const nlohmann::json m = nlohmann::json::parse(mean.out);
  EXPECT_EQ(m["engines_combine"], "mean");
  auto average = [](const std::vector<double>& s) { return (s[0] + s[1]) / 2; };
  EXPECT_EQ(m["chosen"].get<int64_t>(), BestCombined(m, average));
}

TEST(CrossEngineRescoreTest, TheRescoreStepAndCheckWalkEveryEngineAndBadEnginesAreOneLine) {
  TempDir tmp;
  const std::string config = tmp / "walk.yaml";
  WriteFile(config, std::string(kStudy).replace(std::string(kStudy).find("budget"), 0,
                                                "rescore: {top: 2, runs: 1}\n"));
  const fs::path out = tmp / "out";
  const CliResult run = RunStudyCli("run " + Quote(config) + " --out " + Quote(out.string()));
  ASSERT_EQ(run.code, 0) << run.err;
  // The `rescore:` step names every engine in its summary line.
  EXPECT_NE(run.err.find("(worst-engine mean) on 1 unseen runs per engine"), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("simbody "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("mujoco "), std::string::npos) << run.err;

  // `study check` walks its fresh runs on both engines too, under the same seeds.
  const CliResult check = RunStudyCli("check " + Quote(out.string()) +
                                      " --long-runs 0 --fresh-runs 1 --no-view --json");
  ASSERT_EQ(check.code, 0) << check.err;
  const nlohmann::json c = nlohmann::json::parse(check.out);
  ASSERT_EQ(c["fresh_engines"].size(), 2u);
  EXPECT_EQ(c["fresh_engines"][0]["engine"], "simbody");
  EXPECT_EQ(c["fresh_engines"][0]["runs"], c["fresh"]["runs"]);  // env.engine's fresh runs
  EXPECT_EQ(c["fresh_engines"][1]["engine"], "mujoco");
  const std::string md = ReadFile(out / "check.md");
  const std::string mark = "Fresh seeds on every engine of the problem (seed ";
  ASSERT_NE(md.find(mark), std::string::npos) << md;
  const uint64_t fresh_seed = std::stoull(md.substr(md.find(mark) + mark.size()));
  EXPECT_DOUBLE_EQ(
      ReplayScore(out.string(), "mujoco", fresh_seed, 1, " --set episode.time_limit=15"),
      c["fresh_engines"][1]["fitness"].get<double>());

  const std::string best = ReadFile(out / "best.yaml");
  const size_t at = best.find("mujoco]");
  ASSERT_NE(at, std::string::npos) << best;
  WriteFile(out / "best.yaml", std::string(best).replace(at, 6, "havok"));
  const CliResult bad = RunStudyCli("rescore " + Quote(out.string()) + " --top 2 --runs 1");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(NewlineCount(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("problem.engines[1]: must be simbody, mujoco or bullet, got 'havok'"),
            std::string::npos)
      << bad.err;
}

}  // namespace
}  // namespace walkopt::study_test
