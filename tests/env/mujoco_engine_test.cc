// The MuJoCo engine (env.engine: mujoco) passes the facts tests the Simbody engine passes, for
// both robot profiles.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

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

class MujocoEngineTest : public testing::TestWithParam<std::string> {
 protected:
  EnvConfig Config(const std::string& engine) const {
    return Parse("{engine: " + engine + ", profile: " + GetParam() + "}");
  }
};

TEST_P(MujocoEngineTest, SeesTheSameRobotAsSimbody) {
  WalkingEnv simbody(Config("simbody"));
  WalkingEnv mujoco(Config("mujoco"));
  const ModelFacts s = simbody.Facts();
  const ModelFacts m = mujoco.Facts();
  EXPECT_NEAR(m.total_mass_kg, s.total_mass_kg, 1e-9);
  // The datasheet's 5.3054 kg, V-REP's model 5.1423 kg: 0.16 kg apart, far outside 1 g.
  EXPECT_NEAR(m.total_mass_kg, GetParam() == "datasheet" ? 5.3054 : 5.1423, 0.001);
  EXPECT_NEAR(m.zero_pose_torso_height_m, s.zero_pose_torso_height_m, 1e-6);
  EXPECT_EQ(m.degrees_of_freedom, s.degrees_of_freedom);
  EXPECT_EQ(m.simulated_bodies, s.simulated_bodies);
  EXPECT_EQ(m.actuated_joints, s.actuated_joints);
  // Standing after the settle: the contact models differ, by millimetres.
  EXPECT_NEAR(m.stand_torso_height_m, s.stand_torso_height_m, 0.005);
}

TEST_P(MujocoEngineTest, StandsStillInTheInitialPoseFor15Seconds) {
  WalkingEnv env(Config("mujoco"));
  env.Reset(1);
  const auto start = env.TorsoPosition();
  const std::vector<double> hold = env.JointAngles();
  while (!env.done()) env.Step(hold);
  const auto end = env.TorsoPosition();
  EXPECT_FALSE(env.info().fell);
  EXPECT_EQ(env.info().end_reason, "time_limit");
  EXPECT_EQ(env.ticks(), 600);
  EXPECT_LT(std::hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]), 0.01);
  const std::vector<double> obs = env.Step(hold).observation;
  const int n = static_cast<int>(env.ActuatedJoints().size());
  // The soles carry this robot's weight: 52.05 N (datasheet) or 50.45 N (V-REP), 1.6 N apart.
  const double weight = (GetParam() == "datasheet" ? 5.3054 : 5.1423) * 9.81;
  EXPECT_NEAR(obs[13 + 2 * n] + obs[14 + 2 * n], weight, 0.5);
}

TEST_P(MujocoEngineTest, APushedRobotFallsAndTheFallIsDetected) {
  WalkingEnv env(Config("mujoco"));
  env.Reset(1);
  const std::vector<double> hold = env.JointAngles();
  env.ApplyTorsoPush({40.0, 0.0, 0.0}, 0.2);
  int ticks = 0;
  while (!env.done() && ticks++ < 200) env.Step(hold);
  EXPECT_TRUE(env.info().fell);
  EXPECT_EQ(env.info().end_reason, "fall");
  EXPECT_LT(env.time(), 5.0);
  EXPECT_GT(env.TorsoPosition()[2], 0.02);  // it rests on the ground, not below it
}

TEST_P(MujocoEngineTest, ResetGivesABitIdenticalSecondEpisode) {
  WalkingEnv env(Config("mujoco"));
  env.set_record_bodies(true);
  auto episode = [&] {
    env.Reset(5);
    std::vector<double> targets = env.JointAngles();
    for (int k = 0; k < 80 && !env.done(); ++k) {
      targets[0] = 0.1 * std::sin(0.2 * k);  // sway the first joint
      env.Step(targets);
    }
    return env.body_trajectory();
  };
  const std::vector<BodyPoses> first = episode();
  const std::vector<BodyPoses> second = episode();
  ASSERT_EQ(first.size(), second.size());
  ASSERT_GT(first.size(), 50u);
  for (size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(first[k].poses, second[k].poses);
    EXPECT_EQ(first[k].contacts, second[k].contacts);
  }
}

INSTANTIATE_TEST_SUITE_P(Profiles, MujocoEngineTest, testing::Values("datasheet", "vrep_nao"));

TEST(MujocoEngineConfigTest, EngineKeyIsChecked) {
  EXPECT_EQ(Parse("{}").engine, "simbody");
  EXPECT_EQ(Parse("{engine: mujoco}").engine, "mujoco");
  EXPECT_EQ(ErrorOf("{engine: ode}"),
            "e.yaml: env.engine: must be simbody, mujoco or bullet, got 'ode'");
  EXPECT_NE(ErrorOf("{engine: mujoco, servo_solve: diagonal}").find("env.servo_solve"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{engine: mujoco, integrator: {method: rk3}}").find("env.integrator.method"),
            std::string::npos);
}

}  // namespace
}  // namespace walkopt
