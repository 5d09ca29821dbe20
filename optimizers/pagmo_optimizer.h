#ifndef WALKOPT_OPTIMIZERS_PAGMO_OPTIMIZER_H_
#define WALKOPT_OPTIMIZERS_PAGMO_OPTIMIZER_H_

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optimizers/loop_owning_optimizer.h"

namespace walkopt {

// One numeric parameter of a pagmo algorithm: its key in the study YAML (pagmo's own argument
// name), default, inclusive range, and whether it is an integer.
struct PagmoNumber {
  std::string key;
  double fallback;
  double min, max;
  bool integer = false;
};

// One named choice (sga's crossover, mutation and selection).
struct PagmoChoice {
  std::string key;
  std::string fallback;
  std::vector<std::string> names;
};

// How an algorithm spends evaluations, so a budget maps onto its generation count (pagmo
// algorithms that anneal a parameter over their generations need the whole count up front).
enum class PagmoSchedule {
  kPerIndividual,       // population-size evaluations per generation
  kTwicePerIndividual,  // bee colony: employed and onlooker bees
  kOnePerGeneration,    // steady-state: sea, ihs
  kAnnealing,           // simulated annealing: n_T_adj x n_range_adj x bin_size x dimension
  kEvaluations,         // compass_search: a plain evaluation count
};

struct PagmoAlgorithmInfo {
  std::string name;  // pagmo's class name
  std::string description;
  int default_population;
  int min_population;
  PagmoSchedule schedule;
  bool batch;  // evaluates each generation as one batch through pagmo's bfe
  std::vector<PagmoNumber> numbers;
  std::vector<PagmoChoice> choices;
  bool multi_objective = false;  // needs BatchObjective::NumObjectives() >= 2
  int population_multiple = 1;   // nsga2: the population a multiple of 4
};

// Every pagmo 2.18 algorithm that fits a box-bounded problem without gradients (ipopt and nlopt
// are not in Debian's build; NLopt is registered on its own): the single-objective ones, then
// the multi-objective nsga2, moead, nspso and maco.
const std::vector<PagmoAlgorithmInfo>& PagmoAlgorithms();
const PagmoAlgorithmInfo* FindPagmoAlgorithm(const std::string& name);

struct PagmoOptions {
  std::string algorithm = "sade";
  int population = 0;                          // 0: the algorithm's default
  std::map<std::string, double> numbers;       // every PagmoNumber of the algorithm
  std::map<std::string, std::string> choices;  // every PagmoChoice of the algorithm

  bool IsValid(std::string* why) const;
  // Unknown keys and out-of-range values throw OptimizerConfigError naming the key.
  static PagmoOptions FromJson(const std::string& algorithm, const nlohmann::json& params);
  // The algorithm's defaults (what FromJson gives for no parameters).
  static PagmoOptions Defaults(const std::string& algorithm);
};

// A pagmo algorithm, registered as "pagmo:<name>". pagmo owns the loop (evolve), so this is a
// loop-owning optimizer like NLopt: its fitness callbacks go through a LoopEvaluator, which
// counts the budget, keeps the best point and reports a "generation" every population-size
// evaluations; when the budget, target, wall time or an observer ends the run, the callback
// throws, and the exception unwinds pagmo's evolve back to Minimize().
//
// Parallel: the initial population is one batch, and the algorithms marked `batch` hand each
// generation to the study as one batch through pagmo's batch fitness evaluator (bfe); the others
// ask for one point at a time, so their generations run serially (a study gets parallelism
// from independent seeds instead, as `study bench` runs them).
// Deterministic: pagmo's generator is seeded from the run's seed and the initial population
// is drawn by walkopt's; the same seed gives the same points for any thread count, which is
// also how an interrupted study resumes (LoopOwningOptimizer: the cached evaluations replay).
class PagmoOptimizer : public LoopOwningOptimizer {
 public:
  explicit PagmoOptimizer(PagmoOptions options);

  std::string Name() const override { return "pagmo:" + options_.algorithm; }
  OptimizeResult Minimize(BatchObjective& objective, const Budget& budget,
                          Observer* observer) override;

  int PopulationSize() const;

 private:
  PagmoOptions options_;
};

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_PAGMO_OPTIMIZER_H_
