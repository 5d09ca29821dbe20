#include "optimizers/ga_operators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

TEST(GaBlxTest, IntervalIsMinMaxWidenedByAlphaTimesDistance) {
  EXPECT_EQ(BlxInterval(1.0, 3.0, 0.5), std::make_pair(0.0, 4.0));
  EXPECT_EQ(BlxInterval(3.0, 1.0, 0.5), std::make_pair(0.0, 4.0));
  EXPECT_EQ(BlxInterval(-2.0, -2.0, 0.5), std::make_pair(-2.0, -2.0));
  EXPECT_EQ(BlxInterval(0.0, 1.0, 0.0), std::make_pair(0.0, 1.0));
}

TEST(GaBlxTest, ChildGenesFillTheIntervalUniformlyAndIndependently) {
  Rng rng(3);
  const Vector mom = {1.0, 10.0, 5.0}, dad = {3.0, 6.0, 5.0};
  double lo0 = 1e9, hi0 = -1e9, lo1 = 1e9, hi1 = -1e9, sum0 = 0, sq0 = 0, cov = 0;
  constexpr int kDraws = 200000;
  for (int k = 0; k < kDraws; ++k) {
    const Vector c = BlxCrossover(mom, dad, 0.5, rng);
    lo0 = std::min(lo0, c[0]);
    hi0 = std::max(hi0, c[0]);
    lo1 = std::min(lo1, c[1]);
    hi1 = std::max(hi1, c[1]);
    sum0 += c[0];
    sq0 += (c[0] - 2) * (c[0] - 2);
    cov += (c[0] - 2) * (c[1] - 8);
    ASSERT_EQ(c[2], 5.0);  // equal parents: d = 0
  }
  // [min - 0.5 d, max + 0.5 d]: [0, 4] and [4, 12], reached at both ends and never passed.
  EXPECT_GE(lo0, 0.0);
  EXPECT_LT(lo0, 0.001);
  EXPECT_LE(hi0, 4.0);
  EXPECT_GT(hi0, 3.999);
  EXPECT_GE(lo1, 4.0);
  EXPECT_LT(lo1, 4.002);
  EXPECT_LE(hi1, 12.0);
  EXPECT_GT(hi1, 11.998);
  EXPECT_NEAR(sum0 / kDraws, 2.0, 0.01);
  EXPECT_NEAR(sq0 / kDraws, 16.0 / 12.0, 0.01);  // uniform variance w^2 / 12
  EXPECT_NEAR(cov / kDraws, 0.0, 0.02);          // genes drawn independently
}

TEST(GaBlxTest, TwoChildrenOfTheSameParentsDiffer) {
  Rng rng(5);
  const Vector mom = {0.0, 0.0}, dad = {1.0, 1.0};
  EXPECT_NE(BlxCrossover(mom, dad, 0.5, rng), BlxCrossover(mom, dad, 0.5, rng));
}

TEST(GaMutationTest, EachGeneMutatesWithProbabilityP) {
  Rng rng(8);
  const Bounds wide = testing::Box(10, -1e9, 1e9);
  const Vector stddev(10, 1.0);
  int64_t mutated = 0, changed = 0;
  double sq = 0;
  constexpr int kGenomes = 40000;
  for (int k = 0; k < kGenomes; ++k) {
    Vector x(10, 0.0);
    const int m = GaussianMutation(x, wide, 0.05, stddev, rng);
    mutated += m;
    for (double v : x) {
      if (v != 0.0) ++changed;
      sq += v * v;
    }
  }
  // 400000 genes: binomial sd of the rate 0.00034.
  EXPECT_NEAR(static_cast<double>(mutated) / (10.0 * kGenomes), 0.05, 0.002);
  EXPECT_EQ(changed, mutated);
  EXPECT_NEAR(sq / mutated, 1.0, 0.03);  // N(old, 1.0): the step's variance
}

TEST(GaMutationTest, MutatedGenesAreClampedOthersLeftAlone) {
  Rng rng(9);
  const Bounds unit = testing::Box(2, 0.0, 1.0);
  const Vector stddev = {10.0, 10.0};
  int at_bound = 0;
  for (int k = 0; k < 5000; ++k) {
    // Gene 1 starts outside (as a BLX child may); it stays there unless mutated.
    Vector x = {0.5, 1.7};
    GaussianMutation(x, unit, 0.5, stddev, rng);
    EXPECT_GE(x[0], 0.0);
    EXPECT_LE(x[0], 1.0);
    EXPECT_TRUE(x[1] == 1.7 || (x[1] >= 0.0 && x[1] <= 1.0)) << x[1];
    if (x[0] == 0.0 || x[0] == 1.0) ++at_bound;
  }
  EXPECT_GT(at_bound, 2000);  // stddev 10 on a unit range: most mutations clamp
}

TEST(GaMutationTest, ZeroProbabilityTouchesNothing) {
  Rng rng(1);
  Vector x = {0.3, 0.4};
  EXPECT_EQ(GaussianMutation(x, testing::Box(2, 0, 1), 0.0, {1.0, 1.0}, rng), 0);
  EXPECT_EQ(x, (Vector{0.3, 0.4}));
}

double Mean(const Vector& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }

TEST(GaLinearScalingTest, PrescaleKeepsAverageAndSetsMaxToMultiplierTimesAverage) {
  // raw 1, 2, 3, 4, 10: avg 4, max 10; min 1 > (1.2 * 4 - 10) / 0.2 = -26, so no stretching.
  const LinearScalingCoefficients k = LinearScalingPrescale(10, 4, 1, 1.2);
  EXPECT_DOUBLE_EQ(k.a, 0.2 * 4 / 6);
  EXPECT_DOUBLE_EQ(k.b, 4 * (10 - 1.2 * 4) / 6);
  const Vector scaled = LinearScaling({1, 2, 3, 4, 10}, 1.2);
  EXPECT_NEAR(Mean(scaled), 4.0, 1e-12);
  EXPECT_NEAR(*std::max_element(scaled.begin(), scaled.end()), 1.2 * 4.0, 1e-12);
  EXPECT_TRUE(std::is_sorted(scaled.begin(), scaled.end()));
}

TEST(GaLinearScalingTest, StretchesToZeroMinimumWhenMinWouldGoNegative) {
  // c = 2, raw 1, 10, 10, 10: avg 7.75, (2 * 7.75 - 10) / 1 = 5.5 >= min 1: stretch.
  const LinearScalingCoefficients k = LinearScalingPrescale(10, 7.75, 1, 2.0);
  EXPECT_DOUBLE_EQ(k.a, 7.75 / 6.75);
  EXPECT_DOUBLE_EQ(k.b, -1 * 7.75 / 6.75);
  const Vector scaled = LinearScaling({1, 10, 10, 10}, 2.0);
  EXPECT_NEAR(scaled[0], 0.0, 1e-12);
  EXPECT_NEAR(Mean(scaled), 7.75, 1e-12);
}

TEST(GaLinearScalingTest, EqualPopulationIsLeftAsIs) {
  EXPECT_EQ(LinearScaling({3, 3, 3}, 1.2), (Vector{3, 3, 3}));
}

TEST(GaLinearScalingTest, NegativeRawFitnessIsShiftedToZeroMinimumFirst) {
  // The framework minimises: raw fitness is -objective, negative for the sphere.
  EXPECT_EQ(LinearScaling({-5, -3, -1}, 1.2), LinearScaling({0, 2, 4}, 1.2));
  const Vector s = LinearScaling({-5, -3, -1}, 1.2);
  EXPECT_GT(s[2], s[1]);
  EXPECT_GE(s[0], 0.0);
}

TEST(GaLinearScalingTest, FailedEvaluationsGetZeroAndStayOutOfTheStatistics) {
  const double inf = std::numeric_limits<double>::infinity();
  const Vector s = LinearScaling({-inf, 1, 2, 3}, 1.2);
  const Vector t = LinearScaling({1, 2, 3}, 1.2);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(Vector(s.begin() + 1, s.end()), t);
  EXPECT_EQ(LinearScaling({-inf, -inf}, 1.2), (Vector{0, 0}));
}

TEST(GaRouletteTest, SelectsInProportionToWeight) {
  Rng rng(21);
  const Vector weights = {1, 2, 3, 4};
  std::vector<int> counts(4, 0);
  constexpr int kDraws = 100000;
  for (int k = 0; k < kDraws; ++k) ++counts[RouletteWheelSelect(weights, rng)];
  double chi2 = 0;
  for (int i = 0; i < 4; ++i) {
    const double expected = kDraws * weights[i] / 10.0;
    chi2 += (counts[i] - expected) * (counts[i] - expected) / expected;
  }
  EXPECT_LT(chi2, 16.27);  // chi-square, 3 degrees of freedom, p = 0.001
}

TEST(GaRouletteTest, ZeroWeightIsNeverChosenAndAllZeroIsUniform) {
  Rng rng(22);
  for (int k = 0; k < 10000; ++k) EXPECT_NE(RouletteWheelSelect({1, 0, 1}, rng), 1u);
  std::vector<int> counts(3, 0);
  for (int k = 0; k < 30000; ++k) ++counts[RouletteWheelSelect({0, 0, 0}, rng)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(GaTournamentTest, BestOfSizeDrawsWins) {
  Rng rng(23);
  const Vector objectives = {0, 1, 2, 3};  // index 0 is best
  int best = 0;
  constexpr int kDraws = 100000;
  for (int k = 0; k < kDraws; ++k) best += TournamentSelect(objectives, 3, rng) == 0;
  EXPECT_NEAR(static_cast<double>(best) / kDraws, 1 - std::pow(0.75, 3), 0.01);
  int worst = 0;
  for (int k = 0; k < kDraws; ++k) worst += TournamentSelect(objectives, 1, rng) == 3;
  EXPECT_NEAR(static_cast<double>(worst) / kDraws, 0.25, 0.01);  // size 1: uniform
}

}  // namespace
}  // namespace walkopt
