// `study env info` end to end: the model facts and the physical settings a result depends on.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

TEST(EnvInfoCliTest, PrintsTheModelAndTheSettingsOfAConfig) {
  const CliResult plain = RunStudyCli("env info");
  ASSERT_EQ(plain.code, 0) << plain.err;
  const nlohmann::json j = nlohmann::json::parse(plain.out);
  EXPECT_EQ(j["bodies"], 13);
  EXPECT_EQ(j["degrees_of_freedom"], 18);
  EXPECT_EQ(j["settings"]["servo_line"], "cutoff");
  EXPECT_EQ(j["settings"]["servo_solve"], "coupled");
  EXPECT_EQ(j["settings"]["episode"]["start_pose"], "initial");
  EXPECT_EQ(j["settings"]["contact"]["mu_static"], 0.5);
  // Every actuated joint's servo, from the table.
  EXPECT_EQ(j["settings"]["servo"].size(), j["actuated_joints"].size());
  EXPECT_EQ(j["settings"]["servo"]["LKneePitch"]["law"], "position");
  EXPECT_FALSE(j["settings"].contains("bullet"));

  TempDir tmp;
  const std::string file = (tmp.path() / "s.yaml").string();
  WriteFile(file,
            "study: s\nseed: 1\nproblem: {type: walking, "
            "env: {servo_line: dc, servo_solve: coupled}, "
            "episode: {start_pose: gait}, terrain: {type: ramp}}\n"
            "optimizer: {name: random}\nbudget: {max_evaluations: 1}\n");
  const CliResult configured = RunStudyCli("env info " + Quote(file));
  ASSERT_EQ(configured.code, 0) << configured.err;
  const nlohmann::json c = nlohmann::json::parse(configured.out);
  EXPECT_EQ(c["settings"]["servo_line"], "dc");
  EXPECT_EQ(c["settings"]["servo_solve"], "coupled");
  EXPECT_EQ(c["settings"]["episode"]["start_pose"], "gait");
  EXPECT_EQ(c["settings"]["terrain"]["type"], "ramp");
}

}  // namespace
}  // namespace walkopt::study_test
