// Config validation through the real binary: every kind of bad input is one line on stderr,
// exit code 2, and nothing written.
#include <gtest/gtest.h>

#include <string>

#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

// A valid study on the sphere; `edit` replaces one line-level fragment to break it.
std::string SphereConfig(const std::string& out_dir) {
  return "study: cfg\n"
         "seed: 3\n"
         "threads: 1\n"
         "output: " +
         out_dir +
         "\n"
         "problem: {type: sphere, dimension: 3}\n"
         "optimizer:\n"
         "  name: ga\n"
         "  params: {population: 10}\n"
         "budget: {max_generations: 2}\n";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

struct Failure {
  std::string file;
  std::string err;
};

// Runs `study run` on the config and checks the common contract of a config error.
Failure ExpectConfigError(const std::string& config_text) {
  TempDir tmp;
  const std::string out = tmp / "results";
  const std::string file = tmp / "study.yaml";
  WriteFile(file, Replace(config_text, "__OUT__", out));
  const CliResult r = RunStudyCli("run " + Quote(file));
  EXPECT_EQ(r.code, 2) << r.err;
  const std::vector<std::string> lines = Lines(r.err);
  EXPECT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("study: " + file + ": ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "a config error must write nothing";
  // validate reports the same error without running.
  const CliResult v = RunStudyCli("validate " + Quote(file));
  EXPECT_EQ(v.code, 2);
  EXPECT_EQ(v.err, r.err);
  return {file, r.err};
}

TEST(StudyConfigCliTest, ValidConfigValidatesAndWritesNothing) {
  TempDir tmp;
  const std::string file = tmp / "study.yaml";
  WriteFile(file, SphereConfig(tmp / "results"));
  const CliResult r = RunStudyCli("validate " + Quote(file));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "ok: " + file + "\n");
  EXPECT_FALSE(fs::exists(tmp / "results"));
}

TEST(StudyConfigCliTest, UnknownKeyIsReportedWithASuggestion) {
  const Failure f = ExpectConfigError(Replace(SphereConfig("__OUT__"), "budget:", "budgte:"));
  EXPECT_EQ(f.err, "study: " + f.file + ": budgte: unknown key (did you mean 'budget'?)\n");
}

TEST(StudyConfigCliTest, UnknownNestedKeyIsReportedWithItsPath) {
  const Failure f = ExpectConfigError(
      Replace(SphereConfig("__OUT__"), "{max_generations: 2}", "{max_generenations: 2}"));
  EXPECT_EQ(f.err, "study: " + f.file +
                       ": budget.max_generenations: unknown key (did you mean "
                       "'max_generations'?)\n");
}

TEST(StudyConfigCliTest, WrongTypeNamesTheKeyAndTheValue) {
  const Failure f = ExpectConfigError(Replace(SphereConfig("__OUT__"), "seed: 3", "seed: three"));
  EXPECT_EQ(f.err, "study: " + f.file + ": seed: expected an integer, got 'three'\n");
}

TEST(StudyConfigCliTest, BadOptimizerParameterNamesItsPath) {
  const Failure f =
      ExpectConfigError(Replace(SphereConfig("__OUT__"), "{population: 10}", "{population: -4}"));
  EXPECT_NE(f.err.find(": optimizer.params.population: "), std::string::npos) << f.err;
}

TEST(StudyConfigCliTest, UnknownOptimizerSuggestsTheClosestName) {
  const Failure f = ExpectConfigError(Replace(SphereConfig("__OUT__"), "name: ga", "name: gaa"));
  EXPECT_EQ(f.err, "study: " + f.file +
                       ": optimizer.name: unknown optimizer 'gaa' (did you mean 'ga'?)\n");
}

TEST(StudyConfigCliTest, UnknownProblemSuggestsTheClosestName) {
  const Failure f =
      ExpectConfigError(Replace(SphereConfig("__OUT__"), "type: sphere", "type: sphre"));
  EXPECT_EQ(f.err.rfind("study: " + f.file +
                            ": problem.type: unknown problem type 'sphre' (did you mean "
                            "'sphere'?)",
                        0),
            0u)
      << f.err;
}

TEST(StudyConfigCliTest, MissingBudgetLimitIsAnError) {
  const Failure f =
      ExpectConfigError(Replace(SphereConfig("__OUT__"), "budget: {max_generations: 2}\n", ""));
  EXPECT_NE(f.err.find(": budget: set at least one of"), std::string::npos) << f.err;
}

TEST(StudyConfigCliTest, GenomeBoundWithLowerAboveUpperIsAnError) {
  const Failure f = ExpectConfigError(
      Replace(SphereConfig("__OUT__"), "problem: {type: sphere, dimension: 3}",
              "problem:\n  type: walking\n  genome:\n    - {name: T, lower: 600, upper: 200}"));
  EXPECT_NE(f.err.find(": problem.genome"), std::string::npos) << f.err;
}

TEST(StudyConfigCliTest, MissingModelFileIsAnError) {
  const Failure f =
      ExpectConfigError(Replace(SphereConfig("__OUT__"), "problem: {type: sphere, dimension: 3}",
                                "problem:\n  type: walking\n  env: {urdf: /nonexistent/nao.urdf}"));
  EXPECT_NE(f.err.find(": problem.env.urdf: "), std::string::npos) << f.err;
}

TEST(StudyConfigCliTest, MissingConfigFileIsAnError) {
  TempDir tmp;
  const std::string file = tmp / "absent.yaml";
  const CliResult r = RunStudyCli("run " + Quote(file));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "study: " + file + ": cannot open file: No such file or directory\n");
}

TEST(StudyConfigCliTest, ExistingResultsAreNotOverwrittenWithoutResume) {
  TempDir tmp;
  const std::string file = tmp / "study.yaml";
  WriteFile(file, SphereConfig(tmp / "results"));
  const CliResult first = RunStudyCli("run " + Quote(file));
  ASSERT_EQ(first.code, 0) << first.err;
  const std::string summary = ReadFile(tmp / "results/summary.json");
  const CliResult second = RunStudyCli("run " + Quote(file));
  EXPECT_EQ(second.code, 2);
  EXPECT_EQ(Lines(second.err).size(), 1u) << second.err;
  EXPECT_NE(second.err.find("--resume"), std::string::npos) << second.err;
  EXPECT_EQ(ReadFile(tmp / "results/summary.json"), summary);
}

// Every study file shipped under configs/ validates. Warm starts name results/reference folders
// (committed) relative to the repository root, where bin/study runs.
TEST(StudyConfigCliTest, ShippedConfigsValidate) {
  const ScopedCurrentPath in_root(SourcePath(""));
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(SourcePath("configs"))) {
    if (entry.path().extension() != ".yaml") continue;
    // configs/bench holds bench files and configs/gaits gait files, not studies.
    const std::string folder = entry.path().parent_path().filename().string();
    if (folder == "bench" || folder == "gaits") continue;
    const CliResult r = RunStudyCli("validate " + Quote(entry.path().string()));
    EXPECT_EQ(r.code, 0) << entry.path() << ": " << r.err;
    ++checked;
  }
  EXPECT_GE(checked, 50);
}

}  // namespace
}  // namespace walkopt::study_test
