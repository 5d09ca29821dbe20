// Options in the style of Ceres: defaults in the struct, IsValid(why), constructors that refuse
// invalid options, FromJson mapping keys onto the same fields.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "optimizers/ceres_optimizer.h"
#include "optimizers/cmaes.h"
#include "optimizers/ga.h"
#include "optimizers/nlopt_optimizer.h"
#include "optimizers/random_search.h"
#include "optimizers/registry.h"
#include "optimizers/trust_region_bo.h"

namespace walkopt {
namespace {

TEST(OptionsTest, DefaultsAreValid) {
  std::string why = "unchanged";
  EXPECT_TRUE(GaOptions().IsValid(&why));
  EXPECT_TRUE(CmaesOptions().IsValid(&why));
  EXPECT_TRUE(RandomSearchOptions().IsValid(&why));
  EXPECT_TRUE(TrustRegionBoOptions().IsValid(&why));
  EXPECT_TRUE(NloptOptions().IsValid(&why));
  EXPECT_TRUE(CeresOptions().IsValid(&why));
  EXPECT_EQ(why, "unchanged");  // untouched when valid
}

TEST(OptionsTest, FromJsonOfNothingIsTheDefaults) {
  const GaOptions ga = GaOptions::FromJson(nlohmann::json::object());
  EXPECT_EQ(ga.population, GaOptions().population);
  EXPECT_EQ(ga.bound_handling, GaOptions().bound_handling);
  EXPECT_EQ(ga.selection, GaOptions().selection);
  const CmaesOptions cmaes = CmaesOptions::FromJson(nlohmann::json::object());
  EXPECT_EQ(cmaes.restarts, CmaesOptions().restarts);
  EXPECT_EQ(cmaes.bound_handling, CmaesOptions().bound_handling);
  EXPECT_EQ(cmaes.tolerances.max_generations, CmaesOptions().tolerances.max_generations);
  const TrustRegionBoOptions turbo = TrustRegionBoOptions::FromJson(nlohmann::json::object());
  EXPECT_EQ(turbo.kernel, TrustRegionBoOptions().kernel);
  EXPECT_EQ(turbo.length_min, TrustRegionBoOptions().length_min);
  const NloptOptions nlopt = NloptOptions::FromJson("GN_CRS2_LM", nlohmann::json::object());
  EXPECT_EQ(nlopt.population, NloptOptions().population);
  EXPECT_EQ(nlopt.random_start, NloptOptions().random_start);
}

TEST(OptionsTest, IsValidNamesTheFirstBadField) {
  GaOptions ga;
  ga.population = 1;
  std::string why;
  EXPECT_FALSE(ga.IsValid(&why));
  EXPECT_EQ(why, "population must be an integer in [2, 1000000], got 1");
  ga.population = 10;
  ga.elitism = 10;  // its range follows the population
  EXPECT_FALSE(ga.IsValid(&why));
  EXPECT_EQ(why, "elitism must be an integer in [0, 9], got 10");

  CmaesOptions cmaes;
  cmaes.sigma0 = 0;
  EXPECT_FALSE(cmaes.IsValid(&why));
  EXPECT_EQ(why, "sigma0 must be a number in (0.0, 10.0], got 0.0");

  TrustRegionBoOptions turbo;
  turbo.kernel = "matern";
  EXPECT_FALSE(turbo.IsValid(&why));
  EXPECT_EQ(why, "kernel must be one of isotropic|ard, got 'matern'");
  turbo = TrustRegionBoOptions();
  turbo.length_init = turbo.length_min / 2;
  EXPECT_FALSE(turbo.IsValid(&why));
  EXPECT_EQ(why, "needs length_min <= length_init <= length_max");

  NloptOptions nlopt;
  nlopt.algorithm = "LN_NOPE";
  EXPECT_FALSE(nlopt.IsValid(&why));
  EXPECT_EQ(why, "unknown NLopt algorithm 'LN_NOPE'");

  CeresOptions ceres;
  ceres.objective_lower_bound = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(ceres.IsValid(nullptr));  // a null reason is allowed
}

TEST(OptionsTest, ConstructorsRefuseInvalidOptions) {
  GaOptions ga;
  ga.mutation_probability = 2;
  EXPECT_THROW(SteadyStateGa{ga}, std::invalid_argument);
  CmaesOptions cmaes;
  cmaes.reevaluations = 0;
  EXPECT_THROW(Cmaes{cmaes}, std::invalid_argument);
  RandomSearchOptions random;
  random.batch_size = 0;
  try {
    RandomSearch search(random);
    FAIL() << "accepted batch_size 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "random: batch_size must be an integer in [1, 1000000], got 0");
  }
  TrustRegionBoOptions turbo;
  turbo.candidates = 0;
  EXPECT_THROW(TrustRegionBo{turbo}, std::invalid_argument);
  NloptOptions nlopt;
  nlopt.xtol_rel = -1;
  EXPECT_THROW(NloptOptimizer{nlopt}, std::invalid_argument);
  CeresOptions ceres;
  ceres.max_iterations = 0;
  EXPECT_THROW(CeresOptimizer{ceres}, std::invalid_argument);
}

TEST(OptionsTest, TurboCrossFieldConditionKeepsItsKey) {
  try {
    MakeOptimizer("turbo", {{"length_init", 0.001}});
    FAIL() << "accepted length_init below length_min";
  } catch (const OptimizerConfigError& e) {
    EXPECT_EQ(e.key(), "length_init");
    EXPECT_EQ(std::string(e.what()), "needs length_min <= length_init <= length_max");
  }
}

}  // namespace
}  // namespace walkopt
