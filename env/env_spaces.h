#ifndef WALKOPT_ENV_ENV_SPACES_H_
#define WALKOPT_ENV_ENV_SPACES_H_

// The environment's observation and action spaces as data (WalkingEnv::ObservationSpace,
// ActionSpace), built from the observation's layout and the actuated joints' limits.

#include <string>
#include <vector>

#include "env/observation_layout.h"
#include "env/walking_env.h"

namespace walkopt {

BoxSpace MakeObservationSpace(const ObservationLayout& layout);
BoxSpace MakeActionSpace(const std::vector<std::string>& joints, const std::vector<double>& lower,
                         const std::vector<double>& upper);

}  // namespace walkopt

#endif  // WALKOPT_ENV_ENV_SPACES_H_
