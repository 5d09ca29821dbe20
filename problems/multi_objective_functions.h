#ifndef WALKOPT_PROBLEMS_MULTI_OBJECTIVE_FUNCTIONS_H_
#define WALKOPT_PROBLEMS_MULTI_OBJECTIVE_FUNCTIONS_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "problems/problem.h"

namespace walkopt {

// Standard multi-objective minimisation benchmarks on [0, 1]^n whose Pareto fronts are known,
// for checking the multi-objective machinery away from the walking simulation.
//   zdt1   f1 = x0, f2 = g (1 - sqrt(f1 / g))                      front f2 = 1 - sqrt(f1)
//   zdt2   f1 = x0, f2 = g (1 - (f1 / g)^2)                        front f2 = 1 - f1^2
//   zdt3   f1 = x0, f2 = g (1 - sqrt(f1 / g) - f1 / g sin(10 pi f1))  (five disjoint pieces)
//          with g = 1 + 9 sum_{i>=1} x_i / (n - 1); the front is g = 1. n >= 2.
//   dtlz2  m objectives, f_i = (1 + g) prod_{j < m-1-i} cos(x_j pi/2) sin(x_{m-1-i} pi/2)
//          (no sine for i = 0), g = sum_{i >= m-1} (x_i - 0.5)^2; the front is the unit
//          sphere's positive orthant. n >= m >= 2.
// The hypervolume of the true front against the reference point is exact for dtlz2 (a box
// minus the orthant of the unit ball, when every reference value is >= 1) and integrated on a
// grid of 2^20 steps for the zdt fronts (error below 1e-6).
class MultiObjectiveFunction : public Problem {
 public:
  enum class Kind { kZdt1, kZdt2, kZdt3, kDtlz2 };

  // Throws std::invalid_argument for a dimension or objective count the function does not
  // have, or a reference point of the wrong length or with a non-finite value. An empty
  // reference takes DefaultReference().
  MultiObjectiveFunction(Kind kind, int dimension, int objectives,
                         std::vector<double> reference = {});
  // By name (see Names()); throws std::invalid_argument listing the names when unknown.
  static std::unique_ptr<MultiObjectiveFunction> Create(const std::string& name, int dimension,
                                                        int objectives,
                                                        std::vector<double> reference = {});
  static const std::vector<std::string>& Names();
  // 1.1 in every objective: just beyond the front's nadir point (1, ..., 1).
  static std::vector<double> DefaultReference(int objectives);

  std::string Name() const override;
  int Dimension() const override { return dimension_; }
  std::vector<double> Lower() const override { return std::vector<double>(dimension_, 0.0); }
  std::vector<double> Upper() const override { return std::vector<double>(dimension_, 1.0); }
  Sense sense() const override { return Sense::kMinimize; }
  int NumObjectives() const override { return objectives_; }
  std::vector<double> ReferencePoint() const override { return reference_; }
  std::optional<double> KnownFrontHypervolume() const override { return known_hypervolume_; }
  std::unique_ptr<Problem> Clone() const override;

  // Every objective (no size or finiteness checks).
  std::vector<double> Values(const std::vector<double>& x) const;

 protected:
  EvaluationRecord DoEvaluate(const std::vector<double>& x, uint64_t seed) override;

 private:
  std::optional<double> FrontHypervolume() const;

  Kind kind_;
  int dimension_;
  int objectives_;
  std::vector<double> reference_;
  std::optional<double> known_hypervolume_;
};

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_MULTI_OBJECTIVE_FUNCTIONS_H_
