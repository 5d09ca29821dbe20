// An objective written here (the 4-D Rosenbrock function), minimised through walkopt's
// Optimizer interface by CMA-ES or any other registered optimizer.
//   minimize [OPTIMIZER] [SEED]    default: cmaes, seed 1
#include <walkopt/optimizers/registry.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

// walkopt hands over a batch of candidates (one generation) and takes their values in order.
class Rosenbrock : public walkopt::BatchObjective {
 public:
  std::vector<double> EvaluateBatch(const std::vector<walkopt::Vector>& xs) override {
    std::vector<double> values;
    for (const walkopt::Vector& x : xs) {
      double f = 0;
      for (size_t i = 0; i + 1 < x.size(); ++i) {
        f += 100 * (x[i + 1] - x[i] * x[i]) * (x[i + 1] - x[i] * x[i]) + (1 - x[i]) * (1 - x[i]);
      }
      values.push_back(f);
    }
    return values;
  }
};

}  // namespace

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "cmaes";
  try {
    const uint64_t seed = argc > 2 ? std::stoull(argv[2]) : 1;
    auto optimizer = walkopt::MakeOptimizer(name);  // its default parameters
    optimizer->Initialize({std::vector<double>(4, -2.0), std::vector<double>(4, 2.0)}, seed);
    walkopt::Budget budget;
    budget.max_evaluations = 20000;
    budget.target = 1e-12;
    Rosenbrock objective;
    const walkopt::OptimizeResult result = optimizer->Minimize(objective, budget, nullptr);
    std::printf("%s: %s after %lld evaluations\nbest x:", name.c_str(),
                walkopt::ToString(result.stop_reason).c_str(),
                static_cast<long long>(result.evaluations));
    for (double v : result.best_x) std::printf(" %.6f", v);
    std::printf("\nbest objective: %.6g\n", result.best_objective);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    return 2;
  }
  return 0;
}
