// Courses through the real binary: replay's course table and JSON, and its config errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

const char kFlat[] = "configs/gaits/cmaes_flat_coupled_many.yaml";

TEST(CourseCliTest, ReplayOnACourseSaysWhereEachRunEnded) {
  // 2 m of flat ground then 3 m of 5-degree downhill: the flat record reaches the slope and
  // falls on it (docs/results/courses.md).
  const std::string course =
      "terrain={type: course, segments: [{length: 2}, {length: 3, angle_deg: -5}]}";
  const CliResult table =
      RunStudyCli("replay " + Quote(SourcePath(kFlat)) + " --runs 1 --seed 7 --set " +
                  Quote(course) + " --set episode.time_limit=12");
  ASSERT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("course flat 2.0 m, down 5 deg 3.0 m (5.0 m)"), std::string::npos)
      << table.out;
  EXPECT_NE(table.out.find("segment 2 of 2 (down 5 deg)"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("completed 0/1"), std::string::npos) << table.out;
  const CliResult json =
      RunStudyCli("replay " + Quote(SourcePath(kFlat)) + " --runs 1 --seed 7 --json --set " +
                  Quote(course) + " --set episode.time_limit=12");
  ASSERT_EQ(json.code, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["terrain"], "course");
  const nlohmann::json& run = j["course"]["runs"][0];
  EXPECT_FALSE(run["completed"].get<bool>());
  EXPECT_GT(run["along"].get<double>(), 2.0);  // it got onto the slope
  EXPECT_LT(run["along"].get<double>(), 5.0);
}

TEST(CourseCliTest, AShortFlatCourseIsCompleted) {
  const CliResult r =
      RunStudyCli("replay " + Quote(SourcePath(kFlat)) + " --runs 1 --seed 7 --json --set " +
                  Quote("terrain={type: course, segments: [{length: 1.5}]}"));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& run = j["course"]["runs"][0];
  EXPECT_TRUE(run["completed"].get<bool>());
  EXPECT_EQ(run["end_reason"], "course_complete");
  EXPECT_EQ(run["where"], "finished");
  // 10 per metre along, + 2 per second left of the 15 s limit.
  const double t = run["duration_s"].get<double>(), along = run["along"].get<double>();
  EXPECT_NEAR(run["score"].get<double>(), 10 * along + 2 * (15 - t), 1e-9);
  EXPECT_GT(along, 1.3);
}

TEST(CourseCliTest, AShortCourseOnMujocoIsWalkedAlongItsSurface) {
  // The flat gait made for all three engines walks on MuJoCo (0.31 m/s on flat ground): 1 m of
  // flat ground, then 1 m up 3 degrees, within its 15 s.
  const CliResult r = RunStudyCli(
      "replay " +
      Quote(SourcePath("results/reference/engines/cmaes_flat_three_engines3/best_rescored.yaml")) +
      " --runs 1 --seed 7 --json --set env.engine=mujoco --set " +
      Quote("terrain={type: course, segments: [{length: 1}, {length: 1, angle_deg: 3}]}"));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["engine"], "mujoco");
  EXPECT_EQ(j["terrain"], "course");
  const nlohmann::json& run = j["course"]["runs"][0];
  EXPECT_TRUE(run["completed"].get<bool>()) << run;
  EXPECT_EQ(run["end_reason"], "course_complete");
  EXPECT_EQ(run["where"], "finished");
  // At the finish's x: about the 2 m course along its surface (from the torso's start).
  EXPECT_GT(run["along"].get<double>(), 1.9);
  EXPECT_LT(run["along"].get<double>(), 2.2);
  EXPECT_EQ(j["course"]["completed"], 1);
}

TEST(CourseCliTest, ABadCourseIsOneLineAndExit2) {
  const CliResult r = RunStudyCli("replay " + Quote(SourcePath(kFlat)) + " --set " +
                                  Quote("terrain={type: course, course: hil}"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("terrain.course: unknown course 'hil' (did you mean 'hill'?)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

}  // namespace
}  // namespace walkopt::study_test
