// `study check --courses SET` through the real binary: the verdict rows, every engine of the
// problem, the files beside check.md, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "env/env_config.h"
#include "env/terrain_course.h"
#include "study/walking/check_report.h"
#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

const char kLibrary[] = "configs/gaits/cmaes_library_hill_noise.yaml";
// 2 s a run: every run ends on the flat start, so the check is quick and its targets missed.
const char kShort[] = " --courses named --runs 2 --seed 9 --set episode.time_limit=2";

std::string CheckLibrary(const std::string& flags) {
  return "check " + Quote(SourcePath(kLibrary)) + " " + flags;
}

nlohmann::json Rows(const nlohmann::json& j, const std::string& quantity) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& row : j["rows"]) {
    if (row["quantity"] == quantity) out.push_back(row);
  }
  return out;
}

// Whether MuJoCo takes a course with the library's env settings (the env's own rule).
bool MujocoWalksCourses() {
  EnvConfig env;
  env.engine = "mujoco";
  env.terrain = CourseSet("named").front();
  return !CheckEnvCombination(env).failed();
}

TEST(CourseSetCheckCliTest, EveryEngineOfTheProblemIsJudgedAndThreadsDoNotChangeIt) {
  const std::string flags = std::string(kShort) + " --set 'engines=[simbody, bullet]' --json";
  const CliResult one = RunStudyCli(CheckLibrary(flags + " --threads 1"));
  ASSERT_EQ(one.code, 0) << one.err;
  const nlohmann::json j = nlohmann::json::parse(one.out);
  EXPECT_EQ(j["set"], "named");
  EXPECT_EQ(j["seed"], 9);
  EXPECT_EQ(j["runs_per_course"], 2);
  ASSERT_EQ(j["engines"].size(), 2u);
  EXPECT_EQ(j["engines"][0]["engine"], "simbody");
  EXPECT_EQ(j["engines"][1]["engine"], "bullet");
  // Per engine: the set's target and each course's (4 named courses, 2 runs each).
  EXPECT_EQ(j["targets_total"], 2 * 5);
  EXPECT_EQ(j["passed"], false);
  for (const auto& row : j["rows"]) {
    EXPECT_TRUE(row["engine"] == "simbody" || row["engine"] == "bullet") << row;
    EXPECT_FALSE(row["robot"].get<std::string>().empty()) << row;
  }
  const nlohmann::json fast = Rows(j, "completed_fast");
  ASSERT_EQ(fast.size(), 2u);
  for (const auto& row : fast) {
    EXPECT_EQ(row["measured_text"], "0/8");
    EXPECT_EQ(row["target"], ">= 8/8");
    EXPECT_EQ(row["verdict"], "fail");
  }
  for (const auto& row : Rows(j, "ends_by_face")) EXPECT_EQ(row["measured_text"], "8 flat start");
  EXPECT_EQ(Rows(j, "course").size(), 8u);
  const CliResult two = RunStudyCli(CheckLibrary(flags + " --threads 2"));
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
}

TEST(CourseSetCheckCliTest, TargetsAreDeclaredAndCanBeOverridden) {
  const CliResult r = RunStudyCli(CheckLibrary(std::string(kShort) + " --min-completed 0"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("**Verdict: pass** (5 of 5 targets met)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Targets: runs completed at >= 0.50 m/s along the course >= 0 of the runs"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| simbody | datasheet | course rolling: runs completed | 0/2 (0 at >= "
                       "0.50 m/s) | >= 0/2 | **pass** |"),
            std::string::npos)
      << r.out;
  // The replay's own summary of the set follows the verdict.
  EXPECT_NE(r.out.find("course set named: 4 courses, 2 run(s) each"), std::string::npos);
}

TEST(CourseSetCheckCliTest, RowsAgreeWithTheSetsSummaryOnFullRuns) {
  // The study's time limit (40 s): runs finish or fall on their own.
  const CliResult r = RunStudyCli(CheckLibrary(
      "--courses named --runs 2 --seed 9 --min-completed 0.7 --min-speed 0.3 --threads 2 --json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["engines"].size(), 1u);
  const nlohmann::json& summary = j["engines"][0];
  const int runs = summary["runs"], completed = summary["completed"];
  EXPECT_EQ(Rows(j, "completed")[0]["measured_text"],
            std::to_string(completed) + "/" + std::to_string(runs));
  int unfinished = 0;
  for (const auto& [face, n] : summary["ends_by_face"].items()) unfinished += n.get<int>();
  EXPECT_EQ(unfinished, runs - completed);
  EXPECT_DOUBLE_EQ(Rows(j, "ends_by_face")[0]["measured"].get<double>(), runs - completed);
  int met = 0, fast = 0;
  const nlohmann::json courses = Rows(j, "course");
  ASSERT_EQ(courses.size(), summary["courses"].size());
  for (size_t i = 0; i < courses.size(); ++i) {
    const nlohmann::json& c = summary["courses"][i];
    EXPECT_EQ(courses[i]["course"], c["name"]);
    int done = 0;
    for (const auto& run : c["runs"]) {
      if (!run["completed"].get<bool>()) continue;
      ++done;
      fast += run["along"].get<double>() / run["duration_s"].get<double>() >= 0.3 ? 1 : 0;
    }
    EXPECT_EQ(courses[i]["measured_text"].get<std::string>().substr(0, 4),
              std::to_string(done) + "/2 ");
    const std::string verdict = done >= 2 ? "pass" : "fail";  // ceil(0.7 * 2)
    EXPECT_EQ(courses[i]["verdict"], verdict) << courses[i];
    EXPECT_EQ(courses[i]["target"], ">= 2/2");
    met += done >= 2 ? 1 : 0;
  }
  const nlohmann::json set = Rows(j, "completed_fast")[0];
  EXPECT_EQ(set["measured_text"], std::to_string(fast) + "/" + std::to_string(runs));
  EXPECT_EQ(set["label"], "runs completed at >= 0.30 m/s along the course");
  const int needed = static_cast<int>(std::ceil(0.7 * runs - 1e-9));
  EXPECT_EQ(set["target"], ">= " + std::to_string(needed) + "/" + std::to_string(runs));
  EXPECT_EQ(set["verdict"], fast >= needed ? "pass" : "fail");
  met += fast >= needed ? 1 : 0;
  EXPECT_EQ(j["targets_met"], met);
  // The robot walked into the courses: some run got past the flat start.
  EXPECT_GT(completed + static_cast<int>(summary["ends_by_metre"].size()), 0);
}

TEST(CourseSetCheckCliTest, AResultsFolderGetsItsFilesBesideCheckMd) {
  const TempDir dir;
  WriteFile(dir / "best.yaml", ReadFile(SourcePath(kLibrary)));
  WriteFile(dir / "summary.json", R"({"best": {"seed": 5}})");
  const CliResult r = RunStudyCli("check " + Quote(dir.path().string()) +
                                  " --courses named --runs 1 --set episode.time_limit=2 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // Fresh seeds: derived from the study's, never its own.
  EXPECT_EQ(j["seed"].get<uint64_t>(), FreshSeed(5));
  EXPECT_EQ(ReadFile(dir / "courses_named.json"), r.out);
  EXPECT_NE(ReadFile(dir / "courses_named.md").find("# Course set check:"), std::string::npos);
  // One run a course: no per-course targets, the set's only.
  EXPECT_EQ(j["targets_total"], 1);
  EXPECT_FALSE(fs::exists(dir / "check.md"));
}

TEST(CourseSetCheckCliTest, BadFlagsAreOneLineExit2AndWriteNothing) {
  const TempDir dir;
  WriteFile(dir / "best.yaml", ReadFile(SourcePath(kLibrary)));
  const std::string folder = Quote(dir.path().string());
  for (const auto& [flags, message] : std::vector<std::pair<std::string, std::string>>{
           {"--courses random10", "--courses: unknown course set 'random10'; sets: random100"},
           {"--courses named --min-completed 1.5", "--min-completed: must be a fraction in [0, 1]"},
           {"--courses named --min-speed -1", "--min-speed: must be >= 0 m/s"},
           {"--courses named --min-speed fast", "--min-speed"},
           {"--courses named --runs 0", "--runs: must be >= 1"},
           {"--min-speed 0.4", "--min-speed: needs --courses"},
           {"--seed 3", "--seed: needs --courses"},
           {"--courses named --long-runs 2", "--long-runs: not with --courses"},
           {"--courses named --no-view",
            "--no-view: not with --courses (a course set check writes no view page)"},
           {"--courses named --rescored", "--rescored: no best_rescored.yaml"},
           {"--courses named --set episode.time_limt=2", "episode.time_limt"}}) {
    const CliResult r = RunStudyCli("check " + folder + " " + flags);
    EXPECT_EQ(r.code, 2) << flags << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(NewlineCount(r.err), 1) << r.err;
  }
  // Nothing written beside best.yaml.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
  const CliResult file = RunStudyCli(CheckLibrary("--courses named --rescored"));
  EXPECT_EQ(file.code, 2);
  EXPECT_NE(file.err.find("--rescored needs a results folder"), std::string::npos) << file.err;
}

TEST(CourseSetCheckCliTest, AnEngineWithoutCoursesIsRefusedAloneAndNamedAmongOthers) {
  const std::string flat = Quote(SourcePath("configs/gaits/cmaes_flat_coupled_many.yaml"));
  const std::string base = "check " + flat + " --courses named --runs 1 --set episode.time_limit=1";
  const CliResult alone = RunStudyCli(base + " --set env.engine=mujoco --json");
  const CliResult among = RunStudyCli(base + " --set 'engines=[simbody, mujoco]' --json");
  ASSERT_EQ(among.code, 0) << among.err;
  const nlohmann::json j = nlohmann::json::parse(among.out);
  if (!MujocoWalksCourses()) {
    EXPECT_EQ(alone.code, 2);
    EXPECT_NE(alone.err.find("--courses: engine mujoco: terrain.type: a course needs engine"),
              std::string::npos)
        << alone.err;
    EXPECT_EQ(NewlineCount(alone.err), 1);
    ASSERT_EQ(j["engines"].size(), 1u);
    const nlohmann::json not_run = Rows(j, "not_run");
    ASSERT_EQ(not_run.size(), 1u);
    EXPECT_EQ(not_run[0]["engine"], "mujoco");
    EXPECT_EQ(not_run[0]["verdict"], "not run");
  } else {
    EXPECT_EQ(alone.code, 0) << alone.err;
    ASSERT_EQ(j["engines"].size(), 2u);
    EXPECT_EQ(j["engines"][1]["engine"], "mujoco");
  }
  EXPECT_EQ(j["engines"][0]["engine"], "simbody");
}

}  // namespace
}  // namespace walkopt::study_test
