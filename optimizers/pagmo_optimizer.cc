#include "optimizers/pagmo_optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/compass_search.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/maco.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/nspso.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sea.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <stdexcept>

#include "optimizers/loop_evaluator.h"
#include "optimizers/param_reader.h"
#include "optimizers/pareto.h"
#include "optimizers/registry.h"
#include "optimizers/rng.h"

namespace walkopt {
namespace {

// Thrown out of a fitness callback once the LoopEvaluator has stopped the run; it unwinds
// pagmo's evolve (pagmo calls fitness on the caller's thread and lets exceptions through).
struct RunStopped {};

// How a pagmo callback reaches the study: the run's LoopEvaluator (budget, best point,
// observer) and the batch function it evaluates with; for a multi-objective run the function
// leaves every objective of its last batch in `last`.
struct EvaluationChannel {
  LoopEvaluator* evaluator = nullptr;
  LoopEvaluator::BatchFunction function;
  std::vector<Vector> last;
  int objectives = 1;
};

// The problem pagmo sees: the study's objective behind the channel.
struct EvaluatorProblem {
  EvaluationChannel* channel = nullptr;
  pagmo::vector_double lower, upper;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const std::vector<double> f = channel->evaluator->EvaluateWith({x}, channel->function);
    if (f.empty()) throw RunStopped{};
    return channel->objectives > 1 ? channel->last[0] : pagmo::vector_double{f[0]};
  }
  pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const {
    const size_t n = lower.size();
    std::vector<Vector> xs;
    for (size_t i = 0; i + n <= dvs.size(); i += n) {
      xs.emplace_back(dvs.begin() + i, dvs.begin() + i + n);
    }
    std::vector<double> f = channel->evaluator->EvaluateWith(xs, channel->function);
    if (f.size() < xs.size()) throw RunStopped{};
    if (channel->objectives == 1) return f;
    pagmo::vector_double all;
    for (const Vector& v : channel->last) all.insert(all.end(), v.begin(), v.end());
    return all;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {lower, upper};
  }
  pagmo::vector_double::size_type get_nobj() const {
    return static_cast<pagmo::vector_double::size_type>(channel->objectives);
  }
  std::string get_name() const { return "walkopt objective"; }
};

// A multi-objective batch: every objective of each point (NaN as +inf) into `last` and the
// archive; the first objectives go back to the LoopEvaluator.
LoopEvaluator::BatchFunction MultiObjectiveFunction(BatchObjective& objective,
                                                    EvaluationChannel& channel,
                                                    ParetoArchive& archive) {
  return [&objective, &channel, &archive](const std::vector<Vector>& batch) {
    std::vector<Vector> fs = objective.EvaluateObjectivesBatch(batch);
    if (fs.size() != batch.size()) throw std::runtime_error("objectives batch of the wrong size");
    std::vector<double> first;
    for (size_t k = 0; k < fs.size(); ++k) {
      if (static_cast<int>(fs[k].size()) != channel.objectives) {
        throw std::runtime_error("a point came back with " + std::to_string(fs[k].size()) +
                                 " objectives instead of " + std::to_string(channel.objectives));
      }
      for (double& v : fs[k]) {
        if (std::isnan(v)) v = std::numeric_limits<double>::infinity();
      }
      archive.Offer({batch[k], fs[k]});
      first.push_back(fs[k][0]);
    }
    channel.last = std::move(fs);
    return first;
  };
}

// pagmo's messages carry its source location; the user needs the "what" line.
std::string PagmoWhat(const std::string& message) {
  const std::string tag = "what: ";
  const size_t at = message.rfind(tag);
  std::string what = at == std::string::npos ? message : message.substr(at + tag.size());
  while (!what.empty() && (what.back() == '\n' || what.back() == ' ')) what.pop_back();
  std::replace(what.begin(), what.end(), '\n', ' ');
  return what;
}

template <class Uda>
pagmo::algorithm WithBatches(Uda uda) {
  uda.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
  return pagmo::algorithm{std::move(uda)};
}

// `span`: the generations (or, for annealing and compass_search, the evaluations) the budget
// allows.
pagmo::algorithm MakeAlgorithm(const PagmoOptions& o, unsigned span, int dimension, unsigned seed) {
  auto d = [&](const char* key) { return o.numbers.at(key); };
  auto u = [&](const char* key) { return static_cast<unsigned>(std::llround(o.numbers.at(key))); };
  auto c = [&](const char* key) { return o.choices.at(key); };
  const std::string& a = o.algorithm;
  if (a == "de") {
    return pagmo::algorithm{
        pagmo::de(span, d("F"), d("CR"), u("variant"), d("ftol"), d("xtol"), seed)};
  }
  if (a == "sade") {
    return pagmo::algorithm{
        pagmo::sade(span, u("variant"), u("variant_adptv"), d("ftol"), d("xtol"), false, seed)};
  }
  if (a == "de1220") {
    return pagmo::algorithm{pagmo::de1220(span, pagmo::de1220_statics<void>::allowed_variants,
                                          u("variant_adptv"), d("ftol"), d("xtol"), false, seed)};
  }
  if (a == "pso") {
    return pagmo::algorithm{pagmo::pso(span, d("omega"), d("eta1"), d("eta2"), d("max_vel"),
                                       u("variant"), u("neighb_type"), u("neighb_param"), false,
                                       seed)};
  }
  if (a == "pso_gen") {
    return WithBatches(pagmo::pso_gen(span, d("omega"), d("eta1"), d("eta2"), d("max_vel"),
                                      u("variant"), u("neighb_type"), u("neighb_param"), false,
                                      seed));
  }
  if (a == "sga") {
    return pagmo::algorithm{pagmo::sga(span, d("cr"), d("eta_c"), d("m"), d("param_m"),
                                       u("param_s"), c("crossover"), c("mutation"), c("selection"),
                                       seed)};
  }
  if (a == "gwo") return pagmo::algorithm{pagmo::gwo(span, seed)};
  if (a == "bee_colony") return pagmo::algorithm{pagmo::bee_colony(span, u("limit"), seed)};
  if (a == "cmaes") {
    return pagmo::algorithm{pagmo::cmaes(span, d("cc"), d("cs"), d("c1"), d("cmu"), d("sigma0"),
                                         d("ftol"), d("xtol"), false, true, seed)};
  }
  if (a == "xnes") {
    return pagmo::algorithm{pagmo::xnes(span, d("eta_mu"), d("eta_sigma"), d("eta_b"), d("sigma0"),
                                        d("ftol"), d("xtol"), false, true, seed)};
  }
  if (a == "sea") return pagmo::algorithm{pagmo::sea(span, seed)};
  if (a == "ihs") {
    return pagmo::algorithm{
        pagmo::ihs(span, d("phmcr"), d("ppar_min"), d("ppar_max"), d("bw_min"), d("bw_max"), seed)};
  }
  if (a == "simulated_annealing") {
    const double per_temperature = d("n_range_adj") * d("bin_size") * dimension;
    const auto n_t_adj = static_cast<unsigned>(std::max(1.0, std::ceil(span / per_temperature)));
    return pagmo::algorithm{pagmo::simulated_annealing(d("Ts"), d("Tf"), n_t_adj, u("n_range_adj"),
                                                       u("bin_size"), d("start_range"), seed)};
  }
  if (a == "compass_search") {
    return pagmo::algorithm{
        pagmo::compass_search(span, d("start_range"), d("stop_range"), d("reduction_coeff"))};
  }
  if (a == "gaco") {
    return WithBatches(pagmo::gaco(span, u("ker"), d("q"), d("oracle"), d("acc"), u("threshold"),
                                   u("n_gen_mark"), u("impstop"), u("evalstop"), d("focus"), false,
                                   seed));
  }
  if (a == "nsga2") {
    return WithBatches(pagmo::nsga2(span, d("cr"), d("eta_c"), d("m"), d("eta_m"), seed));
  }
  if (a == "moead") {
    return pagmo::algorithm{pagmo::moead(span, c("weight_generation"), c("decomposition"),
                                         u("neighbours"), d("CR"), d("F"), d("eta_m"), d("realb"),
                                         u("limit"), true, seed)};
  }
  if (a == "nspso") {
    return WithBatches(pagmo::nspso(span, d("omega"), d("c1"), d("c2"), d("chi"), d("v_coeff"),
                                    u("leader_selection_range"), c("diversity_mechanism"), false,
                                    seed));
  }
  if (a == "maco") {
    return WithBatches(pagmo::maco(span, u("ker"), d("q"), u("threshold"), u("n_gen_mark"),
                                   u("evalstop"), d("focus"), false, seed));
  }
  throw std::invalid_argument("unknown pagmo algorithm '" + a + "'");
}

// What the budget allows in the algorithm's own unit (MakeAlgorithm's `span`), with one
// generation to spare so the budget, not pagmo's count, ends a run.
unsigned Span(const PagmoAlgorithmInfo& info, const Budget& budget, int population) {
  double evaluations = 1000.0 * population;  // no evaluation or generation limit: wall time
  if (budget.max_evaluations > 0) {
    evaluations = static_cast<double>(budget.max_evaluations - population);
  } else if (budget.max_generations > 0) {
    evaluations = static_cast<double>(budget.max_generations) * population;
  }
  evaluations = std::max(evaluations, 1.0);
  double per_generation = population;
  switch (info.schedule) {
    case PagmoSchedule::kTwicePerIndividual:
      per_generation = 2.0 * population;
      break;
    case PagmoSchedule::kOnePerGeneration:
      per_generation = 1;
      break;
    case PagmoSchedule::kAnnealing:
    case PagmoSchedule::kEvaluations:
      per_generation = 1;
      break;
    case PagmoSchedule::kPerIndividual:
      break;
  }
  const double span = std::ceil(evaluations / per_generation) + 1;
  return static_cast<unsigned>(std::min(span, 4.0e9));
}

}  // namespace

bool PagmoOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& what) {
    if (why) *why = what;
    return false;
  };
  const PagmoAlgorithmInfo* info = FindPagmoAlgorithm(algorithm);
  if (!info) return fail("unknown pagmo algorithm '" + algorithm + "'");
  if (population != 0 && (population < info->min_population || population > 1000000)) {
    return fail("population: expected 0 (the default) or an integer in [" +
                std::to_string(info->min_population) + ", 1000000], got " +
                std::to_string(population));
  }
  for (const PagmoNumber& p : info->numbers) {
    auto it = numbers.find(p.key);
    if (it == numbers.end()) return fail(p.key + ": missing");
    const double v = it->second;
    if (!(v >= p.min && v <= p.max) || (p.integer && v != std::round(v))) {
      return fail(p.key + ": out of range");
    }
  }
  for (const PagmoChoice& c : info->choices) {
    auto it = choices.find(c.key);
    if (it == choices.end() ||
        std::find(c.names.begin(), c.names.end(), it->second) == c.names.end()) {
      return fail(c.key + ": not one of its choices");
    }
  }
  try {
    MakeAlgorithm(*this, 10, 2, 0);
  } catch (const std::invalid_argument& e) {
    return fail(PagmoWhat(e.what()));
  }
  return true;
}

PagmoOptions PagmoOptions::Defaults(const std::string& algorithm) {
  const PagmoAlgorithmInfo* info = FindPagmoAlgorithm(algorithm);
  if (!info) throw OptimizerConfigError("", "unknown pagmo algorithm '" + algorithm + "'");
  PagmoOptions o;
  o.algorithm = algorithm;
  for (const PagmoNumber& p : info->numbers) o.numbers[p.key] = p.fallback;
  for (const PagmoChoice& c : info->choices) o.choices[c.key] = c.fallback;
  return o;
}

PagmoOptions PagmoOptions::FromJson(const std::string& algorithm, const nlohmann::json& params) {
  PagmoOptions o = Defaults(algorithm);
  const PagmoAlgorithmInfo& info = *FindPagmoAlgorithm(algorithm);
  ParamReader r("pagmo:" + algorithm, params);
  o.population = static_cast<int>(r.Int("population", 0, 0, 1000000));
  for (const PagmoNumber& p : info.numbers) {
    double& v = o.numbers[p.key];
    v = p.integer
            ? static_cast<double>(r.Int(p.key, std::llround(p.fallback),
                                        static_cast<int64_t>(p.min), static_cast<int64_t>(p.max)))
            : r.Double(p.key, p.fallback, p.min, p.max);
  }
  for (const PagmoChoice& c : info.choices) o.choices[c.key] = r.Choice(c.key, c.fallback, c.names);
  r.Finish();
  if (o.population != 0 && o.population < info.min_population) {
    throw OptimizerConfigError("population", "pagmo:" + algorithm + ": population: at least " +
                                                 std::to_string(info.min_population));
  }
  if (o.population % info.population_multiple != 0) {
    throw OptimizerConfigError("population", "pagmo:" + algorithm + ": population: a multiple of " +
                                                 std::to_string(info.population_multiple));
  }
  std::string why;
  if (!o.IsValid(&why)) throw OptimizerConfigError("", "pagmo:" + algorithm + ": " + why);
  return o;
}

PagmoOptimizer::PagmoOptimizer(PagmoOptions options) : options_(std::move(options)) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("pagmo: " + why);
}

int PagmoOptimizer::PopulationSize() const {
  const int fallback = FindPagmoAlgorithm(options_.algorithm)->default_population;
  return options_.population > 0 ? options_.population : fallback;
}

OptimizeResult PagmoOptimizer::Minimize(BatchObjective& objective, const Budget& budget,
                                        Observer* observer) {
  RequireInitialized();
  const PagmoAlgorithmInfo& info = *FindPagmoAlgorithm(options_.algorithm);
  const int size = PopulationSize();
  const int n = bounds_.Dimension();
  LoopEvaluator evaluator(objective, budget, observer, size);
  EvaluationChannel channel;
  channel.evaluator = &evaluator;
  ParetoArchive archive;
  if (info.multi_objective) {
    channel.objectives = objective.NumObjectives();
    if (channel.objectives < 2) {
      evaluator.Stop(StopReason::kFailure, Name() + " needs a problem with at least 2 objectives");
      return evaluator.Finish(Name(), seed_, StopReason::kFailure, "");
    }
    channel.function = MultiObjectiveFunction(objective, channel, archive);
    evaluator.set_front(&archive.points());
  } else {
    channel.function = [&objective](const std::vector<Vector>& batch) {
      return objective.EvaluateBatch(batch);
    };
  }

  // The initial population: a warm start first (when given), the rest uniform in the bounds
  // from walkopt's generator, evaluated as one batch.
  std::vector<Vector> xs;
  if (start_point()) xs.push_back(StartPoint(false));
  Rng rng(DeriveSeed(seed_, 1));
  while (static_cast<int>(xs.size()) < size) {
    Vector x(n);
    for (int i = 0; i < n; ++i) x[i] = rng.Uniform(bounds_.lower[i], bounds_.upper[i]);
    xs.push_back(std::move(x));
  }
  const std::vector<double> fs = evaluator.EvaluateWith(xs, channel.function);
  if (fs.size() == xs.size() && !evaluator.stopped()) {
    const auto pagmo_seed = static_cast<unsigned>(DeriveSeed(seed_, 2));
    pagmo::problem problem{EvaluatorProblem{&channel, bounds_.lower, bounds_.upper}};
    pagmo::population population{problem, 0u, pagmo_seed};
    for (size_t i = 0; i < xs.size(); ++i) {
      population.push_back(xs[i], channel.objectives > 1 ? channel.last[i] : Vector{fs[i]});
    }
    try {
      pagmo::algorithm algorithm = MakeAlgorithm(options_, Span(info, budget, size), n, pagmo_seed);
      algorithm.evolve(population);
    } catch (const RunStopped&) {
      // the evaluator holds the reason
    } catch (const std::exception& e) {
      evaluator.Stop(StopReason::kFailure, "pagmo: " + PagmoWhat(e.what()));
    }
  }
  OptimizeResult result = evaluator.Finish(Name(), seed_, StopReason::kConverged,
                                           "pagmo: " + info.name + " ended on its own criteria");
  result.front = archive.points();
  Record(result);
  return result;
}

}  // namespace walkopt
