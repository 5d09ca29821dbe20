#include "env/walking_env.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace walkopt {
namespace {

int Index(const WalkingEnv& env, const std::string& joint) {
  const auto& names = env.ActuatedJoints();
  return static_cast<int>(std::find(names.begin(), names.end(), joint) - names.begin());
}

TEST(WalkingEnvTest, ModelFactsMatchTheNaoSheet) {
  WalkingEnv env(EnvConfig{});
  ModelFacts f = env.Facts();
  EXPECT_NEAR(f.total_mass_kg, 5.3054, 0.001);  // V-REP's body: 5.1423 kg
  EXPECT_NEAR(f.zero_pose_torso_height_m, 0.333, 0.002);
  EXPECT_EQ(f.urdf_links, 27);  // 25 bodies + 2 massless sole frames
  // Torso (with head, pelvis), 2 arms, 2 x 5 leg bodies once locked joints are merged.
  EXPECT_EQ(f.simulated_bodies, 13);
  EXPECT_EQ(f.degrees_of_freedom, 6 + 12);
  EXPECT_GT(f.stand_torso_height_m, 0.32);
  EXPECT_LT(f.stand_torso_height_m, 0.34);
}

TEST(WalkingEnvTest, StandsStillInTheInitialPoseFor15Seconds) {
  WalkingEnv env(EnvConfig{});
  env.Reset(1);
  const auto start = env.TorsoPosition();
  const std::vector<double> hold = env.JointAngles();
  while (!env.done()) env.Step(hold);
  const auto end = env.TorsoPosition();
  EXPECT_FALSE(env.info().fell);
  EXPECT_EQ(env.info().end_reason, "time_limit");
  EXPECT_EQ(env.ticks(), 600);
  EXPECT_LT(std::hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]), 0.01);
}

TEST(WalkingEnvTest, ObservationLayoutAndWeightOnTheFeet) {
  WalkingEnv env(EnvConfig{});
  std::vector<double> obs = env.Reset(3).observation;
  const int n = static_cast<int>(env.ActuatedJoints().size());
  ASSERT_EQ(static_cast<int>(obs.size()), env.ObservationSize());
  ASSERT_EQ(env.ObservationSize(), 13 + 2 * n + 2);
  const double qnorm =
      std::sqrt(obs[3] * obs[3] + obs[4] * obs[4] + obs[5] * obs[5] + obs[6] * obs[6]);
  EXPECT_NEAR(qnorm, 1.0, 1e-9);
  EXPECT_NEAR(obs[2], env.TorsoPosition()[2], 1e-12);
  const double feet = obs[13 + 2 * n] + obs[14 + 2 * n];
  // Standing still: the soles carry the weight, 52.05 N (V-REP's body would give 50.45 N).
  EXPECT_NEAR(feet, 5.3054 * 9.81, 0.5);
  EXPECT_NEAR(obs[13 + 2 * n], obs[14 + 2 * n], 5.0);
}

TEST(WalkingEnvTest, APushedRobotFallsAndTheFallIsDetected) {
  WalkingEnv env(EnvConfig{});
  env.Reset(1);
  const std::vector<double> hold = env.JointAngles();
  env.ApplyTorsoPush({40.0, 0.0, 0.0}, 0.2);
  int ticks = 0;
  while (!env.done() && ticks++ < 200) env.Step(hold);
  EXPECT_TRUE(env.info().fell);
  EXPECT_EQ(env.info().end_reason, "fall");
  EXPECT_LT(env.time(), 5.0);
  // A fallen robot rests on the ground, it does not sink through it.
  EXPECT_GT(env.TorsoPosition()[2], 0.02);
}

TEST(WalkingEnvTest, ServoReachesAStepTargetWithinItsTorqueLimit) {
  EnvConfig config;
  WalkingEnv env(config);
  env.Reset(1);
  std::vector<double> action = env.JointAngles();
  const int i = Index(env, "LShoulderPitch");
  action[i] = 0.8;  // arm forward from 1.57 (down)
  const double limit = config.ServoFor("LShoulderPitch").max_torque;
  double peak = 0;
  for (int k = 0; k < 40; ++k) {  // 1 s
    env.Step(action);
    peak = std::max(peak, std::abs(env.JointTorques()[i]));
  }
  EXPECT_NEAR(env.JointAngles()[i], 0.8, 0.03);
  EXPECT_LE(peak, limit + 1e-9);
  EXPECT_GT(peak, 0.5 * limit);  // a step of 0.77 rad saturates the servo at first
}

// The gait's first tick: straight knees commanded into a deep crouch, gravity helping. Past the
// no-load speed the cut-off line lets the knees fall freely; with back-EMF the motor brakes.
struct Crouch {
  double peak_speed = 0;     // rad/s, tick mean
  double time_to_bend = -1;  // s until the knee passes 1.6 rad
};

Crouch KneesIntoACrouch(const std::string& line, ServoSolve solve = ServoSolve::kDiagonal,
                        double step = 0.002) {
  EnvConfig config;
  config.servo_line = ParseServoLine(line);
  config.servo_solve = solve;
  config.integrator.step = step;
  config.episode.control_tick = 0.004;  // two steps a tick: the speed is sampled finely
  WalkingEnv env(config);
  env.Reset(1);
  std::vector<double> action = env.JointAngles();
  const int knee = Index(env, "LKneePitch");
  // The tick's mean speed, from the angle: the end-of-step speed of a chattering joint swings
  // between ~0 and several times the no-load speed from one step to the next.
  Crouch c;
  double last = action[knee];
  action[knee] = action[Index(env, "RKneePitch")] = 1.7;
  for (int k = 0; k < 100 && !env.done(); ++k) {
    const StepResult r = env.Step(action);
    EXPECT_FALSE(r.info.blew_up);
    const double q = r.observation[13 + knee];
    c.peak_speed = std::max(c.peak_speed, std::abs(q - last) / config.episode.control_tick);
    if (c.time_to_bend < 0 && q > 1.6) c.time_to_bend = r.info.time;
    last = q;
    const double tau = env.JointTorques()[knee];
    EXPECT_LE(std::abs(tau), config.ServoFor("LKneePitch").max_torque + 1e-9);
  }
  return c;
}

// Measured: the cutoff line lets the knees reach ~3x the no-load speed (the explicit line
// chatters between 0 and stall torque), back-EMF braking ~1.9x. Neither holds the no-load
// speed: the driving side stays explicit in both (docs/environment.md, Actuation).
TEST(WalkingEnvTest, BackEmfBrakesAKneePastItsNoLoadSpeed) {
  const double no_load = EnvConfig{}.ServoFor("LKneePitch").no_load_speed;
  const double cutoff = KneesIntoACrouch("cutoff").peak_speed;
  const double dc = KneesIntoACrouch("dc").peak_speed;
  RecordProperty("peak_knee_speed_cutoff", std::to_string(cutoff));
  RecordProperty("peak_knee_speed_dc", std::to_string(dc));
  EXPECT_GT(cutoff, 2.5 * no_load);
  EXPECT_LT(dc, 0.7 * cutoff);
  EXPECT_GT(dc, no_load);
}

// The coupled solve at the default 2 ms step against the converged answer (0.25 ms steps; 0.1
// ms gives the same to 1%). Measured: knee peak 9.0 / 7.7 rad/s (cutoff / dc) against 9.3 /
// 7.8 converged, bend time 0.232 / 0.244 s against 0.232 / 0.244; diagonal at 2 ms: 22 / 13
// rad/s, 0.124 / 0.208 s.
TEST(WalkingEnvTest, CoupledServoSolveAt2msMatchesFineSteps) {
  for (const char* line : {"cutoff", "dc"}) {
    const Crouch coupled = KneesIntoACrouch(line, ServoSolve::kCoupled);
    const Crouch fine = KneesIntoACrouch(line, ServoSolve::kCoupled, 0.00025);
    const Crouch diagonal = KneesIntoACrouch(line);
    RecordProperty(std::string("peak_knee_speed_coupled_") + line, coupled.peak_speed);
    RecordProperty(std::string("peak_knee_speed_fine_") + line, fine.peak_speed);
    EXPECT_NEAR(coupled.peak_speed, fine.peak_speed, 0.08 * fine.peak_speed) << line;
    EXPECT_NEAR(coupled.time_to_bend, fine.time_to_bend, 0.02) << line;
    EXPECT_GT(std::abs(diagonal.peak_speed - fine.peak_speed), 0.3 * fine.peak_speed) << line;
  }
}

// The coupled solve's Newton start (last step's torques) must not carry over episodes.
TEST(WalkingEnvTest, CoupledServoSolveIsDeterministicAcrossResets) {
  EnvConfig config;
  config.servo_solve = ServoSolve::kCoupled;
  config.noise.target_stddev = 0.005;
  WalkingEnv env(config);
  auto walk = [&env] {
    env.Reset(3);
    std::vector<double> action = env.JointAngles();
    std::vector<double> o;
    for (int k = 0; k < 40; ++k) {
      action[Index(env, "LKneePitch")] = 0.5 + 0.4 * std::sin(0.3 * k);
      o = env.Step(action).observation;
    }
    return o;
  };
  const std::vector<double> first = walk();
  EXPECT_EQ(walk(), first);
}

TEST(WalkingEnvTest, ServoSolveNamesParse) {
  EXPECT_EQ(ParseServoSolve("diagonal"), ServoSolve::kDiagonal);
  EXPECT_EQ(ParseServoSolve("coupled"), ServoSolve::kCoupled);
  EXPECT_THROW(ParseServoSolve("full"), std::invalid_argument);
  EXPECT_EQ(EnvConfig{}.servo_solve, ServoSolve::kCoupled);  // more: env_config_test.cc
}

TEST(WalkingEnvTest, ServoLineNamesParse) {
  EXPECT_EQ(ParseServoLine("cutoff"), ServoLine::kCutoff);
  EXPECT_EQ(ParseServoLine("dc"), ServoLine::kDc);
  EXPECT_THROW(ParseServoLine("DC"), std::invalid_argument);
  EXPECT_EQ(EnvConfig{}.ServoFor("LKneePitch").line, ServoLine::kCutoff);
}

TEST(WalkingEnvTest, ResetTakesAStartPose) {
  WalkingEnv env(EnvConfig{});
  env.Reset(1);
  const double standing = env.TorsoPosition()[2];
  std::vector<double> pose = env.JointAngles();
  const int knee = Index(env, "LKneePitch"), rknee = Index(env, "RKneePitch");
  const int hip = Index(env, "LHipPitch"), rhip = Index(env, "RHipPitch");
  const int ankle = Index(env, "LAnklePitch"), rankle = Index(env, "RAnklePitch");
  pose[knee] = pose[rknee] = 1.0;  // a crouch with the feet parallel to the torso
  pose[hip] = pose[rhip] = -0.5;
  pose[ankle] = pose[rankle] = -0.5;
  env.Reset(1, pose);
  EXPECT_NEAR(env.JointAngles()[knee], 1.0, 0.05);
  EXPECT_LT(env.TorsoPosition()[2], standing - 0.02);  // crouched
  const std::vector<double> hold = env.JointAngles();
  for (int k = 0; k < 40; ++k) env.Step(hold);
  EXPECT_FALSE(env.info().fell);
  EXPECT_THROW(env.Reset(1, std::vector<double>(3, 0.0)), std::invalid_argument);
}

TEST(WalkingEnvTest, JointLimitsHoldWhenCommandedFarBeyondThem) {
  WalkingEnv env(EnvConfig{});
  env.Reset(1);
  const int n = static_cast<int>(env.ActuatedJoints().size());
  // The stops are stiff springs (50x the servo gain), evaluated implicitly: a fast arm, or an
  // ankle roll under the fallen robot, overshoots by up to ~0.06 rad (a known limitation).
  for (double sign : {1.0, -1.0}) {
    std::vector<double> action(n, sign * 10.0);
    for (int k = 0; k < 40 && !env.done(); ++k) {
      ASSERT_FALSE(env.Step(action).info.blew_up);
      const auto q = env.JointAngles();
      for (int j = 0; j < n; ++j) {
        EXPECT_GE(q[j], env.LowerLimits()[j] - 0.08) << env.ActuatedJoints()[j];
        EXPECT_LE(q[j], env.UpperLimits()[j] + 0.08) << env.ActuatedJoints()[j];
      }
    }
    env.Reset(1);
  }
}

std::vector<TorsoSample> SwayEpisode(WalkingEnv& env, uint64_t seed, int ticks) {
  env.Reset(seed);
  std::vector<double> action = env.JointAngles();
  const int hip = Index(env, "LHipRoll");
  for (int k = 0; k < ticks && !env.done(); ++k) {
    action[hip] = 0.1 * std::sin(0.2 * k);
    env.Step(action);
  }
  return env.torso_trajectory();
}

TEST(WalkingEnvTest, ResetGivesABitIdenticalSecondEpisode) {
  WalkingEnv env(EnvConfig{});
  const auto first = SwayEpisode(env, 5, 120);
  const auto second = SwayEpisode(env, 5, 120);
  ASSERT_EQ(first.size(), second.size());
  for (size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(first[k].x, second[k].x);
    EXPECT_EQ(first[k].y, second[k].y);
    EXPECT_EQ(first[k].z, second[k].z);
  }
}

TEST(WalkingEnvTest, NoiseIsSeededAndOffMeansIdenticalSeeds) {
  EnvConfig noisy;
  noisy.noise.target_stddev = 0.01;
  noisy.noise.initial_joint_stddev = 0.01;
  noisy.noise.friction_rel_stddev = 0.05;
  WalkingEnv env(noisy);
  const auto a = SwayEpisode(env, 1, 80);
  const auto b = SwayEpisode(env, 1, 80);
  const auto c = SwayEpisode(env, 2, 80);
  EXPECT_EQ(a.back().x, b.back().x);
  EXPECT_NE(a.back().x, c.back().x);
  WalkingEnv quiet(EnvConfig{});
  EXPECT_EQ(SwayEpisode(quiet, 1, 80).back().x, SwayEpisode(quiet, 2, 80).back().x);
}

TEST(WalkingEnvTest, RewardsSumToTheScore) {
  WalkingEnv env(EnvConfig{});
  env.Reset(1);
  std::vector<double> action = env.JointAngles();
  double sum = 0;
  for (int k = 0; k < 100 && !env.done(); ++k) sum += env.Step(action).reward;
  EXPECT_NEAR(1.0 + sum, env.Score(), 1e-9);
  EXPECT_NEAR(env.Score(), PaperScore(env.ticks(), env.dx(), env.dy()), 1e-12);
}

TEST(WalkingEnvTest, PaperScoreFormula) {
  EXPECT_DOUBLE_EQ(PaperScore(0, 0, 0), 1.0);
  EXPECT_DOUBLE_EQ(PaperScore(600, 0, 0), 16.0);
  // 8.1 m straight ahead in 15 s: 1 + 15 + 81 + 162 = 259, the paper's ~260.
  EXPECT_DOUBLE_EQ(PaperScore(600, 8.1, 0), 259.0);
  EXPECT_DOUBLE_EQ(PaperScore(300, -3, 4), 1 + 7.5 + 50);  // backwards earns no x bonus
}

TEST(WalkingEnvTest, RandomActionsWithinLimitsGiveNoNan) {
  WalkingEnv env(EnvConfig{});
  std::mt19937_64 rng(7);
  int ticks = 0;
  while (ticks < 1000) {
    env.Reset(ticks);
    while (!env.done() && ticks < 1000) {
      std::vector<double> action(env.ActuatedJoints().size());
      for (size_t j = 0; j < action.size(); ++j) {
        std::uniform_real_distribution<double> u(env.LowerLimits()[j], env.UpperLimits()[j]);
        action[j] = u(rng);
      }
      const StepResult r = env.Step(action);
      ++ticks;
      EXPECT_FALSE(r.info.blew_up);
      for (double v : r.observation) ASSERT_TRUE(std::isfinite(v));
    }
  }
}

TEST(WalkingEnvTest, BadTargetsAreHeldNotPropagated) {
  WalkingEnv env(EnvConfig{});
  env.Reset(1);
  std::vector<double> action(env.ActuatedJoints().size(), std::nan(""));
  const StepResult r = env.Step(action);
  EXPECT_FALSE(r.info.blew_up);
  for (double v : r.observation) EXPECT_TRUE(std::isfinite(v));
}

// Simbody's own integrators (integrator.method other than semi_implicit_euler) run the same
// episode; the environment once read their state through itself and recursed forever.
TEST(WalkingEnvTest, SimbodyIntegratorsStandTheRobot) {
  for (const char* method : {"semi_explicit_euler", "rk3"}) {
    SCOPED_TRACE(method);
    EnvConfig config;
    config.integrator.method = method;
    config.integrator.step = 0.0005;
    config.episode.time_limit = 0.5;
    WalkingEnv env(config);
    const std::vector<double> start = env.Reset(1).observation;
    EXPECT_GT(start[2], 0.3);  // the torso stands after settling
    const std::vector<double> hold = env.JointAngles();
    while (!env.done()) env.Step(hold);
    EXPECT_EQ(env.info().end_reason, "time_limit");
    EXPECT_FALSE(env.info().fell);
    EXPECT_NEAR(env.SimulatedSeconds(), config.episode.settle_time + 0.5, 1e-9);
    EXPECT_NEAR(env.TorsoPosition()[2], start[2], 0.01);
  }
}

}  // namespace
}  // namespace walkopt
