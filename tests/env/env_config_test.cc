#include "env/env_config.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "base/config_reader.h"

namespace walkopt {
namespace {

EnvConfig Parse(const std::string& yaml) {
  return ParseEnvConfig(ConfigReader(YAML::Load(yaml), "e.yaml", "env"));
}

// The default physics is the converged one: the coupled servo solve at 1 ms
// (docs/environment.md, Actuation). Configs of the diagonal 2 ms physics pin it.
TEST(EnvConfigTest, DefaultPhysicsIsTheCoupledSolveAt1ms) {
  EXPECT_EQ(EnvConfig{}.servo_solve, ServoSolve::kCoupled);
  EXPECT_EQ(EnvConfig{}.integrator.step, 0.001);
  EXPECT_EQ(EnvConfig{}.integrator.method, "semi_implicit_euler");
  const EnvConfig pinned = Parse("{servo_solve: diagonal, integrator: {step: 0.002}}");
  EXPECT_EQ(pinned.servo_solve, ServoSolve::kDiagonal);
  EXPECT_EQ(pinned.integrator.step, 0.002);
}

// The coupled solve lives in walkopt's stepper: choosing one of Simbody's integrators without
// naming a solve gets the diagonal one; asking for coupled with it is a config error.
TEST(EnvConfigTest, SimbodyIntegratorsTakeTheDiagonalSolve) {
  EXPECT_EQ(Parse("{integrator: {method: rk3}}").servo_solve, ServoSolve::kDiagonal);
  try {
    Parse("{servo_solve: coupled, integrator: {method: rk3}}");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("env.servo_solve"), std::string::npos) << e.what();
  }
}

TEST(EnvConfigTest, ServoSolveNamesRoundTrip) {
  for (ServoSolve s : {ServoSolve::kDiagonal, ServoSolve::kCoupled}) {
    EXPECT_EQ(ParseServoSolve(ServoSolveName(s)), s);
  }
}

}  // namespace
}  // namespace walkopt
