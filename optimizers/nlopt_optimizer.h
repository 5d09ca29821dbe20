#ifndef WALKOPT_OPTIMIZERS_NLOPT_OPTIMIZER_H_
#define WALKOPT_OPTIMIZERS_NLOPT_OPTIMIZER_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optimizers/loop_owning_optimizer.h"
#include "optimizers/option_check.h"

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

  bool IsValid(std::string* why) const { return CheckOptions(*this, why); }
  // `algorithm` must be one of NloptOptimizer::Algorithms().
  static NloptOptions FromJson(const std::string& algorithm, const nlohmann::json& params);
  // Only the options an algorithm uses are listed, so a misplaced one is reported.
  template <class O, class V>
  static void Fields(O& o, V& v);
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
// That state is thread-local (Debian's libnlopt keeps its MT19937 generator in a TLS segment)
// and is seeded on the thread that optimises, so NLopt runs on parallel threads, as `study
// bench` runs them, are each reproducible (tests/optimizers/nlopt_optimizer_test.cc).
class NloptOptimizer : public LoopOwningOptimizer {
 public:
  explicit NloptOptimizer(NloptOptions options) : options_(Validated(options, "nlopt")) {}

  std::string Name() const override { return "nlopt:" + options_.algorithm; }
  OptimizeResult Minimize(BatchObjective& objective, const Budget& budget,
                          Observer* observer) override;

  // Supported algorithm names (without "nlopt:"), and a one-line description of each.
  static const std::vector<std::string>& Algorithms();
  static std::string Describe(const std::string& algorithm);
  static bool IsAlgorithm(const std::string& algorithm);
  static bool IsLocal(const std::string& algorithm);
  static bool IsMlsl(const std::string& algorithm);
  static bool TakesPopulation(const std::string& algorithm);

 private:
  NloptOptions options_;
};

template <class O, class V>
void NloptOptions::Fields(O& o, V& v) {
  v.Require(NloptOptimizer::IsAlgorithm(o.algorithm), "algorithm",
            "unknown NLopt algorithm '" + o.algorithm + "'");
  const bool local = NloptOptimizer::IsLocal(o.algorithm);
  const bool mlsl = NloptOptimizer::IsMlsl(o.algorithm);
  if (local || mlsl) v.NumberAbove("initial_step", o.initial_step, 0.0, 1.0);
  v.OneOf("initial_x", o.random_start, {{"center", false}, {"random", true}});
  v.Number("xtol_rel", o.xtol_rel, 0.0, 1.0);
  v.Number("ftol_rel", o.ftol_rel, 0.0, 1.0);
  v.Number("ftol_abs", o.ftol_abs, 0.0, 1e300);
  if (NloptOptimizer::TakesPopulation(o.algorithm)) {
    v.Integer("population", o.population, 0, 1000000);
  }
  v.Integer("observer_interval", o.observer_interval, 0, int64_t{1} << 50);
  if (mlsl) {
    const std::vector<std::pair<std::string, std::string>> locals = {
        {"LN_BOBYQA", "LN_BOBYQA"},
        {"LN_COBYLA", "LN_COBYLA"},
        {"LN_NELDERMEAD", "LN_NELDERMEAD"},
        {"LN_SBPLX", "LN_SBPLX"},
        {"LN_NEWUOA_BOUND", "LN_NEWUOA_BOUND"},
        {"LN_PRAXIS", "LN_PRAXIS"}};
    v.OneOf("local_algorithm", o.local_algorithm, locals);
    v.Number("local_xtol_rel", o.local_xtol_rel, 0.0, 1.0);
    v.Number("local_ftol_rel", o.local_ftol_rel, 0.0, 1.0);
  }
}

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_NLOPT_OPTIMIZER_H_
