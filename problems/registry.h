#ifndef WALKOPT_PROBLEMS_REGISTRY_H_
#define WALKOPT_PROBLEMS_REGISTRY_H_

#include <memory>
#include <string>
#include <vector>

#include "base/config_reader.h"
#include "problems/problem.h"

namespace walkopt {

// Names of the standard test functions: sphere, ellipsoid, rosenbrock, rastrigin, ackley,
// griewank, schwefel, styblinski_tang.
std::vector<std::string> TestProblemNames();

// A test function by name and dimension, optionally wrapped in seeded additive Gaussian noise
// (noise_stddev > 0). Throws ConfigError-free std::invalid_argument for unknown names.
std::unique_ptr<Problem> MakeTestProblem(const std::string& name, int dimension,
                                         double noise_stddev = 0.0);

// The `problem:` mapping of a study config:
//   problem: {type: walking, ...}            -> WalkingProblem::FromConfig
//   problem: {type: rosenbrock, dimension: 10, noise_stddev: 0}
//   problem: {type: zdt1, dimension: 30, reference_point: [1.1, 1.1]}  (zdt1/2/3, dtlz2 with
//            `objectives: m`; multi-objective, problems/multi_objective_functions.h)
// Throws ConfigError with file and key path.
std::unique_ptr<Problem> MakeProblem(const ConfigReader& problem);

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_REGISTRY_H_
