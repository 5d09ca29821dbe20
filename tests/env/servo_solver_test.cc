#include "env/servo_solver.h"

#include <gtest/gtest.h>

#include <random>

namespace walkopt {
namespace {

ServoSettings LegPitch(ServoLine line) {
  ServoSettings s;
  s.kp = 80;
  s.kd = 0.5;
  s.max_torque = 8.5;
  s.no_load_speed = 6.96;
  s.line = line;
  return s;
}

ServoStepResult SolveOne(double inertia, double h, double u_free, ServoStepJoint j) {
  return SolveServoStep(Eigen::MatrixXd::Constant(1, 1, 1.0 / inertia), h,
                        Eigen::VectorXd::Constant(1, u_free), {j}, Eigen::VectorXd::Zero(1));
}

// Below the torque limits one joint on its own is the diagonal stable-PD law.
TEST(ServoSolverTest, OneUnsaturatedJointIsTheStablePdLaw) {
  const ServoSettings s = LegPitch(ServoLine::kCutoff);
  const double inertia = 0.02, h = 0.002, u0 = 0.3;
  const ServoStepResult r = SolveOne(inertia, h, u0, {s, 0.1, 0.12});
  const double stable_pd =
      (s.kp * 0.02 - (s.kp * h + s.kd) * u0) / (1.0 + (s.kp * h + s.kd) * h / inertia);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.torque[0], stable_pd, 1e-12);
}

// Holding against a load at rest the motor gives its full stall torque: the line is not
// taken at the (starved) unloaded acceleration.
TEST(ServoSolverTest, StalledJointGetsTheStallTorque) {
  const ServoSettings s = LegPitch(ServoLine::kCutoff);
  // The load alone would take it to -1 rad/s in the step (stall torque brings it back to
  // -0.15, still not moving forward); the PD asks for far more than stall.
  const ServoStepResult r = SolveOne(0.02, 0.002, -1.0, {s, 0.0, 0.5});
  EXPECT_DOUBLE_EQ(r.torque[0], s.max_torque);
}

// Past the no-load speed, at the END of the step: cutoff gives nothing in the direction of
// motion; dc brakes, on its line at that end speed.
TEST(ServoSolverTest, LineIsTakenAtTheEndOfStepSpeed) {
  const double inertia = 0.002, h = 0.002;
  const ServoStepResult cut = SolveOne(inertia, h, 9.0, {LegPitch(ServoLine::kCutoff), 0, 1.0});
  EXPECT_DOUBLE_EQ(cut.torque[0], 0.0);
  const ServoSettings dc = LegPitch(ServoLine::kDc);
  const ServoStepResult r = SolveOne(inertia, h, 9.0, {dc, 0, 1.0});
  const double u_end = 9.0 + h * r.torque[0] / inertia;
  EXPECT_LT(r.torque[0], 0.0);
  EXPECT_GT(u_end, dc.no_load_speed);
  EXPECT_NEAR(r.torque[0], dc.max_torque * (1.0 - u_end / dc.no_load_speed), 1e-9);
}

// Random stiffly coupled chains, targets far and near, speeds on every piece of the line:
// each solve ends, and its torques and end speeds satisfy the step's equation.
TEST(ServoSolverTest, CoupledSolvesSatisfyTheStepEquation) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  const double h = 0.002;
  int max_passes = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 12;
    Eigen::MatrixXd B(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) B(i, j) = normal(rng);
    }
    // Inverse inertias ~ 50-2000 per kg m^2, strongly off-diagonal, like a leg chain.
    const Eigen::MatrixXd A = 100.0 * (B * B.transpose()) + 50.0 * Eigen::MatrixXd::Identity(n, n);
    std::vector<ServoStepJoint> joints(n);
    Eigen::VectorXd u_free(n);
    for (int i = 0; i < n; ++i) {
      joints[i] = {LegPitch(trial % 2 ? ServoLine::kDc : ServoLine::kCutoff), 0.0,
                   0.5 * normal(rng)};
      u_free[i] = 6.0 * normal(rng);
    }
    const ServoStepResult r = SolveServoStep(A, h, u_free, joints, Eigen::VectorXd::Zero(n));
    ASSERT_TRUE(r.converged) << "trial " << trial;
    max_passes = std::max(max_passes, r.iterations);
    const Eigen::VectorXd u = u_free + h * (A * r.torque);
    for (int i = 0; i < n; ++i) {
      // The torque is g(u): recompute it from u on its own.
      const ServoStepResult alone = SolveOne(1e12, h, u[i], joints[i]);  // A ~ 0: u = u_free
      EXPECT_NEAR(r.torque[i], alone.torque[0], 1e-6) << "trial " << trial << " joint " << i;
      EXPECT_LE(std::abs(r.torque[i]), joints[i].servo.max_torque + 1e-9);
    }
  }
  RecordProperty("max_newton_passes", max_passes);
}

}  // namespace
}  // namespace walkopt
