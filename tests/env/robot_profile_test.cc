#include "env/robot_profile.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "base/config_reader.h"
#include "env/env_config.h"
#include "env/walking_env.h"
#include "tests/env/env_yaml.h"

namespace walkopt {
namespace {

using env_test::ErrorOf;
using env_test::Parse;

TEST(RobotProfileTest, DatasheetIsTheDefault) {
  const EnvConfig c = Parse("{}");
  EXPECT_EQ(c.profile.name, "datasheet");
  EXPECT_EQ(c.ServoFor("LKneePitch").law, ServoLaw::kPosition);
  EXPECT_EQ(DescribeProfile(c.profile), "datasheet");
}

TEST(RobotProfileTest, VrepNaoSetsTheFactsSheetRobot) {
  const EnvConfig c = Parse("{profile: vrep_nao}");
  EXPECT_TRUE(c.profile.is_vrep());
  EXPECT_NE(c.ResolvedUrdf().find("nao_h25_vrep.urdf"), std::string::npos);
  const ServoSettings knee = c.ServoFor("RKneePitch");
  EXPECT_EQ(knee.law, ServoLaw::kVelocity);
  EXPECT_DOUBLE_EQ(knee.max_speed, 3.0);
  EXPECT_DOUBLE_EQ(knee.max_torque, 30.0);
  EXPECT_DOUBLE_EQ(c.contact.mu_static, 1.0);
  EXPECT_DOUBLE_EQ(c.contact.mu_dynamic, 1.0);
  EXPECT_DOUBLE_EQ(c.episode.settle_time, 0.75);
  EXPECT_EQ(DescribeProfile(c.profile), "vrep_nao");
}

TEST(RobotProfileTest, ParametersAreVariedThroughTheProfileAndNamed) {
  const EnvConfig c = Parse("{profile: {name: vrep_nao, servo_max_speed: 4, friction: 0.7}}");
  EXPECT_DOUBLE_EQ(c.ServoFor("LHipPitch").max_speed, 4.0);
  EXPECT_DOUBLE_EQ(c.contact.mu_static, 0.7);
  EXPECT_EQ(DescribeProfile(c.profile), "vrep_nao (servo_max_speed=4, friction=0.7)");
}

TEST(RobotProfileTest, BadProfilesAreOneLineErrorsNamingTheKey) {
  EXPECT_NE(ErrorOf("{profile: vrep}").find("e.yaml: env.profile: unknown robot profile 'vrep'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{profile: {name: vrep_nao, speed: 4}}").find("env.profile.speed"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{profile: {name: vrep_nao, servo_max_speed: -1}}")
                .find("env.profile.servo_max_speed: must be > 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{profile: {servo_gain: 4}}").find("env.profile.name"), std::string::npos);
  // A setting the profile fixes, given beside it.
  EXPECT_NE(ErrorOf("{profile: vrep_nao, contact: {mu_static: 0.5}}")
                .find("env.contact: set by env.profile vrep_nao"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{profile: vrep_nao, servo: {LKneePitch: {kp: 10}}}").find("env.servo:"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{profile: vrep_nao, episode: {settle_time: 1}}")
                .find("env.episode.settle_time: set by env.profile"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{profile: vrep_nao, servo_solve: diagonal}").find("env.servo_solve"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("{profile: vrep_nao, integrator: {step: 0.0005}}"), "");
}

// The V-REP body: 5.1423 kg in the facts (rounded link masses: 5.1416), the datasheet's 5.3054.
TEST(RobotProfileTest, VrepBodyHasTheScenesMass) {
  WalkingEnv vrep(Parse("{profile: vrep_nao}"));
  EXPECT_NEAR(vrep.Facts().total_mass_kg, 5.1423, 0.002);
  WalkingEnv datasheet(Parse("{}"));
  EXPECT_NEAR(datasheet.Facts().total_mass_kg, 5.3054, 0.001);
}

// Standing in the initial pose on the near-rigid contact: no drift, barely any sinking.
TEST(RobotProfileTest, VrepRobotStandsStill) {
  WalkingEnv env(Parse("{profile: vrep_nao, episode: {time_limit: 5}}"));
  env.Reset(1);
  const auto start = env.TorsoPosition();
  const std::vector<double> hold = env.JointAngles();
  while (!env.done()) env.Step(hold);
  EXPECT_FALSE(env.info().fell);
  const auto end = env.TorsoPosition();
  EXPECT_LT(std::hypot(end[0] - start[0], end[1] - start[1]), 0.005);
  EXPECT_NEAR(end[2], start[2], 0.002);
}

// In the air (no gravity), a knee step of 1 rad is followed at the 3 rad/s cap.
TEST(RobotProfileTest, KneeFollowsAStepAtTheSpeedCap) {
  WalkingEnv env(Parse("{profile: {name: vrep_nao, settle_time: 0}, gravity: 0}"));
  env.Reset(1);
  std::vector<double> targets = env.JointAngles();
  const auto& joints = env.ActuatedJoints();
  const size_t knee = std::find(joints.begin(), joints.end(), "LKneePitch") - joints.begin();
  const double q0 = targets[knee];
  targets[knee] = q0 + 1.0;
  env.Step(targets);  // 25 ms
  env.Step(targets);  // 50 ms: still on the cap (0.15 rad moved of 1)
  const double moved = env.JointAngles()[knee] - q0;
  EXPECT_NEAR(moved, 3.0 * 0.05, 0.01);
  for (int k = 0; k < 20; ++k) env.Step(targets);
  EXPECT_NEAR(env.JointAngles()[knee] - q0, 1.0, 0.01);
}

}  // namespace
}  // namespace walkopt
