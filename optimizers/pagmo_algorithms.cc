// The pagmo algorithms walkopt registers, and their parameters: pagmo's argument names and
// defaults (pagmo 2.18's headers), with the ranges pagmo itself accepts.
#include <limits>
#include <string>
#include <vector>

#include "optimizers/pagmo_optimizer.h"

namespace walkopt {
namespace {

constexpr double kHuge = std::numeric_limits<double>::max();

// ftol and xtol: pagmo's own convergence tests (0 turns one off).
std::vector<PagmoNumber> Tolerances() {
  return {{"ftol", 1e-6, 0, kHuge}, {"xtol", 1e-6, 0, kHuge}};
}

std::vector<PagmoNumber> With(std::vector<PagmoNumber> a, const std::vector<PagmoNumber>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<PagmoNumber> SwarmNumbers() {
  return {
      {"omega", 0.7298, 0, 1},          {"eta1", 2.05, 0, 4},       {"eta2", 2.05, 0, 4},
      {"max_vel", 0.5, 1e-12, 1},       {"variant", 5, 1, 6, true}, {"neighb_type", 2, 1, 4, true},
      {"neighb_param", 4, 1, 1e6, true}};
}

std::vector<PagmoAlgorithmInfo> MakeTable() {
  using S = PagmoSchedule;
  return {
      {"de",
       "differential evolution (Storn & Price), variant 2 = rand/1/exp",
       20,
       5,
       S::kPerIndividual,
       false,
       With({{"F", 0.8, 0, 1}, {"CR", 0.9, 0, 1}, {"variant", 2, 1, 10, true}}, Tolerances()),
       {}},
      {"sade",
       "self-adaptive differential evolution (jDE / iDE)",
       20,
       7,
       S::kPerIndividual,
       false,
       With({{"variant", 2, 1, 18, true}, {"variant_adptv", 1, 1, 2, true}}, Tolerances()),
       {}},
      {"de1220",
       "pagmo's DE-1220: self-adaptive DE that also adapts its mutation variant",
       20,
       7,
       S::kPerIndividual,
       false,
       With({{"variant_adptv", 1, 1, 2, true}}, Tolerances()),
       {}},
      {"pso",
       "particle swarm optimisation (Clerc's constriction, ring topology)",
       20,
       2,
       S::kPerIndividual,
       false,
       SwarmNumbers(),
       {}},
      {"pso_gen",
       "generational particle swarm: each generation evaluated as one batch",
       20,
       2,
       S::kPerIndividual,
       true,
       SwarmNumbers(),
       {}},
      {"sga",
       "simple generational genetic algorithm (exponential crossover, polynomial mutation)",
       20,
       2,
       S::kPerIndividual,
       false,
       {{"cr", 0.9, 0, 1},
        {"eta_c", 1, 1, 100},
        {"m", 0.02, 0, 1},
        {"param_m", 1, 0, 100},
        {"param_s", 2, 1, 1e6, true}},
       {{"crossover", "exponential", {"exponential", "binomial", "single", "sbx"}},
        {"mutation", "polynomial", {"polynomial", "gaussian", "uniform"}},
        {"selection", "tournament", {"tournament", "truncated"}}}},
      {"gwo",
       "grey wolf optimizer (Mirjalili 2014); its schedule spans the whole budget",
       20,
       3,
       S::kPerIndividual,
       false,
       {},
       {}},
      {"bee_colony",
       "artificial bee colony (Karaboga), two evaluations per bee per generation",
       20,
       2,
       S::kTwicePerIndividual,
       false,
       {{"limit", 20, 1, 1e6, true}},
       {}},
      {"cmaes",
       "pagmo's CMA-ES (Hansen), candidates kept in the bounds",
       20,
       5,
       S::kPerIndividual,
       false,
       With({{"cc", -1, -1, 1},
             {"cs", -1, -1, 1},
             {"c1", -1, -1, 1},
             {"cmu", -1, -1, 1},
             {"sigma0", 0.5, 1e-12, 1}},
            Tolerances()),
       {}},
      {"xnes",
       "exponential natural evolution strategies (Glasmachers 2010), kept in the bounds",
       20,
       4,
       S::kPerIndividual,
       false,
       With({{"eta_mu", -1, -1, 1},
             {"eta_sigma", -1, -1, 1},
             {"eta_b", -1, -1, 1},
             {"sigma0", -1, -1, 1}},
            Tolerances()),
       {}},
      {"sea",
       "(N+1) simple evolutionary algorithm: one mutant per generation",
       20,
       1,
       S::kOnePerGeneration,
       false,
       {},
       {}},
      {"ihs",
       "improved harmony search: one new harmony per generation",
       20,
       1,
       S::kOnePerGeneration,
       false,
       {{"phmcr", 0.85, 0, 1},
        {"ppar_min", 0.35, 0, 1},
        {"ppar_max", 0.99, 0, 1},
        {"bw_min", 1e-5, 0, kHuge},
        {"bw_max", 1, 0, kHuge}},
       {}},
      {"simulated_annealing",
       "Corana's simulated annealing from the best start point",
       1,
       1,
       S::kAnnealing,
       false,
       {{"Ts", 10, 1e-300, kHuge},
        {"Tf", 0.1, 1e-300, kHuge},
        {"n_range_adj", 1, 1, 1e6, true},
        {"bin_size", 20, 1, 1e6, true},
        {"start_range", 1, 1e-12, 1}},
       {}},
      {"compass_search",
       "compass search (Kolda, Lewis & Torczon) from the best start point",
       1,
       1,
       S::kEvaluations,
       false,
       {{"start_range", 0.1, 1e-12, 1},
        {"stop_range", 0.01, 0, 1},
        {"reduction_coeff", 0.5, 1e-12, 1 - 1e-12}},
       {}},
      {"gaco",
       "extended ant colony optimisation; each generation evaluated as one batch",
       20,
       2,
       S::kPerIndividual,
       true,
       {{"ker", 20, 2, 1e6, true},
        {"q", 1, 0, kHuge},
        {"oracle", 0, -kHuge, kHuge},
        {"acc", 0.01, 0, kHuge},
        {"threshold", 1, 1, 1e6, true},
        {"n_gen_mark", 7, 1, 1e6, true},
        {"impstop", 100000, 1, 1e9, true},
        {"evalstop", 100000, 1, 1e9, true},
        {"focus", 0, 0, kHuge}},
       {}},
  };
}

}  // namespace

const std::vector<PagmoAlgorithmInfo>& PagmoAlgorithms() {
  static const std::vector<PagmoAlgorithmInfo> table = MakeTable();
  return table;
}

const PagmoAlgorithmInfo* FindPagmoAlgorithm(const std::string& name) {
  for (const PagmoAlgorithmInfo& a : PagmoAlgorithms()) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

}  // namespace walkopt
