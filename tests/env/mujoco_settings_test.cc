// env.mujoco: MuJoCo's contact parameters reach MuJoCo's solver, and bad ones are refused with
// a one-line message naming the key.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "base/config_reader.h"
#include "env/env_config.h"
#include "env/walking_env.h"
#include "tests/env/env_yaml.h"

namespace walkopt {
namespace {

using env_test::ErrorOf;
using env_test::Parse;

TEST(MujocoSettingsTest, DefaultsAreMujocosOwn) {
  const MujocoSettings m = Parse("{}").mujoco;
  EXPECT_EQ(m.solref, (std::vector<double>{0.02, 1.0}));
  EXPECT_EQ(m.solimp, (std::vector<double>{0.9, 0.95, 0.001, 0.5, 2.0}));
  EXPECT_EQ(m.cone, "pyramidal");
  EXPECT_EQ(m.impratio, 1.0);
  EXPECT_EQ(m.noslip_iterations, 0);
}

TEST(MujocoSettingsTest, ReadsEveryKey) {
  const MujocoSettings m = Parse(
                               "{mujoco: {solref: [-7500, -15], solimp: [0.01, 0.02, 0.001], "
                               "cone: elliptic, impratio: 10, noslip_iterations: 5}}")
                               .mujoco;
  EXPECT_EQ(m.solref, (std::vector<double>{-7500, -15}));
  EXPECT_EQ(m.solimp, (std::vector<double>{0.01, 0.02, 0.001, 0.5, 2.0}));
  EXPECT_EQ(m.cone, "elliptic");
  EXPECT_EQ(m.impratio, 10.0);
  EXPECT_EQ(m.noslip_iterations, 5);
}

TEST(MujocoSettingsTest, BadValuesNameTheirKey) {
  EXPECT_EQ(ErrorOf("{mujoco: {solref: [0.02]}}"),
            "e.yaml: env.mujoco.solref: expected [timeconst, dampratio] or [-stiffness, "
            "-damping], got 1 numbers");
  EXPECT_EQ(ErrorOf("{mujoco: {solref: [0.02, -1]}}"),
            "e.yaml: env.mujoco.solref: expected both > 0 ([timeconst, dampratio]) or "
            "stiffness < 0 and damping <= 0");
  // Under two steps MuJoCo would raise it silently; the step is the config's.
  EXPECT_EQ(ErrorOf("{integrator: {step: 0.002}, mujoco: {solref: [0.003, 1]}}"),
            "e.yaml: env.mujoco.solref[0]: time constant must be >= 2 steps (0.004000 s)");
  EXPECT_EQ(ErrorOf("{mujoco: {solimp: [0.9, 1.2, 0.001]}}"),
            "e.yaml: env.mujoco.solimp[1]: must be in (0, 1)");
  EXPECT_EQ(ErrorOf("{mujoco: {solimp: [0.9, 0.95]}}"),
            "e.yaml: env.mujoco.solimp: expected [dmin, dmax, width] or [dmin, dmax, width, "
            "midpoint, power]");
  EXPECT_EQ(ErrorOf("{mujoco: {cone: round}}"),
            "e.yaml: env.mujoco.cone: must be pyramidal or elliptic, got 'round'");
  EXPECT_EQ(ErrorOf("{mujoco: {impratio: 0.5}}"),
            "e.yaml: env.mujoco.impratio: must be in [1, 1000]");
  EXPECT_EQ(ErrorOf("{mujoco: {noslip_iterations: -1}}"),
            "e.yaml: env.mujoco.noslip_iterations: must be in [0, 1000]");
  EXPECT_NE(ErrorOf("{mujoco: {solrefs: [0.02, 1]}}").find("env.mujoco.solrefs"),
            std::string::npos);
}

// The robot's standing height after the settle, on MuJoCo with `mujoco` settings.
double StandHeight(const std::string& mujoco) {
  WalkingEnv env(Parse("{engine: mujoco, mujoco: " + mujoco + "}"));
  return env.Facts().stand_torso_height_m;
}

TEST(MujocoSettingsTest, TheSettingsReachMujocosSolver) {
  const double defaults = StandHeight("{}");
  EXPECT_EQ(StandHeight("{solref: [0.02, 1], solimp: [0.9, 0.95, 0.001, 0.5, 2]}"), defaults);
  // The Simbody-matched spring-damper (docs/engines.md), impedance near 0: the robot sinks
  // about as far as on Simbody's compliant spheres, 1.1 mm below MuJoCo's default.
  const double soft = StandHeight("{solref: [-2400, -4.8], solimp: [0.01, 0.01, 0.001]}");
  EXPECT_LT(soft, defaults - 0.0008);
  EXPECT_GT(soft, defaults - 0.003);
  // Elliptic cones change the standing solve's friction, by a fraction of a millimetre.
  const double elliptic = StandHeight("{cone: elliptic, impratio: 10, noslip_iterations: 3}");
  EXPECT_NE(elliptic, defaults);
  EXPECT_NEAR(elliptic, defaults, 0.001);
}

}  // namespace
}  // namespace walkopt
