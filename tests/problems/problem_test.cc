#include "problems/problem.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

namespace walkopt {
namespace {

// A problem whose evaluation throws for x[0] > 0, as a simulator error would.
class ThrowingProblem : public Problem {
 public:
  std::string Name() const override { return "throwing"; }
  int Dimension() const override { return 1; }
  std::vector<double> Lower() const override { return {-1}; }
  std::vector<double> Upper() const override { return {1}; }
  Sense sense() const override { return Sense::kMinimize; }
  std::unique_ptr<Problem> Clone() const override { return std::make_unique<ThrowingProblem>(); }

 protected:
  EvaluationRecord DoEvaluate(const std::vector<double>& x, uint64_t) override {
    if (x[0] > 0) throw std::runtime_error("servo exploded");
    EvaluationRecord r;
    r.fitness = x[0] * x[0];
    return r;
  }
};

TEST(ProblemTest, AnExceptionInOneEvaluationIsAScoredFailureWithItsMessage) {
  ThrowingProblem p;
  const EvaluationRecord bad = p.Evaluate({0.5}, 1);
  EXPECT_EQ(bad.fitness, p.WorstFitness());
  EXPECT_EQ(bad.error, "evaluation failed: servo exploded");
  const EvaluationRecord good = p.Evaluate({-0.5}, 1);
  EXPECT_EQ(good.fitness, 0.25);
  EXPECT_TRUE(good.error.empty());
}

}  // namespace
}  // namespace walkopt
