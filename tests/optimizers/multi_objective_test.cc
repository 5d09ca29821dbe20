// Multi-objective optimisation: the Pareto archive and hypervolume on sets whose values are
// known, and pagmo's multi-objective algorithms on ZDT1 and ZDT2, whose fronts are known
// (f2 = 1 - sqrt(f1) and 1 - f1^2 for f1 in [0, 1]: hypervolumes 2/3 and 1/3 up to (1, 1)).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "optimizers/pareto.h"
#include "optimizers/registry.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

// ZDT1 (convex front) or ZDT2 (concave front) on [0, 1]^n; records every point.
class Zdt : public BatchObjective {
 public:
  Zdt(int which, int n) : which_(which), n_(n) {}
  int NumObjectives() const override { return 2; }
  std::vector<Vector> EvaluateObjectivesBatch(const std::vector<Vector>& xs) override {
    std::vector<Vector> out;
    for (const Vector& x : xs) {
      points.push_back(x);
      double sum = 0;
      for (int i = 1; i < n_; ++i) sum += x[i];
      const double g = 1 + 9 * sum / (n_ - 1);
      const double r = x[0] / g;
      out.push_back({x[0], g * (which_ == 1 ? 1 - std::sqrt(r) : 1 - r * r)});
      for (double v : x) outside += v < 0 || v > 1;
    }
    return out;
  }
  std::vector<double> EvaluateBatch(const std::vector<Vector>& xs) override {
    std::vector<double> first;
    for (const Vector& f : EvaluateObjectivesBatch(xs)) first.push_back(f[0]);
    return first;
  }
  std::vector<Vector> points;
  int outside = 0;

 private:
  int which_, n_;
};

double FrontHypervolume(const OptimizeResult& r) {
  std::vector<Vector> fs;
  for (const ParetoPoint& p : r.front) fs.push_back(p.f);
  return Hypervolume(fs, {1.0, 1.0});
}

OptimizeResult RunOn(Zdt& zdt, const std::string& name, int64_t evaluations, uint64_t seed = 4,
                     const nlohmann::json& params = nlohmann::json::object()) {
  auto optimizer = MakeOptimizer(name, params);
  optimizer->Initialize(testing::Box(10, 0, 1), seed);
  Budget budget;
  budget.max_evaluations = evaluations;
  return optimizer->Minimize(zdt, budget, nullptr);
}

TEST(ParetoTest, ArchiveKeepsTheNonDominatedInArrivalOrder) {
  ParetoArchive a;
  EXPECT_TRUE(a.Offer({{0}, {1, 5}}));
  EXPECT_TRUE(a.Offer({{1}, {5, 1}}));
  EXPECT_FALSE(a.Offer({{2}, {6, 6}}));   // dominated
  EXPECT_FALSE(a.Offer({{3}, {1, 5}}));   // equal to a kept point
  EXPECT_TRUE(a.Offer({{4}, {0.5, 4}}));  // pushes out (1, 5)
  ASSERT_EQ(a.points().size(), 2u);
  EXPECT_EQ(a.points()[0].x, Vector{1});
  EXPECT_EQ(a.points()[1].x, Vector{4});
  // NaN counts as +inf: (inf, 0.1) is dominated by neither kept point.
  EXPECT_TRUE(a.Offer({{5}, {NAN, 0.1}}));
  EXPECT_TRUE(std::isinf(a.points().back().f[0]));
}

TEST(ParetoTest, HypervolumeOfKnownSets) {
  EXPECT_DOUBLE_EQ(Hypervolume({{0, 0}}, {1, 1}), 1.0);
  EXPECT_DOUBLE_EQ(Hypervolume({{0.5, 0}, {0, 0.5}}, {1, 1}), 0.75);
  EXPECT_DOUBLE_EQ(Hypervolume({{0.5, 0}, {2, -1}}, {1, 1}), 0.5);  // (2, -1) is outside
  EXPECT_DOUBLE_EQ(Hypervolume({{0, 0, 0}}, {1, 2, 3}), 6.0);
  EXPECT_THROW(Hypervolume({{0, 0}}, {1, 1, 1}), std::invalid_argument);
  // 1000 points on ZDT1's front: just under its 2/3.
  std::vector<Vector> front;
  for (int i = 0; i < 1000; ++i) front.push_back({i / 999.0, 1 - std::sqrt(i / 999.0)});
  EXPECT_NEAR(Hypervolume(front, {1, 1}), 2.0 / 3.0, 2e-3);
}

// The share of the true front's hypervolume each algorithm reaches in 6000 evaluations with its
// defaults (seed 4, measured: nsga2 0.96 / 0.95, moead 0.99 / 0.97, nspso 1.00 / 1.00, maco
// 0.98 / 0.00). maco collapses onto the f1 = 0 end of ZDT2's concave front (also with
// population and kernel 40 or 63): on ZDT2 only its budget, bounds and front are checked.
double ShareOfTheFront(const std::string& name, int zdt) {
  static const std::map<std::string, std::pair<double, double>> shares = {
      {"pagmo:nsga2", {0.9, 0.9}},
      {"pagmo:moead", {0.95, 0.95}},
      {"pagmo:nspso", {0.95, 0.95}},
      {"pagmo:maco", {0.9, 0.0}}};
  const auto& s = shares.at(name);
  return zdt == 1 ? s.first : s.second;
}

class MultiObjectiveAlgorithmTest : public ::testing::TestWithParam<std::string> {};

TEST_P(MultiObjectiveAlgorithmTest, ApproachesTheKnownFrontsOfZdt1AndZdt2) {
  for (int which : {1, 2}) {
    Zdt zdt(which, 10);
    const OptimizeResult r = RunOn(zdt, GetParam(), 6000);
    const double hv = FrontHypervolume(r);
    std::printf("%-14s ZDT%d: hypervolume %.4f of %.4f, %zu front points, %s\n", GetParam().c_str(),
                which, hv, which == 1 ? 2.0 / 3 : 1.0 / 3, r.front.size(),
                ToString(r.stop_reason).c_str());
    EXPECT_EQ(r.stop_reason, StopReason::kMaxEvaluations) << r.message;
    EXPECT_EQ(r.evaluations, 6000);
    EXPECT_EQ(zdt.points.size(), 6000u);
    EXPECT_EQ(zdt.outside, 0);
    EXPECT_GE(hv, (which == 1 ? 2.0 / 3 : 1.0 / 3) * ShareOfTheFront(GetParam(), which));
    for (const ParetoPoint& p : r.front) {
      for (const ParetoPoint& q : r.front) EXPECT_FALSE(Dominates(p.f, q.f));
    }
  }
}

TEST_P(MultiObjectiveAlgorithmTest, SameSeedSameRunAndBudgetExact) {
  Zdt a(1, 10), b(1, 10), c(1, 10);
  const OptimizeResult ra = RunOn(a, GetParam(), 337, 9);
  RunOn(b, GetParam(), 337, 9);
  RunOn(c, GetParam(), 337, 10);
  EXPECT_EQ(ra.evaluations, 337);
  EXPECT_EQ(a.points, b.points);
  EXPECT_NE(a.points, c.points);
}

TEST_P(MultiObjectiveAlgorithmTest, ObserverSeesTheFrontEachGeneration) {
  auto optimizer = MakeOptimizer(GetParam());
  optimizer->Initialize(testing::Box(10, 0, 1), 2);
  Zdt zdt(1, 10);
  testing::StoppingObserver observer(4);
  Budget budget;
  budget.max_evaluations = 5000;
  const OptimizeResult r = optimizer->Minimize(zdt, budget, &observer);
  EXPECT_EQ(r.stop_reason, StopReason::kStoppedByCaller);
  EXPECT_EQ(observer.calls, 4);
  EXPECT_FALSE(observer.last.front.empty());
  EXPECT_EQ(r.front.size(), NonDominated(r.front).size());
}

TEST_P(MultiObjectiveAlgorithmTest, ASingleObjectiveProblemIsAFailureThatSaysWhy) {
  auto optimizer = MakeOptimizer(GetParam());
  optimizer->Initialize(testing::Box(3, 0, 1), 2);
  testing::RecordingObjective sphere(testing::ShiftedSphere);
  Budget budget;
  budget.max_evaluations = 100;
  const OptimizeResult r = optimizer->Minimize(sphere, budget, nullptr);
  EXPECT_EQ(r.stop_reason, StopReason::kFailure);
  EXPECT_NE(r.message.find("at least 2 objectives"), std::string::npos) << r.message;
  EXPECT_EQ(sphere.evaluations, 0);
}

std::vector<std::string> MultiObjectiveNames() {
  std::vector<std::string> names;
  for (const std::string& name : OptimizerNames()) {
    if (IsMultiObjectiveOptimizer(name)) names.push_back(name);
  }
  return names;
}

INSTANTIATE_TEST_SUITE_P(Pagmo, MultiObjectiveAlgorithmTest,
                         ::testing::ValuesIn(MultiObjectiveNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param.substr(info.param.find(':') + 1);
                         });

TEST(MultiObjectiveAlgorithmTest, FourAreRegistered) {
  EXPECT_EQ(MultiObjectiveNames().size(), 4u);
}

}  // namespace
}  // namespace walkopt
