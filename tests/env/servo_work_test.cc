// The servos' mechanical work (WalkingEnv::servo_work, env/servo_work.h) on every engine: zero at
// the start of an episode (the settling excluded), growing with motion, and in zero gravity, for
// arms moved and then held until the robot is at rest again, the servos take back out most of
// the work they put in (the kinetic energy they gave is braked away) and never more.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "env/walking_env.h"
#include "tests/env/env_yaml.h"

namespace walkopt {
namespace {

int JointIndex(const WalkingEnv& env, const std::string& name) {
  const std::vector<std::string>& joints = env.ActuatedJoints();
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i] == name) return static_cast<int>(i);
  }
  return -1;
}

// The shoulders swung +-amplitude at 1 Hz for `ticks` control ticks from the initial pose.
ServoWork Swing(WalkingEnv& env, int ticks, double amplitude) {
  env.Reset(0);
  const std::vector<double> pose = env.JointAngles();
  const int l = JointIndex(env, "LShoulderPitch"), r = JointIndex(env, "RShoulderPitch");
  for (int k = 0; k < ticks && !env.done(); ++k) {
    std::vector<double> targets = pose;
    const double a = amplitude * std::sin(2 * M_PI * env.time());
    targets[l] += a;
    targets[r] -= a;
    env.Step(targets);
  }
  return env.servo_work();
}

class ServoWorkTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ServoWorkTest, ZeroAtResetAndGrowingWithMotion) {
  WalkingEnv env(env_test::Parse("{engine: " + GetParam() + "}"));
  env.Reset(0);
  EXPECT_EQ(env.servo_work().positive, 0.0);
  EXPECT_EQ(env.servo_work().negative, 0.0);
  EXPECT_GT(env.weight(), 40.0);  // the NAO weighs about 53 N
  const ServoWork still = Swing(env, 40, 0.0);
  const ServoWork swing = Swing(env, 40, 0.6);
  // Measured: the swing costs ~1.5 J on every engine, standing 0.001-0.005 J (Bullet's servo
  // torques taken at the start-of-step speed chattered there for ~1.3 J).
  EXPECT_LT(still.positive + still.negative, 0.02) << GetParam();
  EXPECT_GT(swing.positive - still.positive, 0.5) << GetParam();
  EXPECT_GT(swing.negative, 0.0) << GetParam();
  // The same episode meters the same work.
  const ServoWork again = Swing(env, 40, 0.6);
  EXPECT_EQ(again.positive, swing.positive);
  EXPECT_EQ(again.negative, swing.negative);
}

TEST_P(ServoWorkTest, InZeroGravityArmsMovedAndHeldDoNoNetWork) {
  WalkingEnv env(env_test::Parse("{engine: " + GetParam() + ", gravity: 0}"));
  env.Reset(0);
  std::vector<double> targets = env.JointAngles();
  targets[JointIndex(env, "LShoulderPitch")] -= 1.0;
  targets[JointIndex(env, "RShoulderPitch")] -= 1.0;
  for (int k = 0; k < 80; ++k) env.Step(targets);  // 2 s: moved, then at rest again
  const ServoWork w = env.servo_work();
  EXPECT_GT(w.positive, 0.5) << GetParam();
  // The servos brake back most of what they put in (measured: 80-85%); the rest is lost in the
  // feet's contacts as the floating body turns, never gained.
  EXPECT_GT(w.negative, 0.7 * w.positive) << GetParam();
  EXPECT_LE(w.negative, w.positive) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Engines, ServoWorkTest, ::testing::Values("simbody", "mujoco", "bullet"));

}  // namespace
}  // namespace walkopt
