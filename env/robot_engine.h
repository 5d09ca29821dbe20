#ifndef WALKOPT_ENV_ROBOT_ENGINE_H_
#define WALKOPT_ENV_ROBOT_ENGINE_H_

// Internal to env/: the base of every engine. It holds the robot (RobotModel, built once from
// the URDF and the configuration) and the terrain, and answers the robot's questions from
// them, so an engine only builds its world from model() and simulates it.

#include <array>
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

// An engine whose world takes the servo targets and the torso push each step from the engine
// (MuJoCo, Bullet): it holds them between ticks. (Simbody's forces hold their own.)
class CommandedRobotEngine : public RobotEngine {
 public:
  void SetTargets(const std::vector<double>& targets) override { targets_ = targets; }
  const std::vector<double>& targets() const override { return targets_; }
  void SetPush(const std::array<double, 3>& force, double until) override {
    push_ = force;
    push_until_ = until;
  }

 protected:
  using RobotEngine::RobotEngine;
  // An episode's start: the targets hold `pose`, no push.
  void ResetCommands(const std::vector<double>& pose) {
    targets_ = pose;
    push_ = {0, 0, 0};
    push_until_ = -1;
  }
  bool PushActive(double now) const { return now <= push_until_; }
  const std::array<double, 3>& push() const { return push_; }

 private:
  std::vector<double> targets_;
  std::array<double, 3> push_{0, 0, 0};
  double push_until_ = -1;
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_ROBOT_ENGINE_H_
