#ifndef WALKOPT_ENV_ENV_SPACES_H_
#define WALKOPT_ENV_ENV_SPACES_H_

// The environment's observation and action spaces as data (WalkingEnv::ObservationSpace,
// ActionSpace), built from the actuated joints and their limits.

#include <string>
#include <vector>

#include "env/walking_env.h"

namespace walkopt {

BoxSpace MakeObservationSpace(const std::vector<std::string>& joints);
BoxSpace MakeActionSpace(const std::vector<std::string>& joints, const std::vector<double>& lower,
                         const std::vector<double>& upper);

}  // namespace walkopt

#endif  // WALKOPT_ENV_ENV_SPACES_H_
