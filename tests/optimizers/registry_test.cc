#include "optimizers/registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace walkopt {
namespace {

bool Has(const std::vector<std::string>& names, const std::string& n) {
  return std::find(names.begin(), names.end(), n) != names.end();
}

TEST(RegistryTest, ListsEveryFamily) {
  const std::vector<std::string> names = OptimizerNames();
  for (const char* n : {"ga",
                        "cmaes",
                        "random",
                        "nlopt:LN_BOBYQA",
                        "nlopt:LN_COBYLA",
                        "nlopt:LN_NELDERMEAD",
                        "nlopt:LN_SBPLX",
                        "nlopt:LN_NEWUOA_BOUND",
                        "nlopt:LN_PRAXIS",
                        "nlopt:GN_DIRECT",
                        "nlopt:GN_DIRECT_L",
                        "nlopt:GN_DIRECT_L_RAND",
                        "nlopt:GN_CRS2_LM",
                        "nlopt:GN_ISRES",
                        "nlopt:GN_ESCH",
                        "nlopt:GN_MLSL_LDS",
                        "ceres:lsq",
                        "ceres:lbfgs",
                        "pagmo:sade",
                        "pagmo:pso_gen",
                        "pagmo:gwo",
                        "pagmo:bee_colony",
                        "pagmo:xnes"}) {
    EXPECT_TRUE(Has(names, n)) << n;
  }
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
}

TEST(RegistryTest, EveryNameIsDescribedAndConstructible) {
  for (const std::string& name : OptimizerNames()) {
    const std::string d = DescribeOptimizer(name);
    EXPECT_FALSE(d.empty()) << name;
    EXPECT_EQ(d.find('\n'), std::string::npos) << name;
    EXPECT_NE(d, "unknown optimizer") << name;
    const auto optimizer = MakeOptimizer(name);
    EXPECT_EQ(optimizer->Name(), name);
    const bool library_loop = name.rfind("nlopt:", 0) == 0 || name.rfind("ceres:", 0) == 0 ||
                              name.rfind("pagmo:", 0) == 0;
    EXPECT_EQ(optimizer->OwnsLoop(), library_loop) << name;
  }
  EXPECT_EQ(DescribeOptimizer("nope"), "unknown optimizer");
}

// The error names the key, for "file: optimizer.params.key: ..." reports.
OptimizerConfigError ErrorFor(const std::string& name, const nlohmann::json& params) {
  try {
    MakeOptimizer(name, params);
  } catch (const OptimizerConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << name << " " << params.dump();
  return OptimizerConfigError("", "");
}

TEST(RegistryTest, UnknownKeyIsReportedWithTheExactMessage) {
  const OptimizerConfigError e = ErrorFor("ga", {{"populaton", 100}});
  EXPECT_EQ(e.key(), "populaton");
  EXPECT_STREQ(e.what(), "unknown parameter 'populaton' for optimizer 'ga'");
  EXPECT_EQ(ErrorFor("cmaes", {{"lambda", 10}}).key(), "lambda");
  EXPECT_EQ(ErrorFor("random", {{"population", 10}}).key(), "population");
  EXPECT_EQ(ErrorFor("ceres:lbfgs", {{"objective_lower_bound", 0}}).key(),
            "objective_lower_bound");  // lsq only
  // MLSL-only and population-only parameters are unknown elsewhere.
  EXPECT_EQ(ErrorFor("nlopt:LN_BOBYQA", {{"local_algorithm", "LN_SBPLX"}}).key(),
            "local_algorithm");
  EXPECT_EQ(ErrorFor("nlopt:GN_DIRECT", {{"population", 20}}).key(), "population");
}

TEST(RegistryTest, WrongTypesAndRangesNameTheKey) {
  struct Bad {
    std::string name;
    nlohmann::json params;
    std::string key;
  };
  for (const Bad& b : std::vector<Bad>{
           {"ga", {{"population", "many"}}, "population"},
           {"ga", {{"population", 1}}, "population"},
           {"ga", {{"population", 10.5}}, "population"},
           {"ga", {{"replacement", 0}}, "replacement"},
           {"ga", {{"crossover_probability", 1.5}}, "crossover_probability"},
           {"ga", {{"bound_handling", "wrap"}}, "bound_handling"},
           {"ga", {{"mutation_stddev_relative", 1}}, "mutation_stddev_relative"},
           {"ga", {{"scaling_multiplier", 1.0}}, "scaling_multiplier"},
           {"ga", {{"selection", "rank"}}, "selection"},
           {"ga", {{"elitism", 150}}, "elitism"},
           {"cmaes", {{"sigma0", 0}}, "sigma0"},
           {"cmaes", {{"restarts", "lpop"}}, "restarts"},
           {"cmaes", {{"reevaluations", 0}}, "reevaluations"},
           {"cmaes", {{"popsize", -3}}, "popsize"},
           {"random", {{"batch_size", 0}}, "batch_size"},
           {"nlopt:GN_MLSL_LDS", {{"local_algorithm", "GN_DIRECT"}}, "local_algorithm"},
           {"nlopt:LN_BOBYQA", {{"initial_step", -1}}, "initial_step"},
           {"ceres:lsq", {{"step", 0}}, "step"},
           {"ceres:lsq", {{"objective_lower_bound", "low"}}, "objective_lower_bound"},
       }) {
    const OptimizerConfigError e = ErrorFor(b.name, b.params);
    EXPECT_EQ(e.key(), b.key) << b.name << " " << b.params.dump() << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(b.key), std::string::npos) << e.what();
  }
  const OptimizerConfigError e = ErrorFor("ga", {{"population", "many"}});
  EXPECT_STREQ(e.what(),
               "parameter 'population' of optimizer 'ga' must be an integer in [2, 1000000], "
               "got \"many\"");
}

TEST(RegistryTest, UnknownNameAndNonObjectParams) {
  const OptimizerConfigError e = ErrorFor("nlopt:LD_LBFGS", {});
  EXPECT_EQ(e.key(), "");
  EXPECT_NE(std::string(e.what()).find("unknown optimizer 'nlopt:LD_LBFGS'"), std::string::npos);
  EXPECT_EQ(ErrorFor("ga", nlohmann::json::array({1, 2})).key(), "");
  EXPECT_NO_THROW(MakeOptimizer("ga", nullptr));  // YAML "params:" with nothing
}

TEST(RegistryTest, AcceptsEveryDocumentedParameter) {
  EXPECT_NO_THROW(MakeOptimizer("ga", {{"population", 150},
                                       {"replacement", 0.8},
                                       {"crossover_probability", 0.9},
                                       {"blx_alpha", 0.5},
                                       {"bound_handling", "none"},
                                       {"mutation_probability", 0.05},
                                       {"mutation_stddev", 1.0},
                                       {"mutation_stddev_relative", false},
                                       {"scaling_multiplier", 1.2},
                                       {"selection", "roulette"},
                                       {"tournament_size", 2},
                                       {"elitism", 0},
                                       {"convergence_threshold", 0.01},
                                       {"convergence_generations", 1},
                                       {"evaluate_copies", false}}));
  EXPECT_NO_THROW(MakeOptimizer("cmaes", {{"popsize", 12},
                                          {"sigma0", 0.3},
                                          {"initial_mean", "random"},
                                          {"restarts", "bipop"},
                                          {"max_restarts", 5},
                                          {"popsize_factor", 2.0},
                                          {"reevaluations", 3},
                                          {"bound_handling", "mirror"},
                                          {"tolfun", 1e-11},
                                          {"tolx", 1e-11},
                                          {"tolupsigma", 1e20},
                                          {"tolconditioncov", 1e14},
                                          {"max_generations_per_run", 1000}}));
  EXPECT_NO_THROW(MakeOptimizer("random", {{"batch_size", 32}}));
  EXPECT_NO_THROW(MakeOptimizer("nlopt:GN_MLSL_LDS", {{"initial_step", 0.05},
                                                      {"initial_x", "random"},
                                                      {"xtol_rel", 1e-8},
                                                      {"ftol_rel", 1e-9},
                                                      {"ftol_abs", 0},
                                                      {"population", 4},
                                                      {"observer_interval", 50},
                                                      {"local_algorithm", "LN_SBPLX"},
                                                      {"local_xtol_rel", 1e-5},
                                                      {"local_ftol_rel", 1e-7}}));
  EXPECT_NO_THROW(MakeOptimizer("ceres:lsq", {{"step", 1e-2},
                                              {"initial_x", "center"},
                                              {"max_iterations", 100},
                                              {"function_tolerance", 1e-8},
                                              {"gradient_tolerance", 1e-10},
                                              {"parameter_tolerance", 1e-8},
                                              {"objective_lower_bound", -300},
                                              {"observer_interval", 11}}));
}

}  // namespace
}  // namespace walkopt
