#include <gtest/gtest.h>

#include <random>
#include <set>

#include "env/walking_env.h"

namespace walkopt {
namespace {

TEST(EnvSpacesTest, TheSpacesDescribeTheObservationAndTheAction) {
  WalkingEnv env(EnvConfig{});
  const BoxSpace& obs = env.ObservationSpace();
  const BoxSpace& act = env.ActionSpace();
  const auto& joints = env.ActuatedJoints();
  const int n = static_cast<int>(joints.size());
  ASSERT_EQ(obs.size(), env.ObservationSize());
  ASSERT_EQ(obs.size(), 13 + 2 * n + 2);
  ASSERT_EQ(obs.low.size(), obs.names.size());
  ASSERT_EQ(obs.high.size(), obs.names.size());
  EXPECT_EQ(std::set<std::string>(obs.names.begin(), obs.names.end()).size(), obs.names.size());
  EXPECT_EQ(obs.names[3], "torso_qw");
  EXPECT_EQ(obs.names[13], "q_" + joints[0]);
  EXPECT_EQ(obs.names[13 + n], "u_" + joints[0]);
  EXPECT_EQ(obs.names.back(), "contact_right_n");
  ASSERT_EQ(act.size(), n);
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(act.names[i], "target_" + joints[i]);
    EXPECT_EQ(act.low[i], env.LowerLimits()[i]);
    EXPECT_EQ(act.high[i], env.UpperLimits()[i]);
  }
}

TEST(EnvSpacesTest, ResetAndStepStayInsideTheDeclaredObservationSpace) {
  WalkingEnv env(EnvConfig{});
  const BoxSpace& obs = env.ObservationSpace();
  const BoxSpace& act = env.ActionSpace();
  const ResetResult reset = env.Reset(5);
  EXPECT_EQ(reset.info.ticks, 0);
  EXPECT_EQ(reset.info.time, 0.0);
  EXPECT_EQ(reset.info.end_reason, "");
  auto check = [&](const std::vector<double>& o, int tick) {
    ASSERT_EQ(static_cast<int>(o.size()), obs.size());
    for (int i = 0; i < obs.size(); ++i) {
      EXPECT_GE(o[i], obs.low[i]) << obs.names[i] << " at tick " << tick;
      EXPECT_LE(o[i], obs.high[i]) << obs.names[i] << " at tick " << tick;
    }
  };
  check(reset.observation, 0);
  std::mt19937_64 rng(11);
  for (int tick = 1; tick <= 80 && !env.done(); ++tick) {  // random targets: it stumbles, falls
    std::vector<double> targets(act.size());
    for (int i = 0; i < act.size(); ++i) {
      targets[i] = std::uniform_real_distribution<double>(act.low[i], act.high[i])(rng);
    }
    check(env.Step(targets).observation, tick);
  }
}

}  // namespace
}  // namespace walkopt
