#include "env/terrain_course.h"

#include <algorithm>
#include <cmath>

namespace walkopt {
namespace {

// splitmix64: a fixed, portable sequence from the seed.
class CourseRng {
 public:
  explicit CourseRng(uint64_t seed) : state_(seed) {}
  uint64_t Next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double Uniform(double lo, double hi) {  // [lo, hi)
    return lo + (hi - lo) * static_cast<double>(Next() >> 11) * 0x1.0p-53;
  }

 private:
  uint64_t state_;
};

double Round(double v, double step) { return std::round(v / step) * step; }

enum Kind { kFlat = 0, kUp = 1, kDown = 2 };

constexpr int kRandom100Courses = 100;

}  // namespace

std::vector<TerrainSegment> RandomCourse(const RandomCourseSpec& spec) {
  CourseRng rng(spec.seed);
  std::vector<TerrainSegment> segments = {{kRandomCourseStart, 0.0}};
  double total = kRandomCourseStart;
  int kind = kFlat;
  while (spec.length - total > 1e-9) {
    const double remaining = spec.length - total;
    double length = Round(rng.Uniform(spec.segment_min, spec.segment_max), 0.01);
    // What would be left after this one is too short for a segment: this one takes it.
    if (remaining - length < spec.segment_min - 1e-9) length = remaining;
    kind = (kind + 1 + static_cast<int>(rng.Next() >> 63)) % 3;  // any kind but the last
    const double angle =
        kind == kFlat ? 0.0 : Round(rng.Uniform(spec.max_slope_deg / 4, spec.max_slope_deg), 0.1);
    segments.push_back({length, kind == kDown ? -angle : angle});
    total += length;
  }
  return segments;
}

std::string RandomCourseName(const RandomCourseSpec& spec) {
  if (spec.per_episode) {
    return "random seeds " + std::to_string(spec.seed) + "-" + std::to_string(spec.seed_last) +
           (spec.per_run ? " by run" : "");
  }
  return "random seed " + std::to_string(spec.seed);
}

namespace {

// `seeds: [first, last]`: integers above random100's seeds (1-100), so no training course is
// one of the benchmark's.
void ParseSeedRange(const ConfigReader& k, RandomCourseSpec& s) {
  if (k.Has("seed")) k.Fail("seeds", "give `seed` (one course) or `seeds` (a range), not both");
  const std::vector<double> seeds = k.GetDoubleList("seeds", {});
  constexpr double kMaxSeed = 9007199254740992.0;  // 2^53: every integer up to it is exact
  const bool integers =
      seeds.size() == 2 && seeds[0] == std::floor(seeds[0]) && seeds[1] == std::floor(seeds[1]);
  if (!integers || !(seeds[0] > 100) || !(seeds[1] >= seeds[0]) || !(seeds[1] <= kMaxSeed)) {
    k.Fail("seeds",
           "expected [first, last], integers with 100 < first <= last (seeds 1-100 are the "
           "random100 set), like [101, 1100]");
  }
  s.per_episode = true;
  s.seed = static_cast<uint64_t>(seeds[0]);
  s.seed_last = static_cast<uint64_t>(seeds[1]);
  s.per_run = k.GetBool("per_run", false);
}

}  // namespace

RandomCourseSpec ParseRandomCourse(const ConfigReader& k) {
  RandomCourseSpec s;
  if (k.Has("seeds")) {
    ParseSeedRange(k, s);
  } else {
    if (k.Has("per_run")) {
      k.Fail("per_run", "needs `seeds: [first, last]`, the range whose courses the runs walk");
    }
    if (!k.Has("seed")) {
      k.Fail("seed",
             "required: the course's seed, an integer >= 0 (or `seeds: [first, last]`, a course "
             "per episode)");
    }
    const int64_t seed = k.GetInt("seed", 0);
    if (seed < 0) k.Fail("seed", "must be an integer >= 0");
    s.seed = static_cast<uint64_t>(seed);
  }
  s.max_slope_deg = k.GetDouble("max_slope_deg", s.max_slope_deg);
  if (!(s.max_slope_deg > 0 && s.max_slope_deg <= 30)) {
    k.Fail("max_slope_deg", "must be in (0, 30]");
  }
  const std::vector<double> segment = k.GetDoubleList("segment", {s.segment_min, s.segment_max});
  if (segment.size() != 2 || !(segment[0] >= 0.5) || !(segment[1] >= segment[0]) ||
      !(segment[1] <= 1000)) {
    k.Fail("segment", "expected [min, max] m with 0.5 <= min <= max <= 1000, like [0.5, 4]");
  }
  s.segment_min = segment[0];
  s.segment_max = segment[1];
  s.length = k.GetDouble("length", s.length);
  if (!(s.length >= kRandomCourseStart + s.segment_min && s.length <= 10000)) {
    k.Fail("length", "must be in [2 m start + segment min, 10000] m");
  }
  k.CheckNoUnknownKeys();
  return s;
}

TerrainSettings EpisodeTerrain(const TerrainSettings& t, uint64_t episode_seed, int run) {
  if (!t.random.per_episode) return t;
  RandomCourseSpec spec = t.random;
  const uint64_t count = spec.seed_last - spec.seed + 1;
  if (spec.per_run) {
    spec.seed += static_cast<uint64_t>(std::max(run, 0)) % count;
  } else {
    // Mixed once more so the course is not tied to the first draw of the episode's noise.
    spec.seed += CourseRng(episode_seed ^ 0xC0FFEE5EEDULL).Next() % count;
  }
  spec.per_episode = false;
  spec.per_run = false;
  TerrainSettings course = t;
  course.random = spec;
  course.course = RandomCourseName(spec);
  course.segments = RandomCourse(spec);
  return course;
}

std::vector<TerrainSettings> CourseSet(const std::string& name) {
  std::vector<TerrainSettings> set;
  auto add = [&](const std::string& course, const std::vector<TerrainSegment>& segments) {
    TerrainSettings t;
    t.type = "course";
    t.course = course;
    t.segments = segments;
    set.push_back(t);
  };
  if (name == "random100") {
    for (int i = 1; i <= kRandom100Courses; ++i) {
      RandomCourseSpec spec;
      spec.seed = static_cast<uint64_t>(i);
      add(RandomCourseName(spec), RandomCourse(spec));
    }
  } else if (name == "named") {
    for (const std::string& course : CourseNames()) add(course, *NamedCourse(course));
  }
  return set;
}

std::vector<std::string> CourseSetNames() { return {"random100", "named"}; }

}  // namespace walkopt
