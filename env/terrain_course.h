#ifndef WALKOPT_ENV_TERRAIN_COURSE_H_
#define WALKOPT_ENV_TERRAIN_COURSE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "base/config_reader.h"
#include "env/env_config.h"

namespace walkopt {

// A course drawn from a seed (terrain `random: {seed: 3, length: 12, ...}`): a 2 m flat start
// (the gait's ramp-in), then segments of lengths uniform in `segment`, each of a kind other than
// the one before it (flat, up or down: so an up runs straight into a down at a crest half the
// time), a slope's angle uniform in [max_slope_deg / 4, max_slope_deg]; lengths to 0.01 m,
// angles to 0.1 deg. The last segment takes the rest, so the course is `length` m long (it may
// then be up to segment[0] longer than segment[1]). The same seed gives the same course on any
// machine (the generator is splitmix64 with its own uniform mapping, not <random>'s).
struct RandomCourseSpec {
  uint64_t seed = 0;
  double length = 12;        // m along the surface, the start included
  double max_slope_deg = 8;  // (0, 30]
  double segment_min = 0.5;  // m, >= 0.5 (the contact rule's minimum face)
  double segment_max = 4;    // m, >= segment_min
};

constexpr double kRandomCourseStart = 2.0;  // m of flat ground before the first drawn segment

std::vector<TerrainSegment> RandomCourse(const RandomCourseSpec& spec);
// "random seed 3"
std::string RandomCourseName(const RandomCourseSpec& spec);
// Reads the `random` mapping (its reader); a bad key is a ConfigError naming its path.
RandomCourseSpec ParseRandomCourse(const ConfigReader& k);

// Named benchmark sets of courses, each a complete course terrain (type, name, segments):
//   random100: the random courses of seeds 1 to 100 with the default limits (12 m, 8 deg,
//     segments 0.5 to 4 m);
//   named: the built-in courses (hill, valley, long_hill, rolling).
// Empty for an unknown name.
std::vector<TerrainSettings> CourseSet(const std::string& name);
std::vector<std::string> CourseSetNames();

}  // namespace walkopt

#endif  // WALKOPT_ENV_TERRAIN_COURSE_H_
