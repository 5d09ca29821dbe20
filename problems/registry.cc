#include "problems/registry.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "problems/multi_objective_functions.h"
#include "problems/noisy_problem.h"
#include "problems/test_functions.h"

namespace walkopt {

// Defined in registry_walking.cc: the one file of the registry that sees the walking problem.
std::unique_ptr<Problem> MakeWalkingProblemFromConfig(const ConfigReader& problem);

std::vector<std::string> TestProblemNames() { return TestFunction::Names(); }

std::unique_ptr<Problem> MakeTestProblem(const std::string& name, int dimension,
                                         double noise_stddev) {
  if (!(noise_stddev >= 0) || !std::isfinite(noise_stddev)) {
    throw std::invalid_argument("noise_stddev must be finite and >= 0");
  }
  std::unique_ptr<Problem> problem = TestFunction::Create(name, dimension);
  if (noise_stddev > 0) problem = std::make_unique<NoisyProblem>(std::move(problem), noise_stddev);
  return problem;
}

namespace {

// problem: {type: zdt1, dimension: 30, reference_point: [1.1, 1.1]}; dtlz2 also `objectives`.
std::unique_ptr<Problem> MakeMultiObjectiveProblem(const ConfigReader& problem,
                                                   const std::string& type) {
  const int64_t dimension = problem.GetInt("dimension", 10);
  if (dimension < 1 || dimension > 1000000) {
    problem.Fail("dimension", "must be between 1 and 1000000, got " + std::to_string(dimension));
  }
  int64_t objectives = 2;
  if (type == "dtlz2") {
    objectives = problem.GetInt("objectives", 3);
    if (objectives < 2 || objectives > 20) {
      problem.Fail("objectives", "must be between 2 and 20, got " + std::to_string(objectives));
    }
  }
  if (dimension < (type == "dtlz2" ? objectives : 2)) {
    problem.Fail("dimension", type + " needs a dimension >= " +
                                  std::to_string(type == "dtlz2" ? objectives : 2) + ", got " +
                                  std::to_string(dimension));
  }
  const std::vector<double> reference = problem.GetDoubleList(
      "reference_point", MultiObjectiveFunction::DefaultReference(static_cast<int>(objectives)));
  if (static_cast<int64_t>(reference.size()) != objectives) {
    problem.Fail("reference_point", "has " + std::to_string(reference.size()) +
                                        " values; the problem has " + std::to_string(objectives) +
                                        " objectives");
  }
  for (double v : reference) {
    if (!std::isfinite(v)) problem.Fail("reference_point", "holds a value that is not finite");
  }
  problem.CheckNoUnknownKeys();
  return MultiObjectiveFunction::Create(type, static_cast<int>(dimension),
                                        static_cast<int>(objectives), reference);
}

}  // namespace

std::unique_ptr<Problem> MakeProblem(const ConfigReader& problem) {
  const std::string type = problem.RequireString("type");
  if (type == "walking") return MakeWalkingProblemFromConfig(problem);
  const auto& multi = MultiObjectiveFunction::Names();
  if (std::find(multi.begin(), multi.end(), type) != multi.end()) {
    return MakeMultiObjectiveProblem(problem, type);
  }

  std::vector<std::string> types = TestProblemNames();
  types.insert(types.end(), multi.begin(), multi.end());
  if (std::find(types.begin(), types.end(), type) == types.end()) {
    types.insert(types.begin(), "walking");
    const std::string suggestion = SuggestKey(type, types);
    std::string list;
    for (const auto& t : types) list += (list.empty() ? "" : ", ") + t;
    problem.Fail("type", "unknown problem type '" + type + "'" +
                             (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)") +
                             "; known: " + list);
  }
  const int64_t dimension = problem.GetInt("dimension", 10);
  if (dimension < 1 || dimension > 1000000) {
    problem.Fail("dimension", "must be between 1 and 1000000, got " + std::to_string(dimension));
  }
  const double noise = problem.GetDouble("noise_stddev", 0.0);
  if (noise < 0) {
    std::ostringstream got;
    got << noise;
    problem.Fail("noise_stddev", "must be >= 0, got " + got.str());
  }
  problem.CheckNoUnknownKeys();
  return MakeTestProblem(type, static_cast<int>(dimension), noise);
}

}  // namespace walkopt
