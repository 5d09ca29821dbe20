#ifndef WALKOPT_TESTS_OPTIMIZERS_TEST_OBJECTIVES_H_
#define WALKOPT_TESTS_OPTIMIZERS_TEST_OBJECTIVES_H_

#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "optimizers/optimizer.h"
#include "optimizers/types.h"

namespace walkopt::testing {

inline Bounds Box(int n, double lo, double hi) { return Bounds{Vector(n, lo), Vector(n, hi)}; }

// The optimum is off-centre so that starting in the middle of the box is not a free win.
inline constexpr double kSphereOptimum = 1.234;

inline double ShiftedSphere(const Vector& x) {
  double s = 0;
  for (double v : x) s += (v - kSphereOptimum) * (v - kSphereOptimum);
  return s;
}

inline double Rosenbrock(const Vector& x) {
  double s = 0;
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
  }
  return s;
}

// Condition 1e6 ellipsoid, optimum at 1.234 per coordinate.
inline double Ellipsoid(const Vector& x) {
  double s = 0;
  const double n = static_cast<double>(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const double d = x[i] - kSphereOptimum;
    s += std::pow(1e6, n > 1 ? i / (n - 1) : 0.0) * d * d;
  }
  return s;
}

// Evaluates a plain function and records everything a test may want to check.
class RecordingObjective : public BatchObjective {
 public:
  explicit RecordingObjective(std::function<double(const Vector&)> f, Bounds bounds = {})
      : f_(std::move(f)), bounds_(std::move(bounds)) {}

  std::vector<double> EvaluateBatch(const std::vector<Vector>& xs) override {
    ++batches;
    batch_sizes.push_back(static_cast<int64_t>(xs.size()));
    std::vector<double> out;
    for (const Vector& x : xs) {
      if (throw_after >= 0 && evaluations >= throw_after) {
        throw std::runtime_error("objective exploded at evaluation " + std::to_string(evaluations));
      }
      if (!bounds_.lower.empty() && !bounds_.Contains(x)) ++outside;
      ++evaluations;
      points.push_back(x);
      out.push_back(f_(x));
    }
    return out;
  }

  int64_t evaluations = 0;
  int64_t batches = 0;
  int64_t outside = 0;       // points outside `bounds` (when given)
  int64_t throw_after = -1;  // >= 0: throw at that evaluation
  std::vector<int64_t> batch_sizes;
  std::vector<Vector> points;

 private:
  std::function<double(const Vector&)> f_;
  Bounds bounds_;
};

// Answers false on its `stop_at`-th call.
class StoppingObserver : public Observer {
 public:
  explicit StoppingObserver(int stop_at) : stop_at_(stop_at) {}
  bool OnGeneration(const Progress& p) override {
    ++calls;
    last = p;
    return calls < stop_at_;
  }
  int calls = 0;
  Progress last;

 private:
  int stop_at_;
};

}  // namespace walkopt::testing

#endif  // WALKOPT_TESTS_OPTIMIZERS_TEST_OBJECTIVES_H_
