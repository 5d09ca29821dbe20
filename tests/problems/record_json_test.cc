// A run record's and an evaluation's one JSON form (problems/record_json.h).
#include "problems/record_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace walkopt {
namespace {

using nlohmann::json;

RunRecord CourseRun() {
  RunRecord r;
  r.seed = 18446744073709551557ull;  // above 2^63: a signed field would refuse it
  r.duration_s = 12.5;
  r.dx = 3.25;
  r.dy = -0.125;
  r.distance = std::hypot(r.dx, r.dy);
  r.vx = r.dx / r.duration_s;
  r.fell = true;
  r.end_reason = "fall";
  r.score = 41.5;
  r.along = 3.5;
  r.switches = {{1.5, 0.75, "up", 0.087}, {6.0, 2.5, "flat", 0.0}};
  return r;
}

TEST(RecordJsonTest, ARunReadsBackFieldForField) {
  const RunRecord r = CourseRun();
  const RunRecord back = json::parse(json(r).dump()).get<RunRecord>();
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.duration_s, r.duration_s);
  EXPECT_EQ(back.dx, r.dx);
  EXPECT_EQ(back.dy, r.dy);
  EXPECT_EQ(back.distance, r.distance);
  EXPECT_EQ(back.vx, r.vx);
  EXPECT_EQ(back.fell, r.fell);
  EXPECT_EQ(back.blew_up, r.blew_up);
  EXPECT_EQ(back.end_reason, r.end_reason);
  EXPECT_EQ(back.score, r.score);
  EXPECT_EQ(back.along, r.along);
  EXPECT_EQ(back.completed, r.completed);
  ASSERT_EQ(back.switches.size(), 2u);
  EXPECT_EQ(back.switches[1].gait, "flat");
  EXPECT_EQ(back.switches[0].slope, 0.087);
  EXPECT_EQ(json(back), json(r));
}

TEST(RecordJsonTest, APlainRunHasNeitherCourseNorLibraryKeys) {
  RunRecord r = CourseRun();
  r.along = 0;
  r.switches.clear();
  const json j = r;
  EXPECT_FALSE(j.contains("along"));
  EXPECT_FALSE(j.contains("completed"));
  EXPECT_FALSE(j.contains("switches"));
  EXPECT_EQ(j.size(), 10u);
  // A course run that passed the finish keeps its fields even at along 0.
  r.completed = true;
  EXPECT_TRUE(json(r).contains("along"));
}

TEST(RecordJsonTest, NonFiniteNumbersTravelAsText) {
  RunRecord r = CourseRun();
  r.dx = std::numeric_limits<double>::quiet_NaN();
  r.score = -std::numeric_limits<double>::infinity();
  const json j = r;
  EXPECT_EQ(j.at("dx"), "nan");
  EXPECT_EQ(j.at("score"), "-inf");
  const RunRecord back = json::parse(j.dump()).get<RunRecord>();
  EXPECT_TRUE(std::isnan(back.dx));
  EXPECT_EQ(back.score, -std::numeric_limits<double>::infinity());
}

TEST(RecordJsonTest, AFileShowsTheNamedFieldsOfTheSameForm) {
  const RunRecord r = CourseRun();
  const json all = r;
  const json some = RunJson(r, {"dx", "score", "completed"});
  EXPECT_EQ(some.size(), 3u);
  EXPECT_EQ(some.at("dx"), all.at("dx"));
  EXPECT_EQ(some.at("score"), all.at("score"));
  EXPECT_EQ(some.at("completed"), false);  // named, so present though to_json leaves it out
  EXPECT_EQ(RunJson(RunRecord(), {"switches"}).at("switches"), json::array());
}

TEST(RecordJsonTest, OptionalFieldsMayBeAbsent) {
  const json j = {{"duration_s", 2.0}, {"dx", 3.0},        {"dy", 4.0},        {"vx", 1.5},
                  {"fell", false},     {"blew_up", false}, {"end_reason", ""}, {"score", 10.0}};
  const RunRecord r = j.get<RunRecord>();
  EXPECT_EQ(r.seed, 0u);
  EXPECT_EQ(r.distance, 5.0);  // from dx and dy
  EXPECT_EQ(r.along, 0.0);
  EXPECT_TRUE(r.switches.empty());
}

TEST(RecordJsonTest, ErrorsNameTheKeyInsideTheRecord) {
  json j = CourseRun();
  j.erase("score");
  try {
    (void)j.get<RunRecord>();
    FAIL() << "a run without a score was read";
  } catch (const RecordJsonError& e) {
    EXPECT_EQ(e.key(), "score");
    EXPECT_EQ(e.problem(), "missing");
  }
  json record = EvaluationRecord();
  record["runs"] = json::array({CourseRun()});
  record["runs"][0]["switches"][1]["gait"] = 3;
  try {
    (void)record.get<EvaluationRecord>();
    FAIL() << "a switch with a numeric gait was read";
  } catch (const RecordJsonError& e) {
    EXPECT_EQ(e.key(), "runs[0].switches[1].gait");
    EXPECT_EQ(e.problem(), "expected a string");
  }
}

TEST(RecordJsonTest, AnEvaluationRecordReadsBack) {
  EvaluationRecord r;
  r.fitness = std::numeric_limits<double>::infinity();
  r.runs = {CourseRun(), RunRecord()};
  r.residuals = {1.0, std::numeric_limits<double>::quiet_NaN()};
  r.error = "genome has 3 genes, expected 4";
  const json j = r;
  EXPECT_FALSE(j.contains("objectives"));  // one objective: the key stays out
  const EvaluationRecord back = json::parse(j.dump()).get<EvaluationRecord>();
  EXPECT_EQ(back.fitness, r.fitness);
  ASSERT_EQ(back.runs.size(), 2u);
  EXPECT_EQ(back.runs[0].seed, r.runs[0].seed);
  ASSERT_EQ(back.residuals.size(), 2u);
  EXPECT_TRUE(std::isnan(back.residuals[1]));
  EXPECT_EQ(back.error, r.error);
  r.objectives = {1.5, -2.0};
  EXPECT_EQ(json(r).at("objectives"), json::array({1.5, -2.0}));
  EXPECT_EQ(json(r).get<EvaluationRecord>().objectives, r.objectives);
}

}  // namespace
}  // namespace walkopt
