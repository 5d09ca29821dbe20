// study view on a course: the episode carries the course's profile, through the JSON and back.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "study/viewer/view.h"
#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

TEST(ViewCourseTest, AnEpisodeOnACourseCarriesItsProfile) {
  ViewOptions options;
  options.runs = 1;
  options.seed = 7;
  options.settings = {"terrain={type: course, course: hill}", "episode.time_limit=1"};
  const std::vector<ViewEpisode> episodes = RecordEpisodes(
      ViewJobs(SourcePath("configs/gaits/cmaes_flat_coupled_many.yaml"), options), options);
  ASSERT_EQ(episodes.size(), 1u);
  const ViewTerrain& t = episodes[0].terrain;
  EXPECT_EQ(t.type, "course");
  ASSERT_EQ(t.profile.size(), 6u);  // 5 segments: their starts and the finish
  const double run = 3 * std::cos(5 * 3.14159265358979323846 / 180);
  EXPECT_NEAR(t.profile[2][0], 2 + run, 1e-12);
  EXPECT_NEAR(t.profile[2][1], 3 * std::sin(5 * 3.14159265358979323846 / 180), 1e-12);
  EXPECT_NEAR(t.profile[5][0], 6 + 2 * run, 1e-12);
  const nlohmann::json data = ViewJson(episodes);
  EXPECT_EQ(data["episodes"][0]["terrain"]["profile"].size(), 6u);
  const std::vector<ViewEpisode> back = ParseViewJson(nlohmann::json::parse(data.dump()), "mem");
  EXPECT_EQ(back[0].terrain.profile, t.profile);
  EXPECT_EQ(back[0].run.along, episodes[0].run.along);
  // A profile whose x goes back is refused, naming the entry.
  nlohmann::json bad = data;
  bad["episodes"][0]["terrain"]["profile"][3][0] = 0.5;
  try {
    ParseViewJson(bad, "mem");
    ADD_FAILURE() << "accepted a profile going back";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "mem: episodes[0].terrain.profile[3]: x must increase");
  }
}

}  // namespace
}  // namespace walkopt::study_test
