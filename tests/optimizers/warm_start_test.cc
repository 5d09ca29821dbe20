// Optimizer::SetStartPoint: every optimizer that has a start point begins where it is told.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "optimizers/registry.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

using testing::Box;
using testing::RecordingObjective;
using testing::ShiftedSphere;

const Vector kStart = {1.25, -2.5, 0.75, 3.0, -0.5};

std::vector<Vector> FirstPoints(const std::string& name, std::optional<Vector> start,
                                nlohmann::json params = nlohmann::json::object()) {
  auto optimizer = MakeOptimizer(name, params);
  optimizer->SetStartPoint(std::move(start));
  optimizer->Initialize(Box(5, -5.0, 5.0), 3);
  RecordingObjective objective(ShiftedSphere);
  Budget budget;
  budget.max_evaluations = 12;
  optimizer->Minimize(objective, budget, nullptr);
  return objective.points;
}

bool Contains(const std::vector<Vector>& points, const Vector& x) {
  return std::find(points.begin(), points.end(), x) != points.end();
}

class StartPointEvaluatedTest : public ::testing::TestWithParam<std::string> {};

// The methods that evaluate their start point (NLopt's local methods, Ceres, the GA's first
// member, random search's first candidate) evaluate exactly the warm start.
TEST_P(StartPointEvaluatedTest, EvaluatesTheStartPoint) {
  nlohmann::json params = nlohmann::json::object();
  if (GetParam() == "ga") params["population"] = 10;
  const std::vector<Vector> with = FirstPoints(GetParam(), kStart, params);
  EXPECT_TRUE(Contains(with, kStart)) << GetParam();
  const std::vector<Vector> without = FirstPoints(GetParam(), std::nullopt, params);
  EXPECT_FALSE(Contains(without, kStart)) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Methods, StartPointEvaluatedTest,
                         ::testing::Values("ga", "random", "turbo", "nlopt:LN_BOBYQA",
                                           "nlopt:LN_NELDERMEAD", "nlopt:LN_SBPLX", "ceres:lsq",
                                           "ceres:lbfgs"),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return s;
                         });

TEST(CmaesWarmStart, FirstGenerationIsCentredOnTheStart) {
  // sigma0 0.01 of the range (0.1 here): the first samples lie within a few tenths of the start.
  const std::vector<Vector> points = FirstPoints("cmaes", kStart, {{"sigma0", 0.01}});
  ASSERT_FALSE(points.empty());
  for (const Vector& x : points) {
    for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], kStart[i], 0.6) << "coordinate " << i;
  }
}

TEST(WarmStart, IsClampedIntoTheBounds) {
  const std::vector<Vector> points = FirstPoints("nlopt:LN_BOBYQA", Vector{9, -9, 0, 0, 0});
  ASSERT_FALSE(points.empty());
  EXPECT_EQ(points.front(), (Vector{5, -5, 0, 0, 0}));
}

TEST(WarmStart, SurvivesSaveAndLoadOfRandomSearch) {
  auto a = MakeOptimizer("random", {{"batch_size", 4}});
  a->SetStartPoint(kStart);
  a->Initialize(Box(5, -5.0, 5.0), 3);
  const nlohmann::json state = a->SaveState();
  auto b = MakeOptimizer("random", {{"batch_size", 4}});
  b->SetStartPoint(kStart);
  b->LoadState(state);
  EXPECT_EQ(a->AsAskTell()->Ask(4), b->AsAskTell()->Ask(4));
}

}  // namespace
}  // namespace walkopt
