#include "problems/test_functions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace walkopt {
namespace {

constexpr double kPi = std::numbers::pi;

double Eval(const std::string& name, const std::vector<double>& x) {
  auto f = TestFunction::Create(name, static_cast<int>(x.size()));
  const EvaluationRecord r = f->Evaluate(x, 0);
  EXPECT_TRUE(r.error.empty()) << r.error;
  return r.fitness;
}

// Deterministic points spread over the box (a 64-bit LCG; no dependency on optimizers/).
std::vector<double> PointIn(const Problem& p, uint64_t& state) {
  std::vector<double> x;
  const auto lo = p.Lower(), hi = p.Upper();
  for (int i = 0; i < p.Dimension(); ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state >> 11) * 0x1.0p-53;
    x.push_back(lo[i] + u * (hi[i] - lo[i]));
  }
  return x;
}

TEST(TestFunctionTest, NamesAndCreation) {
  EXPECT_EQ(TestFunction::Names(),
            (std::vector<std::string>{"sphere", "ellipsoid", "rosenbrock", "rastrigin", "ackley",
                                      "griewank", "schwefel", "styblinski_tang"}));
  for (const auto& name : TestFunction::Names()) {
    auto f = TestFunction::Create(name, 3);
    EXPECT_EQ(f->Name(), name);
    EXPECT_EQ(f->Dimension(), 3);
    EXPECT_EQ(f->sense(), Sense::kMinimize);
  }
  try {
    TestFunction::Create("spere", 2);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sphere, ellipsoid"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TestFunction::Create("sphere", 0), std::invalid_argument);
}

TEST(TestFunctionTest, StandardBounds) {
  auto bounds = [](const std::string& name) {
    auto f = TestFunction::Create(name, 2);
    return std::make_pair(f->Lower()[1], f->Upper()[1]);
  };
  EXPECT_EQ(bounds("sphere"), std::make_pair(-5.12, 5.12));
  EXPECT_EQ(bounds("rosenbrock"), std::make_pair(-5.0, 10.0));
  EXPECT_EQ(bounds("rastrigin"), std::make_pair(-5.12, 5.12));
  EXPECT_EQ(bounds("ackley"), std::make_pair(-32.768, 32.768));
  EXPECT_EQ(bounds("griewank"), std::make_pair(-600.0, 600.0));
  EXPECT_EQ(bounds("schwefel"), std::make_pair(-500.0, 500.0));
  EXPECT_EQ(bounds("styblinski_tang"), std::make_pair(-5.0, 5.0));
}

TEST(TestFunctionTest, ValuesComputedByHand) {
  EXPECT_DOUBLE_EQ(Eval("sphere", {1, 2, 3}), 14);
  EXPECT_DOUBLE_EQ(Eval("ellipsoid", {1, 1, 1}), 1 + 1e3 + 1e6);
  EXPECT_DOUBLE_EQ(Eval("ellipsoid", {2}), 4);
  EXPECT_DOUBLE_EQ(Eval("rosenbrock", {0, 0}), 1);
  EXPECT_DOUBLE_EQ(Eval("rosenbrock", {-1, 1, 0}), 4 + 100);
  EXPECT_DOUBLE_EQ(Eval("rosenbrock", {3}), 4);
  EXPECT_NEAR(Eval("rastrigin", {1, 0.5}), 20 + (1 - 10) + (0.25 + 10), 1e-12);
  EXPECT_NEAR(Eval("ackley", {1, 1}), 20 * (1 - std::exp(-0.2)) + std::exp(1.0) - std::exp(1.0),
              1e-12);
  EXPECT_NEAR(Eval("ackley", {0.5}), 20 * (1 - std::exp(-0.1)) + std::exp(1.0) - std::exp(-1.0),
              1e-12);
  EXPECT_NEAR(Eval("griewank", {kPi, 0}), 1 + kPi * kPi / 4000 + 1, 1e-12);
  EXPECT_NEAR(Eval("schwefel", {0, 0}), 2 * 418.9829, 1e-12);
  EXPECT_NEAR(Eval("schwefel", {-1}), 418.9829 + std::sin(1.0) * -1 * -1, 1e-12);
  EXPECT_NEAR(Eval("styblinski_tang", {1, -1}), 0.5 * ((1 - 16 + 5) + (1 - 16 - 5)), 1e-12);
}

TEST(TestFunctionTest, OptimumAtMinimizerAndAboveItElsewhere) {
  for (const auto& name : TestFunction::Names()) {
    for (int n : {1, 2, 5, 10, 30}) {
      auto f = TestFunction::Create(name, n);
      ASSERT_TRUE(f->KnownOptimum().has_value());
      const double opt = *f->KnownOptimum();
      const auto xstar = f->KnownMinimizer();
      ASSERT_EQ(static_cast<int>(xstar.size()), n);
      const EvaluationRecord at = f->Evaluate(xstar, 0);
      EXPECT_NEAR(at.fitness, opt, 2e-5 * n) << name << " n=" << n;
      EXPECT_GE(at.fitness, opt) << name << " n=" << n;
      uint64_t state = 12345 + n;
      for (int k = 0; k < 200; ++k) {
        const auto x = PointIn(*f, state);
        EXPECT_GT(f->Evaluate(x, 0).fitness - opt, 0.0) << name << " n=" << n;
      }
    }
  }
}

TEST(TestFunctionTest, OptimaOfTheRoundedConstants) {
  EXPECT_EQ(*TestFunction::Create("styblinski_tang", 4)->KnownOptimum(), -39.16617 * 4);
  EXPECT_EQ(TestFunction::Create("schwefel", 2)->KnownMinimizer()[0], 420.9687);
  EXPECT_EQ(TestFunction::Create("styblinski_tang", 2)->KnownMinimizer()[1], -2.903534);
  EXPECT_EQ(TestFunction::Create("rosenbrock", 2)->KnownMinimizer()[1], 1.0);
  EXPECT_EQ(*TestFunction::Create("griewank", 2)->KnownOptimum(), 0.0);
}

TEST(TestFunctionTest, ResidualsSquareToFitnessAboveOptimum) {
  for (const auto& name : TestFunction::Names()) {
    for (int n : {1, 2, 7}) {
      auto f = TestFunction::Create(name, n);
      uint64_t state = 99 + n;
      for (int k = 0; k < 20; ++k) {
        const auto x = PointIn(*f, state);
        const EvaluationRecord r = f->Evaluate(x, 0);
        ASSERT_FALSE(r.residuals.empty()) << name;
        double sum = 0;
        for (double v : r.residuals) sum += v * v;
        EXPECT_NEAR(sum, r.fitness - *f->KnownOptimum(), 1e-9 * std::max(1.0, r.fitness))
            << name << " n=" << n;
      }
    }
  }
  // Natural residual counts.
  const std::vector<double> x5(5, 0.3);
  EXPECT_EQ(TestFunction::Create("sphere", 5)->Evaluate(x5, 0).residuals, x5);
  EXPECT_EQ(TestFunction::Create("rosenbrock", 5)->Evaluate(x5, 0).residuals.size(), 8u);
  EXPECT_EQ(TestFunction::Create("ellipsoid", 5)->Evaluate(x5, 0).residuals.size(), 5u);
  EXPECT_EQ(TestFunction::Create("ackley", 5)->Evaluate(x5, 0).residuals.size(), 1u);
}

TEST(TestFunctionTest, BadGenomesAreScoredNotThrown) {
  auto f = TestFunction::Create("sphere", 2);
  const EvaluationRecord out = f->Evaluate({10, -10}, 0);  // outside [-5.12, 5.12]
  EXPECT_EQ(out.fitness, 200);
  EXPECT_TRUE(out.error.empty());
  const EvaluationRecord nan = f->Evaluate({std::nan(""), 0}, 0);
  EXPECT_EQ(nan.fitness, std::numeric_limits<double>::max());
  EXPECT_EQ(nan.fitness, f->WorstFitness());
  EXPECT_EQ(nan.error, "genome contains a non-finite value");
  const EvaluationRecord inf = f->Evaluate({1, std::numeric_limits<double>::infinity()}, 0);
  EXPECT_EQ(inf.fitness, f->WorstFitness());
  const EvaluationRecord size = f->Evaluate({1, 2, 3}, 0);
  EXPECT_EQ(size.fitness, f->WorstFitness());
  EXPECT_EQ(size.error, "genome has 3 values, problem needs 2");
  // An overflow inside the function is also scored worst.
  const EvaluationRecord huge = f->Evaluate({1e200, 1e200}, 0);
  EXPECT_EQ(huge.fitness, f->WorstFitness());
  EXPECT_EQ(huge.error, "objective was not finite");
}

TEST(TestFunctionTest, CloneEvaluatesTheSame) {
  auto f = TestFunction::Create("rastrigin", 4);
  auto g = f->Clone();
  EXPECT_EQ(g->Name(), "rastrigin");
  EXPECT_EQ(g->Dimension(), 4);
  const std::vector<double> x = {0.1, -2, 3.3, 1};
  EXPECT_EQ(g->Evaluate(x, 1).fitness, f->Evaluate(x, 2).fitness);
  EXPECT_EQ(g->VariableNames(), (std::vector<std::string>{"x0", "x1", "x2", "x3"}));
}

}  // namespace
}  // namespace walkopt
