#ifndef WALKOPT_OPTIMIZERS_NLOPT_OPTIMIZER_H_
#define WALKOPT_OPTIMIZERS_NLOPT_OPTIMIZER_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optimizers/loop_owning_optimizer.h"

namespace walkopt {

struct NloptOptions {
  std::string algorithm = "LN_BOBYQA";  // NLopt's name without the "NLOPT_" prefix
  double initial_step = 0.1;            // local algorithms: first step, relative to each range
  bool random_start = false;            // false: start at the centre of the bounds
  double xtol_rel = 1e-10;
  double ftol_rel = 0;            // 0 = off
  double ftol_abs = 0;            // 0 = off
  int population = 0;             // CRS2, ISRES, ESCH, MLSL; 0 = NLopt's default
  int64_t observer_interval = 0;  // evaluations per observer "generation"; 0 = dimension + 1
  std::string local_algorithm = "LN_BOBYQA";  // MLSL only
  double local_xtol_rel = 1e-6;               // MLSL only
  double local_ftol_rel = 0;                  // MLSL only

  // `algorithm` must be one of NloptOptimizer::Algorithms().
  static NloptOptions FromJson(const std::string& algorithm, const nlohmann::json& params);
};

// Any derivative-free, bound-constrained NLopt algorithm, registered as "nlopt:<NAME>".
//
// NLopt calls back through C, so no exception may leave the callback: the LoopEvaluator turns
// objective exceptions, the budget, the target, the wall time and an observer's "stop" into a
// flag, the callback then calls nlopt_force_stop, and Minimize() returns the best point seen
// with the recorded reason (kFailure with the exception's message for a throwing objective).
//
// NLopt's stochastic algorithms (CRS2, ISRES, ESCH, MLSL, DIRECT_L_RAND) draw from NLopt's
// own global generator; Minimize() seeds it with nlopt_srand(seed) right before optimising.
// That state is process-wide, which is fine because the study runs one optimizer per process;
// two NLopt runs in parallel threads of one process would not be reproducible.
class NloptOptimizer : public LoopOwningOptimizer {
 public:
  explicit NloptOptimizer(NloptOptions options) : options_(std::move(options)) {}

  std::string Name() const override { return "nlopt:" + options_.algorithm; }
  OptimizeResult Minimize(BatchObjective& objective, const Budget& budget,
                          Observer* observer) override;

  // Supported algorithm names (without "nlopt:"), and a one-line description of each.
  static const std::vector<std::string>& Algorithms();
  static std::string Describe(const std::string& algorithm);
  static bool IsLocal(const std::string& algorithm);
  static bool IsMlsl(const std::string& algorithm);
  static bool TakesPopulation(const std::string& algorithm);

 private:
  NloptOptions options_;
};

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_NLOPT_OPTIMIZER_H_
