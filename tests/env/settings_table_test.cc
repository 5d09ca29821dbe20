// The env settings' one table (env/settings_table.h): what it reads it writes back, what it
// checks it checks for settings built in code too, and every refusal names the file and key.
#include "env/settings_table.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "env/env_config.h"
#include "tests/env/env_yaml.h"

namespace walkopt::env_test {
namespace {

std::string Written(const EnvConfig& c) { return YAML::Dump(WriteEnvConfig(c)); }

// Written out and read back, a config is the same config, for each section of the table.
TEST(SettingsTableTest, WhatItWritesReadsBackTheSame) {
  for (const char* yaml :
       {"{}",
        "{servo_line: dc, servo_kp_scale: 0.7, servo: {LKneePitch: {kp: 61.5, kd: 0.2}}, "
        "initial_pose: {LKneePitch: 0.3}, gravity: 9.8, contact: {mu_static: 0.8, "
        "friction_model: regularized}, episode: {control_tick: 0.02, start_pose: gait, "
        "ramp_backwards_rule: off}, noise: {push_stddev: 1.5}, terrain: {type: ramp, "
        "ramp_angle_deg: 3.5}}",
        "{integrator: {method: rk3, step: 0.002}, terrain: {type: course, course: valley}}",
        "{engine: mujoco, mujoco: {solref: [-7500, -15], solimp: [0.01, 0.02, 0.001], cone: "
        "elliptic, impratio: 10, noslip_iterations: 3}}",
        "{engine: bullet, profile: {name: vrep_nao, servo_max_speed: 4.5, friction: 0.7, body: "
        "datasheet, clamp_targets: true}, bullet: {step: 0.005, iterations: 50, split_impulse: "
        "false}}"}) {
    SCOPED_TRACE(yaml);
    const EnvConfig first = Parse(yaml);
    const std::string text = Written(first);
    const EnvConfig again = Parse(text);
    EXPECT_EQ(Written(again), text);
    EXPECT_EQ(EnvSettingsTable<nlohmann::json>(again), EnvSettingsTable<nlohmann::json>(first));
  }
  const EnvConfig vrep = Parse("{profile: {name: vrep_nao, servo_max_speed: 4.5}}");
  EXPECT_EQ(Parse(Written(vrep)).ServoFor("LKneePitch").max_speed, 4.5);
  EXPECT_EQ(Parse(Written(vrep)).episode.settle_time, 0.75);  // the profile's, not written
}

TEST(SettingsTableTest, PrintsEverySectionWithItsDefaults) {
  const nlohmann::json j = EnvSettingsTable<nlohmann::json>(EnvConfig{});
  EXPECT_EQ(j["engine"], "simbody");
  EXPECT_EQ(j["servo_solve"], "coupled");
  EXPECT_EQ(j["contact"]["stiffness"], 5.0e3);
  EXPECT_EQ(j["integrator"]["step"], 0.001);
  EXPECT_EQ(j["episode"]["time_limit"], 15.0);
  EXPECT_EQ(j["mujoco"]["solimp"].size(), 5u);
  EXPECT_EQ(j["bullet"]["iterations"], 100);
  EXPECT_EQ(j["profile"]["name"], "datasheet");
  EXPECT_EQ(j["servo"]["LKneePitch"]["max_torque"], 8.505);
}

// The table's bounds and conditions hold for settings built in code, by the same key paths.
TEST(SettingsTableTest, ChecksSettingsBuiltInCode) {
  EXPECT_FALSE(CheckSettings(EnvConfig{}).failed());
  ContactSettings contact;
  contact.mu_dynamic = 0.9;  // above mu_static
  EXPECT_EQ(CheckSettings(contact).key, "mu_dynamic");
  EnvConfig c;
  c.integrator.step = 0.02;
  const SettingFailure f = CheckSettings(c);
  EXPECT_EQ(f.key, "integrator.step");
  EXPECT_EQ(f.what, "must be in (0, 0.01] s");
  c = EnvConfig{};
  c.engine = "mujoco";
  c.servo_solve = ServoSolve::kDiagonal;
  EXPECT_EQ(CheckEnvCombination(c).key, "env.servo_solve");
  c.servo_solve = ServoSolve::kCoupled;
  c.terrain.type = "course";  // MuJoCo builds a course as boxes
  EXPECT_FALSE(CheckEnvCombination(c).failed());
  c.mujoco.solref = {0.0001, 1.0};  // under two steps
  EXPECT_EQ(CheckEnvCombination(c).key, "env.mujoco.solref[0]");
}

TEST(SettingsTableTest, RefusalsNameTheFileAndKeyPath) {
  EXPECT_EQ(ErrorOf("{episode: {control_tick: 0.5}}"),
            "e.yaml: env.episode.control_tick: must be in [0.001, 0.2] s");
  EXPECT_EQ(ErrorOf("{episode: {time_limit: -1}}"),
            "e.yaml: env.episode.time_limit: must be >= 0 s (0 = no time limit)");
  EXPECT_EQ(ErrorOf("{contact: {stifness: 1}}"),
            "e.yaml: env.contact.stifness: unknown key (did you mean 'stiffness'?)");
  EXPECT_EQ(ErrorOf("{contact: {mu_static: 0.4}}"),
            "e.yaml: env.contact.mu_dynamic: must be in [0, mu_static]");
  EXPECT_EQ(ErrorOf("{servo_line: DC}"),
            "e.yaml: env.servo_line: must be cutoff or dc, got 'DC' (did you mean 'dc'?)");
  EXPECT_NE(ErrorOf("{integrator: {method: rk5}}")
                .find("e.yaml: env.integrator.method: must be semi_implicit_euler, "),
            std::string::npos);
  EXPECT_EQ(ErrorOf("{servo: {LKneePitch: {kp: -1}}}"),
            "e.yaml: env.servo.LKneePitch.kp: must be >= 0");
  EXPECT_EQ(ErrorOf("{servo_solve: diagonal, servo: {LKneePitch: {law: velocity, speed_gain: 20, "
                    "max_speed: 3}}}"),
            "e.yaml: env.servo.LKneePitch.law: velocity needs servo_solve coupled");
  EXPECT_EQ(ErrorOf("{noise: {push_stddev: -1}}"), "e.yaml: env.noise.push_stddev: must be >= 0");
  // The walking problem's layout: terrain, episode and noise beside env.
  try {
    ParseEnvConfigSections(
        ConfigReader(YAML::Load("{episode: {fall_drop: 0}}"), "p.yaml", "problem"));
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "p.yaml: problem.episode.fall_drop: must be > 0");
  }
}

TEST(SettingsTableTest, BoundsSayWhatTheyAllow) {
  EXPECT_EQ(Bound::Above(0).Describe(), "must be > 0");
  EXPECT_EQ(Bound::In(-0.1, 0).Unit("m").Describe(), "must be in [-0.1, 0] m");
  EXPECT_EQ(Bound::Open(0, 1).Describe(), "must be in (0, 1)");
  EXPECT_TRUE(Bound::In(1e-4, 0.025).OrZero().Holds(0));
  EXPECT_FALSE(Bound::In(1e-4, 0.025).Holds(0));
  EXPECT_FALSE(Bound::AtLeast(0).Holds(std::nan("")));
}

}  // namespace
}  // namespace walkopt::env_test
