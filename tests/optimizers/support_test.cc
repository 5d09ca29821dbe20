// The small shared pieces: state encoding, bound reflection, the loop evaluator.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "optimizers/bound_repair.h"
#include "optimizers/loop_evaluator.h"
#include "optimizers/state_json.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

TEST(StateJsonTest, NonFiniteValuesSurviveATextRoundTrip) {
  const double inf = std::numeric_limits<double>::infinity();
  const Vector v = {1.0 / 3.0, -inf, inf, 1e-300, -0.0};
  const Vector back = VectorFromJson(nlohmann::json::parse(VectorToJson(v).dump()));
  ASSERT_EQ(back.size(), v.size());
  for (size_t i = 0; i < v.size(); ++i) EXPECT_EQ(back[i], v[i]);
  EXPECT_TRUE(std::isnan(DoubleFromJson(nlohmann::json::parse(DoubleToJson(NAN).dump()))));
  EXPECT_THROW(DoubleFromJson("lots"), std::invalid_argument);
}

TEST(StateJsonTest, BoundsAreChecked) {
  EXPECT_NO_THROW(CheckBounds({{0, 1}, {1, 1}}));
  EXPECT_THROW(CheckBounds({{0}, {1, 2}}), std::invalid_argument);
  EXPECT_THROW(CheckBounds({{}, {}}), std::invalid_argument);
  EXPECT_THROW(CheckBounds({{2}, {1}}), std::invalid_argument);
  EXPECT_THROW(CheckBounds({{0}, {INFINITY}}), std::invalid_argument);
}

TEST(BoundRepairTest, ReflectFoldsBackInside) {
  EXPECT_DOUBLE_EQ(Reflect(1.2, 0, 1), 0.8);
  EXPECT_DOUBLE_EQ(Reflect(-0.25, 0, 1), 0.25);
  EXPECT_DOUBLE_EQ(Reflect(2.25, 0, 1), 0.25);  // past both ends
  EXPECT_DOUBLE_EQ(Reflect(0.5, 0, 1), 0.5);
  EXPECT_DOUBLE_EQ(Reflect(3.0, 2, 2), 2.0);
  EXPECT_DOUBLE_EQ(Reflect(INFINITY, 0, 1), 1.0);
}

TEST(LoopEvaluatorTest, TruncatesToTheBudgetAndTracksTheBest) {
  testing::RecordingObjective sphere(testing::ShiftedSphere);
  Budget budget;
  budget.max_evaluations = 5;
  LoopEvaluator e(sphere, budget, nullptr, 2);
  EXPECT_EQ(e.Evaluate({{0.0}, {1.234}, {2.0}}).size(), 3u);
  EXPECT_FALSE(e.stopped());
  EXPECT_EQ(e.Evaluate({{5.0}, {6.0}, {7.0}}).size(), 2u);
  EXPECT_EQ(e.reason(), StopReason::kMaxEvaluations);
  EXPECT_TRUE(e.Evaluate({{1.0}}).empty());
  EXPECT_EQ(sphere.evaluations, 5);
  EXPECT_EQ(e.best().x, Vector{1.234});
  const OptimizeResult r = e.Finish("x", 3, StopReason::kConverged, "");
  EXPECT_EQ(r.stop_reason, StopReason::kMaxEvaluations);
  EXPECT_EQ(r.generations, 3);  // 2 + 2 + the tail of 1
}

TEST(LoopEvaluatorTest, ExceptionsBecomeFailuresAndNanBecomesInf) {
  testing::RecordingObjective nan([](const Vector&) { return NAN; });
  LoopEvaluator e(nan, Budget{}, nullptr, 10);
  EXPECT_EQ(e.Evaluate({{1.0}}).at(0), std::numeric_limits<double>::infinity());
  nan.throw_after = 1;
  EXPECT_TRUE(e.Evaluate({{1.0}}).empty());
  EXPECT_EQ(e.reason(), StopReason::kFailure);
  EXPECT_EQ(e.message(), "objective exploded at evaluation 1");
}

TEST(LoopEvaluatorTest, ObserverStopAndTargetAreFlags) {
  testing::RecordingObjective sphere(testing::ShiftedSphere);
  testing::StoppingObserver observer(2);
  LoopEvaluator e(sphere, Budget{}, &observer, 1);
  e.Evaluate({{0.0}});
  EXPECT_FALSE(e.stopped());
  e.Evaluate({{0.0}});
  EXPECT_EQ(e.reason(), StopReason::kStoppedByCaller);

  Budget budget;
  budget.target = 0.5;
  LoopEvaluator t(sphere, budget, nullptr, 1);
  t.Evaluate({{0.0}, {1.0}});
  EXPECT_EQ(t.reason(), StopReason::kTargetReached);
}

TEST(OptimizeResultTest, BriefReportIsOneLineWithTheReasonAndCount) {
  OptimizeResult r;
  r.stop_reason = StopReason::kMaxEvaluations;
  r.evaluations = 120;
  EXPECT_EQ(r.BriefReport(), "max_evaluations after 120 evaluations");
  r.stop_reason = StopReason::kConverged;
  r.message = "nlopt: XTOL_REACHED";
  EXPECT_EQ(r.BriefReport(), "converged (nlopt: XTOL_REACHED) after 120 evaluations");
}

}  // namespace
}  // namespace walkopt
