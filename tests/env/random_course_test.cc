// Courses drawn from a seed: what the generator promises (length, kinds, limits, crests),
// that a seed is one course, the config's errors, and the named sets.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "env/env_config.h"
#include "env/terrain.h"
#include "env/terrain_course.h"

namespace walkopt {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseEnvConfig(ConfigReader(YAML::Load(yaml), "e.yaml", "env"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

int Kind(const TerrainSegment& s) { return s.angle_deg > 0 ? 1 : (s.angle_deg < 0 ? 2 : 0); }

TEST(RandomCourseTest, EachCourseKeepsItsLimitsAndChangesKindAtEveryVertex) {
  RandomCourseSpec spec;
  spec.length = 30;
  spec.max_slope_deg = 6;
  spec.segment_min = 0.7;
  spec.segment_max = 3;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    spec.seed = seed;
    const std::vector<TerrainSegment> c = RandomCourse(spec);
    ASSERT_GE(c.size(), 2u);
    EXPECT_EQ(c[0].length, kRandomCourseStart);
    EXPECT_EQ(c[0].angle_deg, 0);
    double total = 0;
    for (size_t i = 0; i < c.size(); ++i) {
      total += c[i].length;
      EXPECT_GE(c[i].length, spec.segment_min - 1e-9) << seed;
      if (i > 0) {
        EXPECT_NE(Kind(c[i]), Kind(c[i - 1])) << seed << " segment " << i;
        // The last segment may take the rest, up to one minimum segment more.
        EXPECT_LE(c[i].length,
                  spec.segment_max + (i + 1 == c.size() ? spec.segment_min : 0) + 1e-9);
      }
      if (c[i].angle_deg != 0) {
        EXPECT_LE(std::abs(c[i].angle_deg), spec.max_slope_deg + 1e-9);
        EXPECT_GE(std::abs(c[i].angle_deg), spec.max_slope_deg / 4 - 0.05);
      }
    }
    EXPECT_NEAR(total, spec.length, 1e-9) << seed;
  }
}

TEST(RandomCourseTest, ASeedIsOneCourseAndSeedsDiffer) {
  RandomCourseSpec a;
  a.seed = 3;
  RandomCourseSpec b = a;
  b.seed = 4;
  const auto ca = RandomCourse(a), cb = RandomCourse(b);
  const auto again = RandomCourse(a);
  ASSERT_EQ(ca.size(), again.size());
  for (size_t i = 0; i < ca.size(); ++i) {
    EXPECT_EQ(ca[i].length, again[i].length);
    EXPECT_EQ(ca[i].angle_deg, again[i].angle_deg);
  }
  bool differ = ca.size() != cb.size();
  for (size_t i = 0; !differ && i < ca.size(); ++i) differ = ca[i].length != cb[i].length;
  EXPECT_TRUE(differ);
  // Pinned: the generator's sequence is its own (splitmix64), the same on every machine; a
  // change to it changes every random course and the set's results.
  EXPECT_EQ(ca.size(), 6u);
  EXPECT_DOUBLE_EQ(ca[1].length, 0.90);
  EXPECT_DOUBLE_EQ(ca[1].angle_deg, -5.7);
}

TEST(RandomCourseTest, TheSetOf100HasCrestsStraightIntoDescents) {
  const std::vector<TerrainSettings> set = CourseSet("random100");
  ASSERT_EQ(set.size(), 100u);
  int crests = 0, dips = 0;
  std::set<std::string> names;
  for (const TerrainSettings& t : set) {
    names.insert(t.course);
    for (size_t i = 1; i < t.segments.size(); ++i) {
      crests += Kind(t.segments[i - 1]) == 1 && Kind(t.segments[i]) == 2;
      dips += Kind(t.segments[i - 1]) == 2 && Kind(t.segments[i]) == 1;
    }
    const Terrain terrain(t);
    EXPECT_NEAR(terrain.SurfaceDistance(0, terrain.finish_x()), 12.0, 1e-9) << t.course;
  }
  EXPECT_EQ(names.size(), 100u);
  EXPECT_EQ(*names.begin(), "random seed 1");
  EXPECT_GT(crests, 50);
  EXPECT_GT(dips, 50);
  EXPECT_EQ(CourseSet("named").size(), CourseNames().size());
  EXPECT_TRUE(CourseSet("random10").empty());
}

TEST(RandomCourseTest, ConfigDrawsTheCourseOfItsSeed) {
  const EnvConfig c = ParseEnvConfig(ConfigReader(
      YAML::Load("{terrain: {type: course, random: {seed: 3, length: 12, max_slope_deg: 8, "
                 "segment: [0.5, 4]}}}"),
      "e"));
  RandomCourseSpec spec;
  spec.seed = 3;
  const std::vector<TerrainSegment> expected = RandomCourse(spec);
  ASSERT_EQ(c.terrain.segments.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(c.terrain.segments[i].length, expected[i].length);
    EXPECT_EQ(c.terrain.segments[i].angle_deg, expected[i].angle_deg);
  }
  EXPECT_EQ(c.terrain.course, "random seed 3");
  // A course on Bullet is accepted (its terrain is one slab per face).
  EXPECT_EQ(ErrorOf("{engine: bullet, terrain: {type: course, random: {seed: 1}}}"), "");
}

TEST(RandomCourseTest, ACoursePerEpisodeIsDrawnFromTheEpisodesSeedWithinTheRange) {
  const EnvConfig c = ParseEnvConfig(ConfigReader(
      YAML::Load("{terrain: {type: course, random: {seeds: [101, 140], max_slope_deg: 6}}}"), "e"));
  ASSERT_TRUE(c.terrain.random.per_episode);
  EXPECT_EQ(c.terrain.course, "random seeds 101-140");
  RandomCourseSpec first;
  first.seed = 101;
  first.max_slope_deg = 6;
  EXPECT_EQ(c.terrain.segments.size(), RandomCourse(first).size());
  std::set<std::string> drawn;
  for (uint64_t episode = 0; episode < 200; ++episode) {
    const TerrainSettings t = EpisodeTerrain(c.terrain, episode);
    EXPECT_FALSE(t.random.per_episode);
    const uint64_t seed = t.random.seed;
    ASSERT_GE(seed, 101u);
    ASSERT_LE(seed, 140u);
    EXPECT_EQ(t.course, "random seed " + std::to_string(seed));
    // The episode's course is exactly the random course of its seed, with the range's limits.
    RandomCourseSpec spec = first;
    spec.seed = seed;
    const std::vector<TerrainSegment> expected = RandomCourse(spec);
    ASSERT_EQ(t.segments.size(), expected.size());
    for (size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(t.segments[i].length, expected[i].length);
      EXPECT_EQ(t.segments[i].angle_deg, expected[i].angle_deg);
    }
    EXPECT_EQ(EpisodeTerrain(c.terrain, episode).course, t.course);  // a seed is one course
    drawn.insert(t.course);
  }
  EXPECT_GT(drawn.size(), 30u);  // 200 draws of 40 courses reach most of them
  // A fixed course is every episode's.
  const EnvConfig hill =
      ParseEnvConfig(ConfigReader(YAML::Load("{terrain: {type: course, random: {seed: 3}}}"), "e"));
  EXPECT_EQ(EpisodeTerrain(hill.terrain, 12345).course, "random seed 3");
}

TEST(RandomCourseTest, ACoursePerRunIsTheRangesSeedOfTheRunIndexForEverySeed) {
  const EnvConfig c = ParseEnvConfig(
      ConfigReader(YAML::Load("{terrain: {type: course, random: {seeds: [101, 103], per_run: true, "
                              "max_slope_deg: 6}}}"),
                   "e"));
  ASSERT_TRUE(c.terrain.random.per_episode);
  ASSERT_TRUE(c.terrain.random.per_run);
  EXPECT_EQ(c.terrain.course, "random seeds 101-103 by run");
  for (int run = 0; run < 7; ++run) {
    const uint64_t seed = 101 + static_cast<uint64_t>(run % 3);  // wraps inside the range
    RandomCourseSpec spec;
    spec.seed = seed;
    spec.max_slope_deg = 6;
    const std::vector<TerrainSegment> expected = RandomCourse(spec);
    // Whatever the episode's seed: every candidate's run `run` walks this course.
    for (uint64_t episode : {0ull, 7ull, 123456789ull}) {
      const TerrainSettings t = EpisodeTerrain(c.terrain, episode, run);
      EXPECT_FALSE(t.random.per_episode);
      EXPECT_FALSE(t.random.per_run);
      EXPECT_EQ(t.course, "random seed " + std::to_string(seed));
      ASSERT_EQ(t.segments.size(), expected.size());
      for (size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(t.segments[i].length, expected[i].length);
        EXPECT_EQ(t.segments[i].angle_deg, expected[i].angle_deg);
      }
    }
  }
  // Without per_run the run index changes nothing: the episode's seed draws the course.
  const EnvConfig drawn = ParseEnvConfig(
      ConfigReader(YAML::Load("{terrain: {type: course, random: {seeds: [101, 1100]}}}"), "e"));
  for (uint64_t episode = 0; episode < 20; ++episode) {
    EXPECT_EQ(EpisodeTerrain(drawn.terrain, episode, 5).course,
              EpisodeTerrain(drawn.terrain, episode, 0).course);
  }
}

TEST(RandomCourseTest, BadRandomKeysGetOneLineErrorsNamingTheKey) {
  const std::string kSeedsError =
      "e.yaml: env.terrain.random.seeds: expected [first, last], integers with 100 < first <= "
      "last (seeds 1-100 are the random100 set), like [101, 1100]";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{terrain: {type: course, random: {length: 12}}}",
       "e.yaml: env.terrain.random.seed: required: the course's seed, an integer >= 0 (or "
       "`seeds: [first, last]`, a course per episode)"},
      {"{terrain: {type: course, random: {seed: 1, seeds: [101, 200]}}}",
       "e.yaml: env.terrain.random.seeds: give `seed` (one course) or `seeds` (a range), not "
       "both"},
      {"{terrain: {type: course, random: {seeds: [50, 200]}}}", kSeedsError},
      {"{terrain: {type: course, random: {seeds: [200, 101]}}}", kSeedsError},
      {"{terrain: {type: course, random: {seeds: [101.5, 200]}}}", kSeedsError},
      {"{terrain: {type: course, random: {seeds: [101]}}}", kSeedsError},
      {"{terrain: {type: course, random: {seed: -1}}}",
       "e.yaml: env.terrain.random.seed: must be an integer >= 0"},
      {"{terrain: {type: course, random: {seed: 1.5}}}",
       "e.yaml: env.terrain.random.seed: expected an integer, got '1.5'"},
      {"{terrain: {type: course, random: {seed: 1, max_slope_deg: 40}}}",
       "e.yaml: env.terrain.random.max_slope_deg: must be in (0, 30]"},
      {"{terrain: {type: course, random: {seed: 1, segment: [0.2, 4]}}}",
       "e.yaml: env.terrain.random.segment: expected [min, max] m with 0.5 <= min <= max <= "
       "1000, like [0.5, 4]"},
      {"{terrain: {type: course, random: {seed: 1, segment: [3, 2]}}}",
       "e.yaml: env.terrain.random.segment: expected [min, max] m with 0.5 <= min <= max <= "
       "1000, like [0.5, 4]"},
      {"{terrain: {type: course, random: {seed: 1, length: 2.2}}}",
       "e.yaml: env.terrain.random.length: must be in [2 m start + segment min, 10000] m"},
      {"{terrain: {type: course, random: {seed: 1, lenght: 12}}}",
       "e.yaml: env.terrain.random.lenght: unknown key (did you mean 'length'?)"},
      {"{terrain: {type: course, random: 3}}",
       "e.yaml: env.terrain.random: expected a mapping, got '3'"},
      {"{terrain: {type: course, course: hill, random: {seed: 1}}}",
       "e.yaml: env.terrain.random: a course takes exactly one of `course` (a name), `segments` "
       "(a list) or `random` (a seed)"},
      {"{terrain: {type: flat, random: {seed: 1}}}",
       "e.yaml: env.terrain.random: applies to type course only"},
      {"{terrain: {type: course, random: {seed: 1, per_run: true}}}",
       "e.yaml: env.terrain.random.per_run: needs `seeds: [first, last]`, the range whose "
       "courses the runs walk"},
      {"{terrain: {type: course, random: {seeds: [101, 200], per_run: 3}}}",
       "e.yaml: env.terrain.random.per_run: expected true or false, got '3'"},
  };
  for (const auto& [yaml, message] : cases) {
    const std::string error = ErrorOf(yaml);
    EXPECT_EQ(error, message) << yaml;
    EXPECT_EQ(error.find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace walkopt
