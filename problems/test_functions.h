#ifndef WALKOPT_PROBLEMS_TEST_FUNCTIONS_H_
#define WALKOPT_PROBLEMS_TEST_FUNCTIONS_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "problems/problem.h"

namespace walkopt {

// Standard minimisation benchmarks in any dimension n >= 1, with their usual bounds, known
// optimum and minimiser, for testing optimizers away from the slow walking simulation.
//   sphere           sum x_i^2                                   [-5.12, 5.12]    0 at 0
//   ellipsoid        sum 1e6^(i/(n-1)) x_i^2                     [-5.12, 5.12]    0 at 0
//   rosenbrock       sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2   [-5, 10]         0 at 1
//   rastrigin        10 n + sum x_i^2 - 10 cos(2 pi x_i)         [-5.12, 5.12]    0 at 0
//   ackley           20 (1 - e^(-0.2 rms(x))) + e - e^(mean cos 2 pi x_i)
//                                                                [-32.768, 32.768] 0 at 0
//   griewank         1 + sum x_i^2 / 4000 - prod cos(x_i / sqrt(i))   [-600, 600] 0 at 0
//   schwefel         418.9829 n - sum x_i sin sqrt|x_i|          [-500, 500]  0 at 420.9687
//   styblinski_tang  sum (x_i^4 - 16 x_i^2 + 5 x_i) / 2          [-5, 5]
//                                                        -39.16617 n at -2.903534
// The schwefel and styblinski_tang optima are the customary rounded values: the function at
// the rounded minimiser is above them by about 1.3e-5 n and 4.3e-6 n.
// Residuals r with f - f_opt = sum r^2 are filled for the least-squares path: sphere x_i,
// ellipsoid sqrt(w_i) x_i, rosenbrock 10 (x_{i+1} - x_i^2) and 1 - x_i, the others the single
// residual sqrt(f - f_opt). Rosenbrock with n = 1 (an empty sum) is taken as (1 - x_0)^2.
class TestFunction : public Problem {
 public:
  enum class Kind {
    kSphere,
    kEllipsoid,
    kRosenbrock,
    kRastrigin,
    kAckley,
    kGriewank,
    kSchwefel,
    kStyblinskiTang
  };

  // Throws std::invalid_argument for dimension < 1.
  TestFunction(Kind kind, int dimension);
  // By name (see Names()); throws std::invalid_argument listing the names when unknown.
  static std::unique_ptr<TestFunction> Create(const std::string& name, int dimension);
  static const std::vector<std::string>& Names();

  std::string Name() const override;
  int Dimension() const override { return dimension_; }
  std::vector<double> Lower() const override;
  std::vector<double> Upper() const override;
  Sense sense() const override { return Sense::kMinimize; }
  std::optional<double> KnownOptimum() const override;
  std::vector<double> KnownMinimizer() const override;
  std::unique_ptr<Problem> Clone() const override;

  Kind kind() const { return kind_; }
  // The plain function value (no size or finiteness checks).
  double Value(const std::vector<double>& x) const;

 protected:
  EvaluationRecord DoEvaluate(const std::vector<double>& x, uint64_t seed) override;

 private:
  std::vector<double> Residuals(const std::vector<double>& x, double value) const;

  Kind kind_;
  int dimension_;
};

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_TEST_FUNCTIONS_H_
