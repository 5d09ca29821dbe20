#include "problems/noisy_problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "problems/test_functions.h"

namespace walkopt {
namespace {

std::unique_ptr<NoisyProblem> NoisySphere(double stddev) {
  return std::make_unique<NoisyProblem>(TestFunction::Create("sphere", 3), stddev);
}

const std::vector<double> kX = {1, 2, 3};  // sphere value 14

TEST(NoisyProblemTest, ReproduciblePerSeedAndDifferentBetweenSeeds) {
  auto p = NoisySphere(0.5);
  const double a = p->Evaluate(kX, 7).fitness;
  EXPECT_EQ(p->Evaluate(kX, 7).fitness, a);
  EXPECT_EQ(p->Clone()->Evaluate(kX, 7).fitness, a);
  EXPECT_NE(p->Evaluate(kX, 8).fitness, a);
  EXPECT_NE(p->Evaluate(kX, 0).fitness, p->Evaluate(kX, 1).fitness);
  EXPECT_EQ(a, 14 + 0.5 * NoisyProblem::StandardNormal(7));
  EXPECT_NE(a, 14.0);
}

TEST(NoisyProblemTest, NoiseHasTheRequestedMeanAndStddev) {
  auto p = NoisySphere(2.0);
  const int n = 20000;
  double sum = 0, sum2 = 0;
  for (int s = 0; s < n; ++s) {
    const double e = p->Evaluate(kX, s).fitness - 14;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * 2.0 / std::sqrt(n));  // 4 standard errors
  EXPECT_NEAR(sd, 2.0, 0.05);
}

TEST(NoisyProblemTest, ForwardsTheInnerProblem) {
  auto p = NoisySphere(0.1);
  EXPECT_EQ(p->Name(), "sphere_noisy");
  EXPECT_EQ(p->Dimension(), 3);
  EXPECT_EQ(p->Lower(), std::vector<double>(3, -5.12));
  EXPECT_EQ(p->Upper(), std::vector<double>(3, 5.12));
  EXPECT_EQ(p->sense(), Sense::kMinimize);
  EXPECT_EQ(*p->KnownOptimum(), 0.0);
  EXPECT_EQ(p->KnownMinimizer(), std::vector<double>(3, 0.0));
  EXPECT_EQ(p->stddev(), 0.1);
  EXPECT_TRUE(p->Evaluate(kX, 3).residuals.empty());
  EXPECT_EQ(NoisySphere(0.0)->Evaluate(kX, 3).fitness, 14.0);
}

TEST(NoisyProblemTest, BadGenomesStayWorstWithoutNoise) {
  auto p = NoisySphere(1.0);
  const EvaluationRecord nan = p->Evaluate({std::nan(""), 0, 0}, 5);
  EXPECT_EQ(nan.fitness, std::numeric_limits<double>::max());
  EXPECT_FALSE(nan.error.empty());
  const EvaluationRecord size = p->Evaluate({1}, 5);
  EXPECT_EQ(size.fitness, std::numeric_limits<double>::max());
  EXPECT_EQ(size.error, "genome has 1 values, problem needs 3");
  // Out of bounds is evaluated, noise included.
  EXPECT_EQ(p->Evaluate({10, 0, 0}, 5).fitness, 100 + NoisyProblem::StandardNormal(5));
}

TEST(NoisyProblemTest, RejectsBadStddev) {
  EXPECT_THROW(NoisySphere(-1.0), std::invalid_argument);
  EXPECT_THROW(NoisySphere(std::nan("")), std::invalid_argument);
  EXPECT_THROW(NoisyProblem(nullptr, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace walkopt
