#ifndef WALKOPT_ENV_TERRAIN_COURSE_H_
#define WALKOPT_ENV_TERRAIN_COURSE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "base/config_reader.h"
#include "env/env_config.h"

namespace walkopt {

// RandomCourseSpec (env/env_config.h) says what a random course is.
constexpr double kRandomCourseStart = 2.0;  // m of flat ground before the first drawn segment

std::vector<TerrainSegment> RandomCourse(const RandomCourseSpec& spec);
// "random seed 3", or for a course per episode "random seeds 101-1100" (by the run index:
// "random seeds 101-1100 by run").
std::string RandomCourseName(const RandomCourseSpec& spec);
// Reads the `random` mapping (its reader); a bad key is a ConfigError naming its path.
RandomCourseSpec ParseRandomCourse(const ConfigReader& k);
// The course run `run` of an evaluation, of seed `episode_seed`, walks: `t` itself unless its
// random courses are drawn per episode (t.random.per_episode), then the random course of a
// seed in [random.seed, random.seed_last], a fixed course named by it: the seed drawn from the
// episode's seed, or with random.per_run seed + run (wrapping inside the range).
TerrainSettings EpisodeTerrain(const TerrainSettings& t, uint64_t episode_seed, int run = 0);

// Named benchmark sets of courses, each a complete course terrain (type, name, segments):
//   random100: the random courses of seeds 1 to 100 with the default limits (12 m, 8 deg,
//     segments 0.5 to 4 m);
//   named: the built-in courses (hill, valley, long_hill, rolling).
// Empty for an unknown name.
std::vector<TerrainSettings> CourseSet(const std::string& name);
std::vector<std::string> CourseSetNames();

}  // namespace walkopt

#endif  // WALKOPT_ENV_TERRAIN_COURSE_H_
