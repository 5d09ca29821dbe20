// The observation's layout (env/observation_layout.h): blocks in order, without gaps, and the
// space and the observation built from it.

#include "env/observation_layout.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "base/config_reader.h"
#include "env/env_config.h"
#include "env/walking_env.h"

namespace walkopt {
namespace {

TEST(ObservationLayout, BlocksFollowEachOtherWithoutGaps) {
  const ObservationLayout layout({"LHipPitch", "RHipPitch", "LKneePitch"});
  int next = 0;
  for (const ObservationLayout::Block& b : layout.blocks()) {
    EXPECT_EQ(b.offset, next) << b.name;
    next += b.size;
  }
  EXPECT_EQ(next, layout.size());
  EXPECT_EQ(layout.block("torso_quaternion").offset, ObservationLayout::kTorsoQuaternion);
  EXPECT_EQ(layout.block("torso_angular_velocity").offset,
            ObservationLayout::kTorsoAngularVelocity);
  EXPECT_EQ(layout.block("joint_angles").size, 3);
  EXPECT_EQ(layout.names()[layout.joint_angle(2)], "q_LKneePitch");
  EXPECT_EQ(layout.names()[layout.joint_speed(0)], "u_LHipPitch");
  EXPECT_EQ(layout.names()[layout.foot_force(1)], "contact_right_n");
  EXPECT_THROW(layout.block("no_such_block"), std::out_of_range);
}

TEST(ObservationLayout, TheEnvWritesItsObservationByIt) {
  WalkingEnv env(ParseEnvConfig(ConfigReader(YAML::Load("{}"), "e.yaml", "env")));
  const std::vector<double> obs = env.Reset(3).observation;
  const ObservationLayout& layout = env.Layout();
  ASSERT_EQ(static_cast<int>(obs.size()), layout.size());
  EXPECT_EQ(env.ObservationSpace().names, layout.names());
  const int q = ObservationLayout::kTorsoQuaternion;
  EXPECT_NEAR(std::hypot(std::hypot(obs[q], obs[q + 1]), std::hypot(obs[q + 2], obs[q + 3])), 1.0,
              1e-9);
  const std::vector<double> angles = env.JointAngles();
  for (size_t i = 0; i < angles.size(); ++i) {
    EXPECT_EQ(obs[layout.joint_angle(static_cast<int>(i))], angles[i]);
  }
  EXPECT_GT(obs[layout.foot_force(0)] + obs[layout.foot_force(1)], 0.0);
}

}  // namespace
}  // namespace walkopt
