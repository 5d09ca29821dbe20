// The robot model every engine builds its world from (env/robot_model.h): the merged tree, the
// actuated joints and the contact spheres, for both robot profiles.

#include "env/robot_model.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "base/config_reader.h"
#include "env/env_config.h"
#include "env/urdf_model.h"

namespace walkopt {
namespace {

EnvConfig Parse(const std::string& yaml) {
  return ParseEnvConfig(ConfigReader(YAML::Load(yaml), "e.yaml", "env"));
}

class RobotModelTest : public testing::TestWithParam<std::string> {};

TEST_P(RobotModelTest, MergesEveryLinkIntoThePinnedBodies) {
  const EnvConfig config = Parse("{profile: " + GetParam() + "}");
  const UrdfModel urdf = LoadUrdf(config.ResolvedUrdf());
  const RobotModel model(urdf, config);
  // One body per actuated joint plus the torso; every link's mass lands in one of them.
  ASSERT_EQ(model.merged_bodies().size(), config.actuated.size() + 1);
  double mass = 0;
  for (const MergedBody& b : model.merged_bodies()) mass += b.mass;
  EXPECT_NEAR(mass, urdf.TotalMass(), 1e-12);
  EXPECT_EQ(model.total_mass(), urdf.TotalMass());
  EXPECT_EQ(model.merged_bodies()[0].parent, -1);
  for (size_t b = 1; b < model.merged_bodies().size(); ++b) {
    const MergedBody& m = model.merged_bodies()[b];
    EXPECT_LT(m.parent, static_cast<int>(b)) << m.name;  // parents come first
    // The quaternion and the rotation matrix are the same rotation: R e_x from both.
    const auto& q = m.quaternion;
    EXPECT_NEAR(1 - 2 * (q[2] * q[2] + q[3] * q[3]), m.rotation[0], 1e-12) << m.name;
    EXPECT_NEAR(2 * (q[1] * q[2] + q[0] * q[3]), m.rotation[3], 1e-12) << m.name;
    EXPECT_NEAR(2 * (q[1] * q[3] - q[0] * q[2]), m.rotation[6], 1e-12) << m.name;
    // Parallel axes: I_origin = I_com + m (c.c 1 - c c^T) on the diagonal's first entry.
    const auto& c = m.com;
    EXPECT_NEAR(m.inertia_origin[0], m.inertia_com[0] + m.mass * (c[1] * c[1] + c[2] * c[2]), 1e-12)
        << m.name;
  }
}

TEST_P(RobotModelTest, ActuatedJointsCarryTheirBodyServoAndStops) {
  const EnvConfig config = Parse("{profile: " + GetParam() + "}");
  const UrdfModel urdf = LoadUrdf(config.ResolvedUrdf());
  const RobotModel model(urdf, config);
  ASSERT_EQ(model.servo_joints().size(), config.actuated.size());
  for (size_t i = 0; i < model.servo_joints().size(); ++i) {
    const ServoJoint& j = model.servo_joints()[i];
    EXPECT_EQ(j.name, config.actuated[i]);
    EXPECT_EQ(model.merged_bodies()[j.body].joint, j.name);
    EXPECT_EQ(j.lower, urdf.FindJoint(j.name)->lower);
    EXPECT_EQ(j.upper, urdf.FindJoint(j.name)->upper);
    EXPECT_EQ(j.servo.max_torque, config.ServoFor(j.name).max_torque);
    EXPECT_EQ(model.lower()[i], j.lower);
    EXPECT_GE(model.initial_angles()[i], j.lower);
    EXPECT_LE(model.initial_angles()[i], j.upper);
  }
  int soles[2] = {0, 0};
  for (const ModelGeometry::Sphere& s : model.Geometry().spheres) {
    if (s.foot >= 0) ++soles[s.foot];
  }
  EXPECT_GT(soles[0], 0);
  EXPECT_EQ(soles[0], soles[1]);
}

INSTANTIATE_TEST_SUITE_P(Profiles, RobotModelTest, testing::Values("datasheet", "vrep_nao"));

TEST(RobotModel, CouplesRHipYawPitchToAnActuatedLHipYawPitch) {
  const EnvConfig config =
      Parse("{actuated: [LHipYawPitch, LHipPitch, RHipPitch, LKneePitch, RKneePitch]}");
  const RobotModel model(LoadUrdf(config.ResolvedUrdf()), config);
  EXPECT_TRUE(model.coupled_hip_yaw_pitch());
  // The partner gets a pin of its own but no servo.
  EXPECT_EQ(model.merged_bodies().size(), config.actuated.size() + 2);
  EXPECT_EQ(model.servo_joints().size(), config.actuated.size());
}

TEST(RobotModel, RefusesAnActuatedJointTheUrdfDoesNotMove) {
  const EnvConfig config = Parse("{actuated: [LHipPitch, NoSuchJoint]}");
  try {
    RobotModel model(LoadUrdf(config.ResolvedUrdf()), config);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.joint[NoSuchJoint]"), std::string::npos);
  }
}

}  // namespace
}  // namespace walkopt
