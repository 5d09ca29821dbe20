// LoadStudyConfig in process: defaults, overrides, the YAML -> JSON parameter conversion.
#include <gtest/gtest.h>

#include "base/config_reader.h"
#include "problems/problem.h"
#include "study/run/config.h"
#include "tests/study/study_test_util.h"

namespace walkopt {
namespace {

using study_test::TempDir;
using study_test::WriteFile;

TEST(StudyYamlToJsonTest, ScalarsTakeTheirNaturalTypes) {
  const YAML::Node n = YAML::Load(
      "{i: 150, neg: -3, d: 0.8, e: 1e-3, t: true, f: false, s: roulette, q: '150', "
      "list: [1, 2.5], nested: {a: 1}, nul: ~}");
  const nlohmann::json j = YamlToJson(n);
  EXPECT_TRUE(j["i"].is_number_integer());
  EXPECT_EQ(j["i"], 150);
  EXPECT_EQ(j["neg"], -3);
  EXPECT_TRUE(j["d"].is_number_float());
  EXPECT_DOUBLE_EQ(j["d"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(j["e"].get<double>(), 1e-3);
  EXPECT_EQ(j["t"], true);
  EXPECT_EQ(j["f"], false);
  EXPECT_EQ(j["s"], "roulette");
  EXPECT_EQ(j["q"], "150");  // quoted stays a string
  EXPECT_EQ(j["list"], nlohmann::json::parse("[1, 2.5]"));
  EXPECT_EQ(j["nested"]["a"], 1);
  EXPECT_TRUE(j["nul"].is_null());
  // And back: the resolved config keeps the parameters' values.
  EXPECT_EQ(YamlToJson(YAML::Load(EmitYaml(JsonToYaml(j)))), j);
}

class StudyConfigTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    const std::string file = tmp_ / "study.yaml";
    WriteFile(file, text);
    return file;
  }
  // The ConfigError message of loading `text`, or "no error".
  std::string LoadError(const std::string& text) {
    try {
      LoadStudyConfig(Write(text));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  TempDir tmp_;
};

TEST_F(StudyConfigTest, DefaultsAndBudgetConversion) {
  const std::string file = Write(
      "study: s1\nproblem: {type: sphere, dimension: 4}\noptimizer: {name: random}\n"
      "budget: {max_evaluations: 50, target: 0.5}\n");
  const StudyConfig c = LoadStudyConfig(file);
  EXPECT_EQ(c.name, "s1");
  EXPECT_EQ(c.seed, 1u);
  EXPECT_EQ(c.threads, 0);
  EXPECT_EQ(c.output, "results/s1");
  EXPECT_EQ(c.checkpoint_every, 1);
  ASSERT_NE(c.problem, nullptr);
  EXPECT_EQ(c.problem->Dimension(), 4);
  const Budget b = c.OptimizerBudget();
  EXPECT_EQ(b.max_evaluations, 50);
  ASSERT_TRUE(b.target.has_value());
  EXPECT_EQ(*b.target, MinimizedObjective(c.problem->sense(), 0.5));
  EXPECT_NE(c.MakeConfiguredOptimizer(), nullptr);
}

TEST_F(StudyConfigTest, OverridesReplaceTheFileAndOnlySeedChangesTheFingerprint) {
  const std::string file = Write(
      "study: s2\nseed: 5\nthreads: 1\nproblem: {type: sphere, dimension: 2}\n"
      "optimizer: {name: ga, params: {population: 12}}\nbudget: {max_generations: 3}\n");
  const StudyConfig plain = LoadStudyConfig(file);
  StudyOverrides o;
  o.threads = 3;
  o.output = "elsewhere";
  const StudyConfig moved = LoadStudyConfig(file, o);
  EXPECT_EQ(moved.threads, 3);
  EXPECT_EQ(moved.output, "elsewhere");
  EXPECT_EQ(moved.Fingerprint(), plain.Fingerprint());
  o.seed = 6;
  const StudyConfig reseeded = LoadStudyConfig(file, o);
  EXPECT_EQ(reseeded.seed, 6u);
  EXPECT_NE(reseeded.Fingerprint(), plain.Fingerprint());
  // The resolved config is itself a valid study file that loads to the same study.
  const StudyConfig again = LoadStudyConfig(Write(EmitYaml(plain.Resolved())));
  EXPECT_EQ(again.Fingerprint(), plain.Fingerprint());
  EXPECT_EQ(again.optimizer_params, plain.optimizer_params);
}

TEST_F(StudyConfigTest, BadValuesThrowConfigErrorWithThePath) {
  const std::string base =
      "study: s3\nproblem: {type: sphere, dimension: 2}\n"
      "optimizer: {name: random}\n";
  auto message = [&](const std::string& extra) { return LoadError(base + extra); };
  const std::string file = tmp_ / "study.yaml";
  EXPECT_EQ(message("budget: {max_evaluations: 10}\ncheckpoint_every: 0\n"),
            file + ": checkpoint_every: must be >= 1");
  EXPECT_EQ(message("budget: {max_evaluations: -1}\n"),
            file + ": budget.max_evaluations: must be >= 0");
  EXPECT_EQ(message("budget: {max_evaluations: 10}\nthreads: -2\n"),
            file + ": threads: must be 0 (all cores) .. 1024");
  EXPECT_EQ(message("budget: {max_evaluations: 10}\noptimizer_: 1\n"),
            file + ": optimizer_: unknown key (did you mean 'optimizer'?)");
  EXPECT_EQ(message("budget: {max_evaluations: 10, max_wall_seconds: soon}\n"),
            file + ": budget.max_wall_seconds: expected a number, got 'soon'");
}

TEST_F(StudyConfigTest, AMultiObjectiveOptimizerNeedsSeveralObjectives) {
  const std::string file = tmp_ / "study.yaml";
  EXPECT_EQ(LoadError("study: s4\nproblem: {type: sphere, dimension: 2}\n"
                      "optimizer: {name: 'pagmo:nsga2'}\nbudget: {max_evaluations: 10}\n"),
            file +
                ": optimizer.name: 'pagmo:nsga2' needs a problem with at least 2 objectives; "
                "this problem has 1");
}

TEST_F(StudyConfigTest, OptimizerStartIsAListOrAnIndividual) {
  const StudyConfig listed = LoadStudyConfig(
      Write("study: w1\nproblem: {type: sphere, dimension: 2}\n"
            "optimizer: {name: cmaes, start: [0.5, -1]}\nbudget: {max_evaluations: 10}\n"));
  ASSERT_TRUE(listed.start_point.has_value());
  EXPECT_EQ(*listed.start_point, (Vector{0.5, -1}));
  EXPECT_EQ(listed.MakeConfiguredOptimizer()->start_point(), listed.start_point);
  // The resolved config (config.yaml, --resume's fingerprint) holds the vector itself.
  EXPECT_EQ(listed.Resolved()["optimizer"]["start"].as<std::vector<double>>(),
            (std::vector<double>{0.5, -1}));

  // A walking problem takes an individual: its free genes in the genome's order.
  const StudyConfig walking = LoadStudyConfig(
      Write("study: w2\nproblem: {type: walking, runs: 1}\n"
            "optimizer: {name: ga, start: " WALKOPT_SOURCE_DIR
            "/configs/individuals/paper_table4_flat.yaml}\nbudget: {max_evaluations: 10}\n"));
  ASSERT_TRUE(walking.start_point.has_value());
  ASSERT_EQ(walking.start_point->size(), 10u);
  EXPECT_DOUBLE_EQ(walking.start_point->front(), 295.0);  // T comes first

  const std::string file = tmp_ / "study.yaml";
  auto message = [&](const std::string& text) { return LoadError(text); };
  EXPECT_EQ(message("study: w3\nproblem: {type: sphere, dimension: 2}\n"
                    "optimizer: {name: cmaes, start: [1, 2, 3]}\n"
                    "budget: {max_evaluations: 10}\n"),
            file + ": optimizer.start: has 3 values, the problem has 2 free variables");
  EXPECT_EQ(message("study: w4\nproblem: {type: sphere, dimension: 2}\n"
                    "optimizer: {name: cmaes, start: best.yaml}\n"
                    "budget: {max_evaluations: 10}\n"),
            file + ": optimizer.start: an individual file needs a walking problem; give a list");
  EXPECT_EQ(message("study: w5\nproblem: {type: walking, runs: 1}\n"
                    "optimizer: {name: cmaes, start: /no/such/folder}\n"
                    "budget: {max_evaluations: 10}\n"),
            file + ": optimizer.start: /no/such/folder: no such file or folder");
}

TEST_F(StudyConfigTest, RescoreIsAWalkingPostProcessOutsideTheFingerprint) {
  const std::string walking =
      "study: r1\nproblem: {type: walking, runs: 1}\n"
      "optimizer: {name: random}\nbudget: {max_evaluations: 10}\n";
  const StudyConfig plain = LoadStudyConfig(Write(walking));
  EXPECT_FALSE(plain.rescore.has_value());
  const StudyConfig with = LoadStudyConfig(Write(walking + "rescore: {top: 4}\n"));
  ASSERT_TRUE(with.rescore.has_value());
  EXPECT_EQ(with.rescore->top, 4);
  EXPECT_EQ(with.rescore->runs, 10);  // default
  // Adding a rescore step to a finished study's file does not block --resume.
  EXPECT_EQ(with.Fingerprint(), plain.Fingerprint());
  EXPECT_EQ(with.Resolved()["rescore"]["runs"].as<int>(), 10);
  const StudyConfig again = LoadStudyConfig(Write(EmitYaml(with.Resolved())));
  ASSERT_TRUE(again.rescore.has_value());
  EXPECT_EQ(again.rescore->top, 4);

  const std::string file = tmp_ / "study.yaml";
  auto message = [&](const std::string& text) { return LoadError(text); };
  EXPECT_EQ(message(walking + "rescore: {runs: 0}\n"), file + ": rescore.runs: must be 1 .. 1000");
  EXPECT_EQ(message(walking + "rescore: {tops: 3}\n"),
            file + ": rescore.tops: unknown key (did you mean 'top'?)");
  EXPECT_EQ(message("study: r2\nproblem: {type: sphere, dimension: 2}\n"
                    "optimizer: {name: random}\nbudget: {max_evaluations: 10}\n"
                    "rescore: {top: 2}\n"),
            file + ": rescore: only walking studies can be rescored (problem 'sphere')");
}

TEST(StudyThreadsTest, ZeroMeansAllCores) {
  EXPECT_GE(ResolveThreads(0), 1);
  EXPECT_EQ(ResolveThreads(3), 3);
}

}  // namespace
}  // namespace walkopt
