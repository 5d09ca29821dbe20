#include "env/physics_engine.h"

namespace walkopt {

std::unique_ptr<PhysicsEngine> MakePhysicsEngine(const EnvConfig& config, const UrdfModel& urdf) {
  if (config.engine == "mujoco") return MakeMujocoEngine(config, urdf);
  return MakeSimbodyEngine(config, urdf);
}

}  // namespace walkopt
