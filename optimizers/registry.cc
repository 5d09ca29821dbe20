#include "optimizers/registry.h"

#include "optimizers/ceres_optimizer.h"
#include "optimizers/cmaes.h"
#include "optimizers/ga.h"
#include "optimizers/nlopt_optimizer.h"
#include "optimizers/pagmo_optimizer.h"
#include "optimizers/random_search.h"
#include "optimizers/trust_region_bo.h"

namespace walkopt {
namespace {

const std::string kNloptPrefix = "nlopt:";
const std::string kPagmoPrefix = "pagmo:";

bool IsNlopt(const std::string& name) { return name.rfind(kNloptPrefix, 0) == 0; }
bool IsPagmo(const std::string& name) { return name.rfind(kPagmoPrefix, 0) == 0; }

}  // namespace

std::vector<std::string> OptimizerNames() {
  std::vector<std::string> names = {"ga", "cmaes", "turbo", "random"};
  for (const std::string& a : NloptOptimizer::Algorithms()) names.push_back(kNloptPrefix + a);
  names.push_back("ceres:lsq");
  names.push_back("ceres:lbfgs");
  for (const PagmoAlgorithmInfo& a : PagmoAlgorithms()) names.push_back(kPagmoPrefix + a.name);
  return names;
}

std::string DescribeOptimizer(const std::string& name) {
  if (name == "ga") {
    return "steady-state GA as in the paper (GAlib 2.4.7): pop 150, 80% replacement, BLX-0.5, "
           "Gaussian mutation 5%, roulette on linearly scaled fitness";
  }
  if (name == "cmaes") {
    return "CMA-ES (Hansen 2016 defaults) with bound penalty/mirror, IPOP/BIPOP restarts, "
           "re-evaluation for noise";
  }
  if (name == "random") return "uniform random search in the bounds (baseline)";
  if (name == "turbo") {
    return "trust-region Bayesian optimization (TuRBO-1): Matern-5/2 GP, Thompson-sampled "
           "batches in a box around the best point, restarts when the box collapses";
  }
  if (name == "ceres:lsq") {
    return "Ceres trust-region least squares on the objective's residuals, central "
           "differences, bounds as parameter bounds";
  }
  if (name == "ceres:lbfgs") {
    return "Ceres L-BFGS over a sine bound transform, central-difference gradient evaluated "
           "as one parallel batch";
  }
  if (IsNlopt(name)) {
    const std::string d = NloptOptimizer::Describe(name.substr(kNloptPrefix.size()));
    if (!d.empty()) return d;
  }
  if (IsPagmo(name)) {
    const PagmoAlgorithmInfo* a = FindPagmoAlgorithm(name.substr(kPagmoPrefix.size()));
    if (a) return "pagmo2 " + a->name + ": " + a->description;
  }
  return "unknown optimizer";
}

std::unique_ptr<Optimizer> MakeOptimizer(const std::string& name, const nlohmann::json& params) {
  if (name == "ga") return std::make_unique<SteadyStateGa>(GaOptions::FromJson(params));
  if (name == "cmaes") return std::make_unique<Cmaes>(CmaesOptions::FromJson(params));
  if (name == "turbo") {
    return std::make_unique<TrustRegionBo>(TrustRegionBoOptions::FromJson(params));
  }
  if (name == "random") {
    return std::make_unique<RandomSearch>(RandomSearchOptions::FromJson(params));
  }
  if (name == "ceres:lsq") {
    return std::make_unique<CeresOptimizer>(
        CeresOptions::FromJson(CeresOptions::Method::kLeastSquares, params));
  }
  if (name == "ceres:lbfgs") {
    return std::make_unique<CeresOptimizer>(
        CeresOptions::FromJson(CeresOptions::Method::kLbfgs, params));
  }
  if (IsNlopt(name)) {
    const std::string algorithm = name.substr(kNloptPrefix.size());
    for (const std::string& a : NloptOptimizer::Algorithms()) {
      if (a == algorithm) {
        return std::make_unique<NloptOptimizer>(NloptOptions::FromJson(algorithm, params));
      }
    }
  }
  if (IsPagmo(name) && FindPagmoAlgorithm(name.substr(kPagmoPrefix.size()))) {
    return std::make_unique<PagmoOptimizer>(
        PagmoOptions::FromJson(name.substr(kPagmoPrefix.size()), params));
  }
  std::string known;
  for (const std::string& n : OptimizerNames()) known += (known.empty() ? "" : ", ") + n;
  throw OptimizerConfigError("", "unknown optimizer '" + name + "'; known: " + known);
}

}  // namespace walkopt
