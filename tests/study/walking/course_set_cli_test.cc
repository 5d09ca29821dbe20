// Course sets through the real binary (replay --courses) and a random course in study view.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "env/terrain.h"
#include "env/terrain_course.h"
#include "study/viewer/view.h"
#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

const char kLibrary[] = "configs/gaits/cmaes_library_hill_noise.yaml";

TEST(CourseSetCliTest, ViewDrawsARandomCourseFromItsSeed) {
  ViewOptions options;
  options.runs = 1;
  options.seed = 7;
  options.settings = {"terrain={type: course, random: {seed: 3}}", "episode.time_limit=1"};
  const std::vector<ViewEpisode> episodes =
      RecordEpisodes(ViewJobs(SourcePath(kLibrary), options), options);
  ASSERT_EQ(episodes.size(), 1u);
  RandomCourseSpec spec;
  spec.seed = 3;
  TerrainSettings settings;
  settings.type = "course";
  settings.segments = RandomCourse(spec);
  const Terrain terrain(settings);
  const ViewTerrain& t = episodes[0].terrain;
  EXPECT_EQ(t.type, "course");
  ASSERT_EQ(t.profile.size(), settings.segments.size() + 1);
  for (size_t i = 0; i < t.profile.size(); ++i) {
    EXPECT_DOUBLE_EQ(t.profile[i][0], terrain.vertices()[i][0]);
    EXPECT_DOUBLE_EQ(t.profile[i][1], terrain.vertices()[i][1]);
  }
}

TEST(CourseSetCliTest, ReplayOverASetSummarisesEveryCourseAndWhereRunsEnded) {
  // 2 s per run: every run ends on the flat start by the time limit, so the ends table is full.
  const std::string base = "replay " + Quote(SourcePath(kLibrary)) +
                           " --courses named --runs 2 --seed 9 --set episode.time_limit=2";
  const CliResult one = RunStudyCli(base + " --json");
  ASSERT_EQ(one.code, 0) << one.err;
  const nlohmann::json j = nlohmann::json::parse(one.out);
  EXPECT_EQ(j["set"], "named");
  EXPECT_EQ(j["runs"], 8);
  EXPECT_EQ(j["completed"], 0);
  ASSERT_EQ(j["courses"].size(), 4u);
  EXPECT_EQ(j["courses"][3]["name"], "rolling");
  int ends = 0;
  for (const auto& [metre, n] : j["ends_by_metre"].items()) ends += n.get<int>();
  EXPECT_EQ(ends, 8);
  EXPECT_EQ(j["ends_by_face"]["flat start"], 8);
  // The robot walked: each run got somewhere along its course.
  for (const auto& c : j["courses"]) {
    for (const auto& run : c["runs"]) EXPECT_GT(run["along"].get<double>(), 0.1);
  }
  // Runs in parallel give the same numbers.
  const CliResult two = RunStudyCli(base + " --json --threads 2");
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  const CliResult table = RunStudyCli(base);
  ASSERT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("course set named: 4 courses, 2 run(s) each"), std::string::npos)
      << table.out;
  EXPECT_NE(table.out.find("completed 0/8 runs"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("| flat start | 8 |"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("| 2 time on flat start at "), std::string::npos) << table.out;
}

TEST(CourseSetCliTest, ARunWalksTheRandomCourseOfItsSeedOnAnyThreadCount) {
  // 8 s per run: past the 2 m flat start, so the runs' courses differ under their feet.
  const std::string base =
      "replay " + Quote(SourcePath(kLibrary)) + " --seed 9 --set episode.time_limit=8 --json";
  const CliResult one = RunStudyCli(base + " --runs 3 --threads 1 --set " +
                                    Quote("terrain={type: course, random: {seeds: [101, 1100]}}"));
  ASSERT_EQ(one.code, 0) << one.err;
  const CliResult two = RunStudyCli(base + " --runs 3 --threads 2 --set " +
                                    Quote("terrain={type: course, random: {seeds: [101, 1100]}}"));
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  const nlohmann::json runs = nlohmann::json::parse(one.out)["course"]["runs"];
  ASSERT_EQ(runs.size(), 3u);
  // Run 0 walks as a replay of its own course does (run 0 has the same seed in both).
  TerrainSettings range;
  range.type = "course";
  range.random.per_episode = true;
  range.random.seed = 101;
  range.random.seed_last = 1100;
  const TerrainSettings course =
      EpisodeTerrain(range, std::stoull(runs[0]["seed"].get<std::string>()));
  const CliResult alone = RunStudyCli(
      base + " --runs 1 --set " +
      Quote("terrain={type: course, random: {seed: " + std::to_string(course.random.seed) + "}}"));
  ASSERT_EQ(alone.code, 0) << alone.err;
  const nlohmann::json run = nlohmann::json::parse(alone.out)["course"]["runs"][0];
  EXPECT_EQ(run["along"], runs[0]["along"]);
  EXPECT_EQ(run["score"], runs[0]["score"]);
  std::set<uint64_t> seeds;
  for (const auto& r : runs) {
    const TerrainSettings t = EpisodeTerrain(range, std::stoull(r["seed"].get<std::string>()));
    seeds.insert(t.random.seed);
    // Each run's end names its own course.
    EXPECT_EQ(r["where"].get<std::string>().rfind(t.course + ": ", 0), 0u) << r["where"];
  }
  EXPECT_EQ(seeds.size(), 3u);
}

TEST(CourseSetCliTest, RunRWalksTheRangesCourseOfRPerRunOnAnyThreadCountAndSeed) {
  const std::string per_run =
      " --set " + Quote("terrain={type: course, random: {seeds: [101, 102], per_run: true}}");
  const std::string base = "replay " + Quote(SourcePath(kLibrary)) +
                           " --set episode.time_limit=8 --json --runs 3" + per_run;
  const CliResult one = RunStudyCli(base + " --seed 9 --threads 1");
  ASSERT_EQ(one.code, 0) << one.err;
  const CliResult two = RunStudyCli(base + " --seed 9 --threads 2");
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  const CliResult other = RunStudyCli(base + " --seed 10 --threads 2");
  ASSERT_EQ(other.code, 0) << other.err;
  const nlohmann::json runs = nlohmann::json::parse(one.out)["course"]["runs"];
  const nlohmann::json other_runs = nlohmann::json::parse(other.out)["course"]["runs"];
  ASSERT_EQ(runs.size(), 3u);
  ASSERT_EQ(other_runs.size(), 3u);
  for (size_t r = 0; r < runs.size(); ++r) {
    // Run r on seed 101 + r, wrapping inside the range; under another seed the same course.
    const std::string course = "random seed " + std::to_string(101 + r % 2) + ": ";
    EXPECT_EQ(runs[r]["where"].get<std::string>().rfind(course, 0), 0u) << runs[r]["where"];
    EXPECT_EQ(other_runs[r]["where"].get<std::string>().rfind(course, 0), 0u)
        << other_runs[r]["where"];
    EXPECT_NE(runs[r]["seed"], other_runs[r]["seed"]);  // the noise is still the episode's
  }
  // Run 1 walks as a replay of its course alone does under the same seed (RunSeed(9, 1)).
  const CliResult alone =
      RunStudyCli("replay " + Quote(SourcePath(kLibrary)) +
                  " --set episode.time_limit=8 --json --runs 2 --seed 9 --set " +
                  Quote("terrain={type: course, random: {seed: 102}}"));
  ASSERT_EQ(alone.code, 0) << alone.err;
  const nlohmann::json run = nlohmann::json::parse(alone.out)["course"]["runs"][1];
  EXPECT_EQ(run["seed"], runs[1]["seed"]);
  EXPECT_EQ(run["along"], runs[1]["along"]);
  EXPECT_EQ(run["score"], runs[1]["score"]);
}

TEST(CourseSetCliTest, BadSetsAreOneLineAndExit2) {
  for (const auto& [flags, message] : std::vector<std::pair<std::string, std::string>>{
           {"--courses random10",
            "--courses: unknown course set 'random10'; sets: random100, named"},
           {"--set " + Quote("terrain={type: course, random: {seed: 3, lenght: 4}}"),
            "terrain.random.lenght: unknown key (did you mean 'length'?)"},
           {"--set " + Quote("terrain={type: course, random: {seeds: [1, 100]}}"),
            "terrain.random.seeds: expected [first, last], integers with 100 < first <= last"},
           {"--set " + Quote("terrain={type: course, random: {seed: 3, per_run: true}}"),
            "terrain.random.per_run: needs `seeds: [first, last]`"}}) {
    const CliResult r = RunStudyCli("replay " + Quote(SourcePath(kLibrary)) + " " + flags);
    EXPECT_EQ(r.code, 2) << flags;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(CourseSetCliTest, ASetReplaysOnMujocoToo) {
  const CliResult r =
      RunStudyCli("replay " + Quote(SourcePath(kLibrary)) +
                  " --courses named --runs 1 --seed 9 --json --set env.engine=mujoco"
                  " --set episode.time_limit=2");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["engine"], "mujoco");
  EXPECT_EQ(j["runs"], 4);
  ASSERT_EQ(j["courses"].size(), 4u);
  for (const auto& c : j["courses"]) {
    ASSERT_EQ(c["runs"].size(), 1u);
    EXPECT_GT(c["runs"][0]["along"].get<double>(), 0.1) << c["name"];
  }
}

}  // namespace
}  // namespace walkopt::study_test
