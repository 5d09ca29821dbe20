// Terrain courses: the polyline ground, its contact on every segment, its config errors, and
// the robot standing on a slope segment.
#include <gtest/gtest.h>

#include <cmath>

#include "env/env_config.h"
#include "env/terrain.h"
#include "env/walking_env.h"

namespace walkopt {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TerrainSettings Course(const std::string& name) {
  TerrainSettings t;
  t.type = "course";
  t.course = name;
  t.segments = *NamedCourse(name);
  return t;
}

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseEnvConfig(ConfigReader(YAML::Load(yaml), "e.yaml", "env"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CourseTerrainTest, HillRisesAndFallsAtItsSegmentsAngles) {
  const Terrain hill(Course("hill"));  // flat 2, up 5 deg 3, flat 2, down 5 deg 3, flat 2
  const double rise = 3 * std::sin(5 * kDeg), run = 3 * std::cos(5 * kDeg);
  EXPECT_EQ(hill.HeightAt(-1.0), 0.0);  // the first segment extends behind the start
  EXPECT_EQ(hill.HeightAt(1.0), 0.0);
  EXPECT_NEAR(hill.HeightAt(2 + run / 2), rise / 2, 1e-12);
  EXPECT_NEAR(hill.HeightAt(2 + run + 1), rise, 1e-12);
  EXPECT_NEAR(hill.HeightAt(4 + 2 * run + 1), 0.0, 1e-12);
  EXPECT_NEAR(hill.HeightAt(100), 0.0, 1e-12);  // the last one past the finish
  EXPECT_NEAR(hill.finish_x(), 6 + 2 * run, 1e-12);
  EXPECT_NEAR(hill.SlopeAt(2 + run / 2), 5 * kDeg, 1e-12);
  EXPECT_NEAR(hill.SlopeAt(4 + 1.5 * run), -5 * kDeg, 1e-12);
  // Distance along the surface: 12 m from start to finish, backwards negative.
  EXPECT_NEAR(hill.SurfaceDistance(0, hill.finish_x()), 12.0, 1e-12);
  EXPECT_NEAR(hill.SurfaceDistance(1, 0.5), -0.5, 1e-12);
  EXPECT_EQ(hill.vertices().size(), 6u);
}

TEST(CourseTerrainTest, ASphereRestsOnEverySegmentAlongItsNormal) {
  for (const std::string& name : CourseNames()) {
    const TerrainSettings settings = Course(name);
    const Terrain terrain(settings);
    double surface = 0;
    for (const TerrainSegment& s : settings.segments) {
      // The middle of the segment, found by its distance along the surface.
      double x = 0;
      while (terrain.SurfaceDistance(0, x) < surface + s.length / 2) x += 1e-3;
      surface += s.length;
      const double a = s.angle_deg * kDeg, r = 0.01;
      std::array<double, 3> n;
      const double z = terrain.HeightAt(x) + r / std::cos(a);
      EXPECT_NEAR(terrain.Penetration({x, 0.3, z}, r, n), 0.0, 1e-9) << name << " x " << x;
      EXPECT_NEAR(n[0], -std::sin(a), 1e-9) << name;
      EXPECT_NEAR(n[2], std::cos(a), 1e-9) << name;
      EXPECT_NEAR(terrain.Penetration({x, 0.3, z - 0.001 / std::cos(a)}, r, n), 0.001, 1e-9);
    }
  }
}

TEST(CourseTerrainTest, KinksAreContinuousInDepthAndTheCrestTurnsItsNormal) {
  const Terrain hill(Course("hill"));
  const double run = 3 * std::cos(5 * kDeg), s5 = std::sin(5 * kDeg);
  // A sphere 1 mm into the ground slid along x across the valley at the foot of the climb and
  // the crest at its top never jumps in depth.
  for (const double kink : {2.0, 2 + run}) {
    double last_pen = NAN, last_nx = -1;
    for (double x = kink - 0.05; x < kink + 0.05; x += 0.0005) {
      std::array<double, 3> n;
      const double pen = hill.Penetration({x, 0, hill.HeightAt(x) + 0.009}, 0.01, n);
      if (!std::isnan(last_pen)) {
        EXPECT_NEAR(pen, last_pen, 1e-4) << "x " << x;
      }
      last_pen = pen;
      if (kink == 2.0) {
        // The valley: the face the sphere is deeper into pushes, flat then the slope.
        EXPECT_TRUE(std::abs(n[0]) < 1e-9 || std::abs(n[0] + s5) < 1e-9) << "x " << x;
      } else {
        // The crest: the push turns from the slope's normal to the flat's, never back.
        EXPECT_GE(n[0], last_nx - 1e-12) << "x " << x;
        EXPECT_GE(n[0], -s5 - 1e-12);
        EXPECT_LE(n[0], 1e-12);
        last_nx = n[0];
      }
    }
  }
  // Right above the crest the push is along the line from the vertex: straight up.
  std::array<double, 3> n;
  const double top = hill.HeightAt(2 + run);
  EXPECT_NEAR(hill.Penetration({2 + run, 0, top + 0.009}, 0.01, n), 0.001, 1e-9);
  EXPECT_NEAR(n[0], 0.0, 1e-9);
}

TEST(CourseTerrainTest, ADownhillRampGoesDown) {
  TerrainSettings s;
  s.type = "ramp";
  s.ramp_angle_deg = -5;
  s.ramp_start_x = 1.0;
  const Terrain ramp(s);
  EXPECT_NEAR(ramp.HeightAt(3.0), -2.0 * std::tan(5 * kDeg), 1e-12);
  std::array<double, 3> n;
  EXPECT_LT(ramp.Penetration({3.0, 0, -0.05}, 0.01, n), 0);  // no floor left at z = 0
  EXPECT_NEAR(n[0], std::sin(5 * kDeg), 1e-9);
}

TEST(CourseTerrainTest, ConfigReadsNamedAndListedCourses) {
  const EnvConfig named =
      ParseEnvConfig(ConfigReader(YAML::Load("{terrain: {type: course, course: valley}}"), "e"));
  ASSERT_EQ(named.terrain.segments.size(), 5u);
  EXPECT_EQ(named.terrain.segments[1].angle_deg, -5);
  const EnvConfig listed = ParseEnvConfig(ConfigReader(
      YAML::Load("{terrain: {type: course, segments: [{length: 1}, {length: 3, angle_deg: 4}]}}"),
      "e"));
  ASSERT_EQ(listed.terrain.segments.size(), 2u);
  EXPECT_EQ(listed.terrain.segments[1].length, 3);
}

TEST(CourseTerrainTest, BadCoursesGetOneLineErrorsNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{terrain: {type: course, course: hil}}",
       "e.yaml: env.terrain.course: unknown course 'hil' (did you mean 'hill'?); courses: hill, "
       "valley, long_hill, rolling"},
      {"{terrain: {type: course}}",
       "e.yaml: env.terrain.course: a course takes exactly one of `course` (a name), `segments` "
       "(a list) or `random` (a seed)"},
      {"{terrain: {type: course, course: hill, segments: [{length: 1}]}}",
       "e.yaml: env.terrain.segments: a course takes exactly one of `course` (a name), "
       "`segments` (a list) or `random` (a seed)"},
      {"{terrain: {type: course, segments: []}}",
       "e.yaml: env.terrain.segments: expected a non-empty list like [{length: 2}, {length: 3, "
       "angle_deg: 5}]"},
      {"{terrain: {type: course, segments: [{length: 0.2}]}}",
       "e.yaml: env.terrain.segments[0].length: must be in [0.5, 1000] m (measured along the "
       "segment's surface)"},
      {"{terrain: {type: course, segments: [{length: 2}, {length: 3, angle_deg: 45}]}}",
       "e.yaml: env.terrain.segments[1].angle_deg: must be within [-30, 30]"},
      {"{terrain: {type: course, segments: [{length: 2, angel_deg: 3}]}}",
       "e.yaml: env.terrain.segments[0].angel_deg: unknown key (did you mean 'angle_deg'?)"},
      {"{terrain: {type: course, course: hill, ramp_angle_deg: 5}}",
       "e.yaml: env.terrain.ramp_angle_deg: applies to type ramp; a course takes `course`, "
       "`segments` or `random`"},
      {"{terrain: {type: ramp, course: hill}}",
       "e.yaml: env.terrain.course: applies to type course only"},
  };
  for (const auto& [yaml, message] : cases) {
    const std::string error = ErrorOf(yaml);
    EXPECT_EQ(error, message) << yaml;
    EXPECT_EQ(error.find('\n'), std::string::npos);
  }
}

TEST(CourseTerrainTest, TheRobotStandsOnASlopeSegment) {
  for (const double angle : {5.0, -5.0}) {
    EnvConfig config;
    // Ankles at the slope's angle keep the torso upright over feet flat on the slope (straight
    // ankles lean it 5 degrees back on the uphill, and it topples backwards).
    config.initial_pose["LAnklePitch"] = config.initial_pose["RAnklePitch"] = -angle * kDeg;
    config.terrain.type = "course";
    config.terrain.segments = {{3.0, angle}, {2.0, 0.0}};
    config.episode.time_limit = 3.0;
    WalkingEnv env(config);
    env.Reset(1);
    const auto start = env.TorsoPosition();
    const std::vector<double> hold = env.JointAngles();
    std::vector<double> obs;
    while (!env.done()) obs = env.Step(hold).observation;
    EXPECT_EQ(env.info().end_reason, "time_limit") << angle;
    const auto end = env.TorsoPosition();
    EXPECT_LT(std::hypot(end[0] - start[0], end[2] - start[2]), 0.02) << angle;
    // Both feet carry the robot's weight (5.3054 kg: 52.05 N; V-REP's body would give 50.45 N)
    // through their contact spheres on the slope.
    const double feet = obs[obs.size() - 2] + obs[obs.size() - 1];
    EXPECT_NEAR(feet, 5.3054 * 9.81, 0.5) << angle;
  }
}

}  // namespace
}  // namespace walkopt
