#ifndef WALKOPT_ENV_ROBOT_ENGINE_H_
#define WALKOPT_ENV_ROBOT_ENGINE_H_

// Internal to env/: the base of every engine. It holds the robot (RobotModel, built once from
// the URDF and the configuration) and the terrain, and answers the robot's questions from
// them, so an engine only builds its world from model() and simulates it.

#include <string>
#include <vector>

#include "env/physics_engine.h"
#include "env/robot_model.h"
#include "env/servo_work.h"
#include "env/terrain.h"

namespace walkopt {

class RobotEngine : public PhysicsEngine {
 public:
  const std::vector<std::string>& actuated() const override { return model_.actuated(); }
  const std::vector<double>& lower() const override { return model_.lower(); }
  const std::vector<double>& upper() const override { return model_.upper(); }
  const std::vector<double>& initial_angles() const override { return model_.initial_angles(); }
  const std::vector<std::string>& body_names() const override { return model_.body_names(); }
  const ModelGeometry& Geometry() const override { return model_.Geometry(); }
  const Terrain& terrain() const override { return terrain_; }
  ServoWork servo_work() const override { return work_.work(); }

 protected:
  RobotEngine(const UrdfModel& urdf, const EnvConfig& config)
      : terrain_(config.terrain), model_(urdf, config) {}
  const RobotModel& model() const { return model_; }
  // Every engine meters its servos' work here, step by step; Start resets it.
  ServoWorkMeter& work_meter() { return work_; }

 private:
  Terrain terrain_;
  RobotModel model_;
  ServoWorkMeter work_;
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_ROBOT_ENGINE_H_
