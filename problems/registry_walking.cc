#include "base/config_reader.h"
#include "problems/walking_problem.h"

namespace walkopt {

// The `type: walking` branch of MakeProblem (registry.cc), kept apart so the registry proper
// depends on the walking problem through this one function only.
std::unique_ptr<Problem> MakeWalkingProblemFromConfig(const ConfigReader& problem) {
  return WalkingProblem::FromConfig(problem);
}

}  // namespace walkopt
