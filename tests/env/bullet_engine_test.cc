// The Bullet engine (env.engine: bullet) against the facts of the robot it drives: the V-REP
// robot's mass, standing still, V-REP's joint controller (its speed cap in the air, its torque
// cap when held), the sole boxes, and bit-identical episodes for any thread count.

#include "env/bullet/bullet_engine.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>
#include <thread>
#include <tuple>

#include "base/config_reader.h"
#include "env/env_config.h"
#include "env/physics_engine.h"
#include "env/urdf_model.h"
#include "env/walking_env.h"
#include "tests/env/env_yaml.h"

namespace walkopt {
namespace {

using env_test::ErrorOf;
using env_test::Parse;

EnvConfig Vrep(const std::string& profile_extra = "") {
  return Parse("{engine: bullet, profile: {name: vrep_nao" + profile_extra + "}}");
}

int JointIndex(const WalkingEnv& env, const std::string& name) {
  const std::vector<std::string>& joints = env.ActuatedJoints();
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i] == name) return static_cast<int>(i);
  }
  return -1;
}

TEST(BulletEngineTest, SeesTheSameRobotAsSimbody) {
  for (const std::string profile : {"datasheet", "vrep_nao"}) {
    WalkingEnv simbody(Parse("{profile: " + profile + "}"));
    WalkingEnv bullet(Parse("{engine: bullet, profile: " + profile + "}"));
    const ModelFacts s = simbody.Facts();
    const ModelFacts b = bullet.Facts();
    // The datasheet's 5.305 kg, V-REP's model 5.142 kg.
    EXPECT_NEAR(b.total_mass_kg, profile == "datasheet" ? 5.305 : 5.142, 0.002) << profile;
    EXPECT_NEAR(b.total_mass_kg, s.total_mass_kg, 1e-9);
    EXPECT_NEAR(b.zero_pose_torso_height_m, s.zero_pose_torso_height_m, 1e-5) << profile;
    EXPECT_EQ(b.degrees_of_freedom, s.degrees_of_freedom);
    EXPECT_EQ(b.actuated_joints, s.actuated_joints);
    // Standing after the settle: V-REP's robot by millimetres (rigid against stiff contact);
    // the datasheet's PD knees sag less on Bullet's rigid soles than on Simbody's springs.
    EXPECT_NEAR(b.stand_torso_height_m, s.stand_torso_height_m,
                profile == "datasheet" ? 0.015 : 0.005)
        << profile;
  }
}

TEST(BulletEngineTest, StartsAtThePoseItIsGiven) {
  const EnvConfig config = Vrep();
  const UrdfModel urdf = LoadUrdf(config.ResolvedUrdf());
  std::unique_ptr<PhysicsEngine> engine = MakePhysicsEngine(config, urdf);
  std::vector<double> pose = engine->initial_angles();
  for (size_t i = 0; i < pose.size(); ++i) {
    pose[i] = engine->lower()[i] + (0.3 + 0.04 * i) * (engine->upper()[i] - engine->lower()[i]);
  }
  engine->Start(pose, 1.0);
  for (size_t i = 0; i < pose.size(); ++i) {
    EXPECT_NEAR(engine->JointQ(i), pose[i], 1e-5) << engine->actuated()[i];
    EXPECT_NEAR(engine->JointU(i), 0.0, 1e-9);
  }
}

TEST(BulletEngineTest, StandsStillFor5SecondsOnItsEightSoleBoxes) {
  const EnvConfig config = Vrep();
  WalkingEnv env(config);
  env.Reset(0);
  const auto start = env.TorsoPosition();
  const std::vector<double> hold = env.JointAngles();
  std::vector<double> obs;
  for (int k = 0; k < 200; ++k) obs = env.Step(hold).observation;
  const auto end = env.TorsoPosition();
  EXPECT_FALSE(env.done());
  EXPECT_LT(std::hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]), 0.01);
  const int n = static_cast<int>(env.ActuatedJoints().size());
  EXPECT_NEAR(obs[13 + 2 * n] + obs[14 + 2 * n], 5.142 * 9.81, 1.0);  // the soles carry it

  const UrdfModel urdf = LoadUrdf(config.ResolvedUrdf());
  std::unique_ptr<PhysicsEngine> engine = MakePhysicsEngine(config, urdf);
  engine->Start(engine->initial_angles(), 1.0);
  engine->Advance(0.75);
  // Bullet (2.83 as 3.24) keeps one 4-point manifold per compound and floor pair, so a foot
  // stands on at most four points; on a rigid floor they span at least three of its boxes.
  const std::vector<int> touching = BulletTouchingSoleBoxes(*engine);
  ASSERT_EQ(touching.size(), 8u);
  EXPECT_GE(touching[0] + touching[1] + touching[2] + touching[3], 3);
  EXPECT_GE(touching[4] + touching[5] + touching[6] + touching[7], 3);
  EXPECT_NEAR(engine->FootForce(0), engine->FootForce(1), 0.3 * 5.142 * 9.81);
}

// The datasheet's PD servos on the light ankle links: taken at the start-of-step speed they
// shook the robot over within a second at a millisecond; at the end-of-step speed (rows for
// the stiff ones) it stands at any of Bullet's steps, its joints nearly still.
TEST(BulletEngineTest, TheDatasheetRobotStandsStillAtEveryStep) {
  for (const std::string step : {"0.0005", "0.001", "0.005"}) {
    WalkingEnv env(Parse("{engine: bullet, bullet: {step: " + step + "}}"));
    env.Reset(0);
    const auto start = env.TorsoPosition();
    const std::vector<double> hold = env.JointAngles();
    const int n = static_cast<int>(env.ActuatedJoints().size());
    double fastest = 0;
    std::vector<double> obs;
    for (int k = 0; k < 200 && !env.done(); ++k) {
      obs = env.Step(hold).observation;
      for (int j = 0; j < n; ++j) fastest = std::max(fastest, std::abs(obs[13 + n + j]));
    }
    const auto end = env.TorsoPosition();
    EXPECT_FALSE(env.done()) << step;
    EXPECT_LT(std::hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]), 0.01) << step;
    EXPECT_LT(fastest, 1.0) << step;  // rad/s; the start-of-step law passed 5 before falling
    EXPECT_NEAR(obs[13 + 2 * n] + obs[14 + 2 * n], 5.305 * 9.81, 0.05 * 5.305 * 9.81) << step;
  }
}

// The same law on both engines: a step of the arm's target (the torque pair, its joint soft
// against its bodies) and of a loaded hip roll's (an implicit row) tracks as on Simbody, to
// within what their different contacts leave.
TEST(BulletEngineTest, TheDatasheetServosTrackTheirTargetsAsOnSimbody) {
  for (const auto& [joint, step, tolerance] :
       {std::tuple<std::string, double, double>{"LShoulderPitch", -0.5, 0.03},
        {"LHipRoll", 0.1, 0.05}}) {
    std::vector<std::vector<double>> paths;
    for (const std::string engine : {"simbody", "bullet"}) {
      WalkingEnv env(Parse("{engine: " + engine + "}"));
      env.Reset(0);
      const int j = JointIndex(env, joint);
      std::vector<double> targets = env.JointAngles();
      targets[j] += step;
      std::vector<double> path;
      for (int k = 0; k < 8; ++k) {
        env.Step(targets);
        path.push_back(env.JointAngles()[j]);
      }
      paths.push_back(path);
    }
    for (int k = 0; k < 8; ++k) EXPECT_NEAR(paths[1][k], paths[0][k], tolerance) << joint << k;
  }
}

TEST(BulletEngineTest, AJointInTheAirRunsAtTheSpeedCap) {
  for (const double cap : {3.0, 5.0}) {
    WalkingEnv env(Vrep(", servo_max_speed: " + std::to_string(cap)));
    env.Reset(0);
    const int s = JointIndex(env, "LShoulderPitch");
    std::vector<double> targets = env.JointAngles();
    targets[s] = -1.0;  // raise the arm, from hanging (1.57)
    env.Step(targets);
    env.Step(targets);
    const StepResult r = env.Step(targets);
    const int n = static_cast<int>(env.ActuatedJoints().size());
    EXPECT_NEAR(r.observation[13 + n + s], -cap, 0.02 * cap);
  }
}

TEST(BulletEngineTest, AHeldJointPushesAtTheTorqueCap) {
  // At a 0.3 N m cap the arm cannot lift itself past where gravity needs 0.3 N m: it stalls
  // there, its motor pushing at the cap.
  WalkingEnv env(Vrep(", servo_max_torque: 0.3"));
  env.Reset(0);
  const int s = JointIndex(env, "LShoulderPitch");
  std::vector<double> targets = env.JointAngles();
  targets[s] = 0.0;  // horizontal
  for (int k = 0; k < 20; ++k) env.Step(targets);
  const double q = env.JointAngles()[s];
  EXPECT_GT(q, 0.3);
  EXPECT_LT(q, 1.5);
  EXPECT_NEAR(env.JointTorques()[s], -0.3, 0.01);
}

std::vector<BodyPoses> Episode(WalkingEnv& env, uint64_t seed) {
  env.set_record_bodies(true);
  env.Reset(seed);
  std::vector<double> targets = env.JointAngles();
  for (int k = 0; k < 60 && !env.done(); ++k) {
    targets[1] = -0.3 + 0.3 * std::sin(0.2 * k);  // swing the left hip
    env.Step(targets);
  }
  return env.body_trajectory();
}

TEST(BulletEngineTest, EpisodesAreBitIdenticalForAnyThreadCount) {
  const EnvConfig config = Parse(
      "{engine: bullet, profile: vrep_nao, noise: {initial_joint_stddev: 0.01, "
      "target_stddev: 0.005, friction_rel_stddev: 0.05}}");
  WalkingEnv env(config);
  const std::vector<BodyPoses> a = Episode(env, 5);
  const std::vector<BodyPoses> b = Episode(env, 6);
  const std::vector<BodyPoses> a_again = Episode(env, 5);
  ASSERT_GT(a.size(), 50u);
  std::vector<BodyPoses> parallel[2];
  std::thread t0([&] {
    WalkingEnv e(config);
    parallel[0] = Episode(e, 5);
  });
  std::thread t1([&] {
    WalkingEnv e(config);
    parallel[1] = Episode(e, 6);
  });
  t0.join();
  t1.join();
  ASSERT_EQ(a.size(), a_again.size());
  ASSERT_EQ(a.size(), parallel[0].size());
  ASSERT_EQ(b.size(), parallel[1].size());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].poses, a_again[k].poses);
    EXPECT_EQ(a[k].poses, parallel[0][k].poses);
  }
  for (size_t k = 0; k < b.size(); ++k) EXPECT_EQ(b[k].poses, parallel[1][k].poses);
  EXPECT_NE(a.back().poses, b.back().poses);  // the seed matters
}

TEST(BulletEngineTest, WalksTheRampAndACourse) {
  for (const std::string terrain :
       {"{type: ramp, ramp_start_x: 0.3}", "{type: course, course: hill}"}) {
    WalkingEnv env(Parse("{engine: bullet, profile: vrep_nao, terrain: " + terrain + "}"));
    env.Reset(0);
    EXPECT_FALSE(env.done()) << terrain;
    const std::vector<double> hold = env.JointAngles();
    for (int k = 0; k < 40; ++k) env.Step(hold);
    EXPECT_FALSE(env.done()) << terrain;
    EXPECT_NEAR(env.TorsoPosition()[2], 0.333, 0.01) << terrain;
  }
}

TEST(BulletEngineConfigTest, BadSettingsNameTheirKey) {
  EXPECT_EQ(Parse("{engine: bullet}").engine, "bullet");
  EXPECT_EQ(Parse("{engine: bullet, bullet: {iterations: 50}}").bullet.iterations, 50);
  EXPECT_EQ(ErrorOf("{engine: bullet, bullet: {iterations: 0}}"),
            "e.yaml: env.bullet.iterations: must be in [1, 10000]");
  EXPECT_EQ(ErrorOf("{engine: bullet, bullet: {step: 0.1}}"),
            "e.yaml: env.bullet.step: must be in [0.0001, 0.025] s (0: by servo law)");
  EXPECT_EQ(ErrorOf("{engine: bullet, bullet: {contact_erp: 2}}"),
            "e.yaml: env.bullet.contact_erp: must be in [0, 1]");
  EXPECT_NE(ErrorOf("{engine: bullet, bullet: {iteration: 5}}").find("env.bullet.iteration"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{engine: bullet, bullet: {split_impulse: maybe}}").find("split_impulse"),
            std::string::npos);
}

}  // namespace
}  // namespace walkopt
