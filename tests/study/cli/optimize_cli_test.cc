// `study optimize` end to end through the real executable.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

TEST(OptimizeCliTest, JsonResultHasSummaryKeysAndTheTrueFitness) {
  const CliResult o = RunStudyCli(
      "optimize --problem sphere --dim 3 --optimizer cmaes --seed 2 --max-evals 600 --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  for (const char* key : {"optimizer", "seed", "evaluations", "stop_reason", "wall_seconds"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["optimizer"], "cmaes");
  EXPECT_EQ(j["seed"], 2);
  EXPECT_LE(j["evaluations"].get<int64_t>(), 600);
  EXPECT_GT(j["evaluations"].get<int64_t>(), 0);
  ASSERT_TRUE(j["best"].contains("fitness"));
  const std::vector<double> x = j["best"]["x"].get<std::vector<double>>();
  ASSERT_EQ(x.size(), 3u);
  // The reported fitness is the sphere at the reported point, and CMA-ES gets close to 0.
  const double fitness = j["best"]["fitness"].get<double>();
  EXPECT_DOUBLE_EQ(fitness, x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  EXPECT_LT(fitness, 1e-3);
}

TEST(OptimizeCliTest, SameSeedSameResult) {
  const std::string args =
      "optimize --problem rastrigin --dim 4 --optimizer ga --seed 7 "
      "--max-evals 300 --json";
  const CliResult a = RunStudyCli(args), b = RunStudyCli(args + " --threads 2");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["best"]["x"], jb["best"]["x"]);
  EXPECT_EQ(ja["best"]["fitness"], jb["best"]["fitness"]);
  EXPECT_EQ(ja["evaluations"], 300);
  EXPECT_EQ(ja["stop_reason"], "max_evaluations");
}

TEST(OptimizeCliTest, TargetStopsTheRunEarly) {
  const CliResult o = RunStudyCli(
      "optimize --problem sphere --dim 2 --optimizer cmaes --target 1e-2 "
      "--max-evals 5000 --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["stop_reason"], "target_reached");
  EXPECT_LE(j["best"]["fitness"].get<double>(), 1e-2);
  EXPECT_LT(j["evaluations"].get<int64_t>(), 5000);
}

TEST(OptimizeCliTest, TextOutputNamesTheResult) {
  const CliResult o =
      RunStudyCli("optimize --problem sphere --dim 2 --optimizer random --max-evals 50");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("random"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("max_evaluations"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("best fitness"), std::string::npos) << o.out;
}

TEST(OptimizeCliTest, ListNamesTheOptimizers) {
  const CliResult o = RunStudyCli("optimize --list");
  ASSERT_EQ(o.code, 0) << o.err;
  std::istringstream lines(o.out);
  bool ga = false, cmaes = false;
  for (std::string line; std::getline(lines, line);) {
    ga = ga || line.rfind("ga", 0) == 0;
    cmaes = cmaes || line.rfind("cmaes", 0) == 0;
  }
  EXPECT_TRUE(ga) << o.out;
  EXPECT_TRUE(cmaes) << o.out;
  EXPECT_GE(NewlineCount(o.out), 5);
}

TEST(OptimizeCliTest, BadInputIsOneLineAndExitCodeTwo) {
  const std::string base = "optimize --problem sphere --dim 2 --max-evals 10 ";
  const struct {
    std::string args;
    std::string expect;
  } cases[] = {
      {base + "--optimizer nosuch", "--optimizer: unknown optimizer 'nosuch'"},
      {base + "--optimizer cmae", "did you mean 'cmaes'"},
      {"optimize --problem spheer --optimizer cmaes", "--problem: unknown test problem"},
      {"optimize --problem sphere --dim abc --optimizer cmaes", "--dim: expected an integer"},
      {"optimize --problem sphere --dim 0 --optimizer cmaes", "--dim: must be"},
      {base + "--optimizer cmaes --max-evals -5", "--max-evals: must be"},
      {base + "--optimizer cmaes --noise -1", "--noise: must be >= 0"},
      {base + "--optimizer cmaes --target x", "--target: expected a finite number"},
      {base + "--optimizer cmaes --params '{bad'", "--params: invalid JSON"},
      {base + "--optimizer cmaes --params '[1]'", "--params: expected a JSON object"},
      {base + "--optimizer cmaes --params '{\"no_such_param\": 1}'", "--params: no_such_param"},
      {"optimize --optimizer cmaes", "--problem: required"},
      {base + "--optimizer cmaes --x0 abc", "--x0: expected a number or a JSON list"},
      {base + "--optimizer cmaes --dim 2 --x0 '[1, 2, 3]'",
       "--x0: expected a number or a list of 2"},
      {base + "--optimizer cmaes --x0 99", "--x0: coordinate 0 = 99 is outside the bounds"},
      {base + "--optimizer cmaes --sigma0 0", "--sigma0: must be > 0"},
      {base + "--optimizer random --sigma0 0.3", "--sigma0: only cmaes"},
      {base + "--optimizer cmaes --sigma0 0.3 --params '{\"sigma0\": 0.1}'",
       "--sigma0: also given in --params"},
  };
  for (const auto& c : cases) {
    const CliResult o = RunStudyCli(c.args);
    EXPECT_EQ(o.code, 2) << c.args;
    EXPECT_EQ(NewlineCount(o.err), 1) << c.args << "\n" << o.err;
    EXPECT_NE(o.err.find(c.expect), std::string::npos) << c.args << "\n" << o.err;
    EXPECT_TRUE(o.out.empty()) << c.args;
  }
}

// pycma's setting: x0 = 0.1 everywhere, sigma0 = 0.3 in the problem's units ([-5, 10]: 0.02 of
// the range); a list x0 is the same start as the scalar.
TEST(OptimizeCliTest, StartPointAndSigma0RunPycmasSetting) {
  const std::string base =
      "optimize --problem rosenbrock --dim 10 --optimizer cmaes --seed 3 --target 1e-8 "
      "--max-evals 20000 --json ";
  const CliResult flags = RunStudyCli(base +
                                      "--x0 0.1 --sigma0 0.3 --params "
                                      "'{\"bound_handling\": \"none\"}'");
  ASSERT_EQ(flags.code, 0) << flags.err;
  const nlohmann::json a = nlohmann::json::parse(flags.out);
  EXPECT_EQ(a.at("stop_reason"), "target_reached");
  const CliResult list =
      RunStudyCli(base +
                  "--x0 '[0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1]' --sigma0 0.3 "
                  "--params '{\"bound_handling\": \"none\"}'");
  ASSERT_EQ(list.code, 0) << list.err;
  EXPECT_EQ(nlohmann::json::parse(list.out).at("evaluations"), a.at("evaluations"));
}

}  // namespace
}  // namespace walkopt::study_test
