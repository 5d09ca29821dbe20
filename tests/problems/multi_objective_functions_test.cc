#include "problems/multi_objective_functions.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "problems/registry.h"

namespace walkopt {
namespace {

constexpr double kPi = std::numbers::pi;

std::string ConfigErrorOf(const std::string& yaml) {
  try {
    MakeProblem(ConfigReader(YAML::Load(yaml), "s.yaml").Child("problem"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// The 2-objective hypervolume of `points` by a staircase sweep, independent of the grid the
// problem integrates on.
double StaircaseHypervolume(std::vector<std::pair<double, double>> points, double r1, double r2) {
  std::sort(points.begin(), points.end());
  std::vector<std::pair<double, double>> front;  // f1 rising, f2 falling
  for (const auto& p : points) {
    if (p.first < r1 && p.second < r2 && (front.empty() || p.second < front.back().second)) {
      front.push_back(p);
    }
  }
  double area = 0;
  for (size_t i = 0; i < front.size(); ++i) {
    const double next = i + 1 < front.size() ? front[i + 1].first : r1;
    area += (next - front[i].first) * (r2 - front[i].second);
  }
  return area;
}

TEST(MultiObjectiveFunctionTest, ZdtOnTheirFronts) {
  for (const std::string name : {"zdt1", "zdt2", "zdt3"}) {
    auto f = MultiObjectiveFunction::Create(name, 10, 2);
    EXPECT_EQ(f->NumObjectives(), 2);
    for (double t : {0.0, 0.25, 0.5, 1.0}) {
      std::vector<double> x(10, 0.0);
      x[0] = t;
      const EvaluationRecord r = f->Evaluate(x, 7);
      ASSERT_TRUE(r.error.empty()) << r.error;
      ASSERT_EQ(r.objectives.size(), 2u);
      EXPECT_EQ(r.fitness, r.objectives[0]);
      EXPECT_DOUBLE_EQ(r.objectives[0], t);
      double front = name == "zdt2" ? 1 - t * t : 1 - std::sqrt(t);
      if (name == "zdt3") front -= t * std::sin(10 * kPi * t);
      EXPECT_NEAR(r.objectives[1], front, 1e-12) << name << " at " << t;
    }
    // Off the front (g > 1) the second objective is worse at the same first.
    std::vector<double> off(10, 0.5);
    off[0] = 0.25;
    EXPECT_GT(f->Evaluate(off, 0).objectives[1], 1 - std::sqrt(0.25) - 0.25);
  }
}

TEST(MultiObjectiveFunctionTest, KnownFrontHypervolumes) {
  // Closed forms against (1.1, 1.1): the strip r2 - front(f1) over [0, 1] plus (r1 - 1) r2.
  EXPECT_NEAR(*MultiObjectiveFunction::Create("zdt1", 5, 2)->KnownFrontHypervolume(),
              1.1 - 1.0 / 3 + 0.1 * 1.1, 1e-6);
  EXPECT_NEAR(*MultiObjectiveFunction::Create("zdt2", 5, 2)->KnownFrontHypervolume(),
              1.1 - 2.0 / 3 + 0.1 * 1.1, 1e-6);
  // zdt3's front is the non-dominated part of its curve: compare with a dense sample of it.
  std::vector<std::pair<double, double>> samples;
  for (int i = 0; i <= 200000; ++i) {
    const double t = i / 200000.0;
    samples.emplace_back(t, 1 - std::sqrt(t) - t * std::sin(10 * kPi * t));
  }
  const double zdt3 = *MultiObjectiveFunction::Create("zdt3", 5, 2)->KnownFrontHypervolume();
  EXPECT_NEAR(zdt3, StaircaseHypervolume(samples, 1.1, 1.1), 1e-4);
  EXPECT_GT(zdt3, 1.0);  // the front dips below 0, to about -0.77
  // dtlz2: the box minus the unit ball's orthant.
  EXPECT_NEAR(*MultiObjectiveFunction::Create("dtlz2", 12, 3)->KnownFrontHypervolume(),
              1.331 - kPi / 6, 1e-12);
  EXPECT_NEAR(*MultiObjectiveFunction::Create("dtlz2", 12, 2, {2.0, 1.5})->KnownFrontHypervolume(),
              3.0 - kPi / 4, 1e-12);
  // A reference inside the orthant has no closed form here.
  EXPECT_FALSE(MultiObjectiveFunction::Create("dtlz2", 12, 2, {0.5, 2.0})->KnownFrontHypervolume());
}

TEST(MultiObjectiveFunctionTest, Dtlz2FrontIsTheUnitSphere) {
  auto f = MultiObjectiveFunction::Create("dtlz2", 7, 3);
  std::vector<double> x(7, 0.5);
  x[0] = 0.3;
  x[1] = 0.8;
  const std::vector<double> v = f->Values(x);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_NEAR(v[0] * v[0] + v[1] * v[1] + v[2] * v[2], 1.0, 1e-12);
  EXPECT_NEAR(v[2], std::sin(0.3 * kPi / 2), 1e-12);
  x[5] = 1.0;  // g = 0.25
  const std::vector<double> w = f->Values(x);
  EXPECT_NEAR(std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]), 1.25, 1e-12);
}

TEST(MultiObjectiveFunctionTest, BadGenomesAreWorstInEveryObjective) {
  auto f = MultiObjectiveFunction::Create("zdt1", 4, 2);
  const EvaluationRecord nan = f->Evaluate({0.1, NAN, 0, 0}, 0);
  EXPECT_FALSE(nan.error.empty());
  EXPECT_EQ(nan.objectives, std::vector<double>(2, f->WorstFitness()));
  EXPECT_EQ(f->Evaluate({0.1}, 0).objectives.size(), 2u);
  // Out of the box zdt1 takes the square root of a negative number: worst there, not NaN.
  const EvaluationRecord out = f->Evaluate({-1, 0, 0, 0}, 0);
  for (double v : out.objectives) EXPECT_TRUE(std::isfinite(v));
}

TEST(MultiObjectiveFunctionTest, ConstructorChecks) {
  EXPECT_THROW(MultiObjectiveFunction::Create("zdt1", 1, 2), std::invalid_argument);
  EXPECT_THROW(MultiObjectiveFunction::Create("zdt1", 5, 3), std::invalid_argument);
  EXPECT_THROW(MultiObjectiveFunction::Create("dtlz2", 2, 3), std::invalid_argument);
  EXPECT_THROW(MultiObjectiveFunction::Create("zdt1", 5, 2, {1.0}), std::invalid_argument);
  EXPECT_THROW(MultiObjectiveFunction::Create("zdt9", 5, 2), std::invalid_argument);
}

TEST(MultiObjectiveFunctionTest, FromAStudyConfig) {
  auto p = MakeProblem(ConfigReader(YAML::Load("problem: {type: dtlz2, dimension: 8, "
                                               "objectives: 4, reference_point: [2, 2, 2, 2]}"),
                                    "s.yaml")
                           .Child("problem"));
  EXPECT_EQ(p->NumObjectives(), 4);
  EXPECT_EQ(p->Dimension(), 8);
  EXPECT_EQ(p->ReferencePoint(), std::vector<double>(4, 2.0));
  EXPECT_EQ(
      MakeProblem(ConfigReader(YAML::Load("problem: {type: zdt2}"), "s.yaml").Child("problem"))
          ->ReferencePoint(),
      std::vector<double>(2, 1.1));
  EXPECT_EQ(ConfigErrorOf("problem: {type: zdt1, reference_point: [1, 2, 3]}"),
            "s.yaml: problem.reference_point: has 3 values; the problem has 2 objectives");
  EXPECT_NE(ConfigErrorOf("problem: {type: zdt1, dimension: 1}").find("problem.dimension"),
            std::string::npos);
  EXPECT_NE(ConfigErrorOf("problem: {type: dtlz2, objectives: 1}").find("problem.objectives"),
            std::string::npos);
  EXPECT_NE(ConfigErrorOf("problem: {type: zdt1, objectives: 3}").find("problem.objectives"),
            std::string::npos);
  EXPECT_NE(ConfigErrorOf("problem: {type: zdt1, noise_stddev: 1}").find("noise_stddev"),
            std::string::npos);
}

}  // namespace
}  // namespace walkopt
