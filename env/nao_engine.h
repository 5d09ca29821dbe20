#ifndef WALKOPT_ENV_NAO_ENGINE_H_
#define WALKOPT_ENV_NAO_ENGINE_H_

// Internal to env/: includes Simbody (C++17 only), through NaoSystem.

#include <string>
#include <vector>

#include "env/nao_system.h"
#include "env/physics_engine.h"

namespace walkopt {

// Both engines build the robot as a NaoSystem (the merged tree, its limits, geometry and
// servos) and describe it from there; Simbody also simulates it, MuJoCo is given its tree.
class NaoEngine : public PhysicsEngine {
 public:
  const std::vector<std::string>& actuated() const override { return nao_.actuated(); }
  const std::vector<double>& lower() const override { return nao_.lower(); }
  const std::vector<double>& upper() const override { return nao_.upper(); }
  const std::vector<double>& initial_angles() const override { return nao_.initial_angles(); }
  const std::vector<std::string>& body_names() const override { return nao_.body_names(); }
  const ModelGeometry& Geometry() const override { return nao_.Geometry(); }
  const Terrain& terrain() const override { return nao_.terrain(); }

 protected:
  NaoEngine(const UrdfModel& urdf, const EnvConfig& config) : nao_(urdf, config) {}
  NaoSystem& nao() { return nao_; }
  const NaoSystem& nao() const { return nao_; }

 private:
  NaoSystem nao_;
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_NAO_ENGINE_H_
