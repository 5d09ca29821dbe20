// Courses and the downhill ramp on MuJoCo (env/mujoco/mujoco_model.cc): the MJCF terrain is a
// box under each face whose top face is the profile, the slabs Bullet builds; a robot standing
// on a course's slope stays put with its soles on the profile, on MuJoCo as on Bullet.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "env/env_config.h"
#include "env/mujoco/mujoco_model.h"
#include "env/robot_model.h"
#include "env/terrain.h"
#include "env/terrain_course.h"
#include "env/urdf_model.h"
#include "env/walking_env.h"
#include "tests/env/env_yaml.h"

namespace walkopt {
namespace {

using env_test::ErrorOf;
using env_test::Parse;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// A box geom of the MJCF text, read back from its attributes.
struct XmlBox {
  std::array<double, 3> half, pos;
  std::array<double, 4> quat;  // w x y z
};

template <size_t N>
std::array<double, N> Numbers(const std::string& text) {
  std::array<double, N> v{};
  std::istringstream in(text);
  for (double& x : v) in >> x;
  return v;
}

std::string ModelXml(const EnvConfig& config) {
  const UrdfModel urdf = LoadUrdf(config.ResolvedUrdf());
  return MujocoModelXml(RobotModel(urdf, config), config);
}

std::vector<XmlBox> TerrainBoxes(const std::string& xml) {
  static const std::regex box(
      "<geom name=\"face\\d+\" type=\"box\" size=\"([^\"]+)\" contype=\"1\" conaffinity=\"0\" "
      "pos=\"([^\"]+)\" quat=\"([^\"]+)\"/>");
  std::vector<XmlBox> boxes;
  for (std::sregex_iterator m(xml.begin(), xml.end(), box), end; m != end; ++m) {
    boxes.push_back({Numbers<3>((*m)[1]), Numbers<3>((*m)[2]), Numbers<4>((*m)[3])});
  }
  return boxes;
}

// A point of the box frame (a corner of its top face: sx = -1 or +1) in the world.
std::array<double, 3> TopCorner(const XmlBox& b, double sx) {
  const auto [w, x, y, z] = b.quat;
  const std::array<double, 3> p = {sx * b.half[0], 0, b.half[2]};
  // R p for the unit quaternion (w, x, y, z).
  const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  std::array<double, 3> out;
  for (int i = 0; i < 3; ++i) out[i] = b.pos[i] + R[i][0] * p[0] + R[i][1] * p[1] + R[i][2] * p[2];
  return out;
}

TEST(MujocoCourseTest, EveryTerrainOfTheOtherEnginesIsTaken) {
  for (const char* terrain :
       {"{type: course, course: rolling}", "{type: course, random: {seed: 1}}",
        "{type: ramp, ramp_angle_deg: -5}"}) {
    EXPECT_EQ(ErrorOf(std::string("{engine: mujoco, terrain: ") + terrain + "}"), "") << terrain;
  }
}

// Each box's top face lies on its face of the profile, from vertex to vertex (the first from
// 60 m behind the start, the last to 60 m past the finish), as Terrain::FaceSlabs gives Bullet.
TEST(MujocoCourseTest, TheModelHasABoxUnderEachFaceItsTopTheProfile) {
  std::vector<TerrainSettings> terrains = CourseSet("named");
  terrains.push_back(CourseSet("random100")[2]);
  TerrainSettings down;
  down.type = "ramp";
  down.ramp_angle_deg = -5;
  terrains.push_back(down);
  for (const TerrainSettings& t : terrains) {
    EnvConfig config = Parse("{engine: mujoco}");
    config.terrain = t;
    const std::string xml = ModelXml(config);
    EXPECT_EQ(xml.find("type=\"plane\""), std::string::npos) << t.course;
    const Terrain terrain(t);
    const std::vector<std::array<double, 2>>& v = terrain.vertices();
    const std::vector<XmlBox> boxes = TerrainBoxes(xml);
    ASSERT_EQ(boxes.size(), v.size() - 1) << t.course;
    const std::vector<std::array<double, 4>> slabs = terrain.FaceSlabs(60.0);
    for (size_t i = 0; i < boxes.size(); ++i) {
      const std::array<double, 3> a = TopCorner(boxes[i], -1), b = TopCorner(boxes[i], 1);
      EXPECT_NEAR(a[0], slabs[i][0], 1e-9) << t.course << " face " << i;
      EXPECT_NEAR(a[2], slabs[i][1], 1e-9) << t.course << " face " << i;
      EXPECT_NEAR(b[0], slabs[i][2], 1e-9) << t.course << " face " << i;
      EXPECT_NEAR(b[2], slabs[i][3], 1e-9) << t.course << " face " << i;
      // Inner ends are the profile's vertices; the extended ones stay on the face's line.
      if (i > 0) {
        EXPECT_NEAR(a[0], v[i][0], 1e-9);
      }
      if (i + 2 < v.size()) {
        EXPECT_NEAR(b[0], v[i + 1][0], 1e-9);
      }
      EXPECT_NEAR(a[2], terrain.HeightAt(a[0] + 1e-9), 1e-8) << t.course << " face " << i;
      EXPECT_NEAR(b[2], terrain.HeightAt(b[0] - 1e-9), 1e-8) << t.course << " face " << i;
      EXPECT_EQ(boxes[i].half[1], 60.0);  // 120 m wide and 1 m thick, as Bullet's slabs
      EXPECT_EQ(boxes[i].half[2], 0.5);
    }
  }
}

TEST(MujocoCourseTest, FlatGroundAndTheUphillRampStayPlanes) {
  const std::string flat = ModelXml(Parse("{engine: mujoco}"));
  EXPECT_NE(flat.find("<geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"1\" "
                      "conaffinity=\"0\"/>"),
            std::string::npos);
  EXPECT_EQ(flat.find("name=\"ramp\""), std::string::npos);
  const std::string ramp =
      ModelXml(Parse("{engine: mujoco, terrain: {type: ramp, ramp_angle_deg: 5}}"));
  EXPECT_NE(ramp.find("<geom name=\"floor\""), std::string::npos);
  EXPECT_NE(ramp.find("<geom name=\"ramp\" type=\"plane\""), std::string::npos);
  EXPECT_TRUE(TerrainBoxes(flat).empty());
  EXPECT_TRUE(TerrainBoxes(ramp).empty());
}

struct Stand {
  std::array<double, 3> start, end;
  std::string end_reason;
  double sole_gap[2];    // each sole's lowest sphere bottom above the profile (m)
  double sole_pitch[2];  // each sole's tilt about y (rad; the slope has -angle)
  int touching = 0;      // sole spheres on the ground at the end
};

// The robot held still for 3 s on a course that starts with 3 m of slope at `angle` degrees,
// its ankles at the slope's angle (the stand test of course_terrain_test.cc).
Stand StandOnSlope(const std::string& engine, double angle) {
  EnvConfig config = Parse("{engine: " + engine + "}");
  config.initial_pose["LAnklePitch"] = config.initial_pose["RAnklePitch"] = -angle * kDeg;
  config.terrain.type = "course";
  config.terrain.segments = {{3.0, angle}, {2.0, 0.0}};
  config.episode.time_limit = 3.0;
  WalkingEnv env(config);
  env.set_record_bodies(true);
  env.Reset(1);
  Stand s;
  s.start = env.TorsoPosition();
  const std::vector<double> hold = env.JointAngles();
  while (!env.done()) env.Step(hold);
  s.end = env.TorsoPosition();
  s.end_reason = env.info().end_reason;
  const Terrain terrain(config.terrain);
  const ModelGeometry geometry = env.Geometry();
  const BodyPoses& last = env.body_trajectory().back();
  s.sole_gap[0] = s.sole_gap[1] = 1e9;
  for (size_t i = 0; i < geometry.spheres.size(); ++i) {
    const ModelGeometry::Sphere& sphere = geometry.spheres[i];
    if (sphere.foot < 0) continue;
    const auto& p = last.poses[sphere.body];
    const auto [w, x, y, z] = std::array<double, 4>{p[3], p[4], p[5], p[6]};
    const auto& c = sphere.center;
    const double wx = p[0] + (1 - 2 * (y * y + z * z)) * c[0] + 2 * (x * y - w * z) * c[1] +
                      2 * (x * z + w * y) * c[2];
    const double wz = p[2] + 2 * (x * z - w * y) * c[0] + 2 * (y * z + w * x) * c[1] +
                      (1 - 2 * (x * x + y * y)) * c[2];
    double& gap = s.sole_gap[sphere.foot];
    gap = std::min(gap, wz - sphere.radius - terrain.HeightAt(wx));
    // The body's z axis is the sole's normal: its tilt about y.
    s.sole_pitch[sphere.foot] = std::atan2(2 * (x * z + w * y), 1 - 2 * (x * x + y * y));
    s.touching += last.contacts[i];
  }
  return s;
}

TEST(MujocoCourseTest, TheRobotStandsOnACourseSlopeWithItsSolesOnTheProfile) {
  for (const double angle : {5.0, -5.0}) {
    const Stand m = StandOnSlope("mujoco", angle);
    EXPECT_EQ(m.end_reason, "time_limit") << angle;
    EXPECT_LT(std::hypot(m.end[0] - m.start[0], m.end[2] - m.start[2]), 0.02) << angle;
    EXPECT_GE(m.touching, 2) << angle;
    for (int foot = 0; foot < 2; ++foot) {
      // Soft contact: a sole sinks a fraction of a millimetre into the slope, never more.
      EXPECT_NEAR(m.sole_gap[foot], 0.0, 0.001) << angle << " foot " << foot;
      // A flat-footed stance reads the slope (the gait library's sense): the sole's normal is
      // the slope's.
      EXPECT_NEAR(m.sole_pitch[foot], -angle * kDeg, 0.5 * kDeg) << angle << " foot " << foot;
    }
    // Bullet builds the same slabs: the robot stands there at the same height within its
    // contact models' millimetres (0.8 mm apart; MuJoCo's torso creeps 7 mm along the slope).
    const Stand b = StandOnSlope("bullet", angle);
    EXPECT_EQ(b.end_reason, "time_limit") << angle;
    EXPECT_NEAR(m.end[2], b.end[2], 0.005) << angle;
    EXPECT_NEAR(m.end[0], b.end[0], 0.015) << angle;
  }
}

}  // namespace
}  // namespace walkopt
