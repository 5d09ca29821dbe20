#ifndef WALKOPT_PROBLEMS_NOISY_PROBLEM_H_
#define WALKOPT_PROBLEMS_NOISY_PROBLEM_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "problems/problem.h"

namespace walkopt {

// Wraps a problem and adds Gaussian noise N(0, stddev^2) to its fitness, drawn from the
// evaluation seed alone: the same seed gives the same noise (for any x), different seeds give
// independent draws. A stand-in for the walking problem's seed-dependent episodes.
// Residuals are dropped: the inner ones are noise-free and would let a least-squares method
// see the function without its noise.
class NoisyProblem : public Problem {
 public:
  // Throws std::invalid_argument for a null inner problem or a negative/non-finite stddev.
  NoisyProblem(std::unique_ptr<Problem> inner, double stddev);

  std::string Name() const override { return inner_->Name() + "_noisy"; }
  int Dimension() const override { return inner_->Dimension(); }
  std::vector<double> Lower() const override { return inner_->Lower(); }
  std::vector<double> Upper() const override { return inner_->Upper(); }
  std::vector<std::string> VariableNames() const override { return inner_->VariableNames(); }
  Sense sense() const override { return inner_->sense(); }
  // The noise has mean zero, so the noise-free optimum is the expected best.
  std::optional<double> KnownOptimum() const override { return inner_->KnownOptimum(); }
  std::vector<double> KnownMinimizer() const override { return inner_->KnownMinimizer(); }
  std::unique_ptr<Problem> Clone() const override;

  double stddev() const { return stddev_; }
  const Problem& inner() const { return *inner_; }
  // The standard normal draw used for `seed` (before scaling by stddev).
  static double StandardNormal(uint64_t seed);

 protected:
  EvaluationRecord DoEvaluate(const std::vector<double>& x, uint64_t seed) override;

 private:
  std::unique_ptr<Problem> inner_;
  double stddev_;
};

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_NOISY_PROBLEM_H_
