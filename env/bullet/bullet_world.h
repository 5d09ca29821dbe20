#ifndef WALKOPT_ENV_BULLET_BULLET_WORLD_H_
#define WALKOPT_ENV_BULLET_BULLET_WORLD_H_

// Internal to env/bullet: the robot and terrain as Bullet objects, built the way V-REP 3.4
// built them for Bullet 2.83 (docs/engines.md, "Bullet, driven as V-REP drove it"). The robot
// comes in as plain structs (merged bodies, actuated joints, contact geometry): nothing here
// knows which engine described it.

#include <btBulletDynamicsCommon.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "env/bullet/bullet_servo_row.h"
#include "env/bullet_settings.h"
#include "env/env_config.h"
#include "env/terrain.h"
#include "env/walking_env.h"

namespace walkopt {

struct MergedBody;

// One actuated joint: the merged body it moves (its pin), its servo and its range.
struct BulletJointSpec {
  int body = -1;
  ServoSettings servo;
  double lower = 0, upper = 0;
};

// A sole box (m, in its body's frame, axis-aligned there).
struct SoleBox {
  int body;
  int foot;
  std::array<double, 3> center, half;
};

// V-REP's sole: four 15 mm boxes per foot. The V-REP URDF stores each box as four corner
// spheres of equal radius at one height (l_sole_box<k>_corner<c>, in ModelGeometry::spheres
// order); the box spans the corners' rectangle grown by the radius, its bottom at the spheres'
// bottom, `height` tall. Empty when the feet are not boxes (the datasheet's sole spheres).
std::vector<SoleBox> SoleBoxesFromCorners(const ModelGeometry& geometry, bool vrep_boxes,
                                          double height);

struct BulletWorldSpec {
  const std::vector<MergedBody>* bodies = nullptr;
  std::vector<BulletJointSpec> joints;
  const ModelGeometry* geometry = nullptr;
  std::vector<SoleBox> sole_boxes;  // when not empty, the feet's spheres are replaced by these
  const Terrain* terrain = nullptr;
  BulletSettings settings;
  double gravity = 9.81;
};

// A discrete dynamics world whose contacts get Bullet 2.83's per-depth ERP before each solve.
class VrepDynamicsWorld;

class BulletWorld {
 public:
  // The robot posed at `pose` (actuated joints), torso upright at x = y = 0, lowered so its
  // lowest sole point touches the terrain; every body at rest; robot friction `mu`.
  BulletWorld(const BulletWorldSpec& spec, const std::vector<double>& pose, double mu);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  btDiscreteDynamicsWorld& world();
  void Lift(double dz);  // moves every robot body up by dz (m)
  btRigidBody& body(int b) { return *bodies_[b]; }
  const btRigidBody& body(int b) const { return *bodies_[b]; }
  int body_count() const { return static_cast<int>(bodies_.size()); }
  btHingeConstraint& hinge(int i) { return *hinges_[i]; }
  const btHingeConstraint& hinge(int i) const { return *hinges_[i]; }
  // The implicit PD row of a position-law joint (the datasheet servo); null for V-REP's loop.
  BulletServoRow* servo_row(int i) { return servo_rows_[i].get(); }
  // Joint angle in the model's convention: Bullet's hinge angle less V-REP's limit offset.
  double JointQ(int i) const;
  double JointU(int i) const;  // rad/s, child relative to parent
  // The joint's inverse inertia (1/(kg m^2)) between its two bodies alone, about its axis.
  double JointInverseInertia(int i) const;
  std::array<double, 3> JointAxis(int i) const;  // world frame, the model's positive sense
  // The body frame (the merged body's, not its inertia frame): x y z qw qx qy qz.
  std::array<double, 7> BodyFramePose(int b) const;
  // World velocity of body b's frame origin.
  std::array<double, 3> BodyFrameVelocity(int b) const;
  btVector3 BodyFrameOrigin(int b) const;
  // Vertical contact force on each foot (N) in the last step of length `step`.
  void FootForces(double step, double out[2]) const;
  // Which sole boxes (SoleBox order) had a contact point in the last step.
  std::vector<int> TouchingSoleBoxes() const;
  double total_mass() const { return total_mass_; }
  int foot_of(int b) const { return foot_of_[b]; }

 private:
  void BuildTerrain(const Terrain& terrain);
  void AddTerrainSlab(double x0, double z0, double x1, double z1, double y0 = -60, double y1 = 60);
  void BuildFarFloor();
  void BuildBodies(const BulletWorldSpec& spec, const std::vector<double>& pose, double mu);
  void BuildHinges(const BulletWorldSpec& spec);

  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<VrepDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> terrain_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<btTransform> inertia_frame_;  // each body's inertia frame in its body frame
  std::vector<std::unique_ptr<btHingeConstraint>> hinges_;
  std::vector<std::unique_ptr<BulletServoRow>> servo_rows_;  // per joint, null for a motor
  std::vector<int> hinge_parent_, hinge_child_;
  std::vector<double> offset_;                 // V-REP's -min - range/2
  std::vector<btVector3> axis_in_child_;       // the joint axis, child inertia frame
  std::vector<int> foot_of_;                   // per body: 0, 1 or -1
  std::vector<std::array<int, 2>> box_child_;  // per sole box: body, compound child index
  double total_mass_ = 0;
  double floor_restitution_ = 0;
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_BULLET_BULLET_WORLD_H_
