#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "study/run/statistics.h"

namespace walkopt {
namespace {

TEST(BenchStatsTest, QuantilesInterpolateLikeNumpy) {
  // numpy.percentile([4, 1, 3, 2], [0, 25, 50, 75, 100]) = 1, 1.75, 2.5, 3.25, 4.
  const std::vector<double> v = {4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(Quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(Quantile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(Median({5, 1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(Median({7}), 7.0);
  EXPECT_TRUE(std::isnan(Median({})));
  const Quartiles q = ComputeQuartiles({10, 20, 30, 40, 50});
  EXPECT_DOUBLE_EQ(q.q1, 20);
  EXPECT_DOUBLE_EQ(q.median, 30);
  EXPECT_DOUBLE_EQ(q.q3, 40);
}

TEST(BenchStatsTest, QuantileOfInfiniteValuesIsInfiniteNotNan) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Median({1, inf, inf}), inf);
  EXPECT_EQ(Quantile({1, 2, inf}, 0.75), inf);
}

TEST(BenchStatsTest, BoxStatsUseTukeyWhiskers) {
  // q1 = 2, q3 = 4, IQR = 2: fences at -1 and 7, so 100 is an outlier.
  const BoxStats box = ComputeBoxStats({3, 1, 100, 2, 4});
  EXPECT_EQ(box.count, 5);
  EXPECT_DOUBLE_EQ(box.quartiles.q1, 2);
  EXPECT_DOUBLE_EQ(box.quartiles.median, 3);
  EXPECT_DOUBLE_EQ(box.quartiles.q3, 4);
  EXPECT_DOUBLE_EQ(box.whisker_low, 1);
  EXPECT_DOUBLE_EQ(box.whisker_high, 4);
  ASSERT_EQ(box.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(box.outliers[0], 100);
}

TEST(BenchStatsTest, EvaluationsToTargetIsTheFirstTracePointAtOrBelowIt) {
  const std::vector<TracePoint> trace = {{1, 10.0}, {5, 1.0}, {20, 1e-9}};
  EXPECT_EQ(EvaluationsToTarget(trace, 1e-8), 20);
  EXPECT_EQ(EvaluationsToTarget(trace, 1.0), 5);
  EXPECT_EQ(EvaluationsToTarget(trace, 100.0), 1);
  EXPECT_FALSE(EvaluationsToTarget(trace, 1e-10).has_value());
  EXPECT_FALSE(EvaluationsToTarget({}, 1.0).has_value());
}

TEST(BenchStatsTest, AverageRunningTimeFollowsCoco) {
  // Two successes (100 and 300 evaluations) and a failure that spent 1000:
  // (100 + 300 + 1000) / 2 = 700.
  const std::vector<RunLength> runs = {{500, 100}, {1000, std::nullopt}, {400, 300}};
  EXPECT_DOUBLE_EQ(AverageRunningTime(runs), 700.0);
  EXPECT_DOUBLE_EQ(SuccessRate(runs), 2.0 / 3.0);
  // With every run successful, aRT is the mean evaluations to target.
  EXPECT_DOUBLE_EQ(AverageRunningTime({{9, 10}, {9, 30}}), 20.0);
  const std::vector<RunLength> failures = {{1000, std::nullopt}, {800, std::nullopt}};
  EXPECT_EQ(AverageRunningTime(failures), std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(SuccessRate(failures), 0.0);
  EXPECT_EQ(AverageRunningTime({}), std::numeric_limits<double>::infinity());
}

TEST(BenchStatsTest, EcdfCountsFractionOfAllRunsAtEachSuccess) {
  const std::vector<RunLength> runs = {{1000, 100}, {1000, 300}, {1000, std::nullopt}, {1000, 100}};
  const std::vector<EcdfPoint> ecdf = Ecdf(runs);
  ASSERT_EQ(ecdf.size(), 2u);
  EXPECT_EQ(ecdf[0].evaluations, 100);
  EXPECT_DOUBLE_EQ(ecdf[0].fraction, 0.5);
  EXPECT_EQ(ecdf[1].evaluations, 300);
  EXPECT_DOUBLE_EQ(ecdf[1].fraction, 0.75);
  EXPECT_TRUE(Ecdf({{10, std::nullopt}}).empty());
}

TEST(BenchStatsTest, LogEvaluationGridRunsFromOneToTheBudget) {
  EXPECT_EQ(LogEvaluationGrid(1000, 4), (std::vector<int64_t>{1, 10, 100, 1000}));
  EXPECT_EQ(LogEvaluationGrid(1, 60), (std::vector<int64_t>{1}));
  EXPECT_TRUE(LogEvaluationGrid(0, 60).empty());
  // Small budgets: rounding collapses neighbours, which are kept once.
  const std::vector<int64_t> grid = LogEvaluationGrid(400, 60);
  ASSERT_GE(grid.size(), 2u);
  EXPECT_LE(grid.size(), 60u);
  EXPECT_EQ(grid.front(), 1);
  EXPECT_EQ(grid.back(), 400);
  EXPECT_TRUE(std::adjacent_find(grid.begin(), grid.end(), std::greater_equal<int64_t>()) ==
              grid.end());
}

TEST(BenchStatsTest, ConvergenceIsTheMedianOfStepTracesAtEachGridPoint) {
  // Three seeds' best-so-far (improvements only); seed b starts at 3, seed c at 8.
  const std::vector<std::vector<TracePoint>> traces = {
      {{1, 10.0}, {5, 4.0}, {20, 1.0}},
      {{3, 8.0}, {10, 2.0}},
      {{8, 6.0}, {30, 0.5}},
  };
  const std::vector<ConvergencePoint> c = Convergence(traces, {1, 2, 3, 5, 8, 10, 20, 30, 100});
  ASSERT_EQ(c.size(), 9u);
  const struct {
    int64_t evaluation;
    int runs;
    double median, min, max;
  } expected[] = {
      {1, 1, 10, 10, 10},   // only a has a value: b and c are left out
      {2, 1, 10, 10, 10},   // a carried flat between improvements
      {3, 2, 9, 8, 10},     // a 10, b 8
      {5, 2, 6, 4, 8},      // a 4, b 8
      {8, 3, 6, 4, 8},      // a 4, b 8, c 6
      {10, 3, 4, 2, 6},     // a 4, b 2, c 6
      {20, 3, 2, 1, 6},     // a 1, b 2, c 6
      {30, 3, 1, 0.5, 2},   // a 1, b 2, c 0.5
      {100, 3, 1, 0.5, 2},  // past every run's last improvement
  };
  for (size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(c[i].evaluation, expected[i].evaluation) << i;
    EXPECT_EQ(c[i].runs, expected[i].runs) << i;
    EXPECT_DOUBLE_EQ(c[i].median, expected[i].median) << i;
    EXPECT_DOUBLE_EQ(c[i].min, expected[i].min) << i;
    EXPECT_DOUBLE_EQ(c[i].max, expected[i].max) << i;
  }
}

TEST(BenchStatsTest, ConvergenceDropsGridPointsBeforeAnyRunHasAValue) {
  const std::vector<std::vector<TracePoint>> traces = {{{3, 8.0}}, {{8, 6.0}}, {}};
  const std::vector<ConvergencePoint> c = Convergence(traces, {1, 2, 3, 8});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].evaluation, 3);
  EXPECT_EQ(c[0].runs, 1);
  EXPECT_DOUBLE_EQ(c[0].median, 8.0);
  EXPECT_EQ(c[1].evaluation, 8);
  EXPECT_EQ(c[1].runs, 2);  // the empty trace never counts
  EXPECT_DOUBLE_EQ(c[1].median, 7.0);
  EXPECT_TRUE(Convergence({}, {1, 10}).empty());
  EXPECT_TRUE(Convergence({{}, {}}, {1, 10}).empty());
}

}  // namespace
}  // namespace walkopt
