// The velocity law of the vrep_nao profile (ServoLaw::kVelocity): V-REP's joint controller,
// commanded speed clamp(gain (target - q), +-max_speed), held with up to max_torque.
#include <gtest/gtest.h>

#include <cmath>

#include "env/robot_profile.h"
#include "env/servo_solver.h"

namespace walkopt {
namespace {

ServoSettings VrepLeg() { return VrepServo(VrepNaoProfile{}, "LKneePitch"); }

// One free joint of the given inertia integrated with the coupled solve's semi-implicit step.
struct OneJoint {
  double inertia, h, q = 0, u = 0, load = 0;  // load: external torque (N m)
  ServoSettings servo = VrepLeg();
  double last_torque = 0;
  void Step(double target) {
    ServoStepJoint j{servo, q, target};
    const double u_free = u + h * load / inertia;
    const ServoStepResult r =
        SolveServoStep(Eigen::MatrixXd::Constant(1, 1, 1.0 / inertia), h,
                       Eigen::VectorXd::Constant(1, u_free), {j}, Eigen::VectorXd::Zero(1));
    ASSERT_TRUE(r.converged);
    last_torque = r.torque[0] + r.stop[0];
    u = u_free + h * last_torque / inertia;
    q += h * u;
  }
};

TEST(VelocityServoTest, ProfileServoIsTheFactsSheetController) {
  const ServoSettings s = VrepLeg();
  EXPECT_EQ(s.law, ServoLaw::kVelocity);
  EXPECT_DOUBLE_EQ(s.speed_gain, 0.1 / 0.005);  // P over V-REP's 5 ms step
  EXPECT_DOUBLE_EQ(s.max_speed, 3.0);
  EXPECT_DOUBLE_EQ(s.max_torque, 30.0);
  EXPECT_DOUBLE_EQ(VrepServo(VrepNaoProfile{}, "HeadYaw").speed_gain, 1.0 / 0.005);
}

// A 1 rad step on a light joint: the speed rises to the 3 rad/s cap within a step and never
// passes it, then the joint settles on the target with V-REP's 50 ms time constant.
TEST(VelocityServoTest, StepTargetIsReachedAtTheCappedSpeed) {
  OneJoint j{0.005, 0.001};
  double max_speed = 0;
  int steps_to_90_percent = -1;
  for (int k = 0; k < 1000; ++k) {
    j.Step(1.0);
    max_speed = std::max(max_speed, j.u);
    if (steps_to_90_percent < 0 && j.q >= 0.9) steps_to_90_percent = k + 1;
  }
  EXPECT_LE(max_speed, 3.0 + 1e-9);
  EXPECT_GT(max_speed, 2.99);
  // Capped for the first 0.85 rad (0.283 s), then exponential: 90% at ~0.29 s.
  EXPECT_NEAR(steps_to_90_percent * j.h, 0.85 / 3.0 + std::log(0.15 / 0.1) / 20.0, 0.01);
  EXPECT_NEAR(j.q, 1.0, 1e-6);
}

// Against a heavy inertia the torque, not the speed, limits: 30 N m and no more.
TEST(VelocityServoTest, TorqueCapHolds) {
  OneJoint j{1.0, 0.001};
  for (int k = 0; k < 50; ++k) {
    j.Step(2.0);
    EXPECT_LE(std::abs(j.last_torque), 30.0 + 1e-9);
  }
  EXPECT_DOUBLE_EQ(j.last_torque, 30.0);
  EXPECT_NEAR(j.u, 30.0 * 50 * 0.001, 1e-9);  // constant acceleration 30 rad/s^2
}

// A load stronger than the motor drives the joint back; within its torque it holds still.
TEST(VelocityServoTest, HoldsAgainstLoadsBelowItsTorque) {
  OneJoint weak{0.01, 0.001};
  weak.load = -20.0;
  for (int k = 0; k < 500; ++k) weak.Step(0.0);
  EXPECT_NEAR(weak.q, 0.0, 2e-3);  // 1 mrad per 20 N m: the tracking stiffness
  OneJoint strong{0.01, 0.001};
  strong.load = -40.0;
  for (int k = 0; k < 100; ++k) strong.Step(0.0);
  EXPECT_LT(strong.q, -0.1);
  EXPECT_DOUBLE_EQ(strong.last_torque, 30.0);
}

// The stop is as rigid as Bullet's hinge limit: the full torque pushing a joint into its limit
// goes at most a few mrad past it.
TEST(VelocityServoTest, JointStopHoldsTheFullTorque) {
  OneJoint j{0.005, 0.001};
  for (int k = 0; k < 2000; ++k) {
    ServoStepJoint joint{j.servo, j.q, 3.0, -1.0, 1.0};
    const ServoStepResult r =
        SolveServoStep(Eigen::MatrixXd::Constant(1, 1, 1.0 / j.inertia), j.h,
                       Eigen::VectorXd::Constant(1, j.u), {joint}, Eigen::VectorXd::Zero(1));
    j.u += j.h * (r.torque[0] + r.stop[0]) / j.inertia;
    j.q += j.h * j.u;
  }
  EXPECT_GT(j.q, 1.0);
  EXPECT_LT(j.q, 1.0 + 0.003);
}

}  // namespace
}  // namespace walkopt
